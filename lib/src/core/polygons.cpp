// core/polygons.cpp — exact region operations (polygons.h) on CGAL::Polygon_set_2.
// Instantiates CGAL's 2D Boolean operations (slow to compile; the light pass has its own fused
// step in light/booleans.cpp).
#include "sciagraph/core/polygons.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_overlay_2.h>
#include <CGAL/Surface_sweep_2/Arr_default_overlay_traits_base.h>

#include <algorithm>
#include <map>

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

// One overlay per cell: the arrangement of the cell's pieces overlaid with that of `by`, each face
// of the result labelled by whether it lies in the cell and in `by`; the faces in both are
// cells[k] ∩ by, those in the cell only cells[k] − by. Every edge of the overlay is an edge of
// the cell or of `by`, so the two faces beside it differ in one label or both: each labelled face
// is a whole connected region, its outer ring counter-clockwise and its inner rings (holes)
// clockwise, as the polygon set's own output. Measured (the SVG of a ground under 4,000
// realistic sites and two suns, docs/benchmarks.md): the intersection and the difference of
// each piece alone cost 4.2 s, 1.9 s of it the ground's lit piece with 3,699 holes against the
// second sun's lit region with 3,935.
namespace {
using Arr = PolygonSet::Arrangement_2;
using Labelled = CGAL::Arrangement_2<PolygonSet::Traits_2, CGAL::Arr_face_extended_dcel<PolygonSet::Traits_2, int>>;
enum : int { kInCell = 1, kInBy = 2 };

struct LabelFaces : CGAL::_Arr_default_overlay_traits_base<Arr, Arr, Labelled> {
  void create_face(Face_handle_A a, Face_handle_B b, Face_handle_R r) const override {
    r->set_data((a->contained() ? kInCell : 0) | (b->contained() ? kInBy : 0));
  }
};

Polygon2 ccb_ring(Labelled::Ccb_halfedge_const_circulator first) {
  std::vector<Point2> v;
  auto c = first;
  do v.push_back(c->source()->point());
  while (++c != first);
  return Polygon2(v.begin(), v.end());
}
}  // namespace

void split_regions(const std::vector<Region>& cells, const Region& by, std::vector<Region>& in,
                   std::vector<Region>& out) {
  in.assign(cells.size(), {});
  out.assign(cells.size(), {});
  if (by.empty()) {
    out = cells;
    return;
  }
  const PolygonSet B = disjoint_set(by);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (cells[k].empty()) continue;
    const PolygonSet C = disjoint_set(cells[k]);
    Labelled R;
    LabelFaces label;
    CGAL::overlay(C.arrangement(), B.arrangement(), R, label);
    for (auto f = R.faces_begin(); f != R.faces_end(); ++f) {
      if (f->is_unbounded() || !(f->data() & kInCell)) continue;
      std::vector<Polygon2> holes;
      for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) holes.push_back(ccb_ring(*h));
      ((f->data() & kInBy) ? in[k] : out[k]).emplace_back(ccb_ring(f->outer_ccb()), holes.begin(), holes.end());
    }
  }
}

// ---------------------------------------------------------------------------- LightCells

namespace {
// Faces of the first overlay: in light 0's lit pieces (label 0), in its shadow pieces (1), or
// outside the face (-1).
struct FirstCells : CGAL::_Arr_default_overlay_traits_base<Arr, Arr, Labelled> {
  void create_face(Face_handle_A a, Face_handle_B b, Face_handle_R r) const override {
    r->set_data(a->contained() ? 0 : b->contained() ? 1 : -1);
  }
};

// Faces of a further overlay: the old face's label with this light appended (1 inside its lit
// pieces), interned in `next`.
struct MoreCells : CGAL::_Arr_default_overlay_traits_base<Labelled, Arr, Labelled> {
  const std::vector<std::vector<char>>* labels = nullptr;
  std::vector<std::vector<char>>* next = nullptr;
  std::map<std::vector<char>, int>* index = nullptr;
  void create_face(Face_handle_A a, Face_handle_B b, Face_handle_R r) const override {
    if (a->data() < 0) {
      r->set_data(-1);
      return;
    }
    std::vector<char> l = (*labels)[static_cast<std::size_t>(a->data())];
    l.push_back(b->contained() ? 1 : 0);
    auto it = index->find(l);
    if (it == index->end()) {
      it = index->emplace(l, static_cast<int>(next->size())).first;
      next->push_back(std::move(l));
    }
    r->set_data(it->second);
  }
};

bool lit_first(const std::vector<char>& a, const std::vector<char>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) { return x > y; });
}
}  // namespace

struct LightCells::Impl {
  std::vector<Cell> flat;  // while no light has split a cell: at most two, each a light's own pieces
  std::unique_ptr<Labelled> arr;  // then: faces labelled by index into `labels` (-1 outside)
  std::vector<std::vector<char>> labels;
};

LightCells::LightCells(const Region& lit, const Region& shadow) : impl_(std::make_unique<Impl>()) {
  if (!lit.empty()) impl_->flat.push_back({lit, {1}});
  if (!shadow.empty()) impl_->flat.push_back({shadow, {0}});
}

LightCells::~LightCells() = default;

std::vector<LightCells::Cell> LightCells::add(const Region& lit, const Region& shadow) {
  Impl& m = *impl_;
  if (!m.arr && m.flat.empty()) return {};  // light 0 drew nothing of the face
  if (lit.empty() || shadow.empty()) {      // the light reaches all of the face or none of it
    const char v = lit.empty() ? 0 : 1;
    for (Cell& c : m.flat) c.lit.push_back(v);
    for (auto& l : m.labels) l.push_back(v);
  } else if (!m.arr && m.flat.size() == 1) {  // one cell, the whole face: the light's own pieces
    const std::vector<char> base = m.flat[0].lit;
    m.flat.clear();
    m.flat.push_back({lit, base});
    m.flat.back().lit.push_back(1);
    m.flat.push_back({shadow, base});
    m.flat.back().lit.push_back(0);
  } else {
    if (!m.arr) {  // the two cells so far as one labelled arrangement
      const PolygonSet a = disjoint_set(m.flat[0].region), b = disjoint_set(m.flat[1].region);
      m.arr = std::make_unique<Labelled>();
      FirstCells first;
      CGAL::overlay(a.arrangement(), b.arrangement(), *m.arr, first);
      m.labels = {m.flat[0].lit, m.flat[1].lit};
      m.flat.clear();
    }
    const PolygonSet B = disjoint_set(lit);
    auto next = std::make_unique<Labelled>();
    std::vector<std::vector<char>> labels;
    std::map<std::vector<char>, int> index;
    MoreCells more;
    more.labels = &m.labels;
    more.next = &labels;
    more.index = &index;
    CGAL::overlay(*m.arr, B.arrangement(), *next, more);
    m.arr = std::move(next);
    m.labels = std::move(labels);
  }
  std::vector<Cell> reached;
  for (Cell& c : cells())
    if (c.lit.back()) reached.push_back(std::move(c));
  return reached;
}

std::vector<LightCells::Cell> LightCells::cells() const {
  const Impl& m = *impl_;
  std::vector<Cell> out;
  if (!m.arr) {
    out = m.flat;
  } else {
    std::vector<Region> by(m.labels.size());
    for (auto f = m.arr->faces_begin(); f != m.arr->faces_end(); ++f) {
      if (f->is_unbounded() || f->data() < 0) continue;
      std::vector<Polygon2> holes;
      for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) holes.push_back(ccb_ring(*h));
      by[static_cast<std::size_t>(f->data())].emplace_back(ccb_ring(f->outer_ccb()), holes.begin(), holes.end());
    }
    for (std::size_t k = 0; k < by.size(); ++k)
      if (!by[k].empty()) out.push_back({std::move(by[k]), m.labels[k]});
  }
  std::stable_sort(out.begin(), out.end(), [](const Cell& a, const Cell& b) { return lit_first(a.lit, b.lit); });
  return out;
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
