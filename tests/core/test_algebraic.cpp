// core/algebraic.h: the presets' expansions, the surfaces' boxes and their tessellations
// (suite algebraic_surfaces).
#include "sciagraph/core/algebraic.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <random>

using namespace sciagraph;

namespace {

using V = Vec3d;

AlgebraicSurface surface(const std::string& kind, std::vector<AlgebraicSurface::Term> terms) {
  AlgebraicSurface s;
  s.name = kind;
  s.kind = kind;
  s.terms = std::move(terms);
  return s;
}

double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(const V& a, const V& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V unit(const V& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// ∇Q from the terms (differentiated term by term).
V gradient(const AlgebraicSurface& s, const V& p) {
  V g{0, 0, 0};
  for (const auto& t : s.terms) {
    const int e[3] = {t.i, t.j, t.k};
    for (int d = 0; d < 3; ++d) {
      if (e[d] == 0) continue;
      double v = t.c * e[d];
      for (int k = 0; k < 3; ++k) v *= std::pow(p[k], k == d ? e[k] - 1 : e[k]);
      g[d] += v;
    }
  }
  return g;
}

// The sum of |c_ijk · x^i y^j z^k| at p: the scale against which the rounding of the expanded
// evaluation is measured (each term carries a relative error of a few ulps).
double magnitude(const AlgebraicSurface& s, const V& p) {
  double m = 0;
  for (const auto& t : s.terms) m += std::fabs(t.c * std::pow(p[0], t.i) * std::pow(p[1], t.j) * std::pow(p[2], t.k));
  return m;
}

struct MeshStats {
  double area = 0, volume = 0;
  int unpaired = 0;      // directed edges without their reverse
  int repeated = 0;      // directed edges used more than once
  double max_edge = 0;
};

MeshStats stats(const RawMesh& m) {
  MeshStats s;
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : m.faces) {
    BOOST_REQUIRE_EQUAL(f.size(), 3u);
    const V& a = m.vertices[f[0]];
    const V& b = m.vertices[f[1]];
    const V& c = m.vertices[f[2]];
    const V n = cross(sub(b, a), sub(c, a));
    s.area += std::sqrt(dot(n, n)) / 2;
    s.volume += dot(a, cross(b, c)) / 6;  // the divergence theorem: outward faces give V > 0
    for (int k = 0; k < 3; ++k) {
      ++edges[{f[k], f[(k + 1) % 3]}];
      const V e = sub(m.vertices[f[(k + 1) % 3]], m.vertices[f[k]]);
      s.max_edge = std::max(s.max_edge, std::sqrt(dot(e, e)));
    }
  }
  for (const auto& [e, n] : edges) {
    s.repeated += n > 1;
    s.unpaired += edges.count({e.second, e.first}) == 0;
  }
  return s;
}

RawMesh tess(const AlgebraicSurface& s, int res, const std::array<double, 6>& fallback = {}) {
  return tessellate(s, surface_box(s, fallback), res);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(algebraic_surfaces)

// Q vanishes on points of the surface given by its geometry and is negative at a point inside.
BOOST_AUTO_TEST_CASE(presets_vanish_on_the_surface_and_are_negative_inside) {
  const V c{1, -2, 0.5};
  const double tol = 1e-12;  // |Q| at points rounded once: a few ulps of the terms' magnitude (≈ 10..100)
  {
    const auto s = surface("sphere", sphere_terms(c, 2));
    BOOST_CHECK_LE(std::fabs(evaluate_surface(s, {c[0] + 2, c[1], c[2]})), tol * 100);
    BOOST_CHECK_LE(std::fabs(evaluate_surface(s, {c[0], c[1], c[2] - 2})), tol * 100);
    BOOST_CHECK_CLOSE(evaluate_surface(s, c), -4, 1e-10);
  }
  {
    const V a = unit({1, 2, 2});  // a = (1, 2, 2)/3; (2, -1, 0)/√5 is perpendicular to it
    const V e = unit({2, -1, 0});
    const auto s = surface("cylinder", cylinder_terms(c, {1, 2, 2}, 0.5));
    for (double t : {-3.0, 0.0, 5.0}) {
      const V p{c[0] + t * a[0] + 0.5 * e[0], c[1] + t * a[1] + 0.5 * e[1], c[2] + t * a[2] + 0.5 * e[2]};
      BOOST_CHECK_LE(std::fabs(evaluate_surface(s, p)), tol * 100);
      const V q{c[0] + t * a[0], c[1] + t * a[1], c[2] + t * a[2]};
      BOOST_CHECK_CLOSE(evaluate_surface(s, q), -0.25, 1e-9);
    }
  }
  {
    // Cone, half-angle 30°: at height h along the axis the radius is h·tan 30°.
    const auto s = surface("cone", cone_terms(c, {0, 0, 1}, 30));
    const double h = 2, r = h * std::tan(M_PI / 6);
    BOOST_CHECK_LE(std::fabs(evaluate_surface(s, {c[0] + r, c[1], c[2] + h})), tol * 100);
    BOOST_CHECK_LE(std::fabs(evaluate_surface(s, {c[0], c[1] - r, c[2] - h})), tol * 100);  // lower nappe
    BOOST_CHECK_LT(evaluate_surface(s, {c[0] + r / 2, c[1], c[2] + h}), 0);
    BOOST_CHECK_GT(evaluate_surface(s, {c[0] + 2 * r, c[1], c[2] + h}), 0);
  }
  {
    // Torus about a tilted axis: the tube's points c + (R + r cos v)·e + r sin v·a.
    const V a = unit({0, 1, 1}), e = unit({1, 0, 0});
    const double R = 2, r = 0.5;
    const auto s = surface("torus", torus_terms(c, {0, 1, 1}, R, r));
    for (double v : {0.0, 1.0, M_PI, 4.0}) {
      V p;
      for (int k = 0; k < 3; ++k) p[k] = c[k] + (R + r * std::cos(v)) * e[k] + r * std::sin(v) * a[k];
      BOOST_CHECK_LE(std::fabs(evaluate_surface(s, p)), tol * 1000);
    }
    V inside, hole;
    for (int k = 0; k < 3; ++k) inside[k] = c[k] + R * e[k];
    hole = c;
    BOOST_CHECK_LT(evaluate_surface(s, inside), 0);
    BOOST_CHECK_GT(evaluate_surface(s, hole), 0);  // the hole is outside
  }
  {
    // Steiner, scale s: the image of the unit sphere (X, Y, Z) -> s·(YZ, ZX, XY).
    const double sc = 1.5;
    const auto s = surface("steiner", steiner_terms(c, sc));
    for (const V& u : {unit({1, 2, 3}), unit({-1, 0.5, 2}), unit({0.3, -0.7, -0.2})}) {
      const V p{c[0] + sc * u[1] * u[2], c[1] + sc * u[2] * u[0], c[2] + sc * u[0] * u[1]};
      BOOST_CHECK_LE(std::fabs(evaluate_surface(s, p)), tol * 100);
    }
    BOOST_CHECK_LT(evaluate_surface(s, {c[0] + 0.1, c[1] + 0.1, c[2] + 0.1}), 0);  // an inner lobe (xyz > 0)
    BOOST_CHECK_GT(evaluate_surface(s, {c[0] + 0.1, c[1] + 0.1, c[2] - 0.1}), 0);  // xyz < 0: outside
  }
}

// The expansion equals the preset's formula evaluated directly. The bound: the expanded terms
// are each rounded (a few ulps, ε = 2⁻⁵² ≈ 2.2e-16, times the terms' count), so their sum differs
// from the formula by a small multiple of ε·Σ|terms| — relative 1e-12 of that magnitude is a
// margin of about 100 over it, yet any wrong coefficient is off by far more.
BOOST_AUTO_TEST_CASE(expansion_equals_direct_evaluation) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-3, 3);
  const V c{0.5, -1.25, 2};
  const V a = unit({0.3, -0.4, 0.866});
  const double R = 1.7, r = 0.4, cs = std::cos(35 * M_PI / 180), sc = 1.3;
  const auto sphere = surface("sphere", sphere_terms(c, 1.1));
  const auto cyl = surface("cylinder", cylinder_terms(c, {0.3, -0.4, 0.866}, 0.7));
  const auto cone = surface("cone", cone_terms(c, {0.3, -0.4, 0.866}, 35));
  const auto torus = surface("torus", torus_terms(c, {0.3, -0.4, 0.866}, R, r));
  const auto steiner = surface("steiner", steiner_terms(c, sc));
  for (int n = 0; n < 200; ++n) {
    const V p{u(rng), u(rng), u(rng)};
    const V d = sub(p, c);
    const double d2 = dot(d, d), t = dot(d, a);
    const struct {
      const AlgebraicSurface* s;
      double direct;
    } cases[] = {
        {&sphere, d2 - 1.1 * 1.1},
        {&cyl, d2 - t * t - 0.7 * 0.7},
        {&cone, cs * cs * d2 - t * t},
        {&torus, (d2 + R * R - r * r) * (d2 + R * R - r * r) - 4 * R * R * (d2 - t * t)},
        {&steiner, d[0] * d[0] * d[1] * d[1] + d[1] * d[1] * d[2] * d[2] + d[2] * d[2] * d[0] * d[0] -
                       sc * d[0] * d[1] * d[2]},
    };
    for (const auto& k : cases) {
      const double q = evaluate_surface(*k.s, p);
      BOOST_CHECK_SMALL(q - k.direct, 1e-12 * magnitude(*k.s, p));
    }
  }
  // Equal monomials merged, zero coefficients dropped: the sphere about the origin is 4 terms.
  BOOST_CHECK_EQUAL(sphere_terms({0, 0, 0}, 1).size(), 4u);
  BOOST_CHECK_EQUAL(steiner_terms({0, 0, 0}, 1).size(), 4u);
  // A torus about +z at the origin: x⁴, y⁴, z⁴, 2x²y², 2y²z², 2z²x², x², y², z², 1 = 10 terms.
  BOOST_CHECK_EQUAL(torus_terms({0, 0, 0}, {0, 0, 1}, 2, 1).size(), 10u);
  BOOST_CHECK_THROW(torus_terms(c, {0, 0, 1}, 1, 1), InputError);
  BOOST_CHECK_THROW(cylinder_terms(c, {0, 0, 0}, 1), InputError);
  BOOST_CHECK_THROW(cone_terms(c, {0, 0, 1}, 90), InputError);
}

BOOST_AUTO_TEST_CASE(boxes) {
  const std::array<double, 6> fallback{-9, -9, -9, 9, 9, 9};
  const auto sb = surface_box(surface("sphere", sphere_terms({1, 2, 3}, 0.5)), fallback);
  const std::array<double, 6> sphere_box{0.5, 1.5, 2.5, 1.5, 2.5, 3.5};
  for (int k = 0; k < 6; ++k) BOOST_CHECK_CLOSE(sb[k], sphere_box[k], 1e-12);
  // Torus about a = (0, 0.6, 0.8): along axis k the circle of radius R in the plane ⊥ a reaches
  // R·sqrt(1 − a_k²), the tube r further: x ± (R + r), y ± (0.8R + r), z ± (0.6R + r).
  const double R = 2, r = 0.5;
  const auto tb = surface_box(surface("torus", torus_terms({0, 0, 1}, {0, 0.6, 0.8}, R, r)), fallback);
  const double ext[3] = {R + r, 0.8 * R + r, 0.6 * R + r};
  for (int k = 0; k < 3; ++k) {
    BOOST_CHECK_CLOSE(tb[3 + k] - tb[k], 2 * ext[k], 1e-9);
    BOOST_CHECK_CLOSE((tb[3 + k] + tb[k]) / 2 + 1, (k == 2 ? 1.0 : 0.0) + 1, 1e-9);
  }
  // Steiner, scale s: c ± s/2 (|YZ| ≤ 1/2 on the unit sphere).
  const auto st = surface_box(surface("steiner", steiner_terms({1, 1, 1}, 3)), fallback);
  for (int k = 0; k < 3; ++k) {
    BOOST_CHECK_CLOSE(st[k], -0.5, 1e-9);
    BOOST_CHECK_CLOSE(st[3 + k], 2.5, 1e-9);
  }
  // Others: the bound, else the fallback.
  auto cyl = surface("cylinder", cylinder_terms({0, 0, 0}, {0, 0, 1}, 1));
  BOOST_CHECK(surface_box(cyl, fallback) == fallback);
  cyl.bound = AlgebraicSurface::Bound::Sphere;
  cyl.centre = {1, 0, 0};
  cyl.radius = 2;
  const std::array<double, 6> bs{-1, -2, -2, 3, 2, 2};
  BOOST_CHECK(surface_box(cyl, fallback) == bs);
}

// Sampled densely, a tessellation's points sit on Q = 0 within a distance bound.
BOOST_AUTO_TEST_CASE(tessellation_vertices_lie_on_the_surface) {
  std::vector<AlgebraicSurface> cases = {
      surface("sphere", sphere_terms({0.3, 0.1, -0.2}, 1)),
      surface("torus", torus_terms({0, 0, 0}, {1, 1, 0}, 1, 0.3)),
      surface("steiner", steiner_terms({0, 0, 0}, 2)),
      surface("polynomial", {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {2, 0, 0, -1}, {0, 2, 0, -1}, {0, 0, 2, -1},
                             {0, 0, 0, 0.2}}),
      surface("cylinder", cylinder_terms({0, 0, 0}, {0, 1, 1}, 0.6)),
  };
  const std::array<double, 6> box{-1.5, -1.5, -1.5, 1.5, 1.5, 1.5};
  for (const auto& s : cases) {
    const int res = 24;
    const RawMesh m = tess(s, res, box);
    BOOST_TEST_CONTEXT(s.kind) {
      BOOST_REQUIRE_GT(m.faces.size(), 50u);
      // The first-order distance |Q|/|∇Q|: parametric vertices are computed on the surface (a few
      // ulps), bisected ones end within 2⁻⁶⁰ of a grid edge (h ≈ 0.1) of a sign change: both far
      // below 1e-9 of the box. Where ∇Q vanishes (Steiner's double lines) the vertex's |Q| is
      // checked against the terms' magnitude instead.
      double worst = 0;
      for (const V& p : m.vertices) {
        const V g = gradient(s, p);
        const double gn = std::sqrt(dot(g, g));
        const double q = std::fabs(evaluate_surface(s, p));
        const double d = gn > 1e-6 ? q / gn : q / std::max(1.0, magnitude(s, p));
        worst = std::max(worst, d);
      }
      BOOST_CHECK_LT(worst, 1e-9);
    }
  }
}

// Parametric sphere and torus: closed, outward, and their area and volume near the analytic.
// The bound: the mesh is inscribed (its vertices on the surface); over a triangle whose vertices
// lie within angle β of each other on a sphere of radius ρ, the flat triangle stays within
// ρ(1 − cos β) ≤ ρβ²/2 of it, so areas and volumes are short by a relative ≤ β² (area, the
// projection's factor cos²β) and ≤ 1.5β² (volume, cos³β). With κ the largest principal curvature
// and h the longest edge, β ≈ κh; the bound used is 1.5(κh)² (for the torus, whose κ is 1/r on
// the tube, the local sphere of that curvature gives the same estimate).
BOOST_AUTO_TEST_CASE(parametric_tessellations_are_closed_outward_and_accurate) {
  for (int res : {16, 48, 96}) {
    BOOST_TEST_CONTEXT("resolution " << res) {
      {
        const double r = 0.8;
        const RawMesh m = tess(surface("sphere", sphere_terms({1, 2, 3}, r)), res);
        const MeshStats st = stats(m);
        BOOST_CHECK_EQUAL(st.unpaired, 0);
        BOOST_CHECK_EQUAL(st.repeated, 0);
        const double bound = 1.5 * std::pow(st.max_edge / r, 2);
        const double A = 4 * M_PI * r * r, Vol = 4.0 / 3 * M_PI * r * r * r;
        BOOST_CHECK_LT(st.area, A);
        BOOST_CHECK_GT(st.area, A * (1 - bound));
        BOOST_CHECK_LT(st.volume, Vol);
        BOOST_CHECK_GT(st.volume, Vol * (1 - bound));
      }
      {
        const double R = 1.5, r = 0.4;
        const RawMesh m = tess(surface("torus", torus_terms({-1, 0.5, 2}, {1, -2, 2}, R, r)), res);
        const MeshStats st = stats(m);
        BOOST_CHECK_EQUAL(st.unpaired, 0);
        BOOST_CHECK_EQUAL(st.repeated, 0);
        const double bound = 1.5 * std::pow(st.max_edge / r, 2);
        const double A = 4 * M_PI * M_PI * R * r, Vol = 2 * M_PI * M_PI * R * r * r;
        BOOST_CHECK_LT(std::fabs(st.area - A), A * bound);
        BOOST_CHECK_GT(st.volume, 0);
        BOOST_CHECK_LT(std::fabs(st.volume - Vol), Vol * bound);
      }
    }
  }
}

// Marching tetrahedra: a surface inside its box gives a closed, outward mesh (every edge used once
// in each direction), whose area converges to the analytic one as the grid refines; vertices are
// shared (connected); one cut by its box is open.
BOOST_AUTO_TEST_CASE(marching_tetrahedra_closed_and_outward) {
  // The sphere as a polynomial (no parametrization): area 4π, volume 4π/3.
  const auto s = surface("polynomial", sphere_terms({0.05, -0.1, 0.02}, 1));
  const std::array<double, 6> box{-1.3, -1.3, -1.3, 1.3, 1.3, 1.3};
  double previous = 1;
  for (int res : {12, 24, 48}) {
    const RawMesh m = tessellate(s, box, res);
    const MeshStats st = stats(m);
    BOOST_TEST_CONTEXT("resolution " << res) {
      BOOST_CHECK_EQUAL(st.unpaired, 0);
      BOOST_CHECK_EQUAL(st.repeated, 0);
      BOOST_CHECK_GT(st.volume, 0);
      // Vertices on the sphere, cells of side h = 2.6/res: chords of the grid's cells (≤ h√3)
      // give the same inscribed bound as above, here with the triangle's size ≤ h√3.
      const double h = 2.6 / res, bound = 1.5 * 3 * h * h;
      BOOST_CHECK_LT(std::fabs(st.area - 4 * M_PI) / (4 * M_PI), bound);
      BOOST_CHECK_LT(std::fabs(st.volume - 4 * M_PI / 3) / (4 * M_PI / 3), bound);
      const double err = std::fabs(st.area - 4 * M_PI);
      BOOST_CHECK_LT(err, previous);
      previous = err;
      // Shared vertices: V − E + F = 2 for a sphere (E = 3F/2).
      BOOST_CHECK_EQUAL(static_cast<long long>(m.vertices.size()) - static_cast<long long>(3 * m.faces.size() / 2) +
                            static_cast<long long>(m.faces.size()),
                        2);
    }
  }
  // A Goursat-like quartic inside its box: closed with genus 0 (χ = 2), outward.
  const auto g = surface("polynomial", {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {2, 0, 0, -1}, {0, 2, 0, -1},
                                        {0, 0, 2, -1}, {0, 0, 0, 0.2}});
  const RawMesh gm = tessellate(g, box, 32);
  const MeshStats gs = stats(gm);
  BOOST_CHECK_EQUAL(gs.unpaired, 0);
  BOOST_CHECK_GT(gs.volume, 0);
  // The cylinder cut by its box is open (its ends), still outward: its volume, closed by the
  // caps it lacks, is not asserted; each triangle's normal points away from the axis.
  const auto c = surface("cylinder", cylinder_terms({0, 0, 0}, {0, 0, 1}, 0.5));
  const RawMesh cm = tessellate(c, {-1, -1, -1, 1, 1, 1}, 16);
  BOOST_CHECK_GT(stats(cm).unpaired, 0);
  for (const auto& f : cm.faces) {
    const V& a = cm.vertices[f[0]];
    const V n = cross(sub(cm.vertices[f[1]], a), sub(cm.vertices[f[2]], a));
    BOOST_CHECK_GT(n[0] * a[0] + n[1] * a[1], 0);
  }
  // No zero in the box: an InputError.
  BOOST_CHECK_THROW(tessellate(s, {5, 5, 5, 6, 6, 6}, 8), InputError);
}

// Steiner's surface bounded by its own box (as scene files bound it): the grid reaches past the
// box so that the tips touching its faces are kept: closed, outward (its four lobes, Q < 0,
// have positive volume), every vertex in the box.
BOOST_AUTO_TEST_CASE(steiner_in_its_box_is_closed) {
  auto s = surface("steiner", steiner_terms({0.5, 0, -1}, 2));
  const auto b = surface_box(s, {});
  s.bound = AlgebraicSurface::Bound::Box;
  s.box_lo = {b[0], b[1], b[2]};
  s.box_hi = {b[3], b[4], b[5]};
  const RawMesh m = tess(s, 16);
  const MeshStats st = stats(m);
  BOOST_CHECK_EQUAL(st.unpaired, 0);
  BOOST_CHECK_GT(st.volume, 0);
  for (const V& p : m.vertices)
    for (int k = 0; k < 3; ++k) {
      BOOST_CHECK_GE(p[k], b[k]);
      BOOST_CHECK_LE(p[k], b[3 + k]);
    }
}

// A bound clips the tessellation: no triangle's centroid outside the bounding box.
BOOST_AUTO_TEST_CASE(bounds_clip_the_tessellation) {
  auto s = surface("sphere", sphere_terms({0, 0, 0}, 1));
  const std::size_t whole = tess(s, 24).faces.size();
  s.bound = AlgebraicSurface::Bound::Box;
  s.box_lo = {-2, -2, 0};
  s.box_hi = {2, 2, 2};
  const RawMesh half = tess(s, 24);
  BOOST_CHECK_LT(half.faces.size(), whole);
  BOOST_CHECK_GT(half.faces.size(), whole / 3);
  for (const auto& f : half.faces) {
    const double z = (half.vertices[f[0]][2] + half.vertices[f[1]][2] + half.vertices[f[2]][2]) / 3;
    BOOST_CHECK_GE(z, 0);
  }
}

BOOST_AUTO_TEST_SUITE_END()
