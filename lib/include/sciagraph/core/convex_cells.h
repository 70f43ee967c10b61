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

}  // namespace sciagraph::detail
