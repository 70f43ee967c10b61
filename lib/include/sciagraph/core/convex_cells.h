// convex_cells.h (private) — polygons with holes as hole-free cells, for writers whose polygons
// cannot have holes (VTK). Exact: CGAL's vertical decomposition (Minkowski_sum_2 package), which
// instantiates the arrangement machinery, so it is compiled once, in convex_cells.cpp.
#pragma once

#include "sciagraph/core/kernel.h"

#include <vector>

namespace sciagraph::detail {

/// Appends to `out` hole-free counter-clockwise cells whose union is `p` (interiors disjoint): the
/// outer boundary itself when p has no hole (not necessarily convex), else the convex pieces of
/// p's vertical decomposition.
void hole_free_cells(const PolygonWithHoles2& p, std::vector<Polygon2>& out);

}  // namespace sciagraph::detail
