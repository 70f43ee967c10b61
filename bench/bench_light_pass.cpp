// Light-pass benchmark: generated cities of N boxes (roof + 4 walls) on a ground quad, or of N
// realistic building sites (--realistic), one sun. Prints faces, candidate pairs, exact pairs and
// times for each configuration (threads: TBB in a -DSCIAGRAPH_THREADS=ON build; jobs: worker
// processes, with the CPU time spent encoding and decoding their results, and the CPU time of
// this process and of the workers; --evaluate: the seconds to evaluate every exact value of the
// map afterwards); no assertions.
// Usage: bench_light_pass [N ...] [--sun X,Y,Z] [--point X,Y,Z] [--repeat K] [--naive]
//                         [--jobs J1,J2,...] [--min-pairs P] [--realistic] [--evaluate]
#include "sciagraph/core/generate.h"
#include "sciagraph/light/occlusion.h"

#include <algorithm>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sciagraph;

// CPU seconds of this process (RUSAGE_SELF) or of its waited-for children (RUSAGE_CHILDREN: the
// light pass's workers). On a shared machine (and under the kernel's autogroup scheduling, which
// shares the cores between sessions, not processes) wall-clock speed-ups need idle neighbours;
// the CPU time of the busiest process is what the parallel pass would take on idle cores.
static double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Seconds to evaluate every exact value of the map (areas, then piece vertices), as summary.json
// does for the areas: lazy in one process, already exact where a worker computed it.
static double evaluate_exact(const OcclusionMap& m) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& f : m.faces) {
    for (const ExactArea* a : {&f.area, &f.exposed_area, &f.hidden_area}) {
      CGAL::exact(a->planar);
      CGAL::exact(a->scale_sq);
    }
    for (const auto* v : {&f.exposed, &f.hidden})
      for (const auto& p : *v) {
        for (const auto& q : p.outer_boundary().vertices()) CGAL::exact(q);
        for (auto h = p.holes_begin(); h != p.holes_end(); ++h)
          for (const auto& q : h->vertices()) CGAL::exact(q);
      }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int main(int argc, char** argv) {
  std::vector<int> sizes;
  Vec3d sun{0.4, -0.6, 0.7};
  bool point = false, naive = false;
  Vec3d lamp{};
  int repeat = 3;
  bool realistic = false;
  long long min_pairs = -1;
  bool evaluate = false;
  std::vector<int> jobs_list{1};
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if ((a == "--sun" || a == "--point") && i + 1 < argc) {
      Vec3d v{};
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &v[0], &v[1], &v[2]) != 3) {
        std::fprintf(stderr, "bench: %s wants X,Y,Z\n", a.c_str());
        return 2;
      }
      if (a == "--sun") sun = v; else { lamp = v; point = true; }
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--naive") {
      naive = true;
    } else if (a == "--min-pairs" && i + 1 < argc) {
      min_pairs = std::atoll(argv[++i]);
    } else if (a == "--evaluate") {
      evaluate = true;
    } else if (a == "--realistic") {
      realistic = true;
    } else if (a == "--jobs" && i + 1 < argc) {
      jobs_list.clear();
      for (const char* p = argv[++i]; *p;) {
        char* e = nullptr;
        jobs_list.push_back(static_cast<int>(std::strtol(p, &e, 10)));
        p = *e == ',' ? e + 1 : e;
        if (e == p && *p) break;
      }
    } else {
      sizes.push_back(std::atoi(a.c_str()));
    }
  }
  if (sizes.empty()) sizes = {1000, 4000, 10000};
  std::printf("%-7s %-8s %-9s %-5s %-10s %-9s %-9s %-9s %-9s %-9s %-9s %-9s %-9s %-9s %-9s\n",
              realistic ? "sites" : "boxes", "faces", "threads", "jobs", "mode", "cand", "exact", "broad_s",
              "exact_s", "total_s", "encode_s", "decode_s", "cpu_self", "cpu_kids", "eval_s");
  double grand = 0;
  for (int n : sizes) {
    const auto tg = std::chrono::steady_clock::now();
    Scene s;
    if (realistic) {
      RealisticCityOptions ro;
      ro.buildings = n;
      s = generate_realistic_city(ro);
    } else {
      s = generate_city(n, 1);
    }
    if (point) s.lights.push_back(point_light(lamp));
    else s.lights.push_back(sun_from_direction(sun));
    const double gen = std::chrono::duration<double>(std::chrono::steady_clock::now() - tg).count();
    std::fprintf(stderr, "bench: city of %d %s built in %.2f s\n", n, realistic ? "sites" : "boxes", gen);
#ifdef SCIAGRAPH_NO_THREADS
    const int pars = 1;  // no TBB in this build
#else
    const int pars = 2;
#endif
    for (int par = 0; par < pars; ++par) for (int jobs : jobs_list) {
      for (int mode = naive ? 0 : 1; mode < 2; ++mode) {
        OcclusionOptions opt;
        opt.parallel = par == 1;
        opt.jobs = jobs;
        if (min_pairs >= 0) opt.jobs_min_pairs = min_pairs;
        opt.convex_hulls = mode == 1;
        double best = 1e300;
        OcclusionStats st;
        double best_cpu = 0, best_kids = 0, best_eval = 0;
        for (int r = 0; r < repeat; ++r) {
          const double c0 = cpu_seconds(RUSAGE_SELF), k0 = cpu_seconds(RUSAGE_CHILDREN);
          OcclusionMap m = compute_shadows(s, 0, opt);
          const double cpu = cpu_seconds(RUSAGE_SELF) - c0, kids = cpu_seconds(RUSAGE_CHILDREN) - k0;
          const double ev = evaluate ? evaluate_exact(m) : 0;
          if (m.stats.seconds_total < best) {
            best = m.stats.seconds_total;
            st = m.stats;
            best_cpu = cpu;
            best_kids = kids;
            best_eval = ev;
          }
        }
        grand += best;
        std::printf("%-7d %-8zu %-9s %-5d %-10s %-9lld %-9lld %-9.3f %-9.3f %-9.3f %-9.3f %-9.3f %-9.3f %-9.3f "
                    "%-9.3f\n", n, s.faces.size(), par ? "tbb" : "1", st.jobs, mode ? "hulls" : "per-face",
                    st.candidate_pairs, st.exact_pairs, st.seconds_broad, st.seconds_exact, st.seconds_total,
                    st.seconds_encode, st.seconds_decode, best_cpu, best_kids, best_eval);
        std::fflush(stdout);
      }
    }
  }
  std::printf("bench_light_pass: %zu city sizes, best of %d runs each, %.2f s of light passes\n",
              sizes.size(), repeat, grand);
  return 0;
}
