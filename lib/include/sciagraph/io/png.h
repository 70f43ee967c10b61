// io/png.h — an Image (raster.h) as a PNG file.
//
// Input: an 8-bit RGB image and a path. Output: a PNG file (8-bit RGB, non-interlaced, written
// by libpng's simplified API); the bytes read back are the image's bytes, exactly (PNG is
// lossless). Nothing here is approximate. An unwritable path is an InputError naming it; libpng
// removes a file it could not finish.
#pragma once

#include "sciagraph/render/raster.h"

#include <cstdint>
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

}  // namespace sciagraph::io
