// kernel.h — the one place where the exact kernel and the exact types are named.
//
// Contract: every geometric quantity of the exact pipeline is a CGAL::Epeck number (a lazily
// evaluated GMP rational, mpq_class). Input doubles are converted once, exactly (a finite double
// is a dyadic rational); nothing here rounds. `to_double` is for writers and shading only.
// Areas of faces that are not axis-aligned are in general irrational in 3D; `ExactArea` keeps
// them exact as  planar · sqrt(scale_sq)  where `planar` is the area of the face's 2D chart
// (the plane with the normal's dominant axis dropped) and `scale_sq` = |n|² / n_axis².
// This header pulls in the Epeck kernel and Polygon_2 only: Boolean operations, arrangements and
// box intersection stay inside lib/src (they cost ~30 s per translation unit to compile).
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <string>
#include <vector>

namespace sciagraph {

using Kernel = CGAL::Epeck;
using FT = Kernel::FT;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using Vector2 = Kernel::Vector_2;
using Vector3 = Kernel::Vector_3;
using Segment2 = Kernel::Segment_2;
using Segment3 = Kernel::Segment_3;
using Plane3 = Kernel::Plane_3;
using Polygon2 = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles2 = CGAL::Polygon_with_holes_2<Kernel>;

/// The exact rational value of a finite double. \pre std::isfinite(x)
FT exact(double x);

/// "p/q" in lowest terms ("p" when q = 1), from the exact value.
std::string rational_string(const FT& x);

/// A double inside the value's interval enclosure (relative error about 1e-15, not always the
/// nearest double; for writers, shading and reports only — no exact evaluation is forced).
double to_double(const FT& x);

/// The double nearest to the exact value (ties: either neighbour); forces the exact value.
double nearest_double(const FT& x);

/// The numbers 0 and 1, each one node shared by every copy: FT(0) and FT(1) allocate a node
/// each time. (A default FT is Epeck's shared 0 too, but its interval is not set until its exact
/// value is asked for: to_double of it reads an uninitialized interval.)
const FT& ft_zero();
const FT& ft_one();

/// Exact area of a planar region in 3D: planar · sqrt(scale_sq). The defaults are shared nodes,
/// not allocated per object: a light pass makes three per face, and a forked worker that
/// replaced allocated ones wrote to (so copied) a page of the parent's heap for each.
struct ExactArea {
  FT planar = ft_zero();     ///< area in the face's 2D chart, exact
  FT scale_sq = ft_one();    ///< |n|² / n_axis² of the face, exact, >= 1

  double value() const;          ///< the 3D area as a double (from the interval enclosures)
  /// True when the 3D area is rational (scale_sq is a square of a rational); then `out` = it.
  bool rational(FT& out) const;
  std::string exact_string() const;  ///< "p/q" when the 3D area is rational, else "p/q*sqrt(r/s)"
  bool operator==(const ExactArea& o) const { return planar == o.planar && scale_sq == o.scale_sq; }
};

/// Exact sum of the terms, added pairwise: the lazy construction DAG is ceil(log2 n) deep, so that
/// sums over the vertices of a face with 10^5–10^6 vertices never recurse deeply when evaluated.
FT pairwise_sum(std::vector<FT> terms);

/// Exact signed area of a polygon (shoelace terms summed pairwise; same value as Polygon_2::area).
FT area(const Polygon2& p);
/// Exact signed area of a polygon with holes (outer minus holes).
FT area(const PolygonWithHoles2& p);
/// Exact sum of the areas of a set of polygons with holes.
FT area(const std::vector<PolygonWithHoles2>& ps);
/// The value of area(p) / area(ps) as one exact leaf: the shoelace summed in rationals from the
/// vertices' exact coordinates (in 128-bit integers between vertices that are doubles), without
/// area()'s lazy DAG. The light pass's areas are these: a DAG of about four nodes per vertex was
/// built for every face and piece, and a writer that printed them evaluated each node (perf, a
/// one-mesh OBJ city of 10,000 boxes: the faces' DAGs were 4 % of the command, the writer's
/// second evaluation from the pieces 6 %).
FT area_leaf(const Polygon2& p);
FT area_leaf(const std::vector<PolygonWithHoles2>& ps);
/// ExactArea{area(ps), scale_sq} with `planar` an exact leaf: the signed chart area summed in
/// rationals from the vertices' exact coordinates, without area()'s lazy DAG (whose exact
/// evaluation, a rational and an MPFR interval per node, is the cost of printing exact areas).
/// For writers that print exact areas; the same value.
ExactArea exact_area_of(const std::vector<PolygonWithHoles2>& ps, const FT& scale_sq);

}  // namespace sciagraph
