// The exact oracle and point location (see shadows.h). Deliberately independent of the light
// pass: no projection, no Boolean; one exact segment (or ray) against every other face.
#include "sciagraph/light/occlusion.h"
#include "sciagraph/light/transmission.h"

#include <algorithm>
#include <array>
#include <limits>

namespace sciagraph {

namespace {

// Does the open segment (X, X + t·v), t in (0, tmax) (tmax < 0: a ray) meet closed face F?
bool meets(const Face& F, const Point3& X, const Vector3& v, bool ray) {
  const Plane3& pl = F.plane;
  const FT hx = pl.a() * X.x() + pl.b() * X.y() + pl.c() * X.z() + pl.d();
  const FT nv = pl.a() * v.x() + pl.b() * v.y() + pl.c() * v.z();
  if (CGAL::is_zero(nv)) {
    if (!CGAL::is_zero(hx)) return false;  // parallel, off the plane
    // In the plane: does the open 2D segment (a, b), or the ray from a through b, meet the
    // closed polygon? Either it crosses or touches an edge at a point other than a (and b), or
    // overlaps an edge along a piece, or lies wholly inside.
    const Point2 a = F.chart(X);
    const Point2 b = F.chart(X + v);
    auto crosses = [&](const Polygon2& ring) {
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Segment2 e(ring[i], ring[(i + 1) % n]);
        const auto hit = ray ? CGAL::intersection(Kernel::Ray_2(a, b), e) : CGAL::intersection(Segment2(a, b), e);
        if (!hit) continue;
        if (const Point2* q = boost::get<Point2>(&*hit)) {
          if (*q != a && (ray || *q != b)) return true;
        } else {
          return true;  // an overlap of positive length contains points of the open set
        }
      }
      return false;
    };
    if (crosses(F.polygon)) return true;
    for (const auto& h : F.hole_polygons)
      if (crosses(h)) return true;
    // No ring met: the open segment lies wholly in the face, in a hole or outside.
    return F.contains(CGAL::midpoint(a, b));
  }
  const FT t = -hx / nv;
  if (!CGAL::is_positive(t)) return false;
  if (!ray && !(t < 1)) return false;
  const Point3 Y = X + t * v;
  return F.contains(F.chart(Y));
}

// A conservative box test in interval arithmetic, before the exact test: may the segment (ray)
// from X along v, t in (0, 1) ((0, ∞) for a ray), meet F's box (Face::bbox, rounded outward)?
// False only when the intervals prove it cannot, so the exact answer is unchanged; it makes the
// oracle O(1) per face that is far from the segment instead of an exact plane test each (0.15 s
// per point on the 3DBAG tile's 43,670 faces). \pre FPU rounding upward (Interval_nt<false>).
struct IntervalSegment {
  CGAL::Interval_nt<false> x[3], v[3];
  bool ray;
  bool may_meet(const std::array<double, 6>& b) const {
    using I = CGAL::Interval_nt<false>;
    double enter = 0, exit = ray ? std::numeric_limits<double>::infinity() : 1;
    for (int k = 0; k < 3; ++k) {
      const I lo = I(b[k]) - x[k], hi = I(b[k + 3]) - x[k];  // box minus start, per axis
      if (v[k].inf() > 0 || v[k].sup() < 0) {
        const I t0 = lo / v[k], t1 = hi / v[k];
        const double tmin = std::min(t0.inf(), t1.inf()), tmax = std::max(t0.sup(), t1.sup());
        enter = std::max(enter, tmin);
        exit = std::min(exit, tmax);
      } else if (v[k].inf() == 0 && v[k].sup() == 0) {
        if (lo.inf() > 0 || hi.sup() < 0) return false;  // parallel to the slab, outside it
      }
      if (enter > exit) return false;
    }
    return true;
  }
};

IntervalSegment interval_segment(const Point3& X, const Vector3& v, bool ray) {
  IntervalSegment s;
  s.ray = ray;
  for (int k = 0; k < 3; ++k) s.x[k] = CGAL::approx(X).cartesian(k), s.v[k] = CGAL::approx(v).cartesian(k);
  return s;
}

}  // namespace

bool oracle_in_shadow(const Scene& scene, int face, const Point2& p, const Light& light) {
  const Face& R = scene.faces[face];
  const Point3 X = R.lift(p);
  const bool two = scene.meshes[R.mesh_id].material.two_sided;
  Vector3 v = light.is_sun() ? light.direction : light.position - X;
  const CGAL::Sign s = CGAL::sign(R.normal * v);
  if (s == CGAL::ZERO || (s == CGAL::NEGATIVE && !two)) return true;
  CGAL::Protect_FPU_rounding<true> upward;
  const IntervalSegment seg = interval_segment(X, v, light.is_sun());
  for (std::size_t j = 0; j < scene.faces.size(); ++j) {
    if (static_cast<int>(j) == face || !seg.may_meet(scene.faces[j].bbox)) continue;
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);  // the exact test as before
    if (meets(scene.faces[j], X, v, light.is_sun())) return true;
  }
  return false;
}

double oracle_transmission(const Scene& scene, int face, const Point2& p, const Light& light,
                           const std::vector<char>& transparent) {
  const Face& R = scene.faces[face];
  const Point3 X = R.lift(p);
  const bool two = scene.meshes[R.mesh_id].material.two_sided;
  Vector3 v = light.is_sun() ? light.direction : light.position - X;
  const CGAL::Sign s = CGAL::sign(R.normal * v);
  if (s == CGAL::ZERO || (s == CGAL::NEGATIVE && !two)) return 0;
  double factor = 1;
  for (std::size_t j = 0; j < scene.faces.size(); ++j) {
    if (static_cast<int>(j) == face || !meets(scene.faces[j], X, v, light.is_sun())) continue;
    if (!transparent[j]) return 0;
    factor *= scene.material_of(scene.faces[j]).kp;
  }
  return factor;
}

namespace {
// Polygon_2::bounded_side requires a simple polygon; Boolean results may touch themselves at a
// vertex (weakly simple), where the crossing count of the free function is still right.
CGAL::Bounded_side side_of(const Polygon2& poly, const Point2& p) {
  return CGAL::bounded_side_2(poly.vertices_begin(), poly.vertices_end(), p, Kernel());
}
}  // namespace

int locate(const std::vector<PolygonWithHoles2>& region, const Point2& p) {
  for (const auto& pwh : region) {
    const auto side = side_of(pwh.outer_boundary(), p);
    if (side == CGAL::ON_BOUNDARY) return 0;
    if (side == CGAL::ON_UNBOUNDED_SIDE) continue;
    bool in_hole = false;
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) {
      const auto hs = side_of(*h, p);
      if (hs == CGAL::ON_BOUNDARY) return 0;
      if (hs == CGAL::ON_BOUNDED_SIDE) { in_hole = true; break; }
    }
    if (!in_hole) return 1;
  }
  return -1;
}

}  // namespace sciagraph
