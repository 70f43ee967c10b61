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

/// Exact symmetric-difference area of two regions (0 iff equal as regularized sets).
FT symmetric_difference_area(const Region& a, const Region& b);

}  // namespace sciagraph
