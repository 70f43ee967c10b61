// core/convex_cells.cpp — see convex_cells.h.
//
// A polygon with holes becomes the triangles of its constrained Delaunay triangulation (the
// rings as constraints; a face is inside when reaching it from the infinite face crosses an odd
// number of constraints). Measured (sciagraph shadows on a one-mesh OBJ city of 4,000 boxes, whose
// ground has one hole per building): CGAL's Polygon_vertical_decomposition_2, used before, took
// 31 s of the 34.6 s run (Compare_xy_2 58 % of all samples, quadratic in the holes); the
// triangulation is O(n log n). Exact: CGAL::Epeck with exact predicates (rings from the Boolean
// operations do not cross; should two constraints meet anyway, Exact_intersections_tag makes
// the crossing point exactly).
#include "sciagraph/core/convex_cells.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <utility>

namespace sciagraph::detail {

namespace {

struct FaceInfo {
  int nesting = -1;  // number of constraints crossed from the infinite face; -1: not reached
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;  // index in the input loop
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_intersections_tag>;

// The same insertions, in the same order, as cdt.insert_constraint(ring[k], ring[k + 1]) for every
// k, but each point is located from the previous one: without a hint every insertion walked from
// the triangulation's first face, O(√n) steps each, and the walk was 40 % of the triangulation of
// a ground lit piece with 10,000 holes (perf, .vtp of a one-mesh city of 10,000 boxes). The same
// triangles, created in another order: the triangulations that make scene faces (the parts of
// non-planar or self-crossing input faces, numbered in creation order) keep the unhinted walk, so
// that a face's part numbers stay what they were.
void insert_ring(Cdt& cdt, const Polygon2& ring, Cdt::Face_handle& hint) {
  const std::size_t n = ring.size();
  if (n == 0) return;
  Cdt::Vertex_handle va = cdt.insert(ring[0], hint);
  for (std::size_t k = 0; k < n; ++k) {
    const Cdt::Vertex_handle vb = cdt.insert(ring[(k + 1) % n], va->face());
    if (va != vb) cdt.insert_constraint(va, vb);
    va = vb;
  }
  hint = va->face();
}

// Breadth-first over faces: the nesting level of every face (CGAL's polygon triangulation example).
void mark_nesting(Cdt& cdt) {
  std::deque<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  while (!queue.empty()) {
    auto [f, level] = queue.front();
    queue.pop_front();
    if (f->info().nesting != -1) continue;
    f->info().nesting = level;
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle g = f->neighbor(i);
      if (g->info().nesting != -1) continue;
      if (cdt.is_constrained(Cdt::Edge(f, i))) queue.emplace_back(g, level + 1);
      else queue.emplace_front(g, level);
    }
  }
}

}  // namespace

bool triangulate_simple(const std::vector<Point2>& loop, std::vector<std::array<int, 3>>& tris) {
  const std::size_t n = loop.size();
  if (n < 3) return false;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> vh(n);
  for (std::size_t k = 0; k < n; ++k) {
    vh[k] = cdt.insert(loop[k]);
    vh[k]->info() = static_cast<int>(k);
  }
  for (std::size_t k = 0; k < n; ++k)
    if (vh[k] != vh[(k + 1) % n]) cdt.insert_constraint(vh[k], vh[(k + 1) % n]);
  if (cdt.number_of_vertices() != n) return false;  // repeated points: not a simple loop
  mark_nesting(cdt);
  std::vector<std::array<int, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info().nesting % 2 == 1) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  if (out.size() != n - 2) return false;  // crossing constraints added points or faces
  tris = std::move(out);
  return true;
}

bool triangulate_with_holes(const std::vector<std::vector<Point2>>& rings, std::vector<std::array<int, 3>>& tris) {
  if (rings.empty()) return false;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (rings[r].size() < 3) return false;
    const Polygon2 ring(rings[r].begin(), rings[r].end());
    if (!ring.is_simple() || ring.orientation() != (r == 0 ? CGAL::COUNTERCLOCKWISE : CGAL::CLOCKWISE)) return false;
  }
  Cdt cdt;
  std::vector<std::vector<Cdt::Vertex_handle>> vh(rings.size());
  int index = 0;
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (const auto& p : rings[r]) {
      const std::size_t before = cdt.number_of_vertices();
      vh[r].push_back(cdt.insert(p));
      if (cdt.number_of_vertices() > before) vh[r].back()->info() = index;  // the first corner at a point
      ++index;
    }
  const std::size_t distinct = cdt.number_of_vertices();
  for (const auto& ring : vh)
    for (std::size_t k = 0; k < ring.size(); ++k) cdt.insert_constraint(ring[k], ring[(k + 1) % ring.size()]);
  if (cdt.number_of_vertices() != distinct) return false;  // constraints crossed
  mark_nesting(cdt);
  std::vector<std::array<int, 3>> out;
  std::vector<FT> inside;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    inside.push_back(CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
  }
  std::vector<FT> expected;
  for (const auto& ring : rings) expected.push_back(area(Polygon2(ring.begin(), ring.end())));
  if (pairwise_sum(std::move(inside)) != pairwise_sum(std::move(expected))) return false;  // nested, outside, shared edges
  tris = std::move(out);
  return true;
}

std::vector<Polygon2> even_odd_triangles(const std::vector<std::vector<Point2>>& loops) {
  Cdt cdt;
  for (const auto& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k)
      if (loop[k] != loop[(k + 1) % loop.size()]) cdt.insert_constraint(loop[k], loop[(k + 1) % loop.size()]);
  mark_nesting(cdt);
  std::vector<Polygon2> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    const Point2 tri[3] = {f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()};
    out.emplace_back(tri, tri + 3);
  }
  return out;
}

void hole_free_cells(const PolygonWithHoles2& p, std::vector<Polygon2>& out) {
  if (p.number_of_holes() == 0) {
    out.push_back(p.outer_boundary());
    return;
  }
  Cdt cdt;
  Cdt::Face_handle hint;
  insert_ring(cdt, p.outer_boundary(), hint);
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) insert_ring(cdt, *h, hint);
  mark_nesting(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    const Point2 tri[3] = {f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()};
    out.emplace_back(tri, tri + 3);  // counter-clockwise, as every triangulation face
  }
}

}  // namespace sciagraph::detail
