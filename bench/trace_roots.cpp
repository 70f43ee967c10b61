// Root finding per ray (trace/roots.h) for the degrees the ray tracer meets: 2 (a sphere), 4 (a
// torus), 8 (the product of two tori's ray polynomials). Rays from random origins 6 units out
// toward random points near the surface (fixed seed; about half hit). Prints, per degree, the time
// per ray of smallest_root and real_roots on the precomputed polynomials, of the whole
// SurfaceSet::intersect (clip + expansion + smallest root) for degrees 2 and 4, and the mean
// counters (Sturm evaluations, bisections, Newton steps) per ray.
//
//   bench_trace_roots [rays]      (default 200000)
#include "sciagraph/trace/roots.h"
#include "sciagraph/trace/surfaces.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::trace;

namespace {

AlgebraicSurface sphere() {
  AlgebraicSurface s;
  s.terms = {{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {0, 0, 0, -1}};
  s.bound = AlgebraicSurface::Bound::Sphere;
  s.radius = 1.0;
  return s;
}

/// (x² + y² + z² + R² − r²)² − 4R²(x² + y²) expanded.
AlgebraicSurface torus(double R, double r) {
  const double A = R * R - r * r;
  AlgebraicSurface s;
  s.terms = {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {2, 2, 0, 2}, {0, 2, 2, 2}, {2, 0, 2, 2},
             {2, 0, 0, 2 * A - 4 * R * R}, {0, 2, 0, 2 * A - 4 * R * R}, {0, 0, 2, 2 * A}, {0, 0, 0, A * A}};
  s.bound = AlgebraicSurface::Bound::Box;
  s.box_lo = {-R - r, -R - r, -r};
  s.box_hi = {R + r, R + r, r};
  return s;
}

struct Ray {
  Vec3 o, d;
};

std::vector<Ray> rays(int n, double extent, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Ray> out;
  for (int k = 0; k < n; ++k) {
    Vec3 dir(u(rng), u(rng), u(rng));
    while (dir.squaredNorm() < 1e-3) dir = Vec3(u(rng), u(rng), u(rng));
    const Vec3 o = 6 * extent * dir.normalized();
    const Vec3 target = extent * Vec3(u(rng), u(rng), 0.4 * u(rng));
    out.push_back({o, target - o});
  }
  return out;
}

Poly multiply(const Poly& a, const Poly& b) {
  Poly p;
  p.degree = a.degree + b.degree;
  for (int i = 0; i <= a.degree; ++i)
    for (int j = 0; j <= b.degree; ++j) p.c[static_cast<std::size_t>(i + j)] += a.c[static_cast<std::size_t>(i)] * b.c[static_cast<std::size_t>(j)];
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void report(const char* what, const std::vector<Poly>& polys, double t1) {
  RootStats st;
  volatile double sink = 0;
  int hits = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (const Poly& p : polys) {
    double t = 0;
    if (smallest_root(p, 0, t1, t, &st)) {
      ++hits;
      sink = sink + t;
    }
  }
  const double s_small = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  std::size_t roots = 0;
  for (const Poly& p : polys) roots += real_roots(p, 0, t1).size();
  const double s_all = seconds_since(t0);
  const double n = static_cast<double>(polys.size());
  std::printf("%-28s smallest_root %7.0f ns/ray   real_roots %7.0f ns/ray   hits %5.1f %%  roots/ray %.2f   "
              "per ray: %.1f Sturm evaluations, %.1f bisections, %.1f Newton steps\n",
              what, 1e9 * s_small / n, 1e9 * s_all / n, 100.0 * hits / n, static_cast<double>(roots) / n,
              st.sturm_evaluations / n, st.bisections / n, st.newton_steps / n);
}

void report_intersect(const char* what, const SurfaceSet& set, const std::vector<Ray>& rs) {
  volatile double sink = 0;
  int hits = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Ray& r : rs) {
    double t = 0;
    if (set.intersect(0, r.o, r.d, 0, 100, false, t)) {
      ++hits;
      sink = sink + t;
    }
  }
  const double s = seconds_since(t0);
  std::printf("%-28s intersect     %7.0f ns/ray   hits %5.1f %%\n", what, 1e9 * s / rs.size(),
              100.0 * hits / rs.size());
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 200000;
  const std::array<double, 6> scene_box{-10, -10, -10, 10, 10, 10};

  const AlgebraicSurface s2 = sphere(), s4 = torus(2, 0.5);
  const std::vector<Ray> r2 = rays(n, 1.2, 1), r4 = rays(n, 2.6, 2);
  std::vector<Poly> p2, p4, p8;
  for (const Ray& r : r2) p2.push_back(ray_polynomial(s2, r.o, r.d));
  for (const Ray& r : r4) p4.push_back(ray_polynomial(s4, r.o, r.d));
  // Degree 8: the ray polynomials of two interlocked tori multiplied (the surface Q1·Q2 = 0); the
  // second is the first moved by 1.5 along x and turned (y ↔ z), applied to the ray instead.
  const AlgebraicSurface& t1 = s4;
  for (const Ray& r : r4) {
    const Vec3 shifted = r.o - Vec3(1.5, 0, 0);
    const Vec3 turned(shifted.x(), shifted.z(), shifted.y()), turned_d(r.d.x(), r.d.z(), r.d.y());
    p8.push_back(multiply(ray_polynomial(t1, r.o, r.d), ray_polynomial(t1, turned, turned_d)));
  }
  std::printf("bench_trace_roots: %d rays per degree, interval (0, 2]: d reaches the target point at t = 1\n", n);
  report("degree 2 (sphere)", p2, 2.0);
  report("degree 4 (torus)", p4, 2.0);
  report("degree 8 (two tori)", p8, 2.0);
  report_intersect("degree 2 (sphere)", SurfaceSet({s2}, scene_box), r2);
  report_intersect("degree 4 (torus)", SurfaceSet({s4}, scene_box), r4);
  return 0;
}
