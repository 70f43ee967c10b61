// core/lift_frame.h (private) — a face's plane and chart in interval arithmetic, for the outputs
// that lift chart points to 3D doubles (the .vtp writers, the shadow SVG, the rasterizer) without
// building an exact construction per point. Defined in lift_frame.cpp.
#pragma once

#include "sciagraph/core/scene.h"

#include <CGAL/Interval_nt.h>

#include <array>

namespace sciagraph::detail {

/// Face f's plane and chart in interval arithmetic, for lifting chart points to 3D doubles
/// without building exact constructions (a writer's last step: doubles are its output).
/// Coordinate i (0: x, 1: y) of p as the tightest interval around its exact value: the
/// approximation when it is one double (then that is the exact value), else after evaluating
/// the point exactly.
CGAL::Interval_nt<false> exact_interval(const Point2& p, int i);

class LiftFrame {
 public:
  /// `tight`: from the tightest intervals around the plane's exact coefficients (evaluated when
  /// their approximations are not single doubles), so that the doubles do not depend on what was
  /// evaluated before; else from the approximations as they are (drawings at a few decimals).
  /// `unit`: Scene::unit, by which the lifted points are scaled (real lengths) and scale() by its
  /// square (real areas).
  explicit LiftFrame(const Face& f, bool tight = true, double unit = 1);
  /// The 3D point of f's plane above chart point p, as doubles (inside the interval enclosure
  /// of Face::lift(p), which is exact), from the tightest intervals around p's exact value —
  /// evaluated if p is still lazy — so that the same exact point gives the same doubles however
  /// it was computed (a merged sun-hours map and one run's; zeros without sign).
  std::array<double, 3> lift(const Point2& p) const;
  /// The same from p's coordinate intervals (u, v) = (the tightest around p.x(), p.y()).
  std::array<double, 3> lift(const CGAL::Interval_nt<false>& u, const CGAL::Interval_nt<false>& v) const;
  double scale() const { return scale_; }  ///< sqrt(|n|² / n_axis²) · unit² as a double

 private:
  int axis_, ua_, ub_;
  CGAL::Interval_nt<false> a_[3], d_;
  double scale_, unit_;
};

}  // namespace sciagraph::detail
