// light/broad_phase.cpp — phase 3 of the light pass: candidate occluder units per receiver
// (phases.h), CGAL::box_intersection_d on conservative boxes (interval arithmetic throughout).
//
// Sun: boxes of the parallel projection along the sun's direction onto the plane x_k = 0 (k its
// dominant axis). Point light: geometry wholly below the light along the frame's axis
// (h = (p − L)·a < 0) is mapped centrally onto the plane h = −1 (u = (p − L)·e1 / −h, likewise
// v), geometry wholly above onto h = +1: an occluder that shadows a receiver overlaps it there,
// and nothing below shadows anything above. What straddles the light's height is paired in 3D, a
// receiver's box grown to hold the light (its shadow pyramid lies inside).
#include "light/phases.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>

namespace sciagraph::detail {

namespace {

using Interval = CGAL::Interval_nt<false>;
using Box2 = CGAL::Box_intersection_d::Box_with_info_d<double, 2, int>;
using Box3 = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
using Candidates = std::vector<std::vector<int>>;

// A 2D box growing over interval pairs. The intervals are Interval_nt<false>: each operation
// assumes the FPU rounds toward +infinity, so every computation of them runs inside a
// Protect_FPU_rounding<true> scope. Without one (before 2026-12-17) the bounds were rounded to
// nearest and could miss the exact value by half an ulp per operation: a cast one ulp from its
// receiver could have been dropped.
struct Bounds2 {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  void add(const Interval& u, const Interval& v) {
    lo[0] = std::min(lo[0], u.inf());
    hi[0] = std::max(hi[0], u.sup());
    lo[1] = std::min(lo[1], v.inf());
    hi[1] = std::max(hi[1], v.sup());
  }
  Box2 box(int info) {  // Box_with_info_d takes non-const arrays
    return Box2(lo, hi, info);
  }
};

void sun_candidates(const Scene& scene, const Light& light, const std::vector<int>& receivers,
                    const OccluderUnits& units, Candidates& cand) {
  Interval d[3];
  for (int i = 0; i < 3; ++i) d[i] = CGAL::to_interval(light.direction.cartesian(i));
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (CGAL::abs(light.direction.cartesian(i)) > CGAL::abs(light.direction.cartesian(k))) k = i;
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  auto box_of = [&](const std::vector<Point3>& pts, int info) {
    Bounds2 bb;
    for (const auto& p : pts) {  // the parallel projection of p along d onto x_k = 0
      const Interval s = Interval(CGAL::to_interval(p.cartesian(k))) / d[k];
      bb.add(Interval(CGAL::to_interval(p.cartesian(a))) - s * d[a],
             Interval(CGAL::to_interval(p.cartesian(b))) - s * d[b]);
    }
    return bb.box(info);
  };
  std::vector<Box2> rb, ub;
  {
    CGAL::Protect_FPU_rounding<true> upward;  // Interval_nt<false> needs it (see Bounds2)
    for (int i : receivers) rb.push_back(box_of(scene.faces[i].vertices, i));
    for (std::size_t u = 0; u < units.units.size(); ++u)
      ub.push_back(box_of(units.points(scene, units.units[u]), static_cast<int>(u)));
  }
  CGAL::box_intersection_d(rb.begin(), rb.end(), ub.begin(), ub.end(),
                           [&](const Box2& r, const Box2& u) { cand[r.info()].push_back(u.info()); });
}

// The point light's frame in intervals: relative coordinates, sides and gnomonic boxes.
class PointFrame {
 public:
  PointFrame(const Light& light, const std::array<Vector3, 3>& frame) : lb_(light.position.bbox()) {
    for (int k = 0; k < 3; ++k) {
      ax_[k] = CGAL::to_interval(frame[0].cartesian(k));
      e1_[k] = CGAL::to_interval(frame[1].cartesian(k));
      e2_[k] = CGAL::to_interval(frame[2].cartesian(k));
      lc_[k] = CGAL::to_interval(light.position.cartesian(k));
    }
  }
  Box3 box3(const std::vector<Point3>& pts, int info, bool with_light) const {
    CGAL::Bbox_3 b = pts.front().bbox();
    for (const auto& p : pts) b += p.bbox();
    if (with_light) b += lb_;
    return Box3(b, info);
  }
  // +1: all certainly behind the light along the axis (h < 0), -1: all certainly beyond (h > 0).
  int side_of(const std::vector<Point3>& pts) const {
    int below = 0, above = 0;
    for (const auto& p : pts) {
      const Interval h = rel(p, ax_);
      if (h.sup() < 0) ++below;
      else if (h.inf() > 0) ++above;
    }
    const int n = static_cast<int>(pts.size());
    return below == n ? 1 : above == n ? -1 : 0;
  }
  Box2 gnomonic(const std::vector<Point3>& pts, int side, int info) const {
    Bounds2 bb;
    for (const auto& p : pts) {
      const Interval h = side > 0 ? -rel(p, ax_) : rel(p, ax_);
      bb.add(rel(p, e1_) / h, rel(p, e2_) / h);
    }
    return bb.box(info);
  }

 private:
  Interval rel(const Point3& p, const Interval* e) const {
    Interval s(0);
    for (int k = 0; k < 3; ++k) s += (Interval(CGAL::to_interval(p.cartesian(k))) - lc_[k]) * e[k];
    return s;
  }
  Interval ax_[3], e1_[3], e2_[3], lc_[3];
  CGAL::Bbox_3 lb_;
};

void point_candidates(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                      const std::vector<int>& receivers, const OccluderUnits& units, Candidates& cand) {
  std::vector<Box2> r_down, r_up, u_down, u_up;
  std::vector<Box3> r_mixed, r_sided, u_mixed, u_all;
  {
  CGAL::Protect_FPU_rounding<true> upward;  // Interval_nt<false> (see Bounds2)
  const PointFrame pf(light, opt.point_frame);
  for (int i : receivers) {
    const auto& pts = scene.faces[i].vertices;
    const int side = pf.side_of(pts);
    if (side == 0) r_mixed.push_back(pf.box3(pts, i, true));
    else {
      (side > 0 ? r_down : r_up).push_back(pf.gnomonic(pts, side, i));
      r_sided.push_back(pf.box3(pts, i, true));
    }
  }
  for (std::size_t u = 0; u < units.units.size(); ++u) {
    const auto& pts = units.points(scene, units.units[u]);
    const int side = pf.side_of(pts);
    const int info = static_cast<int>(u);
    u_all.push_back(pf.box3(pts, info, false));
    if (side == 0) u_mixed.push_back(u_all.back());
    else (side > 0 ? u_down : u_up).push_back(pf.gnomonic(pts, side, info));
  }
  }
  auto add2 = [&](const Box2& r, const Box2& u) { cand[r.info()].push_back(u.info()); };
  auto add3 = [&](const Box3& r, const Box3& u) { cand[r.info()].push_back(u.info()); };
  CGAL::box_intersection_d(r_down.begin(), r_down.end(), u_down.begin(), u_down.end(), add2);
  CGAL::box_intersection_d(r_up.begin(), r_up.end(), u_up.begin(), u_up.end(), add2);
  CGAL::box_intersection_d(r_mixed.begin(), r_mixed.end(), u_all.begin(), u_all.end(), add3);
  CGAL::box_intersection_d(r_sided.begin(), r_sided.end(), u_mixed.begin(), u_mixed.end(), add3);
}

// Nearest occluders first when stopping early pays (the view pass): a key per unit, the
// distance toward the light of its nearest box corner (approximate; only the order depends on
// it, never the result).
std::vector<double> nearness_keys(const Scene& scene, const Light& light, const OccluderUnits& units) {
  std::vector<double> key(units.units.size(), 0);
  for (std::size_t u = 0; u < units.units.size(); ++u) {
    double best = 1e300;
    for (const auto& p : units.points(scene, units.units[u])) {
      double k;
      if (light.is_sun()) {
        k = -(CGAL::to_double(p.x()) * CGAL::to_double(light.direction.x()) +
              CGAL::to_double(p.y()) * CGAL::to_double(light.direction.y()) +
              CGAL::to_double(p.z()) * CGAL::to_double(light.direction.z()));
      } else {
        k = CGAL::to_double(CGAL::squared_distance(p, light.position));
      }
      best = std::min(best, k);
    }
    key[u] = best;
  }
  return key;
}

}  // namespace

Candidates broad_phase(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                       const std::vector<int>& receivers, const OccluderUnits& units, OcclusionStats& st) {
  Candidates cand(scene.faces.size());
  if (light.is_sun()) sun_candidates(scene, light, receivers, units, cand);
  else point_candidates(scene, light, opt, receivers, units, cand);
  const std::vector<double> key = opt.early_cover ? nearness_keys(scene, light, units) : std::vector<double>();
  for (int i : receivers) {
    if (opt.early_cover)
      std::sort(cand[i].begin(), cand[i].end(), [&](int a, int b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
    else
      std::sort(cand[i].begin(), cand[i].end());
    st.candidate_pairs += static_cast<long long>(cand[i].size());
  }
  return cand;
}

}  // namespace sciagraph::detail
