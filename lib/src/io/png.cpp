// io/png.cpp — PNG output through libpng's simplified write API (see io/png.h).
#include "sciagraph/io/png.h"

#include "sciagraph/core/error.h"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <string>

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

}  // namespace sciagraph::io
