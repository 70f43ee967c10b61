// core/lift_frame.cpp — see core/lift_frame.h.
#include "core/lift_frame.h"

#include <cmath>

namespace sciagraph::detail {

// Measured (perf, .vtp of a one-mesh city of 10,000 boxes): Face::lift and the exact chart area
// per cell built lazy constructions only to convert them to doubles — 40 % of the writer. The
// same enclosures in interval arithmetic, without the construction DAG.
// The intervals are the tightest around the exact values (the plane's, the points'), not the
// lazy approximations: those are tighter or wider depending on what forced the exact value
// before (a light pass does for the faces' planes, a merge of shards' partial maps does not), and
// the same exact map must give the same doubles (sun_hours.vtp of a merge and of one run).
// Every interval operation runs with the FPU rounding toward +∞ that Interval_nt<false> assumes
// (Protect_FPU_rounding); the doubles are taken from the intervals after it, rounding to nearest.
LiftFrame::LiftFrame(const Face& f, bool tight, double unit) : axis_(f.axis), ua_(f.ua), ub_(f.ub), unit_(unit) {
  // The tightest intervals around the plane's exact coefficients. When each approximation is
  // one double it is that exact value, and the plane is not evaluated (perf, the .vtp of a
  // one-mesh OBJ city of 10,000 boxes: evaluating every face's plane was 17 % of the writer).
  const auto& ap = CGAL::approx(f.plane);
  if (!tight || (ap.a().is_point() && ap.b().is_point() && ap.c().is_point() && ap.d().is_point())) {
    a_[0] = ap.a();
    a_[1] = ap.b();
    a_[2] = ap.c();
    d_ = ap.d();
  } else {
    const auto& pl = CGAL::exact(f.plane);
    a_[0] = CGAL::to_interval(pl.a());
    a_[1] = CGAL::to_interval(pl.b());
    a_[2] = CGAL::to_interval(pl.c());
    d_ = CGAL::to_interval(pl.d());
  }
  scale_ = std::sqrt(CGAL::to_double(f.area_scale_sq())) * unit * unit;  // an exact leaf: the tightest interval
}

using I = CGAL::Interval_nt<false>;

/// Coordinate i of p as the tightest interval around its exact value (see LiftFrame's comment).
/// A lazy approximation that is a single double is that value (it encloses the exact one): a
/// scene vertex's chart coordinate, read as a double, is not evaluated exactly. Otherwise the
/// exact value is evaluated, which replaces the approximation by the tightest interval around it
/// (CGAL's Lazy_rep::set_at), and that interval is read back: converting the rational again
/// through MPFR was a third of SharedCorners::add (perf, the .vtp of a one-mesh OBJ city of
/// 10,000 boxes).
I exact_interval(const Point2& p, int i) {
  const I a = i == 0 ? CGAL::approx(p).x() : CGAL::approx(p).y();
  if (a.is_point()) return a;
  CGAL::exact(p);  // the point, not p.x(): no lazy node per coordinate
  return i == 0 ? CGAL::approx(p).x() : CGAL::approx(p).y();
}

std::array<double, 3> LiftFrame::lift(const Point2& p) const { return lift(exact_interval(p, 0), exact_interval(p, 1)); }

std::array<double, 3> LiftFrame::lift(const I& u, const I& v) const {
  I x[3];
  x[ua_] = u;
  x[ub_] = v;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    x[axis_] = -(a_[ua_] * u + a_[ub_] * v + d_) / a_[axis_];
    if (unit_ != 1)
      for (I& c : x) c *= unit_;
  }
  // + 0.0: an exact 0 comes out as -0.0 or 0.0 depending on the signs of the terms' intervals
  // (the plane z = 0: -(0·u + 0·v + 0)/c); -0.0 + 0.0 is 0.0.
  return {CGAL::to_double(x[0]) + 0.0, CGAL::to_double(x[1]) + 0.0, CGAL::to_double(x[2]) + 0.0};
}

}  // namespace sciagraph::detail
