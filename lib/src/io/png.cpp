// io/png.cpp — PNG output and input through libpng's simplified API (see io/png.h).
#include "sciagraph/io/png.h"

#include "sciagraph/core/error.h"

#include <png.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace sciagraph::io {

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("write_png: empty image (" + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + ")");
  const std::size_t need = static_cast<std::size_t>(image.width) * image.height * 3;
  if (image.rgb.size() != need)
    throw std::invalid_argument("write_png: buffer holds " + std::to_string(image.rgb.size()) +
                                " bytes, a " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " RGB image needs " + std::to_string(need));
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(image.width);
  img.height = static_cast<png_uint_32>(image.height);
  img.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_file(&img, path.c_str(), /*convert_to_8bit=*/0, image.rgb.data(),
                                         /*row_stride=*/0, /*colormap=*/nullptr);
  const std::string message = img.message;
  png_image_free(&img);
  if (!ok) throw InputError(path, "", "cannot write PNG: " + (message.empty() ? std::string("libpng error") : message));
}

LoadedImage read_png(const std::string& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  auto fail = [&](const std::string& what) -> InputError {
    const std::string message = img.message;
    png_image_free(&img);
    return InputError(path, "", "cannot read PNG: " + (message.empty() ? what : message));
  };
  if (!png_image_begin_read_from_file(&img, path.c_str())) throw fail("libpng error");
  // Keep what the file has: colour or grey, alpha or not; 16 bits as libpng's linear formats.
  const bool color = (img.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (img.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  const bool wide = (img.format & PNG_FORMAT_FLAG_LINEAR) != 0;  // a 16-bit file
  img.format = (color ? PNG_FORMAT_FLAG_COLOR : 0u) | (alpha ? PNG_FORMAT_FLAG_ALPHA : 0u) |
               (wide ? PNG_FORMAT_FLAG_LINEAR : 0u);
  LoadedImage out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.channels = (color ? 3 : 1) + (alpha ? 1 : 0);
  out.bit_depth = wide ? 16 : 8;
  out.linear = wide;
  const std::size_t n = static_cast<std::size_t>(out.width) * out.height * out.channels;
  out.values.resize(n);
  if (wide) {
    std::vector<std::uint16_t> buf(n);
    if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr)) throw fail("corrupt data");
    // Linear formats come premultiplied by alpha: undo it, so that colour is colour.
    const int c = out.channels;
    for (std::size_t k = 0; k < n; k += static_cast<std::size_t>(c)) {
      const float a = alpha ? buf[k + c - 1] / 65535.0f : 1.0f;
      for (int i = 0; i < c; ++i) {
        float v = buf[k + i] / 65535.0f;
        if (alpha && i < c - 1) v = a > 0 ? std::min(1.0f, v / a) : 0.0f;
        out.values[k + i] = v;
      }
    }
  } else {
    std::vector<std::uint8_t> buf(n);
    if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr)) throw fail("corrupt data");
    for (std::size_t k = 0; k < n; ++k) out.values[k] = buf[k] / 255.0f;
  }
  png_image_free(&img);
  return out;
}

}  // namespace sciagraph::io
