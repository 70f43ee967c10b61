// window.h (private) — exact clipping of faces by the camera's window (frustum planes), in the
// face's chart. Shared by the view pass, the depth order and the painter writer.
#pragma once

#include "sciagraph/core/scene.h"

#include <vector>

namespace sciagraph::detail {

// g(p) = A px + B py + C: the value of plane `pl` at the lift of chart point p of face f.
struct ChartLine {
  FT A, B, C;
  FT at(const Point2& p) const { return A * p.x() + B * p.y() + C; }
};
inline ChartLine chart_line(const Face& f, const Plane3& pl) {
  auto val = [&](const Point2& p) {
    const Point3 X = f.lift(p);
    return pl.a() * X.x() + pl.b() * X.y() + pl.c() * X.z() + pl.d();
  };
  const FT c = val(Point2(0, 0));
  return {FT(CGAL::exact(val(Point2(1, 0)) - c)), FT(CGAL::exact(val(Point2(0, 1)) - c)), FT(CGAL::exact(c))};
}

// The part of a convex counter-clockwise polygon where g >= 0.
inline std::vector<Point2> clip_halfplane(const std::vector<Point2>& in, const ChartLine& g) {
  std::vector<Point2> out;
  const std::size_t n = in.size();
  std::vector<FT> v(n);
  std::vector<CGAL::Sign> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = g.at(in[i]);
    s[i] = CGAL::sign(v[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    if (s[i] != CGAL::NEGATIVE) out.push_back(in[i]);
    if ((s[i] == CGAL::POSITIVE && s[k] == CGAL::NEGATIVE) || (s[i] == CGAL::NEGATIVE && s[k] == CGAL::POSITIVE))
      out.push_back(in[i] + (v[i] / (v[i] - v[k])) * (in[k] - in[i]));
  }
  return out;
}

// The window (frustum ∩ face plane) in the face's chart as a convex polygon around the face;
// `whole` when every vertex of the face is strictly inside (no clipping needed); empty if none.
inline std::vector<Point2> window_in_chart(const Face& f, const std::vector<Plane3>& frustum, bool& whole) {
  whole = true;
  for (const auto& pl : frustum)
    for (const auto& p : f.vertices)
      if (pl.oriented_side(p) != CGAL::ON_POSITIVE_SIDE) { whole = false; break; }
  if (whole) return {};
  FT x0 = f.polygon[0].x(), x1 = x0, y0 = f.polygon[0].y(), y1 = y0;
  for (const auto& p : f.polygon.container()) {
    x0 = CGAL::min(x0, p.x());
    x1 = CGAL::max(x1, p.x());
    y0 = CGAL::min(y0, p.y());
    y1 = CGAL::max(y1, p.y());
  }
  x0 -= 1; y0 -= 1; x1 += 1; y1 += 1;
  std::vector<Point2> k{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (const auto& pl : frustum) {
    const ChartLine g = chart_line(f, pl);
    if (CGAL::is_zero(g.A) && CGAL::is_zero(g.B)) {  // face parallel to this plane
      if (CGAL::is_negative(g.C) || CGAL::is_zero(g.C)) return {};
      continue;
    }
    k = clip_halfplane(k, g);
    if (k.size() < 3) return {};
  }
  return k;
}

}  // namespace sciagraph::detail
