// light/casts.cpp — the exact casts of the light pass (receiver.h): occluding parts clipped,
// projected onto the receiver's plane, hulls and silhouettes of convex solids, overlap tests.
#include "light/receiver.h"

#include "sciagraph/core/clip.h"

#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace sciagraph::detail {

namespace {

CGAL::Bbox_2 bbox(const Polygon2& p) { return p.bbox(); }

// A 2D box growing over interval pairs (\pre rounding toward +infinity, as every
// Interval_nt<false> computation here).
struct IntervalBox {
  double lo0 = 1e300, lo1 = 1e300, hi0 = -1e300, hi1 = -1e300;
  void add(const CGAL::Interval_nt<false>& u, const CGAL::Interval_nt<false>& v) {
    lo0 = std::min(lo0, u.inf());
    hi0 = std::max(hi0, u.sup());
    lo1 = std::min(lo1, v.inf());
    hi1 = std::max(hi1, v.sup());
  }
  /// Strictly apart from `box`; false when a bound is NaN or unbounded (no decision).
  bool certainly_apart(const CGAL::Bbox_2& box) const {
    if (!(lo0 <= hi0 && lo1 <= hi1)) return false;
    return hi0 < box.xmin() || box.xmax() < lo0 || hi1 < box.ymin() || box.ymax() < lo1;
  }
};

bool boxes_strictly_apart(const CGAL::Bbox_2& a, const CGAL::Bbox_2& b) {
  return a.xmax() < b.xmin() || b.xmax() < a.xmin() || a.ymax() < b.ymin() || b.ymax() < a.ymin();
}

// The part of convex polygon `in` on the non-negative side of `pl` (core/clip.h).
std::vector<Point3> clip(const std::vector<Point3>& in, const Plane3& pl) { return clip_convex<Kernel>(in, pl); }

}  // namespace

bool covers(const Polygon2& cast, const Polygon2& p) {
  const std::size_t n = cast.size();
  for (const auto& v : p.container())
    for (std::size_t i = 0; i < n; ++i)
      if (CGAL::orientation(cast[i], cast[(i + 1) % n], v) == CGAL::RIGHT_TURN) return false;
  return true;
}

namespace {

// Some edge of convex counter-clockwise p has all of q's vertices on its right: strictly
// (`closed`: the closed polygons are apart) or on it too (their interiors are apart).
bool separated_by_an_edge_of(const Polygon2& p, const Polygon2& q, bool closed) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& s = p[i];
    const Point2& t = p[(i + 1) % n];
    bool all_right = true;
    for (const auto& v : q.container()) {
      const CGAL::Orientation o = CGAL::orientation(s, t, v);
      if (o == CGAL::LEFT_TURN || (closed && o == CGAL::COLLINEAR)) { all_right = false; break; }
    }
    if (all_right) return true;
  }
  return false;
}

}  // namespace

bool convex_interiors_meet(const Polygon2& a, const Polygon2& b) {
  return !separated_by_an_edge_of(a, b, false) && !separated_by_an_edge_of(b, a, false);
}

bool convex_polygons_meet(const Polygon2& a, const Polygon2& b) {
  return !separated_by_an_edge_of(a, b, true) && !separated_by_an_edge_of(b, a, true);
}

Receiver::Receiver(const Face& face, const Light& light, bool back, bool interval_pretest)
    : R_(face), L_(light), sun_(light.is_sun()), back_(back), pretest_(interval_pretest) {
  // No handle of the scene is copied here or in the casts below (pl.a(), q.x(), a copy of the
  // plane or of a vertex each make a node that holds the scene's node: an incref, a write to
  // the scene's page — in a forked worker a copy-on-write fault, ~12 µs, per page; perf on the
  // 4,000-site city counted 29,000 such faults between the two processes). Values are read from
  // the scene's approximations and exact values into leaves of this receiver's own.
  // A coefficient whose interval is one double is that double (the interval encloses the exact
  // value): a leaf of it without evaluating the DAG — integer scenes' planes and n · d (perf, a
  // one-mesh OBJ city of 10,000 boxes: the evaluations were half of this constructor).
  auto leaf = [](const CGAL::Interval_nt<false>& a, auto&& exact) {
    return a.is_point() ? FT(a.inf()) : FT(exact());
  };
  const auto& apl = CGAL::approx(face.plane);
  const Plane3& pl = face.plane;
  pa_ = leaf(apl.a(), [&] { return CGAL::exact(pl).a(); });
  pb_ = leaf(apl.b(), [&] { return CGAL::exact(pl).b(); });
  pc_ = leaf(apl.c(), [&] { return CGAL::exact(pl).c(); });
  pd_ = leaf(apl.d(), [&] { return CGAL::exact(pl).d(); });
  P_ = back ? Plane3(-pa_, -pb_, -pc_, -pd_) : Plane3(pa_, pb_, pc_, pd_);
  if (!sun_) Q_ = Plane3(light.position, -P_.orthogonal_vector());
  box_ = face.polygon.bbox();
  if (sun_) {
    CGAL::Interval_nt<false> ind = 0;
    {
      CGAL::Protect_FPU_rounding<true> upward;
      const auto& an = CGAL::approx(face.normal);
      const auto& ad = CGAL::approx(light.direction);
      ind = an.x() * ad.x() + an.y() * ad.y() + an.z() * ad.z();
    }
    const FT nd = leaf(ind, [&] {
      const auto& en = CGAL::exact(face.normal);
      const auto& ed = CGAL::exact(light.direction);
      return mpq_class(en.x() * ed.x() + en.y() * ed.y() + en.z() * ed.z());
    });
    const auto& ed = CGAL::exact(light.direction);  // the light's own node: one page
    const mpq_class& end = CGAL::exact(nd);
    ra_ = FT(mpq_class(ed.cartesian(face.ua) / end));
    rb_ = FT(mpq_class(ed.cartesian(face.ub) / end));
  } else {
    la_ = FT(CGAL::exact(light.position.cartesian(face.ua)));
    lb_ = FT(CGAL::exact(light.position.cartesian(face.ub)));
    const FT hl = height(light.position);
    hl_ = FT(CGAL::exact(hl));
  }
  ipa_ = CGAL::to_interval(pa_);
  ipb_ = CGAL::to_interval(pb_);
  ipc_ = CGAL::to_interval(pc_);
  ipd_ = CGAL::to_interval(pd_);
  if (sun_) {
    ira_ = CGAL::to_interval(ra_);
    irb_ = CGAL::to_interval(rb_);
  } else {
    ila_ = CGAL::to_interval(la_);
    ilb_ = CGAL::to_interval(lb_);
    ihl_ = CGAL::to_interval(hl_);
  }
  auto ipoint = [](const Point2& p, const Point3* q) {
    const auto& a = CGAL::approx(p);
    return IntervalPoint{a.x(), a.y(), q ? q->rep().id() : 0};
  };
  if (face.convex) {
    convex_parts_.push_back(&face.polygon);  // not copied: a copy increfs every point (a page fault each in a worker)
    const bool same = face.polygon.size() == face.vertices.size();  // chart(vertices[k]) = polygon[k]
    std::vector<IntervalPoint> ip;
    for (std::size_t k = 0; k < face.polygon.size(); ++k) ip.push_back(ipoint(face.polygon[k], same ? &face.vertices[k] : nullptr));
    interval_parts_.push_back(std::move(ip));
  } else {
    triangles_.reserve(face.triangles.size());  // no reallocation: convex_parts_ points into it
    for (const auto& t : face.triangles) {
      Point2 p[3] = {face.chart_corner(t[0]), face.chart_corner(t[1]), face.chart_corner(t[2])};
      triangles_.emplace_back(p, p + 3);
      convex_parts_.push_back(&triangles_.back());
      interval_parts_.push_back({ipoint(p[0], &face.corner(t[0])), ipoint(p[1], &face.corner(t[1])),
                                 ipoint(p[2], &face.corner(t[2]))});
    }
  }
}

namespace {

using IPoint = IntervalPoint;

// Does edge (s, t) of a convex counter-clockwise loop separate loop `b` (no vertex of b strictly
// to its left)? 1 certainly, -1 certainly not, 0 undecided. A vertex of b that is s or t (the
// same scene vertex: equal ids) has the exact orientation 0. \pre rounding toward +infinity.
int edge_separates(const IPoint& s, const IPoint& t, const std::vector<IPoint>& b) {
  bool undecided = false;
  for (const IPoint& v : b) {
    if (v.id != 0 && (v.id == s.id || v.id == t.id)) continue;
    const CGAL::Interval_nt<false> o = (t.x - s.x) * (v.y - s.y) - (t.y - s.y) * (v.x - s.x);
    if (!(o.inf() <= o.sup())) { undecided = true; continue; }  // NaN (unbounded terms)
    if (o.inf() > 0) return -1;  // certainly to the left
    if (o.sup() > 0) undecided = true;
  }
  return undecided ? 0 : 1;
}

// Some edge of a separates b: 1 certainly, -1 certainly none, 0 undecided.
int some_edge_separates(const std::vector<IPoint>& a, const std::vector<IPoint>& b) {
  bool undecided = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int r = edge_separates(a[i], a[(i + 1) % a.size()], b);
    if (r == 1) return 1;
    if (r == 0) undecided = true;
  }
  return undecided ? 0 : -1;
}

}  // namespace

int convex_interiors_meet_interval(const std::vector<IntervalPoint>& a, const std::vector<IntervalPoint>& b) {
  const int ab = some_edge_separates(a, b);
  if (ab == 1) return -1;
  const int ba = some_edge_separates(b, a);
  if (ba == 1) return -1;
  return ab == -1 && ba == -1 ? 1 : 0;
}

int Receiver::overlaps_interval(const std::vector<IntervalPoint>& c) const {
  IntervalBox b;
  for (const IPoint& p : c) b.add(p.x, p.y);
  if (b.certainly_apart(box_)) return -1;
  bool undecided = false;
  for (const auto& part : interval_parts_) {
    const int m = convex_interiors_meet_interval(c, part);
    if (m == 1) return 1;
    if (m == 0) undecided = true;
  }
  return undecided ? 0 : -1;
}

Receiver::Coords Receiver::coords(const Point3& q) {
  const auto& a = CGAL::approx(q);
  if (a.x().is_point() && a.y().is_point() && a.z().is_point())
    return {FT(a.x().inf()), FT(a.y().inf()), FT(a.z().inf())};
  return {q.x(), q.y(), q.z()};  // a constructed point: its lazy coordinates, not evaluated here
}

Point2 Receiver::project(const Point3& q) const {
  // Parallel: q − h(q)/(n·d) · d.  Central: L + h(L)/(h(L) − h(q)) · (q − L).  Chart coordinates.
  const Coords c = coords(q);
  const FT hq = height(c);
  const FT& qa = c[R_.ua];
  const FT& qb = c[R_.ub];
  if (sun_) return Point2(qa - hq * ra_, qb - hq * rb_);
  const FT s = hl_ / (hl_ - hq);
  return Point2(la_ + s * (qa - la_), lb_ + s * (qb - lb_));
}

std::pair<CGAL::Interval_nt<false>, CGAL::Interval_nt<false>> Receiver::project_interval(const Point3& q) const {
  using I = CGAL::Interval_nt<false>;
  const auto& a = CGAL::approx(q);
  const I hq = height_interval(a);
  const I qa = a.cartesian(R_.ua), qb = a.cartesian(R_.ub);
  if (sun_) return {qa - hq * ira_, qb - hq * irb_};
  const I s = ihl_ / (ihl_ - hq);  // throws nothing: Interval_nt<false> division by an interval
                                   // containing 0 gives an unbounded interval
  return {ila_ + s * (qa - ila_), ilb_ + s * (qb - ilb_)};
}

bool Receiver::certainly_apart(const std::vector<Point3>& pts, const std::vector<CGAL::Oriented_side>& side) const {
  // The cast is the hull of the projections of the points on the light's side and of the points
  // where edges cross P (on P: their projection is their chart point). A crossing point lies on
  // the chart segment between its edge's ends, so when some point is behind P the charts of all
  // points bound the crossings. (The charts of the points behind P alone do not: the end on the
  // light's side enters by its chart, not by its projection — found on a real city model, where
  // this filter dropped a wall 7.5 cm from the receiver.)
  const bool any_behind = std::find(side.begin(), side.end(), CGAL::ON_NEGATIVE_SIDE) != side.end();
  CGAL::Protect_FPU_rounding<true> upward;  // Interval_nt<false> arithmetic (broad_phase.cpp's Bounds2)
  IntervalBox b;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (side[k] != CGAL::ON_NEGATIVE_SIDE) {
      const auto [u, v] = project_interval(pts[k]);
      b.add(u, v);
    }
    if (any_behind) {
      const auto& a = CGAL::approx(pts[k]);
      b.add(a.cartesian(R_.ua), a.cartesian(R_.ub));
    }
  }
  return b.certainly_apart(box_);
}

bool Receiver::overlaps(const Polygon2& cast) const {
  if (boxes_strictly_apart(bbox(cast), box_)) return false;
  for (const Polygon2* part : convex_parts_)
    if (convex_interiors_meet(cast, *part)) return true;
  return false;
}

const std::vector<Plane3>& Receiver::pyramid() const {
  if (!pyramid_.empty()) return pyramid_;
  // Planes through the light and each edge of the receiver's convex hull, interior positive.
  std::vector<Point2> hull;
  CGAL::convex_hull_2(R_.polygon.vertices_begin(), R_.polygon.vertices_end(), std::back_inserter(hull));
  std::vector<Point3> w;
  FT cx = 0, cy = 0;
  for (const auto& p : hull) {
    w.push_back(R_.lift(p));
    cx += p.x();
    cy += p.y();
  }
  const FT n = static_cast<int>(hull.size());
  const Point3 inside = R_.lift(Point2(cx / n, cy / n));
  for (std::size_t k = 0; k < w.size(); ++k) {
    Plane3 pl(L_.position, w[k], w[(k + 1) % w.size()]);
    if (pl.oriented_side(inside) == CGAL::ON_NEGATIVE_SIDE) pl = pl.opposite();
    pyramid_.push_back(pl);
  }
  return pyramid_;
}

Point2 Receiver::crossing_chart(const Point3& a, const Point3& b) const {
  // a + t (b − a) with t = h(a) / (h(a) − h(b)), in R's chart. A chart coordinate that a and b
  // share (an edge parallel to that axis: a wall's vertical edges crossing a roof's or the
  // ground's plane, a box's edges) is that coordinate of the scene vertex itself, a leaf: the
  // expression's interval would force exact evaluations at every tie with it (1,000- and
  // 10,000-box cities, docs/benchmarks.md). The same value either way.
  const Coords ca = coords(a), cb = coords(b);
  const FT ha = height(ca), hb = height(cb);
  const FT t = ha / (ha - hb);
  const FT &au = ca[R_.ua], &av = ca[R_.ub], &bu = cb[R_.ua], &bv = cb[R_.ub];
  return Point2(au == bu ? au : au + t * (bu - au), av == bv ? av : av + t * (bv - av));
}

Point2 Receiver::project_vertex(const Point3& q) const {
  // Faces share their mesh's vertex objects: one projection per vertex and receiver, so that the
  // casts of neighbouring faces share their corners' exact values (computed at most once).
  const auto key = q.rep().id();
  auto it = projected_.find(key);
  if (it != projected_.end()) return it->second;
  return projected_.emplace(key, project(q)).first->second;
}

void Receiver::cast_piece(const std::vector<const Point3*>& given, bool clip_q, CGAL::Sign orient,
                          std::vector<Polygon2>& casts, bool& any) const {
  if (orient == CGAL::ZERO) return;  // edge-on to the light (or a degenerate triangle): no area
  // The scene's vertices by pointer: a copy of a handle is an incref, a write to the scene's page
  // (receiver.h; in a worker a copy-on-write fault). The pyramid clip makes points of its own.
  std::vector<Point3> clipped;
  std::vector<const Point3*> own;
  const std::vector<const Point3*>* at = &given;
  if (clip_q) {
    // Parts at or above the light's level: keep only what lies in the pyramid over the receiver,
    // where the light's level is reached at the light alone (see docs/pipeline.md).
    std::vector<Point3> piece;
    for (const Point3* p : given) piece.push_back(*p);
    for (const auto& pl : pyramid()) {
      piece = clip(piece, pl);
      if (piece.size() < 3) return;
    }
    bool above = false;
    for (const auto& p : piece)
      if (Q_.oriented_side(p) != CGAL::ON_POSITIVE_SIDE) { above = true; break; }
    if (above) {
      piece = clip(piece, Q_);
      for (const auto& p : piece)
        if (Q_.oriented_side(p) != CGAL::ON_POSITIVE_SIDE) return;  // touches the light: no area
      if (piece.size() < 3) return;
    }
    clipped = std::move(piece);
    for (const Point3& p : clipped) own.push_back(&p);
    at = &own;
  }
  const std::vector<const Point3*>& piece = *at;
  // The occluding part: the piece on the light's side of P (Sutherland–Hodgman, core/clip.h's
  // rule), each point marked when it lies on P — there its projection is its own chart point, a
  // leaf, where the projection's expression would need an exact evaluation at every tie with the
  // receiver's own corners (neighbouring faces of real models share them).
  const std::size_t n = piece.size();
  std::vector<CGAL::Oriented_side> s(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = P_.oriented_side(*piece[k]);
  auto crosses = [&](std::size_t i, std::size_t k) {
    return (s[i] == CGAL::ON_POSITIVE_SIDE && s[k] == CGAL::ON_NEGATIVE_SIDE) ||
           (s[i] == CGAL::ON_NEGATIVE_SIDE && s[k] == CGAL::ON_POSITIVE_SIDE);
  };
  // The same loop in interval arithmetic first, each point of P marked with its scene vertex: the
  // overlap test decided there (most candidates are rejected, touching neighbours by their shared
  // corners) needs no lazy construction at all. Measured on the 3DBAG tile (docs/benchmarks.md).
  int pre = 0;
  if (pretest_) {
    using I = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> upward;
    std::vector<IntervalPoint> ip;
    ip.reserve(n + 2);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = (i + 1) % n;
      const auto& a = CGAL::approx(*piece[i]);
      if (s[i] == CGAL::ON_ORIENTED_BOUNDARY) ip.push_back({a.cartesian(R_.ua), a.cartesian(R_.ub), piece[i]->rep().id()});
      else if (s[i] == CGAL::ON_POSITIVE_SIDE) {
        const auto [u, v] = project_interval(*piece[i]);
        ip.push_back({u, v, 0});
      }
      if (crosses(i, k)) {
        const auto& b = CGAL::approx(*piece[k]);
        const I ha = height_interval(a), hb = height_interval(b);
        const I t = ha / (ha - hb);
        ip.push_back({a.cartesian(R_.ua) + t * (b.cartesian(R_.ua) - a.cartesian(R_.ua)),
                      a.cartesian(R_.ub) + t * (b.cartesian(R_.ub) - a.cartesian(R_.ub)), 0});
      }
    }
    if (ip.size() < 3) return;  // as proj's below: the same points
    if (orient == CGAL::NEGATIVE) std::reverse(ip.begin(), ip.end());
    pre = overlaps_interval(ip);
  }
  if (pre < 0) return;
  std::vector<Point2> proj;
  proj.reserve(n + 2);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    const Point3& a = *piece[i];
    if (s[i] == CGAL::ON_ORIENTED_BOUNDARY) proj.push_back(R_.chart(a));
    else if (s[i] == CGAL::ON_POSITIVE_SIDE) proj.push_back(clip_q ? project(a) : project_vertex(a));
    if (crosses(i, k)) proj.push_back(crossing_chart(a, *piece[k]));  // on P: its own projection
  }
  if (proj.size() < 3) return;
  // The projection is injective on the piece's plane (the occluder is not edge-on: orient != 0)
  // and keeps convexity, so the projected loop is the cast, in the orientation given by the
  // facing signs of occluder and receiver (docs/pipeline.md, "casts"): no hull, no predicate on
  // the projected points.
  if (orient == CGAL::NEGATIVE) std::reverse(proj.begin(), proj.end());
  Polygon2 cast(proj.begin(), proj.end());
  if (pre == 0 && !overlaps(cast)) return;
#ifdef SCIAGRAPH_PARANOID
  if (pre == 1 && !overlaps(cast)) throw std::logic_error("interval overlap pre-test disagrees with the exact test");
#endif
  casts.push_back(std::move(cast));
  any = true;
}

void Receiver::cast_face(int j, const Face& F, CGAL::Sign facing, std::vector<Polygon2>& casts,
                         std::vector<int>& occ) const {
  // Predicates first: which side of P (and of Q) each vertex is on.
  bool any_pos = false, any_neg = false, q_pos = false, q_nonpos = false;
  std::vector<CGAL::Oriented_side> sides;
  sides.reserve(F.vertices.size());
  for (const auto& p : F.vertices) {
    const auto s = P_.oriented_side(p);
    sides.push_back(s);
    any_pos |= s == CGAL::ON_POSITIVE_SIDE;
    any_neg |= s == CGAL::ON_NEGATIVE_SIDE;
    if (!sun_) {
      const auto q = Q_.oriented_side(p);
      q_pos |= q == CGAL::ON_POSITIVE_SIDE;
      q_nonpos |= q != CGAL::ON_POSITIVE_SIDE;
    }
  }
  if (!any_pos) return;              // nothing strictly on the light's side
  if (!sun_ && !q_pos) return;       // wholly at or above the light's level
  if (facing == CGAL::ZERO) return;  // edge-on to the light: casts no area
  if ((sun_ || !q_nonpos) && certainly_apart(F.vertices, sides)) return;  // filtered
  // The cast of F's front (counter-clockwise in F's chart) is counter-clockwise in the receiver's
  // chart when both face the light the same way.
  const CGAL::Sign orient = back_ ? -facing : facing;
  bool any = false;
  std::vector<const Point3*> piece;
  if (F.convex) {
    for (const Point3& p : F.vertices) piece.push_back(&p);
    cast_piece(piece, q_nonpos, orient, casts, any);
  } else {
    for (const auto& t : F.triangles) {
      const CGAL::Orientation o = CGAL::orientation(F.chart_corner(t[0]), F.chart_corner(t[1]), F.chart_corner(t[2]));
      piece.assign({&F.corner(t[0]), &F.corner(t[1]), &F.corner(t[2])});
      cast_piece(piece, q_nonpos, orient * o, casts, any);
    }
  }
  if (any) occ.push_back(j);
}

void Receiver::crossing_points(const Solid& S, const std::vector<CGAL::Oriented_side>& side,
                               std::vector<Point2>& pts) const {
  std::vector<std::pair<int, int>> done;  // each edge once (its two rings list it twice)
  S.for_each_edge([&](int, int a, int b) {
    if (a > b) std::swap(a, b);
    const bool cross = (side[a] == CGAL::ON_POSITIVE_SIDE && side[b] == CGAL::ON_NEGATIVE_SIDE) ||
                       (side[a] == CGAL::ON_NEGATIVE_SIDE && side[b] == CGAL::ON_POSITIVE_SIDE);
    if (!cross || std::find(done.begin(), done.end(), std::make_pair(a, b)) != done.end()) return;
    done.emplace_back(a, b);
    pts.push_back(crossing_chart(S.vertices[a], S.vertices[b]));  // on P: its own projection
  });
}

void Receiver::convex_solid_occluders(const Solid& S, const std::vector<CGAL::Sign>& sgn, std::vector<int>& occ) const {
  // Each front face's own occluding part, cast as cast_face casts it (a convex face: its loop
  // projected in order, no hull; the interval pre-test first). The hull of its projected points
  // (before 2026-12-17) cost 10.6 % of a 10,000-box city's pass (perf), for the lists alone.
  std::vector<Polygon2> scratch;
  std::vector<const Point3*> piece;
  const CGAL::Sign orient = back_ ? CGAL::NEGATIVE : CGAL::POSITIVE;  // front faces face the light
  for (std::size_t k = 0; k < S.faces.size(); ++k) {
    const int j = S.faces[k];
    if (sgn[j] != CGAL::POSITIVE) continue;
    piece.clear();
    for (int v : S.loops[k]) piece.push_back(&S.vertices[v]);
    bool any = false;
    scratch.clear();
    cast_piece(piece, false, orient, scratch, any);
    if (any) occ.push_back(j);
  }
}

bool Receiver::cast_convex_solid(const Solid& S, const std::vector<CGAL::Sign>& sgn, const std::vector<int>& silhouette,
                                 std::vector<Polygon2>& casts, std::vector<int>& occ, bool lists) const {
  // The occluding part of a convex solid is the convex solid S ∩ {P > 0}: its vertices are S's
  // vertices on the light's side (or on P: a building standing on the ground) and the points
  // where S's edges cross P. Its cast is the hull of their projections. Vertices must lie
  // strictly below a point light's level, where the central projection is defined; otherwise
  // the caller casts S's faces one by one (with the pyramid clip).
  const std::vector<Point3>& V = S.vertices;
  const std::size_t nv = V.size();
  std::vector<CGAL::Oriented_side> side(nv);
  bool any_pos = false, any_neg = false;
  for (std::size_t v = 0; v < nv; ++v) {
    const Point3& p = V[v];
    side[v] = P_.oriented_side(p);
    any_pos |= side[v] == CGAL::ON_POSITIVE_SIDE;
    any_neg |= side[v] == CGAL::ON_NEGATIVE_SIDE;
    if (!sun_ && Q_.oriented_side(p) != CGAL::ON_POSITIVE_SIDE) return false;
  }
  if (!any_pos) return true;  // on or behind the plane: casts nothing of area
  if (certainly_apart(V, side)) return true;  // filtered, before any construction
  std::vector<Point2> proj(nv);
  std::vector<Point2> pts;
  pts.reserve(nv + 8);
  for (std::size_t v = 0; v < nv; ++v)
    if (side[v] != CGAL::ON_NEGATIVE_SIDE) {
      // On P: its own chart point (as cast_piece); else the cached projection, shared with the
      // per-face casts of the occluder lists below.
      proj[v] = side[v] == CGAL::ON_ORIENTED_BOUNDARY ? R_.chart(V[v]) : project_vertex(V[v]);
      pts.push_back(proj[v]);
    }
  // Wholly on the light's side and a silhouette known: the cast is the projected silhouette,
  // counter-clockwise as seen from the light, so no hull (whose coordinate ties on axis-aligned
  // models force exact evaluations) is needed.
  Polygon2 cast;
  const bool use_silhouette = !any_neg && !silhouette.empty();
  if (use_silhouette) {
    std::vector<Point2> loop;
    loop.reserve(silhouette.size());
    for (int v : silhouette) loop.push_back(proj[v]);
    if (back_) std::reverse(loop.begin(), loop.end());
    cast = Polygon2(loop.begin(), loop.end());
#ifdef SCIAGRAPH_PARANOID
    if (!cast.is_simple() || cast.orientation() != CGAL::COUNTERCLOCKWISE)
      throw std::logic_error("silhouette cast is not a counter-clockwise simple polygon");
#endif
  }
  if (any_neg) crossing_points(S, side, pts);  // each crossing edge once
  if (!use_silhouette) {
    std::vector<Point2> hull;
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
    if (hull.size() < 3) return true;
    cast = Polygon2(hull.begin(), hull.end());
  }
  if (!overlaps(cast)) return true;
  casts.push_back(std::move(cast));
  if (!lists) return true;
  convex_solid_occluders(S, sgn, occ);
  return true;
}

}  // namespace sciagraph::detail
