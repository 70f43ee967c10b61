// The light pass. See shadows.h for the contract and docs/pipeline.md for the outline.
#include "sciagraph/shadows.h"

#include "occlusion.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/Interval_nt.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <atomic>
#include <chrono>
#include <mutex>

namespace sciagraph {

const char* to_string(FaceState s) {
  switch (s) {
    case FaceState::Lit: return "lit";
    case FaceState::Attached: return "attached";
    case FaceState::EdgeOn: return "edge-on";
    case FaceState::Skipped: return "skipped";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Sign of n·l for face f: l = sun direction, or (light - a point of f).
CGAL::Sign facing(const Face& f, const Light& light) {
  if (light.is_sun()) return CGAL::sign(f.normal * light.direction);
  switch (f.plane.oriented_side(light.position)) {
    case CGAL::ON_POSITIVE_SIDE: return CGAL::POSITIVE;
    case CGAL::ON_NEGATIVE_SIDE: return CGAL::NEGATIVE;
    default: return CGAL::ZERO;
  }
}

// An occluder unit of the broad phase: one face, or a whole closed convex mesh (cast as a hull).
struct Unit {
  int face = -1;  // >= 0: a face
  int mesh = -1;  // >= 0: a convex mesh
};

using Interval = CGAL::Interval_nt<false>;
using Box2 = CGAL::Box_intersection_d::Box_with_info_d<double, 2, int>;
using Box3 = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;

// Interval enclosure of the parallel projection of p along d onto the plane x_k = 0.
std::pair<Interval, Interval> sun_ref(const Point3& p, const Interval d[3], int k) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  Interval pk = CGAL::to_interval(p.cartesian(k));
  Interval s = pk / d[k];
  return {Interval(CGAL::to_interval(p.cartesian(a))) - s * d[a],
          Interval(CGAL::to_interval(p.cartesian(b))) - s * d[b]};
}


// Silhouette loop of a convex closed or capped mesh for a light (vertex indices into
// Mesh::vertices), or empty when some face is edge-on or the edges do not form one loop.
std::vector<int> silhouette_loop(const Mesh& M, const std::vector<Face>& faces,
                                 const std::vector<CGAL::Sign>& sgn) {
  std::map<std::pair<int, int>, int> owner;  // directed edge -> face
  for (int j = M.first_face; j < M.first_face + M.face_count; ++j) {
    if (sgn[j] == CGAL::ZERO) return {};
    const auto& v = faces[j].vidx;
    for (std::size_t k = 0; k < v.size(); ++k) owner[{v[k], v[(k + 1) % v.size()]}] = j;
  }
  std::map<int, int> next;
  for (const auto& [e, j] : owner) {
    if (sgn[j] != CGAL::POSITIVE) continue;
    auto it = owner.find({e.second, e.first});
    const bool other_back = it == owner.end() || sgn[it->second] == CGAL::NEGATIVE;  // cap or back
    if (!other_back) continue;
    if (next.count(e.first)) return {};
    next[e.first] = e.second;
  }
  if (next.size() < 3) return {};
  std::vector<int> loop;
  int v = next.begin()->first;
  do {
    loop.push_back(v);
    auto it = next.find(v);
    if (it == next.end()) return {};
    v = it->second;
  } while (v != loop.front() && loop.size() <= next.size());
  if (v != loop.front() || loop.size() != next.size()) return {};
  return loop;
}

}  // namespace

ShadowMap compute_shadows(const Scene& scene, int light_index, const ShadowOptions& opt) {
  ShadowMap map = compute_shadows(scene, scene.lights.at(static_cast<std::size_t>(light_index)), opt);
  map.light = light_index;
  return map;
}

ShadowMap compute_shadows(const Scene& scene, const Light& light, const ShadowOptions& opt) {
  const auto t0 = Clock::now();
  const int nf = static_cast<int>(scene.faces.size());
  ShadowMap map;
  map.light = -1;
  map.faces.resize(static_cast<std::size_t>(nf));
  ShadowStats& st = map.stats;

  // 1. Facing: attached shadow and edge-on faces need no Boolean; receivers face the light.
  std::vector<CGAL::Sign> sgn(static_cast<std::size_t>(nf));
  std::vector<int> receivers;
  for (int i = 0; i < nf; ++i) {
    const Face& f = scene.faces[i];
    FaceShadow& out = map.faces[i];
    out.area = f.area();
    CGAL::Sign s = facing(f, light);
    sgn[i] = s;
    const bool two = scene.meshes[f.mesh_id].material.two_sided;
    if (!opt.receivers.empty() && !opt.receivers[i]) {
      out.state = FaceState::Skipped;
      out.lit_area = out.shadow_area = ExactArea{0, out.area.scale_sq};
    } else if (s == CGAL::ZERO || (s == CGAL::NEGATIVE && !two)) {
      out.state = s == CGAL::ZERO ? FaceState::EdgeOn : FaceState::Attached;
      out.shadow.emplace_back(f.polygon);
      out.shadow_area = out.area;
      out.lit_area = ExactArea{0, out.area.scale_sq};
      st.attached++;
    } else {
      receivers.push_back(i);
    }
  }
  st.receivers = static_cast<long long>(receivers.size());

  // 2. Occluder units. Edge-on faces cast nothing of area; back faces of closed meshes are hidden
  //    behind their front faces; a closed convex mesh is cast as one hull.
  //    Both shortcuts assume the light outside the solid: for a point light inside a closed
  //    mesh's bounding box the mesh is treated as open (every face occludes).
  std::vector<Unit> units;
  std::vector<char> mesh_unit(scene.meshes.size(), 0), solid(scene.meshes.size(), 0);
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& M = scene.meshes[m];
    solid[m] = M.closed;
    if (M.capped) {
      bool away = true;
      for (std::size_t c = 0; c < M.caps.size() && away; ++c)
        away = light.is_sun() ? !CGAL::is_positive(M.caps[c] * light.direction)
                              : M.cap_planes[c].oriented_side(light.position) != CGAL::ON_POSITIVE_SIDE;
      solid[m] = away;
    }
    if (solid[m] && !light.is_sun()) {
      CGAL::Bbox_3 b = M.vertices.front().bbox();
      for (const auto& p : M.vertices) b += p.bbox();
      if (CGAL::do_overlap(b, light.position.bbox())) solid[m] = 0;
    }
  }
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (opt.convex_hulls && scene.meshes[m].convex && solid[m]) {
      units.push_back({-1, static_cast<int>(m)});
      mesh_unit[m] = 1;
    }
  if (!opt.occluders.empty())
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      if (!mesh_unit[m]) continue;
      const Mesh& M = scene.meshes[m];
      bool any = false;
      for (int j = M.first_face; j < M.first_face + M.face_count && !any; ++j) any = opt.occluders[j];
      if (!any) {
        units.erase(std::remove_if(units.begin(), units.end(), [&](const Unit& u) { return u.mesh == static_cast<int>(m); }),
                    units.end());
      }
    }
  for (int j = 0; j < nf; ++j) {
    const Face& f = scene.faces[j];
    if (mesh_unit[f.mesh_id]) continue;
    if (!opt.occluders.empty() && !opt.occluders[j]) continue;
    if (sgn[j] == CGAL::ZERO) continue;
    if (sgn[j] == CGAL::NEGATIVE && (solid[f.mesh_id] || !opt.back_faces_occlude) &&
        !scene.meshes[f.mesh_id].material.two_sided)
      continue;
    units.push_back({j, -1});
  }

  //    The cast of a convex solid is bounded by its silhouette: the edges of front faces whose
  //    neighbour is a back face or a cap (which faces away). One loop, in front-face order, seen
  //    from the light; computed once per light. Empty (use a convex hull) if a face is edge-on.
  std::vector<std::vector<int>> silhouette(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (mesh_unit[m]) silhouette[m] = silhouette_loop(scene.meshes[m], scene.faces, sgn);

  // 3. Broad phase: conservative boxes (interval arithmetic), CGAL::box_intersection_d.
  const auto tb = Clock::now();
  std::vector<std::vector<int>> cand(static_cast<std::size_t>(nf));
  auto unit_points = [&](const Unit& u) -> const std::vector<Point3>& {
    return u.face >= 0 ? scene.faces[u.face].vertices : scene.meshes[u.mesh].vertices;
  };
  if (light.is_sun()) {
    Interval d[3];
    for (int i = 0; i < 3; ++i) d[i] = CGAL::to_interval(light.direction.cartesian(i));
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (CGAL::abs(light.direction.cartesian(i)) > CGAL::abs(light.direction.cartesian(k))) k = i;
    auto box_of = [&](const std::vector<Point3>& pts, int info) {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const auto& p : pts) {
        auto uv = sun_ref(p, d, k);
        lo[0] = std::min(lo[0], uv.first.inf());
        hi[0] = std::max(hi[0], uv.first.sup());
        lo[1] = std::min(lo[1], uv.second.inf());
        hi[1] = std::max(hi[1], uv.second.sup());
      }
      return Box2(lo, hi, info);
    };
    std::vector<Box2> rb, ub;
    for (int i : receivers) rb.push_back(box_of(scene.faces[i].vertices, i));
    for (std::size_t u = 0; u < units.size(); ++u) ub.push_back(box_of(unit_points(units[u]), static_cast<int>(u)));
    CGAL::box_intersection_d(rb.begin(), rb.end(), ub.begin(), ub.end(),
                             [&](const Box2& r, const Box2& u) { cand[r.info()].push_back(u.info()); });
  } else {
    // Point light. Geometry wholly below the light along the frame's axis (h = (p − L)·a < 0) is
    // mapped centrally onto the plane h = −1 (u = (p − L)·e1 / −h, likewise v), geometry wholly
    // above onto h = +1: an occluder that shadows a receiver overlaps it there, and nothing below
    // shadows anything above. What straddles the light's height is paired in 3D, a receiver's box grown to hold
    // the light (its shadow pyramid lies inside). Interval arithmetic throughout.
    const Point3& L = light.position;
    Interval ax[3], e1[3], e2[3], lc[3];
    for (int k = 0; k < 3; ++k) {
      ax[k] = CGAL::to_interval(opt.point_frame[0].cartesian(k));
      e1[k] = CGAL::to_interval(opt.point_frame[1].cartesian(k));
      e2[k] = CGAL::to_interval(opt.point_frame[2].cartesian(k));
      lc[k] = CGAL::to_interval(L.cartesian(k));
    }
    const CGAL::Bbox_3 lb = L.bbox();
    auto box3 = [&](const std::vector<Point3>& pts, int info, bool with_light) {
      CGAL::Bbox_3 b = pts.front().bbox();
      for (const auto& p : pts) b += p.bbox();
      if (with_light) b += lb;
      return Box3(b, info);
    };
    auto rel = [&](const Point3& p, const Interval* e) {
      Interval s(0);
      for (int k = 0; k < 3; ++k) s += (Interval(CGAL::to_interval(p.cartesian(k))) - lc[k]) * e[k];
      return s;
    };
    // +1: all certainly behind the light along the axis (h < 0), -1: all certainly beyond (h > 0).
    auto side_of = [&](const std::vector<Point3>& pts) {
      int below = 0, above = 0;
      for (const auto& p : pts) {
        const Interval h = rel(p, ax);
        if (h.sup() < 0) ++below;
        else if (h.inf() > 0) ++above;
      }
      const int n = static_cast<int>(pts.size());
      return below == n ? 1 : above == n ? -1 : 0;
    };
    auto gnomonic = [&](const std::vector<Point3>& pts, int side, int info) {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const auto& p : pts) {
        const Interval h = side > 0 ? -rel(p, ax) : rel(p, ax);
        const Interval u = rel(p, e1) / h;
        const Interval v = rel(p, e2) / h;
        lo[0] = std::min(lo[0], u.inf());
        hi[0] = std::max(hi[0], u.sup());
        lo[1] = std::min(lo[1], v.inf());
        hi[1] = std::max(hi[1], v.sup());
      }
      return Box2(lo, hi, info);
    };
    std::vector<Box2> r_down, r_up, u_down, u_up;
    std::vector<Box3> r_mixed, r_sided, u_mixed, u_all;
    for (int i : receivers) {
      const auto& pts = scene.faces[i].vertices;
      const int side = side_of(pts);
      if (side == 0) r_mixed.push_back(box3(pts, i, true));
      else {
        (side > 0 ? r_down : r_up).push_back(gnomonic(pts, side, i));
        r_sided.push_back(box3(pts, i, true));
      }
    }
    for (std::size_t u = 0; u < units.size(); ++u) {
      const auto& pts = unit_points(units[u]);
      const int side = side_of(pts);
      const int info = static_cast<int>(u);
      u_all.push_back(box3(pts, info, false));
      if (side == 0) u_mixed.push_back(u_all.back());
      else (side > 0 ? u_down : u_up).push_back(gnomonic(pts, side, info));
    }
    auto add2 = [&](const Box2& r, const Box2& u) { cand[r.info()].push_back(u.info()); };
    auto add3 = [&](const Box3& r, const Box3& u) { cand[r.info()].push_back(u.info()); };
    CGAL::box_intersection_d(r_down.begin(), r_down.end(), u_down.begin(), u_down.end(), add2);
    CGAL::box_intersection_d(r_up.begin(), r_up.end(), u_up.begin(), u_up.end(), add2);
    CGAL::box_intersection_d(r_mixed.begin(), r_mixed.end(), u_all.begin(), u_all.end(), add3);
    CGAL::box_intersection_d(r_sided.begin(), r_sided.end(), u_mixed.begin(), u_mixed.end(), add3);
  }
  // Nearest occluders first when stopping early pays (the view pass): a key per unit, the
  // distance toward the light of its nearest box corner (approximate; only the order depends
  // on it, never the result).
  std::vector<double> key(units.size(), 0);
  if (opt.early_cover) {
    for (std::size_t u = 0; u < units.size(); ++u) {
      double best = 1e300;
      for (const auto& p : unit_points(units[u])) {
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
  }
  for (int i : receivers) {
    if (opt.early_cover)
      std::sort(cand[i].begin(), cand[i].end(), [&](int a, int b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
    else
      std::sort(cand[i].begin(), cand[i].end());
    st.candidate_pairs += static_cast<long long>(cand[i].size());
  }
  st.seconds_broad = since(tb);

  // 4. Exact work per receiver.
  const auto te = Clock::now();
  std::atomic<long long> done{0}, exact_pairs{0}, no_cand{0}, booleans{0}, hulls{0};
  std::mutex progress_mutex;
  const long long total = static_cast<long long>(receivers.size());
  const long long step = std::max<long long>(1, total / 100);

  auto work = [&](int i) {
    const Face& R = scene.faces[i];
    FaceShadow& out = map.faces[i];
    out.state = FaceState::Lit;
    const bool back = sgn[i] == CGAL::NEGATIVE;  // a two-sided face lit from behind
    detail::Receiver rec(R, light, back);
    std::vector<Polygon2> casts;
    std::vector<int> occ;
    long long hull_count = 0;
    std::size_t examined = 0;
    for (int u : cand[i]) {
      if (opt.early_cover && examined < casts.size()) {
        // Stop as soon as one cast covers the receiver: wholly hidden, nothing more to learn.
        bool covered = false;
        for (; examined < casts.size() && !covered; ++examined) covered = detail::covers(casts[examined], R.polygon);
        if (covered) break;
      }
      const Unit& unit = units[u];
      if (unit.mesh >= 0) {
        const Mesh& M = scene.meshes[unit.mesh];
        if (unit.mesh == R.mesh_id) {
          // A convex solid does not shadow its own front faces. A two-sided face of it lit from
          // behind receives the light through the solid: the solid's front faces occlude it.
          if (!back) continue;
          for (int j = M.first_face; j < M.first_face + M.face_count; ++j)
            if (j != i && sgn[j] == CGAL::POSITIVE && (opt.occluders.empty() || opt.occluders[j]))
              rec.cast_face(j, scene.faces[j], casts, occ);
          continue;
        }
        if (rec.cast_convex_mesh(M, scene.faces, sgn, silhouette[unit.mesh], casts, occ, opt.occluder_lists)) {
          ++hull_count;
          continue;
        }
        for (int j = M.first_face; j < M.first_face + M.face_count; ++j)
          if (sgn[j] == CGAL::POSITIVE) rec.cast_face(j, scene.faces[j], casts, occ);
      } else if (unit.face != i) {
        rec.cast_face(unit.face, scene.faces[unit.face], casts, occ);
      }
    }
    if (casts.empty()) {
      out.lit.emplace_back(R.polygon);
      out.lit_area = out.area;
      out.shadow_area = ExactArea{0, out.area.scale_sq};
      no_cand++;
    } else {
      detail::shadow_booleans(R.polygon, casts, out.lit, out.shadow, opt.fast_booleans);
      out.shadow_area = ExactArea{area(out.shadow), out.area.scale_sq};
      out.lit_area = ExactArea{area(out.lit), out.area.scale_sq};
      booleans++;
    }
    std::sort(occ.begin(), occ.end());
    occ.erase(std::unique(occ.begin(), occ.end()), occ.end());
    exact_pairs += static_cast<long long>(occ.size());
    if (opt.occluder_lists) out.occluders = std::move(occ);
    hulls += hull_count;
    long long d = ++done;
    if (opt.progress && (d % step == 0 || d == total)) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      opt.progress(d, total);
    }
  };

#ifdef SCIAGRAPH_NO_THREADS
  const bool parallel = false;  // Epeck built without thread safety
#else
  const bool parallel = opt.parallel;
#endif
  if (parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, receivers.size(), 4),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t k = r.begin(); k != r.end(); ++k) work(receivers[k]);
                      });
  } else {
    for (int i : receivers) work(i);
  }
  st.exact_pairs = exact_pairs;
  st.no_candidates = no_cand;
  st.booleans = booleans;
  st.hull_casts = hulls;
  st.seconds_exact = since(te);
  st.seconds_total = since(t0);
  return map;
}

std::vector<ShadowMap> compute_all_shadows(const Scene& scene, const ShadowOptions& opt) {
  std::vector<ShadowMap> maps;
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    maps.push_back(compute_shadows(scene, static_cast<int>(l), opt));
  return maps;
}

}  // namespace sciagraph
