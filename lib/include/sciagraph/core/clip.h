// core/clip.h — Sutherland–Hodgman clipping of a convex polygon by a plane, for any CGAL kernel:
// the exact light pass (Epeck) and the floating-point baseline pipeline (Epick, Cartesian) use
// the same code, so the baseline differs from the exact method only by its number type.
//
// Input: a convex polygon (a vertex loop, any orientation) and an oriented plane. Output: the
// part on the plane's non-negative side (vertices on the plane are kept), as a loop in the same
// orientation; fewer than 3 vertices when nothing of area is left. Exact with an exact kernel:
// sides are the kernel's orientation predicate, crossing points a + t (b − a) with
// t = h(a) / (h(a) − h(b)), h the plane's value.
#pragma once

#include <CGAL/enum.h>

#include <vector>

namespace sciagraph {

template <class K>
std::vector<typename K::Point_3> clip_convex(const std::vector<typename K::Point_3>& in,
                                             const typename K::Plane_3& pl) {
  using P3 = typename K::Point_3;
  using FT = typename K::FT;
  std::vector<P3> out;
  const std::size_t n = in.size();
  if (n == 0) return out;
  std::vector<CGAL::Oriented_side> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = pl.oriented_side(in[i]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    if (s[i] != CGAL::ON_NEGATIVE_SIDE) out.push_back(in[i]);
    if ((s[i] == CGAL::ON_POSITIVE_SIDE && s[k] == CGAL::ON_NEGATIVE_SIDE) ||
        (s[i] == CGAL::ON_NEGATIVE_SIDE && s[k] == CGAL::ON_POSITIVE_SIDE)) {
      const P3& a = in[i];
      const P3& b = in[k];
      const FT ha = pl.a() * a.x() + pl.b() * a.y() + pl.c() * a.z() + pl.d();
      const FT hb = pl.a() * b.x() + pl.b() * b.y() + pl.c() * b.z() + pl.d();
      out.push_back(a + (ha / (ha - hb)) * (b - a));
    }
  }
  return out;
}

}  // namespace sciagraph
