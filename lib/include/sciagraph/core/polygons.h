// polygons.h — exact 2D region operations on sets of polygons with holes (CGAL Polygon_set_2).
//
// Inputs: regions as vectors of polygons with holes (outer boundary counter-clockwise, holes
// clockwise, as CGAL returns them). Outputs: exact areas and regions. Used by tests (partition
// and overlap checks) and by later stages; the light pass has its own fused Boolean step.
// Everything is exact. Instantiated in lib/src/booleans.cpp only.
#pragma once

#include "sciagraph/core/kernel.h"

#include <vector>

namespace sciagraph {

using Region = std::vector<PolygonWithHoles2>;

/// Exact area of the union of the regions.
FT union_area(const std::vector<Region>& regions);
/// Exact area of the intersection of two regions.
FT intersection_area(const Region& a, const Region& b);
/// The union of the polygons of a region (overlapping allowed), exactly.
Region union_region(const Region& r);
/// a ∩ b, exactly.
Region intersection(const Region& a, const Region& b);
/// a − b, exactly.
Region difference(const Region& a, const Region& b);
/// in[k] = cells[k] ∩ by and out[k] = cells[k] − by, exactly, for every k. The pieces of each
/// region must have pairwise disjoint interiors (a map's lit or shadow pieces, cells of an earlier
/// split): they are inserted into the polygon sets as they are, without a join's sweep, `by`'s
/// set is built once for all cells, and each cell is split by one overlay whose faces are
/// labelled in/out of the cell and of `by` (both results from one sweep). Pieces come out as the
/// polygon set's do: outer ring counter-clockwise, holes clockwise. (The SVG of a ground under
/// 4,000 buildings and two lights spent 14.6 s in per-cell joins, intersections and differences,
/// then 4.2 s in an intersection and a difference per piece; docs/benchmarks.md.)
void split_regions(const std::vector<Region>& cells, const Region& by, std::vector<Region>& in,
                   std::vector<Region>& out);

/// Exact symmetric-difference area of two regions (0 iff equal as regularized sets).
FT symmetric_difference_area(const Region& a, const Region& b);

}  // namespace sciagraph
