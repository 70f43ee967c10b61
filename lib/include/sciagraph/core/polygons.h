// polygons.h — exact 2D region operations on sets of polygons with holes (CGAL Polygon_set_2).
//
// Inputs: regions as vectors of polygons with holes (outer boundary counter-clockwise, holes
// clockwise, as CGAL returns them). Outputs: exact areas and regions. Used by tests (partition
// and overlap checks) and by later stages; the light pass has its own fused Boolean step.
// Everything is exact. Instantiated in lib/src/booleans.cpp only.
#pragma once

#include "sciagraph/core/kernel.h"

#include <memory>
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

/// The cells of one face under lights 0, 1, …: where each combination of the lights reaches it
/// (the SVG's colours). Light 0's lit and shadow pieces are the first cells; each further light
/// that reaches only part of the face splits every cell at once: the cells are the faces of one
/// arrangement labelled by the lights that reach them, overlaid with the light's lit pieces —
/// one sweep per light. (split_regions' one overlay per cell swept the ground's whole
/// arrangement once per cell: 2.9 s of the 4.4 s of writing for 4,000 sites under two suns,
/// docs/benchmarks.md.) Exact; pieces come out as the polygon set's: outer rings
/// counter-clockwise, holes clockwise.
class LightCells {
 public:
  struct Cell {
    Region region;
    std::vector<char> lit;  ///< lit[l]: light l reaches the cell
  };
  /// Light 0's lit and shadow pieces of the face (disjoint interiors, together the face).
  LightCells(const Region& lit, const Region& shadow);
  ~LightCells();
  LightCells(const LightCells&) = delete;
  LightCells& operator=(const LightCells&) = delete;
  /// The next light's lit and shadow pieces of the same face; returns the cells it reaches, in
  /// cells()'s order.
  std::vector<Cell> add(const Region& lit, const Region& shadow);
  /// Every cell with area, ordered light by light, lit before unlit (lexicographic on `lit`, 1
  /// before 0).
  std::vector<Cell> cells() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Exact symmetric-difference area of two regions (0 iff equal as regularized sets).
FT symmetric_difference_area(const Region& a, const Region& b);

}  // namespace sciagraph
