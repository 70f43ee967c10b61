// The exact pipeline's polygon algorithm on a floating-point kernel (baselines.h): what a user who
// wants speed would write with CGAL::Epick ("float-epick": exact predicates on the rounded
// coordinates, constructions in double) or CGAL::Simple_cartesian<double> ("float-cartesian":
// everything in double), so that `sciagraph bench` can count how often it throws, answers
// garbage, or disagrees with the exact answer.
//
// Per light: facing from n·l in doubles (n·l < 0 one-sided: attached; = 0: edge-on; both wholly in
// shadow, casting nothing); back faces of closed or capped solids do not occlude (as in the exact
// pipeline, from the solids' exact topology flags). Broad phase: CGAL::box_intersection_d on double
// boxes — for the sun the vertices projected along the direction onto the plane x_k = 0 (k the
// direction's dominant axis), for a point light 3D boxes, a receiver's grown to hold the light.
// Per receiver R (light on the positive side of its oriented plane P) and candidate F ≠ R: F
// (or, when F is not convex, each triangle of it) is clipped to P's positive side
// (Sutherland–Hodgman with the kernel's oriented_side, crossings t = h_a/(h_a − h_b) in double);
// for a point light a piece that reaches the light's level is first clipped to the pyramid from the
// light over R's convex hull and then by the plane Q through the light parallel to P, as in the
// exact pipeline; projected (parallel along the sun, centrally from the light) into R's chart,
// oriented counter-clockwise by its signed area, dropped when that area is 0 or when its interior
// misses R's (box test, then the separating-axis test with the kernel's orientation predicate, as
// in the exact pipeline). All casts of R are joined at once (Polygon_set_2<K>::join over the
// range), intersected with R; shadow area = planar area / |n_axis| (n unit). No convex-hull units,
// no clipping of casts to convex receivers, no "one cast covers R" shortcut: those are the exact
// pipeline's speed-ups on top of the same algorithm.
//
// Failures. CGAL checks are ON in this translation unit (CGAL_DEBUG below, before any CGAL
// header): Polygon_set_2 then validates every input polygon (simple, counter-clockwise) and the
// arrangement code checks its assertions (Arr_segment_traits_2::Intersect_2: the supporting lines
// of two crossing segments meet, inside both x-ranges), so a violation throws
// CGAL::Failure_exception and is counted. Without checks (measured: random_city(200) under any
// of five suns) the same receivers crash the process with SIGSEGV inside the sweep. Each
// receiver's work is wrapped in try/catch(const std::exception&): count, first messages, area NaN,
// no shadow polygons (in_shadow then reads its points as lit). A Polygon_set_2 whose join threw
// is leaked, not destroyed (its arrangement may already be deleted by the merge). "Garbage" is a
// result that cannot be right — a polygon with holes that is_valid_polygon_with_holes rejects (or
// whose validation throws), an area that is NaN, negative, or larger than the face beyond
// rounding (1e-9 relative) — counted and reported in messages(); its area is kept as computed (it
// is the method's answer). CGAL's warnings during run() (failed checks CGAL lets pass) are counted
// and listed too, not printed.
// Checks in one TU, and no ODR violation: this file is its own shared object
// (lib/CMakeLists.txt, sciagraph_float_pipeline: hidden visibility, -Bsymbolic), so CGAL's
// inline templates instantiated here with checks are never merged with the copies the exact
// stages instantiate without them.
// Nothing here is exact; nothing here throws for a geometric reason.
#define CGAL_DEBUG 1  // CGAL preconditions and assertions even under NDEBUG (see above)

#include "baselines/float_pipeline.h"
#include "sciagraph/core/clip.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/assertions_behaviour.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace sciagraph::baselines {

namespace {

constexpr std::size_t kMaxMessages = 8;

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Counters shared by both kernels (float_pipeline_counts reads them).
class FloatPipelineBase : public Method {
 public:
  FloatPipelineCounts counts;
  std::vector<std::string> warning_messages;
};

// During run(), CGAL's warnings (failed checks that CGAL lets pass, e.g. "Arrangement edges are
// not disjoint", printed to stderr by default) are counted into the running pipeline; the previous
// handler is restored afterwards. run() is serial, so one pipeline at a time per thread.
thread_local FloatPipelineBase* warning_sink = nullptr;
void count_warning(const char* type, const char* expr, const char* file, int line, const char* msg) {
  if (!warning_sink) return;
  ++warning_sink->counts.warnings;
  if (warning_sink->warning_messages.size() < 8)
    warning_sink->warning_messages.push_back(std::string("warning: ") + (msg && *msg ? msg : expr) + " (" +
                                             file + ":" + std::to_string(line) + ")");
}
struct WarningScope {
  CGAL::Failure_function previous;
  explicit WarningScope(FloatPipelineBase* p) : previous(CGAL::set_warning_handler(count_warning)) { warning_sink = p; }
  ~WarningScope() {
    CGAL::set_warning_handler(previous);
    warning_sink = nullptr;
  }
};

template <class K>
class FloatPipeline final : public FloatPipelineBase {
  using FT = typename K::FT;
  using P2 = typename K::Point_2;
  using P3 = typename K::Point_3;
  using V3 = typename K::Vector_3;
  using Plane = typename K::Plane_3;
  using Poly = CGAL::Polygon_2<K>;
  using Pwh = CGAL::Polygon_with_holes_2<K>;
  using PSet = CGAL::Polygon_set_2<K>;
  using Box2 = CGAL::Box_intersection_d::Box_with_info_d<double, 2, int>;
  using Box3 = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;

 public:
  FloatPipeline(std::string name, std::string engine) : name_(std::move(name)), engine_(std::move(engine)) {}
  std::string name() const override { return name_; }
  std::string parameter() const override { return ""; }
  double parameter_value() const override { return 0; }
  std::string engine() const override { return engine_; }
  const std::vector<double>& shadow_areas() const override { return areas_; }
  long long exceptions() const override { return counts.exceptions; }
  std::vector<std::string> messages() const override {
    std::vector<std::string> out = exception_messages_;
    out.insert(out.end(), garbage_messages_.begin(), garbage_messages_.end());
    out.insert(out.end(), warning_messages.begin(), warning_messages.end());
    return out;
  }

  void run(const Scene& scene, const FloatScene& fs, const Light& light) override;
  bool in_shadow(int face, const Vec3d& p) const override;

 private:
  struct Receiver {
    const FloatFace* R = nullptr;
    Plane P, Q;  // P: R's plane, light on its positive side; Q: through a point light, parallel
    Vec3d nP{};
    double dP = 0;
    CGAL::Bbox_2 box;
    std::vector<Plane> pyramid;  // point light: planes through the light and R's hull edges
    std::vector<Poly> parts;     // R's chart polygon if convex, else its triangles
  };

  // Separating-axis test with the kernel's orientation predicate: do the interiors of two convex
  // counter-clockwise polygons meet? (The exact pipeline's filter; touching casts are dropped.)
  static bool convex_interiors_meet(const Poly& a, const Poly& b) {
    auto separated = [](const Poly& p, const Poly& q) {
      const std::size_t n = p.size();
      for (std::size_t i = 0; i < n; ++i) {
        bool all_right = true;
        for (const auto& v : q.container())
          if (CGAL::orientation(p[i], p[(i + 1) % n], v) == CGAL::LEFT_TURN) {
            all_right = false;
            break;
          }
        if (all_right) return true;
      }
      return false;
    };
    return !separated(a, b) && !separated(b, a);
  }

  P2 chart(const FloatFace& f, const P3& p) const { return P2(p[f.ua], p[f.ub]); }
  double height(const Receiver& r, const P3& q) const {
    return r.nP[0] * q.x() + r.nP[1] * q.y() + r.nP[2] * q.z() + r.dP;
  }
  static std::vector<P3> clip(const std::vector<P3>& in, const Plane& pl);
  void make_pyramid(Receiver& r) const;
  void cast_face(const Receiver& r, const FloatFace& F, bool convex, std::vector<Poly>& casts) const;
  void cast_piece(const Receiver& r, std::vector<P3> piece, bool clip_p, bool clip_q,
                  std::vector<Poly>& casts) const;
  void receive(int i, bool back, const std::vector<int>& cand, const std::vector<char>& convex);
  std::vector<int> facing(const FloatScene& fs, std::vector<CGAL::Sign>& sgn, std::vector<char>& convex);
  std::vector<char> solid_components(const Scene& scene, const FloatScene& fs) const;
  std::vector<std::vector<int>> candidates(const FloatScene& fs, const std::vector<int>& receivers,
                                           const std::vector<int>& occluders) const;
  static void note(std::vector<std::string>& list, const char* kind, int face, const std::string& what) {
    if (list.size() < kMaxMessages) list.push_back(std::string(kind) + ": face " + std::to_string(face) + ": " + what);
  }

  std::string name_, engine_;
  const FloatScene* fs_ = nullptr;  // valid during run() only
  std::vector<std::array<int, 2>> chart_axes_;  // per face (ua, ub), for in_shadow after run()
  FloatLight light_;
  std::vector<double> areas_;
  std::vector<char> whole_;  // attached or edge-on: wholly in shadow
  std::vector<std::vector<Pwh>> shadow_;
  std::vector<std::string> exception_messages_, garbage_messages_;
};

template <class K>
std::vector<typename K::Point_3> FloatPipeline<K>::clip(const std::vector<P3>& in, const Plane& pl) {
  return clip_convex<K>(in, pl);  // the exact light pass's clip (core/clip.h), on K
}

template <class K>
void FloatPipeline<K>::make_pyramid(Receiver& r) const {
  const FloatFace& R = *r.R;
  std::vector<P2> pts, hull;
  for (const auto& v : R.v) pts.emplace_back(v[R.ua], v[R.ub]);
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull), K());
  auto lift = [&](const P2& p) {
    Vec3d x{};
    x[R.ua] = p.x();
    x[R.ub] = p.y();
    x[R.axis] = -(R.n[R.ua] * p.x() + R.n[R.ub] * p.y() + R.d) / R.n[R.axis];
    return P3(x[0], x[1], x[2]);
  };
  double cx = 0, cy = 0;
  for (const auto& p : hull) {
    cx += p.x();
    cy += p.y();
  }
  const P3 inside = lift(P2(cx / hull.size(), cy / hull.size()));
  const P3 L(light_.pos[0], light_.pos[1], light_.pos[2]);
  for (std::size_t k = 0; k < hull.size(); ++k) {
    Plane pl(L, lift(hull[k]), lift(hull[(k + 1) % hull.size()]));
    if (pl.oriented_side(inside) == CGAL::ON_NEGATIVE_SIDE) pl = pl.opposite();
    r.pyramid.push_back(pl);
  }
}

template <class K>
void FloatPipeline<K>::cast_piece(const Receiver& r, std::vector<P3> piece, bool clip_p, bool clip_q,
                                  std::vector<Poly>& casts) const {
  const FloatFace& R = *r.R;
  if (clip_q) {
    for (const auto& pl : r.pyramid) {
      piece = clip(piece, pl);
      if (piece.size() < 3) return;
    }
    bool above = false;
    for (const auto& p : piece) above |= r.Q.oriented_side(p) != CGAL::ON_POSITIVE_SIDE;
    if (above) {
      piece = clip(piece, r.Q);
      for (const auto& p : piece)
        if (r.Q.oriented_side(p) != CGAL::ON_POSITIVE_SIDE) return;  // touches the light
      if (piece.size() < 3) return;
    }
  }
  if (clip_p) {
    piece = clip(piece, r.P);
    if (piece.size() < 3) return;
  }
  std::vector<P2> proj;
  proj.reserve(piece.size());
  if (light_.sun) {
    const Vec3d& d = light_.dir;
    const double nd = dot(r.nP, d);
    for (const auto& q : piece) {
      const double s = height(r, q) / nd;
      proj.push_back(chart(R, P3(q.x() - s * d[0], q.y() - s * d[1], q.z() - s * d[2])));
    }
  } else {
    const Vec3d& l = light_.pos;
    const double hl = dot(r.nP, l) + r.dP;
    for (const auto& q : piece) {
      const double s = hl / (hl - height(r, q));
      proj.push_back(chart(R, P3(l[0] + s * (q.x() - l[0]), l[1] + s * (q.y() - l[1]), l[2] + s * (q.z() - l[2]))));
    }
  }
  std::vector<P2> pts;
  for (const auto& p : proj)
    if (pts.empty() || pts.back() != p) pts.push_back(p);
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  if (pts.size() < 3) return;
  Poly cast(pts.begin(), pts.end());
  const FT a = cast.area();
  if (a == 0) return;  // edge-on to the light
  if (a < 0) cast.reverse_orientation();
  const CGAL::Bbox_2 b = cast.bbox();
  if (b.xmax() < r.box.xmin() || r.box.xmax() < b.xmin() || b.ymax() < r.box.ymin() || r.box.ymax() < b.ymin())
    return;
  bool meets = false;
  for (const auto& part : r.parts) meets = meets || convex_interiors_meet(cast, part);
  if (!meets) return;
  casts.push_back(std::move(cast));
}

template <class K>
void FloatPipeline<K>::cast_face(const Receiver& r, const FloatFace& F, bool convex, std::vector<Poly>& casts) const {
  std::vector<P3> pts;
  pts.reserve(F.v.size());
  bool any_pos = false, any_neg = false, q_pos = false, q_nonpos = false;
  for (const auto& v : F.v) {
    pts.emplace_back(v[0], v[1], v[2]);
    const auto s = r.P.oriented_side(pts.back());
    any_pos |= s == CGAL::ON_POSITIVE_SIDE;
    any_neg |= s == CGAL::ON_NEGATIVE_SIDE;
    if (!light_.sun) {
      const auto q = r.Q.oriented_side(pts.back());
      q_pos |= q == CGAL::ON_POSITIVE_SIDE;
      q_nonpos |= q != CGAL::ON_POSITIVE_SIDE;
    }
  }
  if (!any_pos) return;                // nothing strictly on the light's side
  if (!light_.sun && !q_pos) return;   // wholly at or above the light's level
  if (convex) {
    cast_piece(r, pts, any_neg, q_nonpos, casts);
  } else {
    for (const auto& t : F.tris) cast_piece(r, {pts[t[0]], pts[t[1]], pts[t[2]]}, any_neg, q_nonpos, casts);
  }
}

template <class K>
void FloatPipeline<K>::receive(int i, bool back, const std::vector<int>& cand, const std::vector<char>& convex) {
  const FloatFace& R = fs_->faces[i];
  Receiver r;
  r.R = &R;
  const double sg = back ? -1 : 1;
  r.nP = {sg * R.n[0], sg * R.n[1], sg * R.n[2]};
  r.dP = sg * R.d;
  r.P = Plane(r.nP[0], r.nP[1], r.nP[2], r.dP);
  // Receivers with holes are beyond this baseline (its Boolean step takes simple receivers).
  if (R.holes) throw std::runtime_error("a face with holes (not handled by the float pipeline)");
  Poly rpoly;
  for (const auto& v : R.v) rpoly.push_back(P2(v[R.ua], v[R.ub]));
  r.box = rpoly.bbox();
  if (convex[i]) {
    r.parts.push_back(rpoly);
  } else {
    for (const auto& t : R.tris) {
      const P2 tri[3] = {rpoly[t[0]], rpoly[t[1]], rpoly[t[2]]};
      r.parts.emplace_back(tri, tri + 3);
    }
  }
  if (!light_.sun) {
    r.Q = Plane(P3(light_.pos[0], light_.pos[1], light_.pos[2]), V3(-r.nP[0], -r.nP[1], -r.nP[2]));
    make_pyramid(r);
  }
  std::vector<Poly> casts;
  for (int j : cand)
    if (j != i) cast_face(r, fs_->faces[j], convex[j], casts);
  if (casts.empty()) {
    areas_[i] = 0;
    return;
  }
  ++counts.booleans;
  // When a check fails inside join(), the set's arrangement has already been handed to (and
  // possibly deleted by) the divide-and-conquer merge: destroying it then is a double free. So a
  // set whose operation threw is leaked, not destroyed (one per failed receiver).
  auto S = std::make_unique<PSet>();
  std::vector<Pwh> out;
  try {
    S->join(casts.begin(), casts.end());
    S->intersection(rpoly);
    S->polygons_with_holes(std::back_inserter(out));
  } catch (...) {
    S.release();
    throw;
  }
  S.reset();
  double planar = 0;
  for (const auto& p : out) {
    planar += CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) planar += CGAL::to_double(h->area());  // clockwise
  }
  areas_[i] = planar / std::abs(R.n[R.axis]);
  // Garbage: answers that cannot be right.
  std::string bad;
  if (!std::isfinite(areas_[i]) || areas_[i] < 0 || areas_[i] > R.area * (1 + 1e-9)) {
    bad = "shadow area " + std::to_string(areas_[i]) + " of a face of area " + std::to_string(R.area);
  } else {
    try {
      typename PSet::Traits_2 traits;
      for (const auto& p : out)
        if (!CGAL::is_valid_polygon_with_holes(p, traits)) {
          bad = "invalid polygon with holes in the result";
          break;
        }
    } catch (const std::exception& e) {
      bad = std::string("validating the result threw: ") + e.what();
    }
  }
  if (!bad.empty()) {
    ++counts.garbage;
    note(garbage_messages_, "garbage", i, bad);
  }
  shadow_[i] = std::move(out);
}

// Step 1: facing in doubles; wholly shadowed faces marked, receivers returned; `convex`: convex
// in its own chart (else cast triangle by triangle).
template <class K>
std::vector<int> FloatPipeline<K>::facing(const FloatScene& fs, std::vector<CGAL::Sign>& sgn, std::vector<char>& convex) {
  const int nf = static_cast<int>(fs.faces.size());
  std::vector<int> receivers;
  const P3 L(light_.pos[0], light_.pos[1], light_.pos[2]);
  for (int i = 0; i < nf; ++i) {
    const FloatFace& f = fs.faces[i];
    if (light_.sun) {
      sgn[i] = CGAL::sign(dot(f.n, light_.dir));
    } else {
      const auto s = Plane(f.n[0], f.n[1], f.n[2], f.d).oriented_side(L);
      sgn[i] = s == CGAL::ON_POSITIVE_SIDE ? CGAL::POSITIVE : s == CGAL::ON_NEGATIVE_SIDE ? CGAL::NEGATIVE : CGAL::ZERO;
    }
    if (sgn[i] == CGAL::ZERO || (sgn[i] == CGAL::NEGATIVE && !f.two_sided)) {
      whole_[i] = 1;
      areas_[i] = f.area;
    } else {
      receivers.push_back(i);
    }
    const std::size_t n = static_cast<std::size_t>(f.ring);
    convex[i] = convex[i] && !f.holes;
    for (std::size_t k = 0; k < n && convex[i]; ++k) {
      const Vec3d &a = f.v[k], &b = f.v[(k + 1) % n], &c = f.v[(k + 2) % n];
      convex[i] = CGAL::orientation(P2(a[f.ua], a[f.ub]), P2(b[f.ua], b[f.ub]), P2(c[f.ua], c[f.ub])) != CGAL::RIGHT_TURN;
    }
  }
  return receivers;
}

// Step 2: solids (connected components, core/scene.h) whose back faces hide behind their front
// faces: closed or capped, the light outside the solid's box.
template <class K>
std::vector<char> FloatPipeline<K>::solid_components(const Scene& scene, const FloatScene& fs) const {
  std::vector<char> solid(scene.solids.size(), 0);
  for (std::size_t s = 0; s < scene.solids.size(); ++s) {
    const Solid& S = scene.solids[s];
    solid[s] = S.closed && S.encloses;
    if (S.capped && S.encloses) {
      bool away = true;
      for (std::size_t c = 0; c < S.caps.size() && away; ++c) {
        if (light_.sun) {
          const Vec3d cap{to_double(S.caps[c].x()), to_double(S.caps[c].y()), to_double(S.caps[c].z())};
          away = dot(cap, light_.dir) <= 0;
        } else {
          const Plane3& cp = S.cap_planes[c];
          away = to_double(cp.a()) * light_.pos[0] + to_double(cp.b()) * light_.pos[1] +
                     to_double(cp.c()) * light_.pos[2] + to_double(cp.d()) <= 0;
        }
      }
      solid[s] = away;
    }
    if (solid[s] && !light_.sun && !S.faces.empty()) {
      std::array<double, 6> b = fs.faces[S.faces.front()].bbox;
      for (int j : S.faces)
        for (int k = 0; k < 3; ++k) {
          b[k] = std::min(b[k], fs.faces[j].bbox[k]);
          b[k + 3] = std::max(b[k + 3], fs.faces[j].bbox[k + 3]);
        }
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside &= b[k] <= light_.pos[k] && light_.pos[k] <= b[k + 3];
      if (inside) solid[s] = 0;
    }
  }
  return solid;
}

// Step 3: candidate occluders per receiver, on double boxes (the sun's projection, or 3D boxes
// with the receiver's grown to hold the light).
template <class K>
std::vector<std::vector<int>> FloatPipeline<K>::candidates(const FloatScene& fs, const std::vector<int>& receivers,
                                                           const std::vector<int>& occluders) const {
  const int nf = static_cast<int>(fs.faces.size());
  std::vector<std::vector<int>> cand(nf);
  if (light_.sun) {
    const Vec3d& d = light_.dir;
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(d[a]) > std::abs(d[k])) k = a;
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    auto box_of = [&](int f) {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const auto& v : fs.faces[f].v) {
        const double s = v[k] / d[k];
        const double u = v[a] - s * d[a], w = v[b] - s * d[b];
        lo[0] = std::min(lo[0], u);
        hi[0] = std::max(hi[0], u);
        lo[1] = std::min(lo[1], w);
        hi[1] = std::max(hi[1], w);
      }
      return Box2(lo, hi, f);
    };
    std::vector<Box2> rb, ob;
    for (int i : receivers) rb.push_back(box_of(i));
    for (int j : occluders) ob.push_back(box_of(j));
    CGAL::box_intersection_d(rb.begin(), rb.end(), ob.begin(), ob.end(),
                             [&](const Box2& r, const Box2& o) { cand[r.info()].push_back(o.info()); });
  } else {
    auto box_of = [&](int f, bool with_light) {
      const auto& bb = fs.faces[f].bbox;
      double lo[3] = {bb[0], bb[1], bb[2]}, hi[3] = {bb[3], bb[4], bb[5]};
      if (with_light)
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], light_.pos[k]);
          hi[k] = std::max(hi[k], light_.pos[k]);
        }
      return Box3(lo, hi, f);
    };
    std::vector<Box3> rb, ob;
    for (int i : receivers) rb.push_back(box_of(i, true));
    for (int j : occluders) ob.push_back(box_of(j, false));
    CGAL::box_intersection_d(rb.begin(), rb.end(), ob.begin(), ob.end(),
                             [&](const Box3& r, const Box3& o) { cand[r.info()].push_back(o.info()); });
  }

  return cand;
}

template <class K>
void FloatPipeline<K>::run(const Scene& scene, const FloatScene& fs, const Light& light) {
  fs_ = &fs;
  light_ = to_float(light);
  const int nf = static_cast<int>(fs.faces.size());
  chart_axes_.clear();
  for (const FloatFace& f : fs.faces) chart_axes_.push_back({f.ua, f.ub});
  counts = FloatPipelineCounts{};
  warning_messages.clear();
  const WarningScope warnings(this);
  exception_messages_.clear();
  garbage_messages_.clear();
  areas_.assign(nf, 0.0);
  whole_.assign(nf, 0);
  shadow_.assign(nf, {});

  std::vector<CGAL::Sign> sgn(nf);
  std::vector<char> convex(nf, 1);
  const std::vector<int> receivers = facing(fs, sgn, convex);
  counts.receivers = static_cast<long long>(receivers.size());
  // Occluders: not edge-on, and not the back face of a solid.
  const std::vector<char> solid = solid_components(scene, fs);
  std::vector<int> occluders;
  for (int j = 0; j < nf; ++j) {
    const FloatFace& f = fs.faces[j];
    if (sgn[j] == CGAL::ZERO) continue;
    if (sgn[j] == CGAL::NEGATIVE && solid[scene.faces[j].solid] && !f.two_sided) continue;
    occluders.push_back(j);
  }
  std::vector<std::vector<int>> cand = candidates(fs, receivers, occluders);
  // Per receiver: casts, one join, one intersection; failures counted, never passed on.
  for (int i : receivers) {
    std::sort(cand[i].begin(), cand[i].end());
    counts.candidate_pairs += static_cast<long long>(cand[i].size());
    try {
      receive(i, sgn[i] == CGAL::NEGATIVE, cand[i], convex);
    } catch (const std::exception& e) {
      ++counts.exceptions;
      note(exception_messages_, "exception", i, e.what());
      areas_[i] = std::numeric_limits<double>::quiet_NaN();
      shadow_[i].clear();
    }
  }
}

template <class K>
bool FloatPipeline<K>::in_shadow(int face, const Vec3d& p) const {
  if (whole_[face]) return true;
  const auto [ua, ub] = chart_axes_[face];
  const P2 q(p[ua], p[ub]);
  const K k;
  for (const auto& s : shadow_[face]) {
    const Poly& o = s.outer_boundary();
    if (CGAL::bounded_side_2(o.vertices_begin(), o.vertices_end(), q, k) == CGAL::ON_UNBOUNDED_SIDE) continue;
    bool in_hole = false;
    for (auto h = s.holes_begin(); h != s.holes_end() && !in_hole; ++h)
      in_hole = CGAL::bounded_side_2(h->vertices_begin(), h->vertices_end(), q, k) == CGAL::ON_BOUNDED_SIDE;
    if (!in_hole) return true;  // shadow is closed: its boundary counts
  }
  return false;
}

}  // namespace

__attribute__((visibility("default"))) std::unique_ptr<Method> make_float_pipeline(FloatKernel kernel) {
  if (kernel == FloatKernel::Epick)
    return std::make_unique<FloatPipeline<CGAL::Epick>>("float-epick", "epick");
  return std::make_unique<FloatPipeline<CGAL::Simple_cartesian<double>>>("float-cartesian", "cartesian");
}

__attribute__((visibility("default"))) FloatPipelineCounts float_pipeline_counts(const Method& m) {
  return dynamic_cast<const FloatPipelineBase&>(m).counts;
}

}  // namespace sciagraph::baselines
