// io/png.h — an Image (raster.h) as a PNG file, and PNG files read back (texture images).
//
// Writing — input: an 8-bit RGB image and a path. Output: a PNG file (8-bit RGB, non-interlaced,
// written by libpng's simplified API); the bytes read back are the image's bytes, exactly (PNG is
// lossless). Nothing here is approximate. An unwritable path is an InputError naming it; libpng
// removes a file it could not finish.
// Reading — input: a PNG file of any colour type and bit depth (libpng's simplified read API:
// palettes expanded, 1/2/4-bit grey widened). Output: a LoadedImage of floats in [0, 1], one to
// four channels (grey, grey+alpha, RGB, RGBA as the file has them), rows top to bottom. An 8-bit
// file gives its stored values / 255 exactly (sRGB-encoded, as libpng's 8-bit formats are; a file
// tagged with another gamma is converted to sRGB by libpng); a 16-bit file gives linear values
// (libpng's linear formats: an untagged 16-bit file is taken as linear, so its stored values /
// 65535 come back exactly), with alpha un-premultiplied. A missing or corrupt file is an
// InputError naming it.
#pragma once

#include "sciagraph/render/raster.h"

#include <cstdint>
#include <cstddef>
#include <string>
#include <vector>

namespace sciagraph::io {

/// Write `image` to `path` as PNG. \throws InputError(path, "", "cannot write PNG: ...") when the
/// file cannot be written; std::invalid_argument when the image is empty or its buffer does not
/// hold width · height · 3 bytes.
void write_png(const std::string& path, const Image& image);

/// Write 16-bit RGB samples (width · height · 3, rows top to bottom) to `path` as a 16-bit PNG,
/// with an sRGB chunk when `srgb` (the samples are sRGB-encoded) or gAMA 1.0 (linear samples).
/// \throws as write_png.
void write_png16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& rgb, bool srgb);

/// A PNG file's samples as floats in [0, 1].
struct LoadedImage {
  int width = 0, height = 0;
  int channels = 0;   ///< 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  int bit_depth = 8;  ///< 8 or 16: the precision kept (files below 8 bits are widened to 8)
  /// true: values are linear light (16-bit files); false: sRGB-encoded (8-bit files).
  bool linear = false;
  std::vector<float> values;  ///< width · height · channels, row 0 = top
  float at(int x, int y, int c) const {
    return values[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

/// Read `path`. \throws InputError(path, "", "cannot read PNG: ...") when the file is missing,
/// unreadable or not a valid PNG.
LoadedImage read_png(const std::string& path);

}  // namespace sciagraph::io
