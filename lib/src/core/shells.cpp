// core/shells.cpp — see shells.h.
#include "core/shells.h"

#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace sciagraph::detail {

namespace {

using Triangle3 = Kernel::Triangle_3;
using I = CGAL::Interval_nt<false>;  // under Protect_FPU_rounding<true> (first_crossing)
using IPoint = std::array<I, 3>;

// Interval filters that prove two triangles meet at most in what they share, before any exact
// test: the exact fallback of a filtered predicate on the lazy points (a rational evaluation,
// thrown for) cost 5–10 µs per pair, for 500,000 pairs of the 3DBAG tile's buildings. Each
// returns true only when the intervals prove it.

I orient3(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const I bx = b[0] - a[0], by = b[1] - a[1], bz = b[2] - a[2];
  const I cx = c[0] - a[0], cy = c[1] - a[1], cz = c[2] - a[2];
  const I dx = d[0] - a[0], dy = d[1] - a[1], dz = d[2] - a[2];
  return bx * (cy * dz - cz * dy) - by * (cx * dz - cz * dx) + bz * (cx * dy - cy * dx);
}

// 2D orientation of (p, q, r) with axis k dropped.
I orient2(const IPoint& p, const IPoint& q, const IPoint& r, int k) {
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  return (q[u] - p[u]) * (r[v] - p[v]) - (q[v] - p[v]) * (r[u] - p[u]);
}

// Up to three corner positions of a triangle.
struct Corners {
  int n = 0;
  std::array<int, 3> at{};
  void add(int i) { at[n++] = i; }
  const int* begin() const { return at.data(); }
  const int* end() const { return at.data() + n; }
};

// The listed corners of y strictly on one side of the plane of (a, b, c).
bool strictly_one_side(const IPoint& a, const IPoint& b, const IPoint& c, const std::array<const IPoint*, 3>& y,
                       const Corners& which) {
  int side = 0;
  for (int i : which) {
    const I o = orient3(a, b, c, *y[i]);
    const int sd = o.inf() > 0 ? 1 : o.sup() < 0 ? -1 : 0;
    if (sd == 0 || (side != 0 && sd != side)) return false;
    side = sd;
  }
  return true;
}

// Projected with axis k dropped, is there an edge line of triangle s or t with the other
// triangle's listed points strictly beyond it (on the side away from its own third vertex)?
// Disjoint projections mean disjoint triangles, and a shared apex's projection is the only
// common point when the separating line runs through it.
bool separated_in_projection(const std::array<const IPoint*, 3>& s, const std::array<const IPoint*, 3>& t, int k,
                             const Corners& t_free, const Corners& s_free, int s_apex, int t_apex) {
  // x's edge lines; with a shared apex only those through it (the apex is in both triangles).
  auto beyond = [&](const std::array<const IPoint*, 3>& x, const std::array<const IPoint*, 3>& y,
                    const Corners& y_free, int apex) {
    for (int e = 0; e < 3; ++e) {
      if (apex >= 0 && e != apex && (e + 1) % 3 != apex) continue;
      const IPoint &p = *x[e], &q = *x[(e + 1) % 3], &r = *x[(e + 2) % 3];
      const I own = orient2(p, q, r, k);
      const int own_side = own.inf() > 0 ? 1 : own.sup() < 0 ? -1 : 0;
      if (own_side == 0) return false;  // x degenerate in this projection
      bool all = y_free.n > 0;
      for (int j : y_free) {
        const I o = orient2(p, q, *y[j], k);
        all = all && (own_side > 0 ? o.sup() < 0 : o.inf() > 0);
      }
      if (all) return true;
    }
    return false;
  };
  return beyond(s, t, t_free, s_apex) || beyond(t, s, s_free, t_apex);
}

// The dot product of the normals (by vertex order, unnormalized) of triangles s and t.
I normal_dot(const std::vector<IPoint>& ip, const ShellTriangle& s, const ShellTriangle& t) {
  auto normal = [&](const ShellTriangle& x) {
    const IPoint &a = ip[x.v[0]], &b = ip[x.v[1]], &c = ip[x.v[2]];
    return std::array<I, 3>{orient2(a, b, c, 0), orient2(a, b, c, 1), orient2(a, b, c, 2)};
  };
  const auto n = normal(s), m = normal(t);
  return n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
}

// The axis with the largest normal component of triangle (a, b, c), from the midpoints.
int dominant_axis(const IPoint& a, const IPoint& b, const IPoint& c) {
  double n[3];
  for (int k = 0; k < 3; ++k) n[k] = std::abs(CGAL::to_double(orient2(a, b, c, k)));
  return n[0] >= n[1] ? (n[0] >= n[2] ? 0 : 2) : (n[1] >= n[2] ? 1 : 2);
}

// Do triangles s and t (of different faces) meet other than along shared edges and at shared
// vertices? Exact (filtered predicates on the welded points).
bool meet_improperly(const std::vector<Point3>& p, const std::vector<IPoint>& ip, const ShellTriangle& s,
                     const ShellTriangle& t) {
  int shared = 0, si = -1, ti = -1;  // the last shared corner's positions
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s.v[i] == t.v[j]) ++shared, si = i, ti = j;
  if (shared <= 1) {
    // Intervals first: the corners the other triangle does not share strictly on one side of a
    // triangle's plane, or the two separated in the projection along either one's dominant axis.
    const std::array<const IPoint*, 3> S{&ip[s.v[0]], &ip[s.v[1]], &ip[s.v[2]]}, T{&ip[t.v[0]], &ip[t.v[1]], &ip[t.v[2]]};
    Corners s_free, t_free;
    for (int i = 0; i < 3; ++i) {
      if (shared == 0 || i != si) s_free.add(i);
      if (shared == 0 || i != ti) t_free.add(i);
    }
    if (strictly_one_side(*S[0], *S[1], *S[2], T, t_free) || strictly_one_side(*T[0], *T[1], *T[2], S, s_free))
      return false;
    const int sa = shared ? si : -1, ta = shared ? ti : -1;
    if (separated_in_projection(S, T, dominant_axis(*S[0], *S[1], *S[2]), t_free, s_free, sa, ta) ||
        separated_in_projection(S, T, dominant_axis(*T[0], *T[1], *T[2]), t_free, s_free, sa, ta))
      return false;
  }
  // The exact tests under the rounding they expect (first_crossing rounds upward for the filters).
  CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
  const auto tri = [&](const ShellTriangle& x) { return Triangle3(p[x.v[0]], p[x.v[1]], p[x.v[2]]); };
  switch (shared) {
    case 3:
      return true;  // the same triangle in two faces
    case 2: {
      // Shared edge (a, b): the planes meet in its line, so only coplanar triangles on one side of
      // it overlap.
      int c1 = -1, c2 = -1;
      for (int i = 0; i < 3; ++i) {
        if (std::find(t.v.begin(), t.v.end(), s.v[i]) == t.v.end()) c1 = s.v[i];
        if (std::find(s.v.begin(), s.v.end(), t.v[i]) == s.v.end()) c2 = t.v[i];
      }
      int a = -1, b = -1;
      for (int i = 0; i < 3; ++i)
        if (s.v[i] != c1) (a < 0 ? a : b) = s.v[i];
      // Coplanar triangles lie on one side of the edge iff they run along it the same way with
      // normals (by vertex order) the same way round, or opposite ways with opposite normals: a
      // pair proven otherwise in intervals does not overlap, coplanar or not (the usual case, a
      // consistently oriented neighbour across a mesh edge).
      auto runs = [](const ShellTriangle& x, int from, int to) {
        for (int i = 0; i < 3; ++i)
          if (x.v[i] == from && x.v[(i + 1) % 3] == to) return true;
        return false;
      };
      const bool same_way = runs(s, a, b) == runs(t, a, b);
      I d;
      {
        CGAL::Protect_FPU_rounding<true> upward;  // back to upward for the interval dot product
        d = normal_dot(ip, s, t);
      }
      if (same_way ? d.sup() < 0 : d.inf() > 0) return false;
      if (!CGAL::coplanar(p[a], p[b], p[c1], p[c2])) return false;
      return CGAL::coplanar_orientation(p[a], p[b], p[c1], p[c2]) == CGAL::POSITIVE;
    }
    case 1: {
      // Shared vertex a: beyond a, the triangles meet iff the edge opposite a in one of them
      // meets the other (the contact set is a segment or sector from a; its far end lies on an
      // opposite edge).
      const Segment3 es(p[s.v[(si + 1) % 3]], p[s.v[(si + 2) % 3]]);
      const Segment3 et(p[t.v[(ti + 1) % 3]], p[t.v[(ti + 2) % 3]]);
      return CGAL::do_intersect(es, tri(t)) || CGAL::do_intersect(et, tri(s));
    }
    default:
      return CGAL::do_intersect(tri(s), tri(t));
  }
}

}  // namespace

std::optional<std::pair<int, int>> first_crossing(const std::vector<Point3>& points,
                                                  const std::vector<ShellTriangle>& triangles) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<CGAL::Bbox_3> pb;
  pb.reserve(points.size());
  for (const Point3& q : points) pb.push_back(q.bbox());
  std::vector<Box> boxes;
  boxes.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& v = triangles[i].v;
    boxes.emplace_back(pb[v[0]] + pb[v[1]] + pb[v[2]], i);
  }
  CGAL::Protect_FPU_rounding<true> rounding;  // the interval filters round outward
  std::vector<IPoint> ip;
  ip.reserve(points.size());
  for (const Point3& q : points) ip.push_back({CGAL::approx(q).x(), CGAL::approx(q).y(), CGAL::approx(q).z()});
  std::optional<std::pair<int, int>> found;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    const ShellTriangle& s = triangles[x.info()];
    const ShellTriangle& t = triangles[y.info()];
    if (s.owner == t.owner) return;
    const std::pair<int, int> pair(std::min(s.owner, t.owner), std::max(s.owner, t.owner));
    if (found && !(pair < *found)) return;  // only a smaller pair could change the answer
    if (meet_improperly(points, ip, s, t)) found = pair;
  });
  return found;
}

}  // namespace sciagraph::detail
