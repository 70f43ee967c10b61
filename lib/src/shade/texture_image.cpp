// shade/texture_image.cpp — texture images: bilinear lookups, mip-map pyramids, trilinear
// filtering by footprint (shade/texture.h, docs/textures.md "Filtering").
//
// Texel (i, j) of a W × H level has its centre at u = (i + 1/2)/W, v = 1 − (j + 1/2)/H (row 0 is
// the top). A lookup turns (u, v) into continuous texel coordinates x = u·W − 1/2,
// y = (1 − v)·H − 1/2, so that a centre is an integer, and blends the four texels around it;
// at a centre the weights are (1, 0, 0, 0) and the texel comes back as stored.
#include "sciagraph/shade/texture.h"

#include <algorithm>
#include <cmath>

namespace sciagraph::shade {

namespace {

// The texel columns (rows) i0 = ⌊x⌋ and i0 + 1, wrapped into [0, n); x ∈ [−1/2, n − 1/2] once u is
// reduced to [0, 1], so a compare does what a remainder would.
void wrap_pair(double x0, int n, int& i0, int& i1) {
  const long long lo = static_cast<long long>(x0);
  if (lo >= -1 && lo < n) {
    i0 = lo < 0 ? n - 1 : static_cast<int>(lo);
    i1 = lo + 1 >= n ? 0 : static_cast<int>(lo + 1);
    return;
  }
  const long long r = ((lo % n) + n) % n;
  i0 = static_cast<int>(r);
  i1 = static_cast<int>((r + 1) % n);
}

}  // namespace

void TextureImage::bilinear(int level, double u, double v, float* out) const {
  const Level& L = levels[static_cast<std::size_t>(std::clamp(level, 0, static_cast<int>(levels.size()) - 1))];
  if (!std::isfinite(u)) u = 0;
  if (!std::isfinite(v)) v = 0;
  // Only the fractional parts matter (images repeat); taking them first keeps x, y small.
  u -= std::floor(u);
  v -= std::floor(v);
  const double x = u * L.width - 0.5, y = (1.0 - v) * L.height - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  int i0, i1, j0, j1;
  wrap_pair(x0, L.width, i0, i1);
  wrap_pair(y0, L.height, j0, j1);
  const int c = channels;
  const float* t00 = &L.texels[(static_cast<std::size_t>(j0) * L.width + i0) * c];
  const float* t10 = &L.texels[(static_cast<std::size_t>(j0) * L.width + i1) * c];
  const float* t01 = &L.texels[(static_cast<std::size_t>(j1) * L.width + i0) * c];
  const float* t11 = &L.texels[(static_cast<std::size_t>(j1) * L.width + i1) * c];
  for (int k = 0; k < c; ++k) {
    const double top = t00[k] + fx * (double(t10[k]) - t00[k]);
    const double bottom = t01[k] + fx * (double(t11[k]) - t01[k]);
    out[k] = static_cast<float>(top + fy * (bottom - top));
  }
}

void TextureImage::sample(double u, double v, double footprint_texels, float* out) const {
  // Level λ = log2(footprint): level 0 up to one texel per pixel, then between ⌊λ⌋ and ⌊λ⌋ + 1.
  const int last = static_cast<int>(levels.size()) - 1;
  if (!(footprint_texels > 1) || last == 0) return bilinear(0, u, v, out);
  const double lambda = std::log2(footprint_texels);
  if (lambda >= last) return bilinear(last, u, v, out);
  const int l0 = static_cast<int>(std::floor(lambda));
  const double f = lambda - l0;
  float a[4], b[4];
  bilinear(l0, u, v, a);
  bilinear(l0 + 1, u, v, b);
  for (int k = 0; k < channels; ++k) out[k] = static_cast<float>(a[k] + f * (double(b[k]) - a[k]));
}

void build_mipmaps(TextureImage& img) {
  img.levels.resize(1);
  const int c = img.channels;
  while (img.levels.back().width > 1 || img.levels.back().height > 1) {
    const TextureImage::Level& s = img.levels.back();
    TextureImage::Level d;
    d.width = (s.width + 1) / 2;
    d.height = (s.height + 1) / 2;
    d.texels.resize(static_cast<std::size_t>(d.width) * d.height * c);
    auto at = [&](int i, int j, int k) {
      return double(s.texels[(static_cast<std::size_t>(j % s.height) * s.width + i % s.width) * c + k]);
    };
    for (int j = 0; j < d.height; ++j)
      for (int i = 0; i < d.width; ++i)
        for (int k = 0; k < c; ++k)
          d.texels[(static_cast<std::size_t>(j) * d.width + i) * c + k] = static_cast<float>(
              0.25 * (at(2 * i, 2 * j, k) + at(2 * i + 1, 2 * j, k) + at(2 * i, 2 * j + 1, k) +
                      at(2 * i + 1, 2 * j + 1, k)));
    img.levels.push_back(std::move(d));
  }
}

}  // namespace sciagraph::shade
