// core/polygons.cpp — exact region operations (polygons.h) on CGAL::Polygon_set_2.
// Instantiates CGAL's 2D Boolean operations (slow to compile; the light pass has its own fused
// step in light/booleans.cpp).
#include "sciagraph/core/polygons.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

namespace sciagraph {

namespace {
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
PolygonSet make_set(const Region& r) {
  PolygonSet s;
  if (!r.empty()) s.join(r.begin(), r.end());
  return s;
}
PolygonSet disjoint_set(const Region& r) {
  PolygonSet s;
  if (!r.empty()) s.insert(r.begin(), r.end());
  return s;
}
FT set_area(const PolygonSet& s) {
  Region out;
  s.polygons_with_holes(std::back_inserter(out));
  return area(out);
}
}  // namespace

FT union_area(const std::vector<Region>& regions) {
  Region all;
  for (const auto& r : regions) all.insert(all.end(), r.begin(), r.end());
  return set_area(make_set(all));
}

FT intersection_area(const Region& a, const Region& b) {
  PolygonSet s = make_set(a);
  s.intersection(make_set(b));
  return set_area(s);
}

Region union_region(const Region& r) {
  Region out;
  make_set(r).polygons_with_holes(std::back_inserter(out));
  return out;
}

Region intersection(const Region& a, const Region& b) {
  if (a.empty() || b.empty()) return {};
  PolygonSet s = make_set(a);
  s.intersection(make_set(b));
  Region out;
  s.polygons_with_holes(std::back_inserter(out));
  return out;
}

// Each piece of a cell meets `by` only through the pieces and holes of `by` whose boxes meet the
// piece's box: a hole disjoint from the piece leaves it wholly inside or outside `by`'s piece, and
// an island in a hole lies inside the hole's box. So every piece of every cell is split alone, by
// the pieces of `by` whose boxes meet its box with only the holes whose boxes do (the same point
// sets; those pieces stay disjoint, as an island is kept only where its hole is). Measured (the
// SVG of a ground under 4,000 realistic sites and two suns): the ground's two cells, its lit
// region of 351 pieces and 3,699 holes and its 3,700 shadow pieces, were each intersected with
// and subtracted from the second sun's whole lit region (3,935 holes) — 80 % of the SVG writer.
void split_regions(const std::vector<Region>& cells, const Region& by, std::vector<Region>& in,
                   std::vector<Region>& out) {
  in.assign(cells.size(), {});
  out.assign(cells.size(), {});
  const PolygonSet B = disjoint_set(by);
  std::vector<CGAL::Bbox_2> piece_box;
  std::vector<std::vector<CGAL::Bbox_2>> hole_box(by.size());
  for (std::size_t j = 0; j < by.size(); ++j) {
    piece_box.push_back(by[j].outer_boundary().bbox());  // from the intervals: encloses the exact points
    for (auto h = by[j].holes_begin(); h != by[j].holes_end(); ++h) hole_box[j].push_back(h->bbox());
  }
  Region near;
  for (std::size_t k = 0; k < cells.size(); ++k)
    for (const PolygonWithHoles2& piece : cells[k]) {
      const CGAL::Bbox_2 box = piece.outer_boundary().bbox();
      near.clear();
      bool whole = true;  // every piece and hole of `by` kept: its set is B
      for (std::size_t j = 0; j < by.size(); ++j) {
        if (!CGAL::do_overlap(piece_box[j], box)) {
          whole = false;
          continue;
        }
        PolygonWithHoles2 q(by[j].outer_boundary());
        std::size_t h = 0;
        for (auto hole = by[j].holes_begin(); hole != by[j].holes_end(); ++hole, ++h) {
          if (CGAL::do_overlap(hole_box[j][h], box)) q.add_hole(*hole);
          else whole = false;
        }
        near.push_back(std::move(q));
      }
      if (near.empty()) {  // disjoint from `by`
        out[k].push_back(piece);
        continue;
      }
      const PolygonSet local = whole ? PolygonSet() : disjoint_set(near);
      const PolygonSet& by_here = whole ? B : local;
      PolygonSet c = disjoint_set({piece});
      PolygonSet i = c;
      i.intersection(by_here);
      i.polygons_with_holes(std::back_inserter(in[k]));
      c.difference(by_here);
      c.polygons_with_holes(std::back_inserter(out[k]));
    }
}

Region difference(const Region& a, const Region& b) {
  if (a.empty() || b.empty()) return a;
  PolygonSet s = make_set(a);
  s.difference(make_set(b));
  Region out;
  s.polygons_with_holes(std::back_inserter(out));
  return out;
}

FT symmetric_difference_area(const Region& a, const Region& b) {
  PolygonSet s = make_set(a);
  s.symmetric_difference(make_set(b));
  return set_area(s);
}

}  // namespace sciagraph
