// The one translation unit that instantiates CGAL's 2D Boolean operations (slow to compile).
#include "occlusion.h"
#include "sciagraph/polygons.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include <stdexcept>

namespace sciagraph::detail {

namespace {
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

bool contains_convex(const Polygon2& convex, const Polygon2& p) {
  for (const auto& v : p.container())
    if (convex.bounded_side(v) == CGAL::ON_UNBOUNDED_SIDE) return false;
  return true;
}

void validate(const Polygon2& p, const char* what) {
#ifdef SCIAGRAPH_PARANOID
  if (p.size() < 3 || !p.is_simple() || p.orientation() != CGAL::COUNTERCLOCKWISE)
    throw std::logic_error(std::string("invalid polygon before a Boolean: ") + what);
#else
  (void)p;
  (void)what;
#endif
}
}  // namespace

void shadow_booleans(const Polygon2& R, const std::vector<Polygon2>& casts,
                     std::vector<PolygonWithHoles2>& lit, std::vector<PolygonWithHoles2>& shadow) {
  validate(R, "receiver");
  for (const auto& c : casts) {
    validate(c, "cast");
    if (contains_convex(c, R)) {  // one cast covers the receiver: wholly in shadow
      shadow.emplace_back(R);
      return;
    }
  }
  PolygonSet S;
  S.join(casts.begin(), casts.end());
  S.intersection(R);
  S.polygons_with_holes(std::back_inserter(shadow));
  PolygonSet Lit(R);
  Lit.difference(S);
  Lit.polygons_with_holes(std::back_inserter(lit));
}

}  // namespace sciagraph::detail

namespace sciagraph {

namespace {
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
PolygonSet make_set(const Region& r) {
  PolygonSet s;
  if (!r.empty()) s.join(r.begin(), r.end());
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

FT symmetric_difference_area(const Region& a, const Region& b) {
  PolygonSet s = make_set(a);
  s.symmetric_difference(make_set(b));
  return set_area(s);
}

}  // namespace sciagraph
