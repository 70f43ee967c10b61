// light/receiver.h (private) — the exact per-receiver steps of the light pass (casts.cpp,
// booleans.cpp).
//
// A Receiver holds one face i and one light. `cast_face` / `cast_convex_solid` turn an occluder
// into convex polygons in i's chart: the occluding part (strictly on the light's side of plane(i);
// for a point light also strictly below the light's level, after clipping to the pyramid from the
// light over i), projected exactly (parallel along the sun direction, or centrally from the
// light), as the convex hull of the projected vertices; pieces whose interior does not meet i's
// interior (exact separating-axis test) are dropped. `shadow_booleans` does the one aggregated
// join, one intersection and one difference. All exact.
#pragma once

#include "sciagraph/core/kernel.h"
#include "sciagraph/core/scene.h"

#include <CGAL/Interval_nt.h>

#include <array>
#include <unordered_map>
#include <vector>

namespace sciagraph::detail {

/// A point of a cast's loop or of a receiver's convex part in interval arithmetic, with the id of
/// the scene vertex whose chart point it is (0: none). Equal non-zero ids: the same exact point.
struct IntervalPoint {
  CGAL::Interval_nt<false> x, y;
  std::ptrdiff_t id = 0;
};

/// convex_interiors_meet in interval arithmetic (separating axes; an orientation with a vertex
/// that is an end of the edge, by id, is exactly 0): 1 the interiors certainly meet, -1 they
/// certainly do not, 0 undecided. Convex counter-clockwise loops. \pre FPU rounding toward
/// +infinity (CGAL::Protect_FPU_rounding<true>).
int convex_interiors_meet_interval(const std::vector<IntervalPoint>& a, const std::vector<IntervalPoint>& b);

class Receiver {
 public:
  /// \pre face faces the light (or is two-sided and lit from behind: back = true).
  /// `interval_pretest`: decide the casts' overlap test in interval arithmetic where it can
  /// (OcclusionOptions::interval_overlaps).
  Receiver(const Face& face, const Light& light, bool back, bool interval_pretest = true);
  Receiver(const Receiver&) = delete;  // convex_parts_ may point into triangles_
  Receiver& operator=(const Receiver&) = delete;
  bool back() const { return back_; }

  /// Append the cast of face F (index j; `facing`: its facing sign, phases.h) to `casts` and j to
  /// `occ` when it overlaps.
  void cast_face(int j, const Face& F, CGAL::Sign facing, std::vector<Polygon2>& casts, std::vector<int>& occ) const;

  /// A closed (or capped) convex solid casts the hull of its occluding part's projected
  /// vertices: appended, its overlapping front faces appended to `occ` (if `lists`), returns true.
  /// Returns false (nothing appended) when some vertex is not strictly below a point light's
  /// level; cast its faces instead. `silhouette`: the solid's silhouette loop for this light
  /// (indices into S.vertices; may be empty: then a hull).
  bool cast_convex_solid(const Solid& S, const std::vector<CGAL::Sign>& sgn, const std::vector<int>& silhouette,
                         std::vector<Polygon2>& casts, std::vector<int>& occ, bool lists) const;

 private:
  Point2 project(const Point3& q) const;
  /// project(q) for a vertex of the scene (faces share their mesh's vertex objects), cached.
  Point2 project_vertex(const Point3& q) const;
  /// Interval enclosure of project(q) (no exact construction). \pre q strictly below the light.
  std::pair<CGAL::Interval_nt<false>, CGAL::Interval_nt<false>> project_interval(const Point3& q) const;
  /// Filter: is the cast of these points (projections of those on or beyond P; when some are
  /// behind P, the charts of all, which bound the crossing points) certainly apart from the
  /// receiver's box?
  bool certainly_apart(const std::vector<Point3>& pts, const std::vector<CGAL::Oriented_side>& side) const;
  bool overlaps(const Polygon2& convex_cast) const;

  /// The interval pre-test of `overlaps` (separating axes in interval arithmetic, with the exact
  /// zeros of shared scene vertices): -1 the interiors certainly do not meet, 1 they certainly
  /// do, 0 undecided (then the exact test decides). \pre FPU rounding toward +infinity.
  int overlaps_interval(const std::vector<IntervalPoint>& convex_cast) const;
  /// The cast of a convex piece of an occluder face, its points scene vertices (`clip_q`: to be
  /// clipped by the pyramid and Q first; `orient`: the sign of its projection's orientation in
  /// the receiver's chart).
  void cast_piece(const std::vector<const Point3*>& piece, bool clip_q, CGAL::Sign orient,
                  std::vector<Polygon2>& casts, bool& any) const;
  /// Where segment ab crosses P (a and b strictly on either side), in R's chart (on P: its own
  /// projection).
  Point2 crossing_chart(const Point3& a, const Point3& b) const;
  const std::vector<Plane3>& pyramid() const;
  /// The points where a convex solid's edges cross plane(R) (each edge once), in R's chart,
  /// appended to `pts`.
  void crossing_points(const Solid& S, const std::vector<CGAL::Oriented_side>& side, std::vector<Point2>& pts) const;
  /// The front faces of a convex solid whose own occluding part overlaps the receiver, into `occ`.
  void convex_solid_occluders(const Solid& S, const std::vector<CGAL::Sign>& sgn, std::vector<int>& occ) const;

  const Face& R_;
  const Light& L_;
  bool sun_;
  bool back_;
  bool pretest_;
  Plane3 P_;  // receiver plane, light on its positive side
  Plane3 Q_;  // point light: parallel through the light, receiver on its positive side
  CGAL::Bbox_2 box_;
  // Exact leaves (no lazy DAG below them), computed once per receiver: the plane's coefficients,
  // and for the sun the direction divided by n·d, for a point light its coordinates and h(L).
  FT pa_, pb_, pc_, pd_;
  FT ra_, rb_;       // sun: d[ua] / (n·d), d[ub] / (n·d)
  FT la_, lb_, hl_;  // point light: L[ua], L[ub], h(L)
  CGAL::Interval_nt<false> ipa_, ipb_, ipc_, ipd_, ira_, irb_, ila_, ilb_, ihl_;
  /// A point's coordinates as leaves of this process's own (its doubles, or copies of its exact
  /// values): no handle of q is copied (see the constructor).
  using Coords = std::array<FT, 3>;
  static Coords coords(const Point3& q);
  FT height(const Coords& q) const { return pa_ * q[0] + pb_ * q[1] + pc_ * q[2] + pd_; }
  FT height(const Point3& q) const { return height(coords(q)); }
  /// height in interval arithmetic, of a point's interval enclosure. \pre rounding toward +infinity.
  CGAL::Interval_nt<false> height_interval(const CGAL::Point_3<CGAL::Simple_cartesian<CGAL::Interval_nt<false>>>& q) const {
    return ipa_ * q.x() + ipb_ * q.y() + ipc_ * q.z() + ipd_;
  }
  std::vector<Polygon2> triangles_;            // a non-convex R's triangles
  std::vector<const Polygon2*> convex_parts_;  // R's polygon itself, or its triangles
  std::vector<std::vector<IntervalPoint>> interval_parts_;  // the same, as interval points with ids
  mutable std::vector<Plane3> pyramid_;
  mutable std::unordered_map<std::ptrdiff_t, Point2> projected_;  // project_vertex's cache
};

/// lit = R − ∪casts, shadow = R ∩ ∪casts, R the outer ring minus the holes (clockwise); casts are
/// convex, counter-clockwise, non-degenerate; a receiver with holes always takes the generic path.
/// `fast`: clip casts to a convex receiver and build R − S directly for a single cast; false:
/// always the generic join / intersection / difference (the reference the tests compare with).
void shadow_booleans(const Polygon2& R, const std::vector<Polygon2>& holes, const std::vector<Polygon2>& casts,
                     std::vector<PolygonWithHoles2>& lit, std::vector<PolygonWithHoles2>& shadow,
                     bool fast = true);

/// A copy of a ring whose points that are doubles are new leaves of those doubles (the same
/// values); other points are shared. A copy of the scene's handles increfs every point, a write
/// to the scene's page — in a forked worker a copy-on-write fault (casts.cpp, the Receiver).
Polygon2 own_ring(const Polygon2& p);

/// Exact: does convex polygon `cast` contain polygon `p` (closed)?
bool covers(const Polygon2& cast, const Polygon2& p);

/// Exact: do the interiors of two convex counter-clockwise polygons meet?
bool convex_interiors_meet(const Polygon2& a, const Polygon2& b);

/// Exact: do two convex counter-clockwise polygons meet as closed sets (touching counts)?
bool convex_polygons_meet(const Polygon2& a, const Polygon2& b);

}  // namespace sciagraph::detail
