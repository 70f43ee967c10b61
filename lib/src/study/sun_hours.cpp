// The exact sun-hours overlay (study/sun_hours.h; docs/sunstudy.md, "The overlay").
//
// Per face: the face's boundary and every partially lit step's lit boundary become segments of
// one arrangement. Each segment carries a jump: what crossing it from its right to its left
// adds, seen along the segment's lexicographic direction (from its xy-smaller end to the larger):
// (+1 inside, 0 s) for the face's boundary walked with the face on its left, (0, +d) for a step
// of d seconds walked with its lit part on the left; opposite walks count negatively. Where
// segments overlap the arrangement merges them and the jumps add. Edges whose jump is zero
// separate equal values: they are dropped, the rest inserted again (they no longer cross), and a
// walk from the unbounded face (outside everything: value 0) gives every face its value. The
// faces inside the face are the regions of constant sun hours, maximal by construction.
#include "sciagraph/study/sun_hours.h"

#include "sciagraph/light/occlusion.h"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <array>
#include <deque>
#include <map>
#include <numeric>
#include <stdexcept>

namespace sciagraph::study {

namespace {

static_assert(sizeof(long) == sizeof(long long), "whole seconds through GMP's long constructor");

/// What crossing an edge leftward adds (see the top of this file).
struct Jump {
  long long inside = 0, seconds = 0;
  bool zero() const { return inside == 0 && seconds == 0; }
  bool operator==(const Jump& o) const { return inside == o.inside && seconds == o.seconds; }
};

struct AddJumps {
  Jump operator()(const Jump& a, const Jump& b) const { return {a.inside + b.inside, a.seconds + b.seconds}; }
};

using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_curve_data_traits_2<SegmentTraits, Jump, AddJumps>;
using Curve = Traits::Curve_2;
using XCurve = Traits::X_monotone_curve_2;
/// Face data: the value (inside count, seconds) and whether the walk has reached the face.
struct FaceValue {
  Jump value;
  bool reached = false;
};
using Dcel = CGAL::Arr_face_extended_dcel<Traits, FaceValue>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;

/// A point as an exact leaf: its rational coordinates, no construction history (the lit
/// polygons' vertices are projections and crossings of the light pass; the overlay's own
/// crossings and its filter failures then evaluate over leaves, not over those DAGs).
Point2 leaf(const Point2& p) { return Point2(FT(CGAL::exact(p.x())), FT(CGAL::exact(p.y()))); }

/// A segment's ends in lexicographic order, exactly, as a map key.
using Key = std::array<mpq_class, 4>;

/// The segments of the overlay, equal segments merged (their jumps summed) before the sweep:
/// consecutive steps share much of their boundaries (a face's own edges, a footprint, a shadow
/// that did not move), and the sweep's overlap handling costs more than a lookup.
class Segments {
 public:
  /// The segments of a ring walked with its region on the left (a ccw outer boundary, a cw
  /// hole), each with `jump` signed by its lexicographic direction.
  void add_ring(const Polygon2& ring, const Jump& jump) {
    const std::size_t n = ring.size();
    std::vector<Point2> pts;
    pts.reserve(n);
    for (const Point2& p : ring) pts.push_back(leaf(p));
    for (std::size_t i = 0; i < n; ++i) {
      const Point2& a = pts[i];
      const Point2& b = pts[(i + 1) % n];
      const CGAL::Comparison_result c = CGAL::compare_xy(a, b);
      if (c == CGAL::EQUAL) continue;
      const Point2& lo = c == CGAL::SMALLER ? a : b;
      const Point2& hi = c == CGAL::SMALLER ? b : a;
      const Jump j = c == CGAL::SMALLER ? jump : Jump{-jump.inside, -jump.seconds};
      Key k{CGAL::exact(lo.x()), CGAL::exact(lo.y()), CGAL::exact(hi.x()), CGAL::exact(hi.y())};
      auto [it, fresh] = index_.emplace(std::move(k), segments_.size());
      if (fresh) {
        segments_.push_back({lo, hi});
        jumps_.push_back(j);
      } else {
        Jump& s = jumps_[it->second];
        s = {s.inside + j.inside, s.seconds + j.seconds};
      }
    }
  }
  void add_region(const PolygonWithHoles2& p, const Jump& jump) {
    add_ring(p.outer_boundary(), jump);
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) add_ring(*h, jump);
  }
  /// The curves with a non-zero jump.
  std::vector<Curve> curves() const {
    std::vector<Curve> out;
    out.reserve(segments_.size());
    for (std::size_t i = 0; i < segments_.size(); ++i)
      if (!jumps_[i].zero()) out.emplace_back(SegmentTraits::Curve_2(segments_[i].first, segments_[i].second), jumps_[i]);
    return out;
  }
  std::size_t size() const { return segments_.size(); }

 private:
  std::map<Key, std::size_t> index_;
  std::vector<std::pair<Point2, Point2>> segments_;
  std::vector<Jump> jumps_;
};

/// value(left of h) − value(right of h).
Jump jump_of(Arrangement::Halfedge_const_handle h) {
  const Jump& j = h->curve().data();
  return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? j : Jump{-j.inside, -j.seconds};
}

/// Gives every face of `arr` its value, walking across edges from the unbounded face.
/// \throws std::logic_error if a face is reached with two different values (a broken overlay).
void assign_values(Arrangement& arr) {
  std::deque<Arrangement::Face_handle> todo;
  Arrangement::Face_handle outer = arr.unbounded_face();
  outer->data() = {Jump{}, true};
  todo.push_back(outer);
  auto visit = [&](Arrangement::Halfedge_handle h) {
    // h has the current face on its left; its twin's face is on the right.
    Arrangement::Face_handle f = h->face(), g = h->twin()->face();
    const Jump j = jump_of(h);
    const Jump v{f->data().value.inside - j.inside, f->data().value.seconds - j.seconds};
    if (!g->data().reached) {
      g->data() = {v, true};
      todo.push_back(g);
    } else if (!(g->data().value == v)) {
      throw std::logic_error("sun-hours overlay: a face reached with two values");
    }
  };
  while (!todo.empty()) {
    Arrangement::Face_handle f = todo.front();
    todo.pop_front();
    if (!f->is_unbounded()) {
      auto c = f->outer_ccb(), e = c;
      do visit(c); while (++c != e);
    }
    for (auto hole = f->inner_ccbs_begin(); hole != f->inner_ccbs_end(); ++hole) {
      auto c = *hole, e = c;
      do visit(c); while (++c != e);
    }
  }
}

/// Whole seconds as an exact number (long is 64 bits here; GMP has no long long constructor).
FT exact_seconds(long long s) { return FT(mpq_class(static_cast<long>(s))); }

/// The ring of a boundary cycle, without the vertices where it goes straight on (left by
/// segments that were split where another step's boundary met them and then dropped).
Polygon2 ring_of(Arrangement::Ccb_halfedge_const_circulator c) {
  std::vector<Point2> pts;
  auto e = c;
  do pts.push_back(c->source()->point()); while (++c != e);
  Polygon2 ring;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = pts[(i + n - 1) % n], &b = pts[i], &d = pts[(i + 1) % n];
    if (CGAL::collinear(a, b, d) && CGAL::collinear_are_ordered_along_line(a, b, d)) continue;
    ring.push_back(b);
  }
  return ring;
}

}  // namespace

void FaceHoursBuilder::add(const std::vector<PolygonWithHoles2>& lit, const FT& lit_planar, long long seconds,
                           bool whole, bool keep) {
  if (seconds == 0) return;
  if (whole) {
    constant_ += seconds;
    return;
  }
  if (lit.empty()) return;
  ++partial_count_;
  partial_seconds_ += seconds;
  lit_area_seconds_.push_back(lit_planar * exact_seconds(seconds));
  if (keep) partial_.emplace_back(lit, seconds);
}

void FaceHoursBuilder::add_totals(const FaceSunHours& part) {
  constant_ += part.constant_seconds;
  partial_count_ += part.partial_steps;
  partial_seconds_ += part.max_seconds - part.constant_seconds;
  lit_area_seconds_.push_back((part.mean_seconds - exact_seconds(part.constant_seconds)) * part.area.planar);
}

FaceSunHours FaceHoursBuilder::finish(const Face& face, bool with_regions) const {
  FaceSunHours out;
  out.computed = true;
  out.area = face.area();
  out.constant_seconds = constant_;
  out.partial_steps = partial_count_;
  if (!with_regions) {
    out.min_seconds = constant_;
    out.max_seconds = constant_ + partial_seconds_;
    out.mean_seconds = exact_seconds(constant_) + pairwise_sum(lit_area_seconds_) / out.area.planar;
    return out;
  }
  out.has_regions = true;
  if (partial_.empty()) {
    HoursRegion r;
    r.polygon = face.region();
    r.seconds = constant_;
    r.area = out.area;
    out.regions.push_back(std::move(r));
    out.min_seconds = out.max_seconds = constant_;
    out.mean_seconds = exact_seconds(constant_);
    return out;
  }
  Segments segments;
  segments.add_region(face.region(), Jump{1, 0});
  for (const auto& [lit, seconds] : partial_)
    for (const PolygonWithHoles2& p : lit) segments.add_region(p, Jump{0, seconds});
  const std::vector<Curve> curves = segments.curves();
  Arrangement all;
  CGAL::insert(all, curves.begin(), curves.end());
  // The edges that separate different values, inserted again: they meet only at their ends now.
  std::vector<XCurve> kept;
  for (auto e = all.edges_begin(); e != all.edges_end(); ++e)
    if (!e->curve().data().zero()) kept.push_back(e->curve());
  Arrangement regions;
  CGAL::insert_non_intersecting_curves(regions, kept.begin(), kept.end());
  assign_values(regions);

  for (auto f = regions.faces_begin(); f != regions.faces_end(); ++f) {
    const Jump& v = f->data().value;
    if (f->is_unbounded() || v.inside == 0) continue;
    if (v.inside != 1 || v.seconds < 0)
      throw std::logic_error("sun-hours overlay: a region with inside count or seconds out of range");
    HoursRegion r;
    std::vector<Polygon2> holes;
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) holes.push_back(ring_of(*h));
    r.polygon = PolygonWithHoles2(ring_of(f->outer_ccb()), holes.begin(), holes.end());
    r.seconds = v.seconds + constant_;
    out.regions.push_back(std::move(r));
  }
  summarize_regions(out, face);
  return out;
}

void summarize_regions(FaceSunHours& map, const Face& face) {
  const FT scale_sq = face.area_scale_sq();
  map.area = face.area();
  map.has_regions = true;
  std::vector<FT> weighted;
  for (HoursRegion& r : map.regions) {
    r.area = exact_area_of({r.polygon}, scale_sq);
    weighted.push_back(r.area.planar * exact_seconds(r.seconds));
  }
  std::stable_sort(map.regions.begin(), map.regions.end(),
                   [](const HoursRegion& a, const HoursRegion& b) { return a.seconds < b.seconds; });
  map.min_seconds = map.regions.front().seconds;
  map.max_seconds = map.regions.back().seconds;
  map.mean_seconds = pairwise_sum(std::move(weighted)) / map.area.planar;
}

bool seconds_at(const FaceSunHours& map, const Point2& p, long long& lo, long long& hi) {
  bool found = false;
  for (const HoursRegion& r : map.regions) {
    const int where = locate({r.polygon}, p);
    if (where < 0) continue;
    if (!found) {
      lo = hi = r.seconds;
      found = true;
    } else {
      lo = std::min(lo, r.seconds);
      hi = std::max(hi, r.seconds);
    }
    if (where > 0) {
      lo = hi = r.seconds;
      return true;
    }
  }
  return found;
}

std::string hours_string(long long seconds) {
  const long long g = std::gcd(seconds < 0 ? -seconds : seconds, 3600LL);
  const long long num = seconds / (g ? g : 1), den = 3600 / (g ? g : 3600);
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

std::string hours_string(const FT& seconds) { return rational_string(seconds / FT(3600)); }

}  // namespace sciagraph::study
