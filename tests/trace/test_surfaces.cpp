// Rays against algebraic surfaces (trace/surfaces.h): sphere, torus and Steiner's Roman surface,
// their terms written out here by hand (not core/algebraic.cpp's presets), hits against roots
// derived by hand from the geometry, grazing rays, secondary rays, normals, bad input.
//
// Tolerances. The ray polynomial's coefficients are sums of products Σ c_ijk C·o^a·d^b; each is
// off by at most γ Σ |c_ijk| C |o|^a |d|^b, γ = 32ε (a product of ≤ 8 + 3 factors and a sum of ≤ 45
// terms per coefficient, with room), i.e. by γ times the coefficient of the same expansion with
// every c, o, d replaced by its absolute value (`abs_polynomial`). At a root t that perturbs p by
// δ = γ·|p|(|t|) (plus Horner's rounding, smaller), so a simple root moves by ≤ δ / |p'(t)| and a
// double one by ≤ √(δ / |p''(t)/2|); the tests allow twice that. The analytic values themselves
// (square roots of a few terms) are good to a few ulps, far inside.
#include "sciagraph/core/error.h"
#include "sciagraph/trace/surfaces.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::trace;
using Term = AlgebraicSurface::Term;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kR = 2, kr = 0.5;  // the torus: tube radius kr around the circle of radius kR

/// |p − c|² − r² = x² + y² + z² − 2c·p + |c|² − r².
AlgebraicSurface sphere(const Vec3& c, double r) {
  AlgebraicSurface s;
  s.name = "sphere";
  s.kind = "sphere";
  s.terms = {{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {1, 0, 0, -2 * c.x()}, {0, 1, 0, -2 * c.y()},
             {0, 0, 1, -2 * c.z()}, {0, 0, 0, c.squaredNorm() - r * r}};
  s.bound = AlgebraicSurface::Bound::Sphere;
  s.centre = {c.x(), c.y(), c.z()};
  s.radius = 1.25 * r;
  return s;
}

/// (x² + y² + z² + R² − r²)² − 4R²(x² + y²), with S = x² + y² + z², A = R² − r²:
/// S² + 2AS + A² − 4R²(x² + y²), S² = x⁴ + y⁴ + z⁴ + 2x²y² + 2y²z² + 2z²x².
AlgebraicSurface torus() {
  const double A = kR * kR - kr * kr;
  AlgebraicSurface s;
  s.name = "torus";
  s.kind = "torus";
  s.terms = {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {2, 2, 0, 2}, {0, 2, 2, 2}, {2, 0, 2, 2},
             {2, 0, 0, 2 * A - 4 * kR * kR}, {0, 2, 0, 2 * A - 4 * kR * kR}, {0, 0, 2, 2 * A}, {0, 0, 0, A * A}};
  s.bound = AlgebraicSurface::Bound::Box;
  s.box_lo = {-(kR + kr), -(kR + kr), -kr};
  s.box_hi = {kR + kr, kR + kr, kr};
  return s;
}

/// Steiner's Roman surface x²y² + y²z² + z²x² − xyz (scale 1: |x|, |y|, |z| ≤ 1/2 on it).
AlgebraicSurface steiner() {
  AlgebraicSurface s;
  s.name = "steiner";
  s.kind = "steiner";
  s.terms = {{2, 2, 0, 1}, {0, 2, 2, 1}, {2, 0, 2, 1}, {1, 1, 1, -1}};
  s.bound = AlgebraicSurface::Bound::Box;
  s.box_lo = {-0.5, -0.5, -0.5};
  s.box_hi = {0.5, 0.5, 0.5};
  return s;
}

const std::array<double, 6> kSceneBox{-10, -10, -10, 10, 10, 10};

AlgebraicSurface absolute(const AlgebraicSurface& s) {
  AlgebraicSurface a = s;
  for (auto& t : a.terms) t.c = std::fabs(t.c);
  return a;
}

double p2(const Poly& p, double t) {
  double v = 0;
  for (int i = p.degree; i >= 2; --i) v = v * t + i * (i - 1) * p.c[i];
  return v;
}

/// δ(t) of the header comment.
double perturbation(const AlgebraicSurface& s, const Vec3& o, const Vec3& d, double t) {
  return 32 * kEps * ray_polynomial(absolute(s), o.cwiseAbs(), d.cwiseAbs())(std::fabs(t));
}
double simple_tol(const AlgebraicSurface& s, const Vec3& o, const Vec3& d, double t) {
  return 2 * perturbation(s, o, d, t) / std::fabs(ray_polynomial(s, o, d).derivative(t)) + 4 * kEps * std::fabs(t);
}
double double_tol(const AlgebraicSurface& s, const Vec3& o, const Vec3& d, double t) {
  return 2 * std::sqrt(perturbation(s, o, d, t) / std::fabs(p2(ray_polynomial(s, o, d), t) / 2));
}

/// All roots of the ray polynomial in (t0, t1].
std::vector<double> roots(const AlgebraicSurface& s, const Vec3& o, const Vec3& d, double t0, double t1) {
  return real_roots(ray_polynomial(s, o, d), t0, t1);
}

/// The torus's analytic unit normal at p: (p − R ρ̂) / r.
Vec3 torus_normal(const Vec3& p) {
  const Vec3 rho = Vec3(p.x(), p.y(), 0).normalized();
  return (p - kR * rho).normalized();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(trace_surfaces)

// The substitution expands exactly: on dyadic data every coefficient is exact, so == holds.
BOOST_AUTO_TEST_CASE(ray_polynomial_expansion) {
  // Sphere |p|² − 4 on o = (−3, 0.5, 0), d = (1, 0.5, 0.25): |d|² t² + 2 o·d t + |o|² − 4.
  const Poly p = ray_polynomial(sphere(Vec3(0, 0, 0), 2), Vec3(-3, 0.5, 0), Vec3(1, 0.5, 0.25));
  BOOST_TEST(p.degree == 2);
  BOOST_TEST(p.c[2] == 1.3125);
  BOOST_TEST(p.c[1] == 2 * (-3 + 0.25));
  BOOST_TEST(p.c[0] == 9.25 - 4);
  // Torus on the x axis from x = −5: Q(t − 5, 0, 0) = ((t − 5)² + A)² − 4R²(t − 5)², A = 3.75:
  // roots at x = ±(R ± r); its leading coefficient is 1, its constant (25 + 3.75)² − 16·25.
  const Poly q = ray_polynomial(torus(), Vec3(-5, 0, 0), Vec3(1, 0, 0));
  BOOST_TEST(q.degree == 4);
  BOOST_TEST(q.c[4] == 1);
  BOOST_TEST(q.c[0] == 28.75 * 28.75 - 400);
  BOOST_TEST(evaluate(torus(), Vec3(2.5, 0, 0)) == 0);
  BOOST_TEST(evaluate(torus(), Vec3(2, 0, 0)) < 0);  // inside the tube
  const Vec3 g = gradient(torus(), Vec3(2.5, 0, 0));  // 4(S + A)x − 8R²x at x = 2.5: 100 − 80
  BOOST_TEST(g.x() == 20);
  BOOST_TEST(g.y() == 0);
  BOOST_TEST(g.z() == 0);
}

// Random rays (fixed seed, |d| ≠ 1) against the sphere: hit or miss as the analytic quadratic's
// discriminant says, at its smaller positive root; the normal is (p − c)/r.
BOOST_AUTO_TEST_CASE(sphere_vs_quadratic) {
  const Vec3 c(1, 2, 3);
  const double r = 2;
  const SurfaceSet set({sphere(c, r)}, kSceneBox);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0, misses = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 o = c + 8 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 d = (0.5 + 3 * (u(rng) + 1)) * (c + 3 * Vec3(u(rng), u(rng), u(rng)) - o).normalized();
    const double a = d.squaredNorm(), b = 2 * d.dot(o - c), cc = (o - c).squaredNorm() - r * r;
    const double disc = b * b - 4 * a * cc;
    if (std::fabs(disc) < 1e-6 * b * b || cc < 0) continue;  // near-tangent rays: the grazing tests
    double t = 0;
    const bool hit = set.intersect(0, o, d, 0, 1e9, false, t);
    BOOST_TEST(hit == (disc > 0 && b < 0));
    if (!hit || disc <= 0) {
      ++misses;
      continue;
    }
    ++hits;
    const double q = -0.5 * (b - std::sqrt(disc));  // b < 0: no cancellation
    const double t1 = std::min(q / a, cc / q);
    BOOST_TEST(std::fabs(t - t1) <= simple_tol(set.surface(0), o, d, t1), "ray " << k << ": " << t << " vs " << t1);
    const Vec3 p = o + t * d;
    BOOST_TEST((set.normal(0, p) - (p - c) / r).norm() <= 1e-13);
    // The secondary ray on through the sphere finds the far root, not t ≈ 0; back out finds nothing.
    const double t2 = std::max(q / a, cc / q);
    double s = 0;
    BOOST_TEST_REQUIRE(set.intersect(0, p, d, 0, 1e9, true, s));
    BOOST_TEST(std::fabs(s - (t2 - t)) <= simple_tol(set.surface(0), o, d, t2) + simple_tol(set.surface(0), o, d, t1));
    BOOST_TEST(!set.intersect(0, p, -d, 0, 1e9, true, s));
  }
  BOOST_TEST(hits > 100);
  BOOST_TEST(misses > 50);
}

// Bounds: Bound::None is clipped to the scene box (the near half of the sphere cut away: the far
// root is the hit), and tmax cuts the ray.
BOOST_AUTO_TEST_CASE(bounds_and_interval) {
  AlgebraicSurface s = sphere(Vec3(0, 0, 0), 1);
  s.bound = AlgebraicSurface::Bound::None;
  const SurfaceSet set({s, torus()}, {-5, -5, -5, 0, 5, 5});
  BOOST_TEST((set.box(0) == std::array<double, 6>{-5, -5, -5, 0, 5, 5}));
  BOOST_TEST((set.box(1) == std::array<double, 6>{-2.5, -2.5, -0.5, 2.5, 2.5, 0.5}));
  BOOST_TEST(set.sphere_centre(1) == Vec3(0, 0, 0));
  BOOST_TEST(set.sphere_radius(1) == std::sqrt(2.5 * 2.5 * 2 + 0.25));
  double t = 0;
  BOOST_TEST_REQUIRE(set.intersect(0, Vec3(5, 0, 0), Vec3(-1, 0, 0), 0, 100, false, t));
  BOOST_TEST(std::fabs(t - 6) <= 6 * 4 * kEps);  // x = −1; x = +1 (t = 4) is outside the box
  BOOST_TEST(!set.intersect(0, Vec3(5, 0, 0), Vec3(-1, 0, 0), 0, 5.5, false, t));
  BOOST_TEST_REQUIRE(set.intersect(0, Vec3(5, 0, 0), Vec3(-1, 0, 0), 0, 6, false, t));  // (tmin, tmax]
  BOOST_TEST(std::fabs(t - 6) <= 6 * 4 * kEps);
  BOOST_TEST(!set.intersect(0, Vec3(5, 0, 0), Vec3(-1, 0, 0), 6, 100, false, t));
}

// A root exactly at the bound's entry: the unit sphere cut by the box face x = 0.6 at the circle
// through P = (0.6, 0.8, 0); rays entering the box through P (random directions) hit there — the
// slab test's rounding of the entry must not cut the root off.
BOOST_AUTO_TEST_CASE(root_at_bound_entry) {
  AlgebraicSurface s = sphere(Vec3(0, 0, 0), 1);
  s.bound = AlgebraicSurface::Bound::Box;
  s.box_lo = {-1, -1, -1};
  s.box_hi = {0.6, 1, 1};
  const SurfaceSet set({s}, kSceneBox);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 P(0.6, 0.8, 0);
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec3 d = Vec3(-1, 0.6 * u(rng), 0.6 * u(rng)) * (1 + u(rng) + 1);
    if (d.dot(P) >= 0) continue;  // must enter the sphere at P
    const Vec3 o = P - 3 * d;
    double t = 0;
    const bool hit = set.intersect(0, o, d, 0, 100, false, t);
    BOOST_TEST(hit, "ray " << k);
    if (!hit) continue;
    ++hits;
    BOOST_TEST(std::fabs(t - 3) <= simple_tol(s, o, d, 3) + 1e-14);
  }
  BOOST_TEST(hits > 100);
}

// The torus seen along its axis: the ray passes through the hole (Q = (z² + A)² > 0 on the axis).
BOOST_AUTO_TEST_CASE(torus_hole_misses) {
  const SurfaceSet set({torus()}, kSceneBox);
  double t = 0;
  BOOST_TEST(!set.intersect(0, Vec3(0, 0, -5), Vec3(0, 0, 1), 0, 100, false, t));
  BOOST_TEST(roots(torus(), Vec3(0, 0, -5), Vec3(0, 0, 1), 0, 100).empty());
  // Oblique through the hole: at |z| ≤ r the ray is within 0.45 of the axis, inside ρ < R − r.
  BOOST_TEST(!set.intersect(0, Vec3(0.3, -0.2, -5), Vec3(-0.05, 0.02, 1), 0, 100, false, t));
  // But through the tube's inner wall: the same from further out hits.
  BOOST_TEST(set.intersect(0, Vec3(1.7, 0, -5), Vec3(0, 0, 1), 0, 100, false, t));
}

// A ray through both sides of the tube in the plane z = h: the cross-section there is the annulus
// R − w ≤ ρ ≤ R + w, w = √(r² − h²); the line y = y0 meets its circles at x = ±√(ρ² − y0²), four
// roots. In directions θ about the axis (rotational symmetry: the same t), |d| = 2.
BOOST_AUTO_TEST_CASE(torus_four_hits) {
  const SurfaceSet set({torus()}, kSceneBox);
  for (double h : {0.0, 0.3}) {
    for (double theta : {0.0, 0.6, 2.2}) {
      const double y0 = 0.7, w = std::sqrt(kr * kr - h * h);
      const Vec3 e(std::cos(theta), std::sin(theta), 0), n(-std::sin(theta), std::cos(theta), 0);
      const Vec3 o = -5 * e + y0 * n + Vec3(0, 0, h), d = 2 * e;
      std::vector<double> expected;
      for (double x : {-std::sqrt((kR + w) * (kR + w) - y0 * y0), -std::sqrt((kR - w) * (kR - w) - y0 * y0),
                       std::sqrt((kR - w) * (kR - w) - y0 * y0), std::sqrt((kR + w) * (kR + w) - y0 * y0)})
        expected.push_back((x + 5) / 2);
      const std::vector<double> got = roots(torus(), o, d, 0, 10);
      BOOST_TEST_REQUIRE(got.size() == 4u, "h " << h << ", θ " << theta);
      double tmin = 0;
      for (int i = 0; i < 4; ++i) {
        const double tol = simple_tol(torus(), o, d, expected[i]);
        BOOST_TEST(std::fabs(got[i] - expected[i]) <= tol);
        double t = 0;  // the hits one after another: each the smallest in (previous, 100]
        BOOST_TEST_REQUIRE(set.intersect(0, o, d, tmin, 100, false, t));
        BOOST_TEST(std::fabs(t - expected[i]) <= tol);
        const Vec3 p = o + t * d;
        BOOST_TEST((set.normal(0, p) - torus_normal(p)).norm() <= 1e-12);
        tmin = t;
      }
      double t = 0;
      BOOST_TEST(!set.intersect(0, o, d, tmin, 100, false, t));
    }
  }
}

// Grazing rays: tangent to the outer equator (ρ = R + r, z = 0) and to the top circle (ρ = R,
// z = r, on the bound's top face) — double roots; in axis directions (dyadic, exact coefficients)
// and turned by φ = 0.7 (rounded coefficients: the double root is noise-level). A ray 1e-6 above
// the top circle misses, one 1e-6 below hits (two roots 2·√(1e-6·…) apart).
BOOST_AUTO_TEST_CASE(torus_grazing) {
  const SurfaceSet set({torus()}, kSceneBox);
  for (double phi : {0.0, 0.7, 2.9}) {
    const Vec3 radial(std::cos(phi), std::sin(phi), 0), tangent(-std::sin(phi), std::cos(phi), 0);
    for (const Vec3& point : {Vec3((kR + kr) * radial), Vec3(kR * radial + Vec3(0, 0, kr))}) {
      const Vec3 o = point - 4 * tangent, d = 1.7 * tangent;
      const double expected = 4 / 1.7;
      double t = 0;
      BOOST_TEST_REQUIRE(set.intersect(0, o, d, 0, 100, false, t), "φ " << phi << " at " << point.transpose());
      BOOST_TEST(std::fabs(t - expected) <= double_tol(torus(), o, d, expected));
      BOOST_TEST(roots(torus(), o, d, 0, 100).size() == 1u);  // once, not twice
    }
    // The top circle's tangent line in the plane z = r, from x = −5 along +x at φ = 0 touches the
    // circle ρ = R twice, at x = ±R: two double roots.
    if (phi == 0) {
      const std::vector<double> two = roots(torus(), Vec3(-5, 0, kr), Vec3(1, 0, 0), 0, 100);
      BOOST_TEST_REQUIRE(two.size() == 2u);
      BOOST_TEST(std::fabs(two[0] - 3) <= double_tol(torus(), Vec3(-5, 0, kr), Vec3(1, 0, 0), 3));
      BOOST_TEST(std::fabs(two[1] - 7) <= double_tol(torus(), Vec3(-5, 0, kr), Vec3(1, 0, 0), 7));
    }
    double t = 0;
    const Vec3 above = kR * radial + Vec3(0, 0, kr + 1e-6) - 4 * tangent, below = above - Vec3(0, 0, 2e-6);
    AlgebraicSurface unbounded = torus();
    unbounded.bound = AlgebraicSurface::Bound::None;  // the box's top face would clip "above"
    const SurfaceSet loose({unbounded}, kSceneBox);
    BOOST_TEST(!loose.intersect(0, above, tangent, 0, 100, false, t));
    BOOST_TEST(loose.intersect(0, below, tangent, 0, 100, false, t));
    BOOST_TEST(roots(torus(), below, tangent, 0, 100).size() == 2u);
  }
}

// Secondary rays from a hit on the torus: on along the ray they find the tube's next wall (not
// t ≈ 0), back out of the outer wall they find nothing.
BOOST_AUTO_TEST_CASE(torus_secondary_rays) {
  const SurfaceSet set({torus()}, kSceneBox);
  for (double theta : {0.0, 0.6}) {
    const Vec3 e(std::cos(theta), std::sin(theta), 0);
    const Vec3 o = -5 * e + Vec3(0, 0, 0.2), d = e;
    const double w = std::sqrt(kr * kr - 0.04);
    double t = 0, s = 0;
    BOOST_TEST_REQUIRE(set.intersect(0, o, d, 0, 100, false, t));
    BOOST_TEST(std::fabs(t - (5 - kR - w)) <= simple_tol(torus(), o, d, 5 - kR - w));
    const Vec3 p = o + t * d;
    BOOST_TEST_REQUIRE(set.intersect(0, p, d, 0, 100, true, s));
    BOOST_TEST(std::fabs(s - 2 * w) <= 2 * simple_tol(torus(), o, d, 5 - kR + w));
    BOOST_TEST(!set.intersect(0, p, -d, 0, 100, true, s));
    // Reflected off the outer wall (n = the analytic normal): leaves the torus for good.
    const Vec3 n = torus_normal(p), r = d - 2 * d.dot(n) * n;
    BOOST_TEST(!set.intersect(0, p, r, 0, 100, true, s));
  }
}

// Steiner's surface: in the plane y = z = a it is a²(2x² − x + a²) = 0 (x = (1 ± √(1 − 8a²))/4);
// on the lines x = x0 + t, y = y0 + t, z = c: with u = xy and D = (x0 − y0)², Q = u² + (2c² − c)u
// + c²D, so u = ((c − 2c²) ± √((2c² − c)² − 4c²D))/2 and t² + (x0 + y0)t + x0y0 − u = 0: four roots.
// The surface contains the axes: across the z axis (x = 0: Q = y²z²) the ray touches, a double
// root; along the x axis Q ≡ 0, the zero polynomial: no isolated hit.
BOOST_AUTO_TEST_CASE(steiner_hits) {
  const SurfaceSet set({steiner()}, kSceneBox);
  double t = 0;
  {
    const double a = 0.25, s = std::sqrt(1 - 8 * a * a);
    const Vec3 o(-1, a, a), d(1, 0, 0);
    const double t1 = (1 - s) / 4 + 1, t2 = (1 + s) / 4 + 1;
    const std::vector<double> got = roots(steiner(), o, d, 0, 10);
    BOOST_TEST_REQUIRE(got.size() == 2u);
    BOOST_TEST(std::fabs(got[0] - t1) <= simple_tol(steiner(), o, d, t1));
    BOOST_TEST(std::fabs(got[1] - t2) <= simple_tol(steiner(), o, d, t2));
    BOOST_TEST_REQUIRE(set.intersect(0, o, d, 0, 10, false, t));
    BOOST_TEST(std::fabs(t - t1) <= simple_tol(steiner(), o, d, t1));
  }
  {
    const double c = 0.2, x0 = -1, y0 = -0.9, D = (x0 - y0) * (x0 - y0);
    const double bu = 2 * c * c - c, su = std::sqrt(bu * bu - 4 * c * c * D);
    std::vector<double> expected;
    for (double uu : {(-bu + su) / 2, (-bu - su) / 2}) {
      const double st = std::sqrt((x0 + y0) * (x0 + y0) - 4 * (x0 * y0 - uu));
      expected.push_back((-(x0 + y0) - st) / 2);
      expected.push_back((-(x0 + y0) + st) / 2);
    }
    std::sort(expected.begin(), expected.end());
    const Vec3 o(x0, y0, c), d(1, 1, 0);
    const Poly p = ray_polynomial(steiner(), o, d);
    BOOST_TEST(p.degree == 4);
    const std::vector<double> got = real_roots(p, 0, 10);
    BOOST_TEST_REQUIRE(got.size() == 4u);
    for (int i = 0; i < 4; ++i) BOOST_TEST(std::fabs(got[i] - expected[i]) <= simple_tol(steiner(), o, d, expected[i]));
    BOOST_TEST_REQUIRE(set.intersect(0, o, d, 0, 10, false, t));
    BOOST_TEST(std::fabs(t - expected[0]) <= simple_tol(steiner(), o, d, expected[0]));
    // The normal: ∇Q = (2xy² + 2xz² − yz, 2yx² + 2yz² − xz, 2zy² + 2zx² − xy), normalized.
    const Vec3 q = o + t * d;
    const Vec3 g(2 * q.x() * (q.y() * q.y() + q.z() * q.z()) - q.y() * q.z(),
                 2 * q.y() * (q.x() * q.x() + q.z() * q.z()) - q.x() * q.z(),
                 2 * q.z() * (q.x() * q.x() + q.y() * q.y()) - q.x() * q.y());
    BOOST_TEST((set.normal(0, q) - g.normalized()).norm() <= 1e-12);
  }
  {
    const Vec3 o(0, -1, 0.2), d(0, 1, 0);  // Q = 0.04 (t − 1)²
    BOOST_TEST_REQUIRE(set.intersect(0, o, d, 0, 10, false, t));
    BOOST_TEST(std::fabs(t - 1) <= double_tol(steiner(), o, d, 1));
  }
  BOOST_TEST(ray_polynomial(steiner(), Vec3(-1, 0, 0), Vec3(1, 0, 0)).c == (std::array<double, kMaxDegree + 1>{}));
  BOOST_TEST(!set.intersect(0, Vec3(-1, 0, 0), Vec3(1, 0, 0), 0, 10, false, t));
}

// A far origin (1e4 away, |d| = 1e-3): the hit is as good as from nearby, since the origin is moved
// to the bound's entry before the expansion (from the far origin itself the torus's coefficients
// would cancel ~(1e4)^4 into values of ~1: no digits left).
BOOST_AUTO_TEST_CASE(far_origin) {
  const SurfaceSet set({torus()}, kSceneBox);
  const Vec3 e = Vec3(1, 0.3, 0.05).normalized();
  const Vec3 target(2.5, 0, 0);  // on the outer equator; the ray enters there (|z| small)
  const Vec3 o = target - 1e4 * e, d = 1e-3 * e;
  double t = 0;
  BOOST_TEST_REQUIRE(set.intersect(0, o, d, 0, 1e12, false, t));
  const Vec3 p = o + t * d;
  // p = o + t·d carries |o|·ε·√3 ≈ 4e-12 of rounding per point, |∇Q| ≤ 100 on the torus: 4e-10.
  BOOST_TEST(std::fabs(evaluate(torus(), p)) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(bad_input) {
  AlgebraicSurface s = sphere(Vec3(0, 0, 0), 1);
  s.where = "surfaces[3]";
  s.terms.push_back({5, 4, 0, 1});
  BOOST_CHECK_THROW(SurfaceSet({s}, kSceneBox), InputError);
  s = sphere(Vec3(0, 0, 0), 1);
  s.radius = 0;
  BOOST_CHECK_THROW(SurfaceSet({s}, kSceneBox), InputError);
  s = sphere(Vec3(0, 0, 0), 1);
  s.bound = AlgebraicSurface::Bound::None;
  BOOST_CHECK_THROW(SurfaceSet({s}, {0, 0, 0, -1, 1, 1}), InputError);
  s.terms = {{0, 0, 0, 1}};
  BOOST_CHECK_THROW(SurfaceSet({s}, kSceneBox), InputError);
  try {
    s = torus();
    s.where = "surfaces[3]";
    s.terms[0].c = std::numeric_limits<double>::quiet_NaN();
    SurfaceSet bad({s}, kSceneBox);
    BOOST_ERROR("no error");
  } catch (const InputError& e) {
    BOOST_TEST(e.element() == "surfaces[3]");
  }
}

BOOST_AUTO_TEST_SUITE_END()
