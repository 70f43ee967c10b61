// Rays per second of the ray tracer's acceleration structures (trace/accel.h): closest hits of
// primary rays (coherent: the perspective preset's pixel centres, row by row, shade/pixel_camera.h)
// and random rays (incoherent: origins in and around the scene's box, half aimed into it), on the
// bundled scenes and a generated city of boxes, for each kind on 1 and 2 threads (chunks of 256
// rays handed out dynamically). Embree also in its batch modes: rtcIntersect1 per ray
// (closest), packets of 4 / 8 / 16, streams of 64 and the default choice (closest_n). None and Spheres get fewer rays
// on large scenes (a rate, not a total). No assertions.
// Usage: trace_rays [--boxes N] [--size WxH] [--random N] [--repeat K] [--kind K ...]
//                   [--scenes DIR | --no-scenes]
#include "trace/accel_detail.h"

#include "sciagraph/core/generate.h"
#include "sciagraph/io/scene_json.h"
#include "sciagraph/shade/pixel_camera.h"
#include "sciagraph/trace/accel.h"
#include "sciagraph/view/camera.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::trace;

namespace {

std::vector<RayQuery> primary_rays(const Scene& s, int w, int h) {
  const Camera cam = make_camera(camera_preset("perspective", s, w, h), &s);
  const shade::PixelCamera pc(cam, 1);
  std::vector<RayQuery> rays;
  rays.reserve(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      RayQuery q;
      pc.ray(i + 0.5, j + 0.5, q.o, q.d);
      rays.push_back(q);
    }
  return rays;
}

// Every k-th ray (k ≥ 1) so that at most `budget` remain, in order (coherence kept).
std::vector<RayQuery> thin(const std::vector<RayQuery>& rays, std::size_t budget) {
  if (rays.size() <= budget) return rays;
  std::size_t k = (rays.size() + budget - 1) / budget;
  k += k % 2 == 0;  // odd: the random set alternates aimed and free rays
  std::vector<RayQuery> out;
  for (std::size_t i = 0; i < rays.size(); i += k) out.push_back(rays[i]);
  return out;
}

// batch −2: closest per ray; else closest_n. The threads take chunks of 256 rays (the tracer's
// row chunks) from a shared counter: contiguous halves would give one thread the sky (misses,
// cheap) and the other the city.
double run(const Accel& a, const std::vector<RayQuery>& rays, int threads, int batch, long long& hits) {
  std::vector<long long> h(static_cast<std::size_t>(threads), 0);
  std::atomic<std::size_t> next{0};
  const std::size_t n = rays.size(), chunk = 256;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      long long c = 0;
      Hit out[chunk];
      for (std::size_t i; (i = next.fetch_add(chunk)) < n;) {
        const int m = static_cast<int>(std::min(chunk, n - i));
        if (batch == -2) {
          for (int k = 0; k < m; ++k) c += a.closest(rays[i + static_cast<std::size_t>(k)]).hit();
        } else {
          a.closest_n(&rays[i], out, m);
          for (int k = 0; k < m; ++k) c += out[k].hit();
        }
      }
      h[static_cast<std::size_t>(t)] = c;
    });
  for (auto& th : pool) th.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  hits = 0;
  for (long long c : h) hits += c;
  return s;
}

struct Options {
  int w = 1000, h = 750, nrandom = 500000, repeat = 2;
  std::vector<AccelKind> kinds = {AccelKind::None, AccelKind::Spheres, AccelKind::Bvh, AccelKind::Embree};
};

void bench_scene(const std::string& name, const Scene& s, const Options& opt) {
  const int w = opt.w, hgt = opt.h, nrandom = opt.nrandom;
  const TraceGeometry g = make_geometry(s, nullptr);
  if (g.triangles.empty()) return;
  const std::vector<RayQuery> primary = primary_rays(s, w, hgt);
  const std::vector<RayQuery> random = detail::random_rays(g.box, nrandom, 1);
  for (AccelKind k : opt.kinds) {
    if (k == AccelKind::Embree && !embree_available()) continue;
    auto a = make_accel(k, g);
    // About 2e9 triangle tests at most for None, 2e8 for Spheres' culled loop.
    const double work = static_cast<double>(g.triangles.size());
    const std::size_t budget = k == AccelKind::None      ? static_cast<std::size_t>(std::max(2000.0, 2e8 / work))
                               : k == AccelKind::Spheres ? static_cast<std::size_t>(std::max(20000.0, 4e8 / work))
                                                         : primary.size();
    struct Mode { const char* name; int batch; };
    std::vector<Mode> modes = {{"closest", -2}};
    if (k == AccelKind::Embree) modes = {{"rtcIntersect1", -2}, {"packet4", 4}, {"packet8", 8}, {"packet16", 16}, {"stream64", 0}, {"closest_n", -1}};
    for (const char* set : {"primary", "random"}) {
      const std::vector<RayQuery> rays = thin(std::string(set) == "primary" ? primary : random, budget);
      for (const Mode& m : modes) {
        if (m.batch > -2) detail::set_embree_batch(*a, m.batch);
        for (int threads : {1, 2}) {
          long long hits = 0;
          double best = 1e300;
          for (int rep = 0; rep < opt.repeat; ++rep) best = std::min(best, run(*a, rays, threads, m.batch, hits));
          std::printf("%-18s %8zu %-8s %-8s %-14s %2d %9zu %8.3f %9.3f %6.1f%%  build %.3fs\n", name.c_str(),
                      g.triangles.size(), to_string(k), set, m.name, threads, rays.size(), best,
                      rays.size() / best / 1e6, 100.0 * hits / rays.size(), a->build_seconds);
          std::fflush(stdout);
        }
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int boxes = 1000;
  Options opt;
  std::string scenes = SCIAGRAPH_BENCH_DATA_DIR "/scenes";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--boxes" && i + 1 < argc) boxes = std::atoi(argv[++i]);
    else if (a == "--size" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &opt.w, &opt.h);
    else if (a == "--random" && i + 1 < argc) opt.nrandom = std::atoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc) opt.repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--kind" && i + 1 < argc) {
      if (opt.kinds.size() == 4) opt.kinds.clear();
      opt.kinds.push_back(parse_accel(argv[++i]));
    } else if (a == "--scenes" && i + 1 < argc) scenes = argv[++i];
    else if (a == "--no-scenes") scenes.clear();
    else {
      std::fprintf(stderr, "usage: trace_rays [--boxes N] [--size WxH] [--random N] [--repeat K] [--kind K ...] "
                           "[--scenes DIR | --no-scenes]\n");
      return 2;
    }
  }
  std::printf("%-18s %8s %-8s %-8s %-14s %2s %9s %8s %9s %7s\n", "scene", "tris", "kind", "rays", "mode", "th",
              "count", "seconds", "Mrays/s", "hits");
  if (boxes > 0) bench_scene("city" + std::to_string(boxes), generate_city(boxes, 1), opt);
  if (!scenes.empty()) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(scenes))
      if (e.path().extension() == ".json" && e.path().string().find(".expected.") == std::string::npos)
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& p : files) bench_scene(p.stem().string(), io::read_scene(p.string()).scene, opt);
  }
  return 0;
}
