// core/convex_cells.h — polygons with holes as hole-free cells, for writers whose polygons
// cannot have holes (VTK). Exact: the triangles of a constrained Delaunay triangulation of the
// rings (CGAL, Epeck), compiled once, in convex_cells.cpp; O(n log n) in the number of vertices,
// so a ground with thousands of holes (one per building) costs what its vertices cost.
#pragma once

#include "sciagraph/core/kernel.h"

#include <array>
#include <vector>

namespace sciagraph::detail {

/// Appends to `out` hole-free counter-clockwise cells whose union is `p` (interiors disjoint): the
/// outer boundary itself when p has no hole (not necessarily convex), else the triangles of p's
/// constrained triangulation (convex).
void hole_free_cells(const PolygonWithHoles2& p, std::vector<Polygon2>& out);

/// Triangles (indices into `loop`, counter-clockwise) of a simple counter-clockwise loop, from
/// the same constrained triangulation: O(n log n), for faces with thousands of vertices. False
/// (tris untouched) when the loop is not simple (repeated points, crossing edges).
bool triangulate_simple(const std::vector<Point2>& loop, std::vector<std::array<int, 3>>& tris);

/// Triangles of a polygon with holes, from the same constrained triangulation: rings[0] is the
/// outer boundary (counter-clockwise), the others holes (clockwise); indices run over the rings'
/// vertices concatenated. Rings may touch each other at vertices. False (tris untouched) when
/// the rings do not bound a valid polygon with holes: a ring not simple, two rings crossing or
/// sharing an edge, a hole not inside the outer boundary, holes nested or overlapping — decided
/// exactly: no constraint may cross another (no new vertex), and the triangles inside must have
/// exactly the area of the outer boundary minus the holes.
bool triangulate_with_holes(const std::vector<std::vector<Point2>>& rings, std::vector<std::array<int, 3>>& tris);

/// The even-odd region of any closed loops (they may cross and touch: crossing points are
/// constructed exactly) as counter-clockwise triangles whose union is the region, interiors
/// disjoint. For rings that are no valid polygon with holes.
std::vector<Polygon2> even_odd_triangles(const std::vector<std::vector<Point2>>& loops);

}  // namespace sciagraph::detail
