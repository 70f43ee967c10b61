// render/shading.h — the flat shading formula shared by the raster images (raster.cpp) and the
// SVG writers (io/svg.h: shadows.svg, view.svg, painter.svg), so that an SVG and a PNG of the same
// map agree to the byte: colour = C · (kt·It + Σ_lit kr·IZ·Lc·max(0, n̂·l̂) / a), per channel, clamped to [0, 1] and
// rounded to a byte (no gamma). l̂ points toward the light from the face's area centroid; a = 1
// for a sun, a = d + d0 for a point light, d the distance from the light to the centroid;
// |n̂·l̂| for a two-sided face. The sum runs over the lights in their order, starting from 0.0,
// and the ambient term is added last (the raster's order, so doubles round the same way).
// Doubles only: shading is approximate by nature.
#pragma once

#include "sciagraph/core/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sciagraph::shading {

using Rgb = std::array<double, 3>;

inline double dot3(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Area centroid of a planar face (doubles; fan triangulation with signed weights).
inline Vec3d centroid(const Face& f, const Vec3d& n) {
  std::vector<Vec3d> v;
  v.reserve(f.vertices.size());
  for (const auto& p : f.vertices) v.push_back({to_double(p.x()), to_double(p.y()), to_double(p.z())});
  Vec3d avg{0, 0, 0};
  for (const auto& p : v)
    for (int c = 0; c < 3; ++c) avg[c] += p[c] / static_cast<double>(v.size());
  Vec3d acc{0, 0, 0};
  double wsum = 0;
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const Vec3d a{v[k][0] - v[0][0], v[k][1] - v[0][1], v[k][2] - v[0][2]};
    const Vec3d b{v[k + 1][0] - v[0][0], v[k + 1][1] - v[0][1], v[k + 1][2] - v[0][2]};
    const Vec3d cr{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double w = dot3(cr, n);
    wsum += w;
    for (int c = 0; c < 3; ++c) acc[c] += w * (v[0][c] + v[k][c] + v[k + 1][c]) / 3.0;
  }
  if (!(wsum > 0) || !std::isfinite(wsum)) return avg;
  return {acc[0] / wsum, acc[1] / wsum, acc[2] / wsum};
}

// The diffuse term kr · IZ · Lc · max(0, n̂·l̂) / a of face f under `light` (see the contract).
inline Rgb diffuse(const Scene& scene, const Face& f, const Light& light, double d0) {
  const Material& mat = scene.meshes.at(f.mesh_id).material;
  const Vec3d n{to_double(f.normal.x()), to_double(f.normal.y()), to_double(f.normal.z())};
  const double nn = std::sqrt(dot3(n, n));
  Vec3d l;
  double att = 1;
  if (light.is_sun()) {
    l = {to_double(light.direction.x()), to_double(light.direction.y()), to_double(light.direction.z())};
  } else {
    const Vec3d c = centroid(f, n);
    l = {to_double(light.position.x()) - c[0], to_double(light.position.y()) - c[1],
         to_double(light.position.z()) - c[2]};
    att = std::sqrt(dot3(l, l)) + d0;
  }
  const double ll = std::sqrt(dot3(l, l));
  if (!(nn > 0) || !(ll > 0) || !(att > 0)) return {0, 0, 0};
  double cosine = dot3(n, l) / (nn * ll);
  if (mat.two_sided) cosine = std::abs(cosine);
  const double k = mat.kr * light.intensity * std::max(0.0, cosine) / att;
  return {k * light.color[0], k * light.color[1], k * light.color[2]};
}

inline std::uint8_t to_byte(double v) {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return 255;
  // std::lround's value (half away from zero) without its library call, which was 1.3 % of a
  // 1,000-box city's command (perf; once per channel and pixel): x − trunc(x) is exact here.
  const double x = v * 255.0;
  const int i = static_cast<int>(x);
  return static_cast<std::uint8_t>(x - i >= 0.5 ? i + 1 : i);
}

/// The shading of one face under a list of lights: ambient term, material colour and one
/// diffuse term per light; `rgb(lit)` is the colour of a piece lit by the lights flagged 1.
struct FaceShade {
  Rgb color{0, 0, 0};
  double ambient = 0;        ///< kt · It
  std::vector<Rgb> diffuse;  ///< per light of the list

  Rgb rgb(const std::vector<char>& lit) const {
    Rgb sum{0, 0, 0};
    for (std::size_t l = 0; l < diffuse.size() && l < lit.size(); ++l)
      if (lit[l])
        for (int ch = 0; ch < 3; ++ch) sum[ch] += diffuse[l][ch];
    return {color[0] * (ambient + sum[0]), color[1] * (ambient + sum[1]), color[2] * (ambient + sum[2])};
  }
  std::array<std::uint8_t, 3> bytes(const std::vector<char>& lit) const {
    const Rgb c = rgb(lit);
    return {to_byte(c[0]), to_byte(c[1]), to_byte(c[2])};
  }
};

/// `lights`: indices into scene.lights (an index out of range contributes nothing).
inline FaceShade face_shade(const Scene& scene, const Face& f, const std::vector<int>& lights, double ambient,
                            double d0) {
  const Material& mat = scene.meshes.at(f.mesh_id).material;
  FaceShade s;
  s.color = mat.color;
  s.ambient = mat.kt * ambient;
  for (const int l : lights)
    s.diffuse.push_back(l >= 0 && l < static_cast<int>(scene.lights.size())
                            ? diffuse(scene, f, scene.lights[l], d0)
                            : Rgb{0, 0, 0});
  return s;
}

}  // namespace sciagraph::shading
