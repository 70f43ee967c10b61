// io/png.cpp — PNG output and input through libpng's simplified API (see io/png.h).
#include "sciagraph/io/png.h"

#include "sciagraph/core/error.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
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
  img.flags = PNG_IMAGE_FLAG_FAST;
  const int ok = png_image_write_to_file(&img, path.c_str(), /*convert_to_8bit=*/0, image.rgb.data(),
                                         /*row_stride=*/0, /*colormap=*/nullptr);
  const std::string message = img.message;
  png_image_free(&img);
  if (!ok) throw InputError(path, "", "cannot write PNG: " + (message.empty() ? std::string("libpng error") : message));
}

void write_png16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& rgb, bool srgb) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("write_png16: empty image (" + std::to_string(width) + " x " + std::to_string(height) + ")");
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::invalid_argument("write_png16: " + std::to_string(rgb.size()) + " samples for a " + std::to_string(width) +
                                " x " + std::to_string(height) + " RGB image");
  // The simplified API writes 16-bit only as linear data; the full API writes any samples.
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) throw InputError(path, "", std::string("cannot write PNG: ") + std::strerror(errno));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(fp);
    throw std::runtime_error("write_png16: out of memory");
  }
  std::vector<png_byte> row(static_cast<std::size_t>(width) * 6);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::remove(path.c_str());
    throw InputError(path, "", "cannot write PNG: libpng error");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 16, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb)
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  else
    png_set_gAMA_fixed(png, info, PNG_GAMMA_LINEAR);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    for (int k = 0; k < width * 3; ++k) {  // PNG samples are big-endian
      const std::uint16_t v = rgb[static_cast<std::size_t>(y) * width * 3 + k];
      row[2 * k] = static_cast<png_byte>(v >> 8);
      row[2 * k + 1] = static_cast<png_byte>(v & 0xff);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) throw InputError(path, "", std::string("cannot write PNG: ") + std::strerror(errno));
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
