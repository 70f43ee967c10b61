// sampling.h (private) — what the sampled baselines (shadow map, ray-sampled) share: vector
// arithmetic on Vec3d, the attached-shadow test, and grid cell centres over a face's chart.
// Doubles only; no CGAL here.
#pragma once

#include "sciagraph/baselines/baselines.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sciagraph::baselines::detail {

inline Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }
inline Vec3d normalized(const Vec3d& a) { return scale(a, 1.0 / norm(a)); }

/// Which side of face f the light is on: n·dir for a sun, n·pos + d for a point light (the sign
/// is the same at every point of the plane). Positive: the front faces the light.
inline double light_side(const FloatFace& f, const FloatLight& l) {
  return l.sun ? dot(f.n, l.dir) : dot(f.n, l.pos) + f.d;
}

/// Attached shadow (the exact pipeline's semantics, in doubles): a one-sided face with
/// light_side <= 0, a two-sided face with light_side == 0 (edge-on).
inline bool attached_shadow(const FloatFace& f, const FloatLight& l) {
  const double s = light_side(f, l);
  return f.two_sided ? s == 0 : s <= 0;
}

/// The point of face f's plane above chart point (u, v).
inline Vec3d lift(const FloatFace& f, double u, double v) {
  Vec3d p;
  p[f.ua] = u;
  p[f.ub] = v;
  p[f.axis] = -(f.n[f.ua] * u + f.n[f.ub] * v + f.d) / f.n[f.axis];
  return p;
}

/// Centroid of the face's largest triangle: a point inside the face even when it is not convex
/// (the stand-in sample of a face too small for any grid cell centre).
Vec3d representative_point(const FloatFace& f);

/// Calls fn(p) for the centre p (lifted to the plane) of every cell of a gu × gv grid over face
/// f's chart bounding box that lies strictly inside the face's chart polygon (in doubles: a
/// centre on an edge, or on the horizontal line through a vertex and on the boundary, is left
/// out). Rows are scanned with their crossings of the polygon's edges (every ring's: a face
/// with holes is its even-odd region). Returns the count.
template <class Fn>
long long for_grid_points(const FloatFace& f, int gu, int gv, Fn&& fn) {
  const std::size_t n = f.v.size();
  // Edges (j, i) of every ring: the outer ring, then the holes.
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(n);
  std::size_t start = 0;
  for (int end : f.ring_ends.empty() ? std::vector<int>{static_cast<int>(n)} : f.ring_ends) {
    for (std::size_t i = start; i < static_cast<std::size_t>(end); ++i)
      edges.emplace_back(i == start ? static_cast<std::size_t>(end) - 1 : i - 1, i);
    start = static_cast<std::size_t>(end);
  }
  std::vector<double> cu(n), cv(n);
  double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    cu[i] = f.v[i][f.ua];
    cv[i] = f.v[i][f.ub];
    u0 = std::min(u0, cu[i]), u1 = std::max(u1, cu[i]);
    v0 = std::min(v0, cv[i]), v1 = std::max(v1, cv[i]);
  }
  const double hu = (u1 - u0) / gu, hv = (v1 - v0) / gv;
  // Strictly inside: off every edge, and an odd number of edges crossed to the right (+u).
  auto inside = [&](double u, double v) {
    bool odd = false;
    for (const auto& [j, i] : edges) {
      const double ex = cu[i] - cu[j], ey = cv[i] - cv[j];
      const double o = ex * (v - cv[j]) - ey * (u - cu[j]);
      if (o == 0 && u >= std::min(cu[i], cu[j]) && u <= std::max(cu[i], cu[j]) &&
          v >= std::min(cv[i], cv[j]) && v <= std::max(cv[i], cv[j]))
        return false;
      if ((cv[i] > v) != (cv[j] > v) && u < cu[j] + (v - cv[j]) * ex / ey) odd = !odd;
    }
    return odd;
  };
  long long count = 0;
  std::vector<double> xs;
  for (int r = 0; r < gv; ++r) {
    const double v = v0 + (r + 0.5) * hv;
    bool vertex_row = false;
    xs.clear();
    for (const auto& [j, i] : edges) {
      if (cv[i] == v) vertex_row = true;
      if ((cv[i] > v) != (cv[j] > v)) xs.push_back(cu[j] + (v - cv[j]) * (cu[i] - cu[j]) / (cv[i] - cv[j]));
    }
    if (vertex_row) {  // a vertex on this row: test each centre on its own
      for (int c = 0; c < gu; ++c) {
        const double u = u0 + (c + 0.5) * hu;
        if (inside(u, v)) { fn(lift(f, u, v)); ++count; }
      }
      continue;
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 = std::max(0, static_cast<int>(std::floor((xs[k] - u0) / hu - 0.5)));
      const int c1 = std::min(gu - 1, static_cast<int>(std::ceil((xs[k + 1] - u0) / hu - 0.5)));
      for (int c = c0; c <= c1; ++c) {
        const double u = u0 + (c + 0.5) * hu;
        if (u > xs[k] && u < xs[k + 1]) { fn(lift(f, u, v)); ++count; }
      }
    }
  }
  return count;
}

/// min(tan θ, 10) for cos θ = c (either sign): the slope factor of the shadow map's bias.
inline double clamped_tan(double c) {
  c = std::abs(c);
  return c <= 0 ? 10.0 : std::min(10.0, std::sqrt(std::max(0.0, 1 - c * c)) / c);
}

/// The sun map's frame (shadow_map.cpp): image axes u, v ⊥ dir, the rectangle's corner (u0, v0)
/// and its square texel, w × h texels (R along the longer side).
struct SunFrame {
  Vec3d u, v;
  double u0 = 0, v0 = 0, texel = 1;
  int w = 1, h = 1;
};
SunFrame sun_frame(const FloatScene& fs, const Vec3d& dir, int R);

/// Scene-relative distance below which a hit along a shadow ray is taken to be the ray's own
/// origin: 2^-20 (about 8 float ulps) times the larger of the scene's bounding-box diagonal and
/// its largest coordinate magnitude.
double origin_epsilon(const FloatScene& fs);

/// Diagonal of the scene's bounding box.
double scene_diagonal(const FloatScene& fs);

}  // namespace sciagraph::baselines::detail
