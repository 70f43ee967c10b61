// light/booleans.cpp — the Boolean step of the light pass: one aggregated join of a receiver's
// casts, one intersection with the receiver and one difference (receiver.h), with exact shortcuts
// for convex receivers. Instantiates CGAL's 2D Boolean operations (slow to compile).
#include "light/receiver.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>
#include <stdexcept>

namespace sciagraph::detail {

namespace {
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

// CGAL::orientation and == on points without the filter's exception: Epeck's interval predicate
// throws (Uncertain_conversion_exception) when its intervals cannot decide, and the filter catches
// it before the exact one — a throw and an unwind per tie, 6 % of a 10,000-box city's command
// (perf: clip_convex and contact_edges, where cast corners lie on the receiver's edges). Here the
// interval answer is read without conversions, and the exact points are compared when it is
// undecided. The same answers.
CGAL::Orientation orient(const Point2& a, const Point2& b, const Point2& c) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    using I = CGAL::Interval_nt<false>;
    const auto& A = CGAL::approx(a);
    const auto& B = CGAL::approx(b);
    const auto& C = CGAL::approx(c);
    const I d = (B.x() - A.x()) * (C.y() - A.y()) - (B.y() - A.y()) * (C.x() - A.x());
    if (d.inf() > 0) return CGAL::LEFT_TURN;
    if (d.sup() < 0) return CGAL::RIGHT_TURN;
    if (d.inf() == 0 && d.sup() == 0) return CGAL::COLLINEAR;  // the enclosure of an exact 0
  }
  return CGAL::orientation(CGAL::exact(a), CGAL::exact(b), CGAL::exact(c));
}

bool same_point(const Point2& a, const Point2& b) {
  if (a.rep().id() == b.rep().id()) return true;
  const auto& A = CGAL::approx(a);
  const auto& B = CGAL::approx(b);
  auto apart = [](const CGAL::Interval_nt<false>& x, const CGAL::Interval_nt<false>& y) {
    return x.sup() < y.inf() || y.sup() < x.inf();
  };
  if (apart(A.x(), B.x()) || apart(A.y(), B.y())) return false;
  if (A.x().is_point() && A.y().is_point() && A.x().inf() == B.x().inf() && A.x().sup() == B.x().sup() &&
      A.y().inf() == B.y().inf() && A.y().sup() == B.y().sup())
    return true;  // both enclosures one and the same point
  return CGAL::exact(a) == CGAL::exact(b);
}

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

// Crossing points of cast edges with the receiver's edges, shared between the casts of one
// receiver: neighbouring faces' casts share edges (the same vertex objects, receiver.h), and a
// shared edge crossing ∂R gives one point object, whose exact value (when a tie needs it) is
// computed once and whose ties with itself are decided on that value.
using CrossingKey = std::tuple<std::ptrdiff_t, std::ptrdiff_t, std::size_t>;
using CrossingCache = std::map<CrossingKey, Point2>;

// The part of convex polygon `s` inside convex counter-clockwise polygon `r` (exact
// Sutherland–Hodgman in 2D); empty when it has no area.
std::vector<Point2> clip_convex(const Polygon2& s, const Polygon2& r, CrossingCache& cache) {
  std::vector<Point2> cur(s.vertices_begin(), s.vertices_end()), next;
  const std::size_t m = r.size();
  for (std::size_t e = 0; e < m && cur.size() >= 3; ++e) {
    const Point2& a = r[e];
    const Point2& b = r[(e + 1) % m];
    next.clear();
    const std::size_t n = cur.size();
    std::vector<CGAL::Orientation> o(n);
    bool all_in = true;
    for (std::size_t i = 0; i < n; ++i) {
      o[i] = orient(a, b, cur[i]);
      all_in &= o[i] != CGAL::RIGHT_TURN;
    }
    if (all_in) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = (i + 1) % n;
      if (o[i] != CGAL::RIGHT_TURN) next.push_back(cur[i]);
      if ((o[i] == CGAL::LEFT_TURN && o[k] == CGAL::RIGHT_TURN) ||
          (o[i] == CGAL::RIGHT_TURN && o[k] == CGAL::LEFT_TURN)) {
        const Point2* p = &cur[i];
        const Point2* q = &cur[k];
        if (q->rep().id() < p->rep().id()) std::swap(p, q);
        const CrossingKey key{p->rep().id(), q->rep().id(), e};
        auto it = cache.find(key);
        if (it == cache.end()) {
          const FT dp = CGAL::determinant(b - a, *p - a);
          const FT dq = CGAL::determinant(b - a, *q - a);
          it = cache.emplace(key, *p + (dp / (dp - dq)) * (*q - *p)).first;
        }
        next.push_back(it->second);
      }
    }
    cur.swap(next);
  }
  // Drop repeated and collinear vertices so that the result is a valid polygon.
  std::vector<Point2> out;
  for (std::size_t i = 0; i < cur.size(); ++i) {
    const Point2& p = cur[(i + cur.size() - 1) % cur.size()];
    const Point2& q = cur[i];
    const Point2& n = cur[(i + 1) % cur.size()];
    if (orient(p, q, n) == CGAL::LEFT_TURN) out.push_back(q);
  }
  if (out.size() < 3) out.clear();
  return out;
}

// For each vertex of S ⊂ R: the edge of R it lies on, or -1 (interior). A vertex at an R corner
// is given the edge that starts there.
std::vector<int> contact_edges(const Polygon2& R, const std::vector<Point2>& S) {
  const std::size_t m = R.size(), n = S.size();
  std::vector<int> on(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t e = 0; e < m; ++e) {
      const Point2& a = R[e];
      const Point2& b = R[(e + 1) % m];
      if (same_point(S[i], a)) { on[i] = static_cast<int>(e); break; }
      if (!same_point(S[i], b) && orient(a, b, S[i]) == CGAL::COLLINEAR) { on[i] = static_cast<int>(e); break; }
    }
  return on;
}

// The lit piece right of the interior chain S[i..j] (contact vertices A = S[i], B = S[j]): from
// A along ∂R counter-clockwise to B, then back along the chain. False when it is degenerate.
bool chain_piece(const Polygon2& R, const std::vector<Point2>& S, const std::vector<int>& on, std::size_t i,
                 std::size_t j, std::vector<PolygonWithHoles2>& lit) {
  const std::size_t m = R.size(), n = S.size();
  const Point2& A = S[i];
  const Point2& B = S[j];
  if (A == B) return false;
  std::vector<Point2> piece{A};
  const int ea = on[i], eb = on[j];
  bool direct = false;
  if (ea == eb) {
    const Point2& a = R[ea];
    const Vector2 dir = R[(ea + 1) % m] - a;
    direct = (B - a) * dir > (A - a) * dir;  // B ahead of A along the same edge
  }
  if (!direct) {
    int e = ea;
    do {
      e = (e + 1) % static_cast<int>(m);
      piece.push_back(R[e]);
    } while (e != eb);
  }
  piece.push_back(B);
  for (std::size_t k = (j + n - 1) % n; k != i; k = (k + n - 1) % n) piece.push_back(S[k]);
  // drop repeated points (A or B at an R corner)
  std::vector<Point2> clean;
  for (const auto& p : piece)
    if (clean.empty() || clean.back() != p) clean.push_back(p);
  while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
  if (clean.size() < 3) return false;
  Polygon2 poly(clean.begin(), clean.end());
  if (poly.orientation() != CGAL::COUNTERCLOCKWISE || !poly.is_simple()) return false;
  lit.emplace_back(std::move(poly));
  return true;
}

// lit = R − S for convex counter-clockwise R and a convex counter-clockwise S ⊂ R, built
// directly (exact predicates, no arrangement). Returns false for the configurations it does not
// handle (S touching ∂R at a single point); the caller then uses Polygon_set_2.
bool convex_minus_contained_convex(const Polygon2& R, const std::vector<Point2>& S,
                                   std::vector<PolygonWithHoles2>& lit) {
  const std::size_t n = S.size();
  const std::vector<int> on = contact_edges(R, S);
  if (std::all_of(on.begin(), on.end(), [](int e) { return e < 0; })) {  // strictly inside: R with a hole
    PolygonWithHoles2 p(R);
    std::vector<Point2> hole(S.rbegin(), S.rend());
    p.add_hole(Polygon2(hole.begin(), hole.end()));
    lit.push_back(std::move(p));
    return true;
  }
  // An S edge lies on ∂R iff both ends lie on ∂R and its midpoint does too (S is inside R).
  auto edge_on_boundary = [&](std::size_t i) {
    const std::size_t k = (i + 1) % n;
    if (on[i] < 0 || on[k] < 0) return false;
    const Point2 mid = CGAL::midpoint(S[i], S[k]);
    return R.bounded_side(mid) == CGAL::ON_BOUNDARY;
  };
  // Interior chains: maximal runs of interior edges, from contact vertex A to contact vertex B
  // (S counter-clockwise, so S lies to the left of a chain and the lit piece to its right).
  std::size_t start = n;
  for (std::size_t i = 0; i < n; ++i)
    if (on[i] >= 0 && !edge_on_boundary(i)) { start = i; break; }
  if (start == n) return false;  // every edge on ∂R: S = R (handled by the caller)
  std::size_t i = start;
  std::size_t guard = 0;
  do {
    std::size_t j = (i + 1) % n;
    while (on[j] < 0) j = (j + 1) % n;
    if (!chain_piece(R, S, on, i, j, lit)) return false;
    // continue past the on-boundary edges to the next chain start
    i = j;
    while (edge_on_boundary(i)) i = (i + 1) % n;
    if (++guard > n) return false;
  } while (i != start);
  return true;
}

namespace {

// Strictly inside the convex counter-clockwise polygon R (every vertex strictly left of every edge).
bool strictly_inside_convex(const Polygon2& R, const Polygon2& p) {
  const std::size_t m = R.size();
  for (const auto& v : p.container())
    for (std::size_t e = 0; e < m; ++e)
      if (orient(R[e], R[(e + 1) % m], v) != CGAL::LEFT_TURN) return false;
  return true;
}

// The Booleans of many casts clipped to a convex receiver R (a ground under a city), cluster by
// cluster. Casts that meet as closed sets (touching counts; candidates from overlapping interval
// boxes), transitively, form a cluster; clusters are strictly apart. A cluster whose union is one
// polygon strictly inside R is a shadow piece as it is, its outline a hole of the lit piece
// around it and its own holes lit islands; the other clusters (and holed ones whose box meets
// theirs) go through one join and one difference, and the holes are then placed in the innermost
// lit piece that holds them. The same regions as one join of every cast and one difference (the generic path),
// whose sweeps over the whole ground were 44 % of a 10,000-box city's pass (docs/benchmarks.md).
void clustered_booleans(const Polygon2& R, const std::vector<Polygon2>& clipped,
                        std::vector<PolygonWithHoles2>& lit, std::vector<PolygonWithHoles2>& shadow) {
  const std::size_t n = clipped.size();
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (std::size_t k = 0; k < n; ++k) boxes.emplace_back(clipped[k].bbox(), k);
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const std::size_t ra = find(a.info()), rb = find(b.info());
    if (ra == rb) return;
    if (!convex_polygons_meet(clipped[a.info()], clipped[b.info()])) return;  // strictly apart
    parent[std::max(ra, rb)] = std::min(ra, rb);
  });
  std::vector<std::vector<std::size_t>> clusters(n);
  for (std::size_t k = 0; k < n; ++k) clusters[find(k)].push_back(k);
  // Each cluster's union. One component strictly inside R: its outline becomes a hole of the lit
  // piece around it, its holes lit islands (pieces of their own); otherwise the cluster goes to
  // the general join and difference.
  struct Union {
    std::vector<std::size_t> casts;
    std::vector<PolygonWithHoles2> u;
    CGAL::Bbox_2 box;
    bool general = false;
  };
  std::vector<Union> unions;
  for (auto& c : clusters) {
    if (c.empty()) continue;
    Union un;
    un.casts = std::move(c);
    if (un.casts.size() == 1) {
      un.u.emplace_back(clipped[un.casts[0]]);
    } else {
      std::vector<Polygon2> members;
      for (std::size_t k : un.casts) members.push_back(clipped[k]);
      PolygonSet S;
      S.join(members.begin(), members.end());
      S.polygons_with_holes(std::back_inserter(un.u));
    }
    for (std::size_t k : un.casts) un.box += clipped[k].bbox();
    un.general = !(un.u.size() == 1 && strictly_inside_convex(R, un.u[0].outer_boundary()));
    unions.push_back(std::move(un));
  }
  // A general cluster inside a holed one's hole would be missed by its island: such holed
  // clusters (boxes meeting a general one's) go general too, until none is left.
  for (bool changed = true; changed;) {
    changed = false;
    for (const Union& g : unions) {
      if (!g.general) continue;
      for (Union& h : unions)
        if (!h.general && h.u[0].has_holes() && CGAL::do_overlap(g.box, h.box)) h.general = changed = true;
    }
  }
  std::vector<Polygon2> outlines, general;
  std::vector<PolygonWithHoles2> islands;
  for (Union& un : unions) {
    if (un.general) {
      for (std::size_t k : un.casts) general.push_back(clipped[k]);
      continue;
    }
    PolygonWithHoles2& w = un.u[0];
    outlines.push_back(w.outer_boundary());
    for (auto h = w.holes_begin(); h != w.holes_end(); ++h)
      islands.emplace_back(Polygon2(h->vertices().rbegin(), h->vertices().rend()));  // holes are clockwise
    shadow.push_back(std::move(w));
  }
  std::vector<PolygonWithHoles2> pieces;
  if (general.empty()) {
    pieces.emplace_back(R);
  } else {
    PolygonSet S;
    S.join(general.begin(), general.end());
    S.polygons_with_holes(std::back_inserter(shadow));
    PolygonSet L(R);
    L.difference(S);
    L.polygons_with_holes(std::back_inserter(pieces));
  }
  for (auto& i : islands) pieces.push_back(std::move(i));
  // Each outline lies strictly inside R and strictly apart from every other cluster, so strictly
  // inside the lit pieces that hold its first vertex (inside the outer boundary, outside the
  // holes); those are nested, and it belongs to the innermost: the smallest box.
  std::vector<CGAL::Bbox_2> piece_box;
  for (const auto& p : pieces) piece_box.push_back(p.outer_boundary().bbox());
  std::vector<std::vector<Polygon2>> holes(pieces.size());
  for (const Polygon2& o : outlines) {
    const Point2& v = o[0];
    const CGAL::Bbox_2 vb = v.bbox();
    std::size_t at = pieces.size();
    double at_area = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const CGAL::Bbox_2& pb = piece_box[p];
      if (!CGAL::do_overlap(pb, vb)) continue;
      const double area = (pb.xmax() - pb.xmin()) * (pb.ymax() - pb.ymin());
      if (at < pieces.size() && area >= at_area) continue;
      if (pieces.size() > 1) {
        if (pieces[p].outer_boundary().bounded_side(v) != CGAL::ON_BOUNDED_SIDE) continue;
        bool in_hole = false;
        for (auto h = pieces[p].holes_begin(); h != pieces[p].holes_end() && !in_hole; ++h)
          in_hole = h->bounded_side(v) != CGAL::ON_UNBOUNDED_SIDE;
        if (in_hole) continue;
      }
      at = p;
      at_area = area;
    }
    if (at == pieces.size()) throw std::logic_error("clustered Booleans: a shadow outline in no lit piece");
    holes[at].emplace_back(o.vertices().rbegin(), o.vertices().rend());  // holes are clockwise
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (holes[p].empty()) {
      lit.push_back(std::move(pieces[p]));
      continue;
    }
    for (auto h = pieces[p].holes_begin(); h != pieces[p].holes_end(); ++h) holes[p].push_back(*h);
    lit.emplace_back(pieces[p].outer_boundary(), holes[p].begin(), holes[p].end());
  }
}

}  // namespace

Polygon2 own_ring(const Polygon2& p) {
  std::vector<Point2> v;
  v.reserve(p.size());
  for (const Point2& q : p.container()) {
    const auto& a = CGAL::approx(q);
    if (a.x().is_point() && a.y().is_point()) v.emplace_back(a.x().inf(), a.y().inf());
    else v.push_back(q);
  }
  return Polygon2(v.begin(), v.end());
}

void shadow_booleans(const Polygon2& region_outer, const std::vector<Polygon2>& holes,
                     const std::vector<Polygon2>& casts, std::vector<PolygonWithHoles2>& lit,
                     std::vector<PolygonWithHoles2>& shadow, bool fast) {
  const Polygon2& R = region_outer;
  // The region with its holes is built only where a result or a Boolean needs it: a copy of the
  // face's rings increfs every point (in a worker a copy-on-write fault per page, receiver.h).
  auto region = [&] { return PolygonWithHoles2(region_outer, holes.begin(), holes.end()); };
  validate(R, "receiver");
  for (const auto& c : casts) {
    validate(c, "cast");
    if (contains_convex(c, R)) {  // one cast covers the receiver: wholly in shadow
      shadow.push_back(region());
      return;
    }
  }
  PolygonSet S;
  // Clip-first pays for one cast (no arrangement at all when it lies inside) and for the hundreds
  // of casts on a ground (most lie inside it: the clip constructs nothing); between, the join of
  // unclipped casts followed by one intersection is faster: on the 3DBAG tile's walls and roofs
  // (6–60 casts, neighbours' casts sharing edges) clipping constructed a crossing point per cast
  // edge, and ties between them forced exact evaluations — Booleans 17.4 s clipped, 10.4 s not;
  // generated cities 1,000 boxes / 1,000 realistic sites 0.48 / 0.93 s either way
  // (docs/benchmarks.md).
  constexpr std::size_t kClipFirstMin = 64;
  if (fast && holes.empty() && (casts.size() == 1 || casts.size() > kClipFirstMin) && R.is_convex()) {
    // The receiver's own copy: the crossing points and the lit pieces built on it hold its
    // points, each an incref of the scene's otherwise (own_ring).
    const Polygon2 R = own_ring(region_outer);
    // Clip every cast to the receiver first (exact, no arrangement): then shadow = their union
    // and lit = receiver − shadow, one Boolean each (none for the union of a single cast).
    std::vector<Polygon2> clipped;
    CrossingCache cache;
    for (const auto& c : casts) {
      std::vector<Point2> p = clip_convex(c, R, cache);
      if (!p.empty()) clipped.emplace_back(p.begin(), p.end());
    }
    if (clipped.empty()) {
      lit.emplace_back(R);
      return;
    }
    for (const auto& c : clipped) validate(c, "clipped cast");
    if (clipped.size() == 1) {
      shadow.emplace_back(clipped.front());
      std::vector<PolygonWithHoles2> direct;
      const std::vector<Point2> sv(clipped.front().vertices_begin(), clipped.front().vertices_end());
      if (fast && convex_minus_contained_convex(R, sv, direct)) {
        lit = std::move(direct);
        return;
      }
      S = PolygonSet(clipped.front());
    } else {
      clustered_booleans(R, clipped, lit, shadow);
      return;
    }
  } else {
    S.join(casts.begin(), casts.end());
    S.intersection(region());
    S.polygons_with_holes(std::back_inserter(shadow));
  }
  PolygonSet Lit(region());
  Lit.difference(S);
  Lit.polygons_with_holes(std::back_inserter(lit));
}

}  // namespace sciagraph::detail
