// convex_cells.cpp — see convex_cells.h.
#include "sciagraph/core/convex_cells.h"

#include <CGAL/Polygon_vertical_decomposition_2.h>

#include <iterator>

namespace sciagraph::detail {

void hole_free_cells(const PolygonWithHoles2& p, std::vector<Polygon2>& out) {
  if (p.number_of_holes() == 0) {
    out.push_back(p.outer_boundary());
    return;
  }
  CGAL::Polygon_vertical_decomposition_2<Kernel> decompose;
  const std::size_t first = out.size();
  decompose(p, std::back_inserter(out));
  for (std::size_t k = first; k < out.size(); ++k)
    if (out[k].orientation() == CGAL::CLOCKWISE) out[k].reverse_orientation();
}

}  // namespace sciagraph::detail
