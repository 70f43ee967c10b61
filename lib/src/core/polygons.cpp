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

void split_regions(const std::vector<Region>& cells, const Region& by, std::vector<Region>& in,
                   std::vector<Region>& out) {
  in.assign(cells.size(), {});
  out.assign(cells.size(), {});
  const PolygonSet B = disjoint_set(by);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    PolygonSet c = disjoint_set(cells[k]);
    PolygonSet i = c;
    i.intersection(B);
    i.polygons_with_holes(std::back_inserter(in[k]));
    c.difference(B);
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
