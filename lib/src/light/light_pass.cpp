// light/light_pass.cpp — the light pass's driver (occlusion.h has the contract; phases.h the
// phases before the exact work; receiver.h the exact casts; docs/pipeline.md the outline).
#include "sciagraph/light/occlusion.h"

#include "light/phases.h"
#include "light/receiver.h"
#include "light/workers.h"

#include <gmpxx.h>

#ifndef SCIAGRAPH_NO_THREADS
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

namespace sciagraph {

const char* to_string(FaceState s) {
  switch (s) {
    case FaceState::Facing: return "lit";
    case FaceState::TurnedAway: return "attached";
    case FaceState::EdgeOn: return "edge-on";
    case FaceState::Skipped: return "skipped";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using detail::ReceiverCounts;

// Everything the exact per-receiver work reads.
struct PassInputs {
  const Scene& scene;
  const Light& light;
  const OcclusionOptions& opt;
  const std::vector<CGAL::Sign>& sgn;
  const detail::OccluderUnits& units;
};

// The casts of the candidate units of receiver i (in candidate order), and their faces in `occ`.
// Stops early, when asked, once one cast covers the receiver. Returns the hull casts made.
long long cast_candidates(const PassInputs& in, int i, const detail::Receiver& rec, const std::vector<int>& cand,
                          std::vector<Polygon2>& casts, std::vector<int>& occ) {
  const Scene& scene = in.scene;
  const OcclusionOptions& opt = in.opt;
  const Face& R = scene.faces[i];
  long long hulls = 0;
  std::size_t examined = 0;
  for (int u : cand) {
    if (opt.early_cover && examined < casts.size()) {
      // Stop as soon as one cast covers the receiver: wholly hidden, nothing more to learn.
      bool covered = false;
      for (; examined < casts.size() && !covered; ++examined) covered = detail::covers(casts[examined], R.polygon);
      if (covered) break;
    }
    const detail::Unit& unit = in.units.units[u];
    if (unit.solid < 0) {
      if (unit.face != i) rec.cast_face(unit.face, scene.faces[unit.face], in.sgn[unit.face], casts, occ);
      continue;
    }
    const Solid& S = scene.solids[unit.solid];
    if (unit.solid == R.solid) {
      // A convex solid does not shadow its own front faces. A two-sided face of it lit from
      // behind receives the light through the solid: the solid's front faces occlude it.
      if (!rec.back()) continue;
      for (int j : S.faces)
        if (j != i && in.sgn[j] == CGAL::POSITIVE && (opt.occluders.empty() || opt.occluders[j]))
          rec.cast_face(j, scene.faces[j], in.sgn[j], casts, occ);
      continue;
    }
    if (rec.cast_convex_solid(S, in.sgn, in.units.silhouette[unit.solid], casts, occ, opt.occluder_lists)) {
      ++hulls;
      continue;
    }
    for (int j : S.faces)
      if (in.sgn[j] == CGAL::POSITIVE) rec.cast_face(j, scene.faces[j], in.sgn[j], casts, occ);
  }
  return hulls;
}

// The face's region on own_ring's copies (receiver.h): 3,000 copy-on-write faults on the
// 4,000-site city, for receivers whose candidates all cast nothing.
PolygonWithHoles2 own_region(const Face& f) {
  PolygonWithHoles2 r(detail::own_ring(f.polygon));
  for (const Polygon2& h : f.hole_polygons) r.add_hole(detail::own_ring(h));
  return r;
}

std::size_t vertex_count(const std::vector<PolygonWithHoles2>& ps) {
  std::size_t n = 0;
  for (const auto& p : ps) {
    n += p.outer_boundary().size();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) n += h->size();
  }
  return n;
}

// The exact work of receiver i: its casts, then the Boolean step (or wholly exposed).
ReceiverCounts occlude_receiver(const PassInputs& in, int i, const std::vector<int>& cand, FaceOcclusion& out) {
  const Face& R = in.scene.faces[i];
  out.state = FaceState::Facing;
  const bool back = in.sgn[i] == CGAL::NEGATIVE;  // a two-sided face lit from behind
  const detail::Receiver rec(R, in.light, back, in.opt.interval_overlaps);
  std::vector<Polygon2> casts;
  std::vector<int> occ;
  ReceiverCounts c;
  c.hulls = cast_candidates(in, i, rec, cand, casts, occ);
  if (casts.empty()) {
    out.exposed.push_back(own_region(R));
    out.exposed_area = out.area;
    out.hidden_area = ExactArea{ft_zero(), out.area.scale_sq};
    c.no_candidates = 1;
  } else {
    detail::shadow_booleans(R.polygon, R.hole_polygons, casts, out.exposed, out.hidden, in.opt.fast_booleans);
    // Exact leaves (kernel.h area_leaf): every writer of summary.json, the workers' wire and
    // the checks read these values exactly. The pieces partition the face, so the side with more
    // vertices gets the face's area minus the other's: one shoelace instead of two (a ground's
    // lit piece has a hole per building, the same vertices as its shadows).
    const bool lit_first = vertex_count(out.exposed) <= vertex_count(out.hidden);
    const FT measured = area_leaf(lit_first ? out.exposed : out.hidden);
    const FT rest(CGAL::exact(out.area.planar) - CGAL::exact(measured));
    out.hidden_area = ExactArea{lit_first ? rest : measured, out.area.scale_sq};
    out.exposed_area = ExactArea{lit_first ? measured : rest, out.area.scale_sq};
    c.booleans = 1;
  }
  std::sort(occ.begin(), occ.end());
  occ.erase(std::unique(occ.begin(), occ.end()), occ.end());
  c.exact_pairs = static_cast<long long>(occ.size());
  if (in.opt.occluder_lists) out.occluders = std::move(occ);
  return c;
}

// Phase 4 in worker processes (workers.h): receivers without candidates here (no exact work),
// the others in `jobs` workers.
void occlude_receivers_in_workers(const PassInputs& in, const std::vector<int>& receivers,
                                  const std::vector<std::vector<int>>& cand, int jobs, OcclusionMap& map) {
  std::vector<int> busy, heavy;
  ReceiverCounts sum;
  long long pairs = 0;
  for (int i : receivers) {
    if (cand[i].empty()) sum += occlude_receiver(in, i, cand[i], map.faces[i]);
    else busy.push_back(i);
    pairs += static_cast<long long>(cand[i].size());
  }
  // Receivers with more candidates than a worker's fair share of a chunk stay here (a ground
  // under a city): their results, with a hole per building, are the costliest to send — on
  // 4,000 realistic sites the workers spent 1.5 s encoding, most of it the ground's lit piece.
  const long long heavy_min = std::max<long long>(256, pairs / (16LL * jobs));
  std::vector<int> rest;
  for (int i : busy) {
    const bool is_heavy = static_cast<long long>(cand[i].size()) >= heavy_min && heavy.size() < 8;
    (is_heavy ? heavy : rest).push_back(i);
  }
  busy.swap(rest);
  const long long total = static_cast<long long>(receivers.size());
  const long long here = total - static_cast<long long>(busy.size() + heavy.size());
  std::function<void(long long, long long)> progress;
  if (in.opt.progress) progress = [&](long long done, long long) { in.opt.progress(here + done, total); };
  const detail::WorkerRun run = detail::run_workers(
      busy, jobs, [&](int i, FaceOcclusion& out) { return occlude_receiver(in, i, cand[i], out); }, map.faces,
      progress, in.opt.worker_hook, heavy);
  sum += run.counts;
  if (in.opt.progress && busy.empty() && heavy.empty() && total > 0) in.opt.progress(total, total);
  OcclusionStats& st = map.stats;
  st.exact_pairs = sum.exact_pairs;
  st.no_candidates = sum.no_candidates;
  st.booleans = sum.booleans;
  st.hull_casts = sum.hulls;
  st.jobs = jobs;
  st.seconds_encode = run.seconds_encode;
  st.seconds_decode = run.seconds_decode;
}

// Phase 4: every receiver's exact work: in forked workers, serially, or (thread-safe Epeck only)
// with TBB.
void occlude_receivers(const PassInputs& in, const std::vector<int>& receivers,
                       const std::vector<std::vector<int>>& cand, OcclusionMap& map) {
#ifdef SCIAGRAPH_NO_THREADS
  long long pairs = 0;
  for (int i : receivers) pairs += static_cast<long long>(cand[i].size());
  const int jobs = detail::worker_count(in.opt.jobs, static_cast<long long>(receivers.size()), pairs,
                                        in.opt.jobs_min_pairs);
  if (jobs > 1) return occlude_receivers_in_workers(in, receivers, cand, jobs, map);
#endif
  std::atomic<long long> done{0}, exact_pairs{0}, no_cand{0}, booleans{0}, hulls{0};
  std::mutex progress_mutex;
  const long long total = static_cast<long long>(receivers.size());
  const long long step = std::max<long long>(1, total / 100);
  auto work = [&](int i) {
    const ReceiverCounts c = occlude_receiver(in, i, cand[i], map.faces[i]);
    exact_pairs += c.exact_pairs;
    no_cand += c.no_candidates;
    booleans += c.booleans;
    hulls += c.hulls;
    const long long d = ++done;
    if (in.opt.progress && (d % step == 0 || d == total)) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      in.opt.progress(d, total);
    }
  };
#ifdef SCIAGRAPH_NO_THREADS
  for (int i : receivers) work(i);  // Epeck built without thread safety
#else
  if (in.opt.parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, receivers.size(), 4),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t k = r.begin(); k != r.end(); ++k) work(receivers[k]);
                      });
  } else {
    for (int i : receivers) work(i);
  }
#endif
  OcclusionStats& st = map.stats;
  st.exact_pairs = exact_pairs;
  st.no_candidates = no_cand;
  st.booleans = booleans;
  st.hull_casts = hulls;
}

// A sun whose direction is the primitive integer vector along the given one (the same ray
// direction exactly: a positive rational multiple). The casts' ratios d_u / (n · d) are then
// quotients of integers, not of 53-bit dyadics: --sun 0.4,-0.7,0.6 read exactly is (4, -7, 6),
// and as doubles (3602879701896397, -6305039478318694, 5404319552844595) (measured: the 3DBAG
// tile's pass, docs/benchmarks.md). A direction whose integers would pass 2^62 is kept.
Light integral_direction(const Light& light) {
  if (!light.is_sun()) return light;
  mpq_class q[3];
  mpz_class den = 1, g = 0;
  for (int k = 0; k < 3; ++k) {
    q[k] = CGAL::exact(light.direction.cartesian(k));
    mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), q[k].get_den_mpz_t());
  }
  mpz_class n[3];
  for (int k = 0; k < 3; ++k) {
    n[k] = q[k].get_num() * (den / q[k].get_den());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), n[k].get_mpz_t());
  }
  if (g == 0) return light;  // zero (rejected where lights are made)
  Light l = light;
  FT c[3];
  for (int k = 0; k < 3; ++k) {
    n[k] /= g;
    if (mpz_sizeinbase(n[k].get_mpz_t(), 2) > 62) return light;
    c[k] = FT(mpq_class(n[k]));
  }
  l.direction = Vector3(c[0], c[1], c[2]);
  return l;
}

}  // namespace

OcclusionMap compute_shadows(const Scene& scene, int light_index, const OcclusionOptions& opt) {
  OcclusionMap map = compute_occlusion(scene, scene.lights.at(static_cast<std::size_t>(light_index)), opt);
  map.light = light_index;
  return map;
}

OcclusionMap compute_occlusion(const Scene& scene, const Light& given, const OcclusionOptions& opt) {
  const auto t0 = Clock::now();
  const Light light = integral_direction(given);
  OcclusionMap map;
  map.light = -1;
  map.faces.resize(scene.faces.size());
  std::vector<CGAL::Sign> sgn;
  const std::vector<int> receivers = detail::classify_faces(scene, light, opt, map, sgn);
  map.stats.receivers = static_cast<long long>(receivers.size());
  const detail::OccluderUnits units = detail::occluder_units(scene, light, opt, sgn);
  const auto tb = Clock::now();
  const auto cand = detail::broad_phase(scene, light, opt, receivers, units, map.stats);
  map.stats.seconds_broad = since(tb);
  const auto te = Clock::now();
  occlude_receivers(PassInputs{scene, light, opt, sgn, units}, receivers, cand, map);
  map.stats.seconds_exact = since(te);
  map.stats.seconds_total = since(t0);
  return map;
}

std::vector<OcclusionMap> compute_all_shadows(const Scene& scene, const OcclusionOptions& opt) {
  std::vector<OcclusionMap> maps;
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    maps.push_back(compute_shadows(scene, static_cast<int>(l), opt));
  return maps;
}

}  // namespace sciagraph
