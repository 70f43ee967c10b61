// The lighting models of shade/lighting.h at one point of a lit quad, against hand-computed values
// (the literals were worked out by hand / with a desk calculator from the formulas of
// docs/lighting.md, not with this code), the published Fresnel figures of glass (n = 1.5), and
// integral identities checked by quadrature: Beckmann's normalization, the V-groove masking's
// projected-area identity, and the white furnace test of Torrance–Sparrow. Also: the flat formula of
// render/shading.h (SVG / PNG writers) is shade() with kz = 0.
//
// The quad lies in z = 0, normal n = +z; its material kt = 0.2, kr = 0.7, C = (0.8, 0.6, 0.4);
// the scene It = 0.5, d0 = 2 (not 1, so that a sun wrongly divided by d + d0 = 0 + d0 shows).
//
// Tolerances: a term is a dozen floating-point operations on inputs given to 1 ulp, so its
// relative error is below ~20 · 2^-53 ≈ 2e-15: kRel = 1e-14. cos^m α multiplies the relative error
// of cos α (≤ 4 ulp) by m: (m + 20) · 1e-15. Quadratures: see each test.
#include "sciagraph/render/shading.h"
#include "sciagraph/shade/lighting.h"
#include "support.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::shade;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-14;
const double kDeg = kPi / 180;

bool close(double a, double b, double rel = kRel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

void check_rgb(const Rgb& got, const Rgb& want, double rel = kRel) {
  for (int c = 0; c < 3; ++c)
    BOOST_CHECK_MESSAGE(close(got[c], want[c], rel), "channel " << c << ": got " << std::setprecision(17) << got[c]
                                                      << ", want " << want[c]);
}

SurfacePoint quad_point() {
  Material mat;
  mat.kt = 0.2;
  mat.kr = 0.7;
  mat.color = {0.8, 0.6, 0.4};
  SurfacePoint s = surface_from(mat);
  s.p = {1, 1, 0};
  s.n = {0, 0, 1};
  s.e = {0, 0, 1};
  return s;
}

LightingSettings settings(Attenuation att = Attenuation::Linear) {
  LightingSettings set;
  set.ambient = 0.5;
  set.d0 = 2;
  set.attenuation = att;
  return set;
}

/// A sun at `theta` from the zenith in the xz-plane (toward +x), IZ = 2, colour `color`.
LightSample sun_at(double theta, Rgb color = {1, 1, 1}) {
  Light sun = sun_from_direction({std::sin(theta), 0, std::cos(theta)});
  sun.intensity = 2;
  sun.color = {color[0], color[1], color[2]};
  return sample_light(sun, {0, 0, 0});
}

/// Unit direction at polar angle theta, azimuth phi around n = +z.
Vec3 polar(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

/// A perfect-mirror microfacet material (F = 1: KPsi::Constant, kz = 1, kr = 0) for the furnace.
SurfacePoint mirror_facets(double roughness) {
  SurfacePoint s = quad_point();
  s.kr = 0;
  s.kz = 1;
  s.specular = Material::Specular::TorranceSparrow;
  s.k_psi = Material::KPsi::Constant;
  s.roughness = roughness;
  return s;
}

/// Directional albedo ∫ f(l, e) (n·e) dω_e over the upper hemisphere, midpoint rule with
/// n_theta × 2·n_theta cells in (θe ∈ [0, π/2], φe ∈ [0, π]) doubled (l lies in the xz-plane, so
/// the integrand is even in φe).
double albedo(double roughness, const Vec3& l, int n_theta) {
  SurfacePoint s = mirror_facets(roughness);
  const int n_phi = 2 * n_theta;
  const double dt = 0.5 * kPi / n_theta, dp = kPi / n_phi;
  double sum = 0;
  for (int i = 0; i < n_theta; ++i) {
    const double th = (i + 0.5) * dt;
    double ring = 0;
    for (int j = 0; j < n_phi; ++j) {
      s.e = polar(th, (j + 0.5) * dp);
      ring += torrance_sparrow_brdf(s, l) * s.e.z();
    }
    sum += ring * std::sin(th);
  }
  return 2 * sum * dt * dp;
}

/// A midpoint-rule integral at N and 2N cells per dimension. The rule's error is c·h² + O(h⁴)
/// for a smooth integrand, so fine − I ≈ (coarse − fine)/3: `value` is the Richardson
/// extrapolation fine + (fine − coarse)/3 (error O(h⁴)), and `err` = |coarse − fine|/3, the
/// estimated error of the fine sum itself, bounds it with a wide margin (plus 1e-12 for the
/// rounding of ~10⁶ additions). A kink of G's min() keeps the error at O(h²), not above.
struct Quadrature {
  double coarse, fine, value, err;
  Quadrature(double c, double f)
      : coarse(c), fine(f), value(f + (f - c) / 3), err(std::abs(c - f) / 3 + 1e-12) {}
};

}  // namespace

BOOST_AUTO_TEST_SUITE(shade_lighting)

BOOST_AUTO_TEST_CASE(light_samples) {
  // Sun toward (0, 1, 1): l = (0, 1, 1)/√2 whatever the point; radiance IZ·colour.
  Light sun = sun_from_direction({0, 1, 1});
  sun.intensity = 2;
  sun.color = {1, 0.5, 0.25};
  const LightSample a = sample_light(sun, {7, -3, 11});
  BOOST_TEST(a.sun);
  BOOST_TEST(close(a.l.x() + 1, 1));
  BOOST_TEST(close(a.l.y(), std::sqrt(0.5)));
  BOOST_TEST(close(a.l.z(), std::sqrt(0.5)));
  check_rgb(a.radiance, {2, 1, 0.5});
  // Point light at (4, 1, 4) seen from (1, 1, 0): the 3-4-5 triangle, l = (0.6, 0, 0.8), d = 5.
  const LightSample b = sample_light(point_light({4, 1, 4}, 3), {1, 1, 0});
  BOOST_TEST(!b.sun);
  BOOST_TEST(close(b.distance, 5));
  BOOST_TEST(close(b.l.x(), 0.6));
  BOOST_TEST(close(b.l.y() + 1, 1));
  BOOST_TEST(close(b.l.z(), 0.8));
  check_rgb(b.radiance, {3, 3, 3});
}

BOOST_AUTO_TEST_CASE(surface_from_copies_the_material) {
  Material m;
  m.kt = 0.11, m.kr = 0.22, m.kz = 0.33, m.m = 44, m.kp = 0.55, m.refractive_index = 1.66, m.roughness = 0.77;
  m.color = {0.1, 0.2, 0.3};
  m.specular_color = {0.4, 0.5, 0.6};
  m.specular = Material::Specular::TorranceSparrow;
  m.k_psi = Material::KPsi::Schlick;
  const SurfacePoint s = surface_from(m);
  BOOST_TEST(s.kt == 0.11);
  BOOST_TEST(s.kr == 0.22);
  BOOST_TEST(s.kz == 0.33);
  BOOST_TEST(s.m == 44);
  BOOST_TEST(s.kp == 0.55);
  BOOST_TEST(s.refractive_index == 1.66);
  BOOST_TEST(s.roughness == 0.77);
  BOOST_TEST((s.color == Rgb(0.1, 0.2, 0.3)).all());
  BOOST_TEST((s.specular_color == Rgb(0.4, 0.5, 0.6)).all());
  BOOST_TEST((s.specular == Material::Specular::TorranceSparrow));
  BOOST_TEST((s.k_psi == Material::KPsi::Schlick));
}

BOOST_AUTO_TEST_CASE(ambient_and_diffuse_hand_values) {
  const SurfacePoint s = quad_point();
  // Ambient kt·It·C = 0.2 · 0.5 · (0.8, 0.6, 0.4).
  check_rgb(ambient_term(s, settings()), {0.08, 0.06, 0.04});

  // Sun toward (0, 1, 1), IZ = 2, colour (1, 0.5, 0.25): kr·IZ·Lc·C·(n·l) / 1
  // = 0.7 · 2 · (0.8, 0.3, 0.1) / √2 — a = 1 whatever d0 (= 2 here).
  Light sun = sun_from_direction({0, 1, 1});
  sun.intensity = 2;
  sun.color = {1, 0.5, 0.25};
  const LightSample ls = sample_light(sun, s.p);
  check_rgb(diffuse_term(s, ls, settings()), {0.7919595949289331, 0.2969848480983499, 0.09899494936611664});
  check_rgb(diffuse_term(s, ls, settings(Attenuation::InverseSquare)),
            {0.7919595949289331, 0.2969848480983499, 0.09899494936611664});

  // Point light at (4, 1, 4), IZ = 2, white; point (1, 1, 0): n·l = 0.8, d = 5.
  // Linear: 0.7 · 2 · 0.8 / (5 + 2) = 0.16 → 0.16 C.  InverseSquare: 1.12 / 25 = 0.0448 → 0.0448 C.
  const LightSample lp = sample_light(point_light({4, 1, 4}, 2), s.p);
  check_rgb(diffuse_term(s, lp, settings()), {0.128, 0.096, 0.064});
  check_rgb(diffuse_term(s, lp, settings(Attenuation::InverseSquare)), {0.03584, 0.02688, 0.01792});
  // kz = 0: light_term is the diffuse term alone.
  check_rgb(light_term(s, lp, settings()), {0.128, 0.096, 0.064});
}

BOOST_AUTO_TEST_CASE(phong_hand_values) {
  // Sun at 60° from the normal (ψ = 60°), IZ = 2; mirror r = (−sin 60°, 0, cos 60°). The eye at
  // angle α from r (rotated toward t = (cos 60°, 0, sin 60°) ⊥ r): cos α = c exactly as given.
  // Term = kz · IZ · S · c^m / 1 with kz = 0.5, S = (1, 0.9, 0.8): 1 · c^m · S.
  SurfacePoint s = quad_point();
  s.kz = 0.5;
  s.specular_color = {1, 0.9, 0.8};
  const LightSample l = sun_at(60 * kDeg);
  const Vec3 r{-std::sin(60 * kDeg), 0, std::cos(60 * kDeg)};
  const Vec3 t{std::cos(60 * kDeg), 0, std::sin(60 * kDeg)};
  struct Case {
    double m, c, cm;  // exponent, cos α, hand value of cos^m α
  };
  const double half_sqrt3 = 0.8660254037844386;  // cos 30°
  for (const Case& k : {Case{1, half_sqrt3, half_sqrt3}, Case{10, half_sqrt3, 243.0 / 1024},  // (3/4)^5
                        Case{200, 0.99, 0.13397967485796172}, Case{200, 1, 1}, Case{10, 0.5, 1.0 / 1024}}) {
    s.m = k.m;
    s.e = k.c * r + std::sqrt(1 - k.c * k.c) * t;
    const double tol = (k.m + 20) * 1e-15;
    BOOST_TEST_CONTEXT("m = " << k.m << ", cos α = " << k.c) {
      check_rgb(specular_term(s, l, settings()), k.cm * s.specular_color, tol);
      // light_term adds the diffuse kr·IZ·C·cos 60° = 0.7 · 2 · 0.5 · C = 0.7 C.
      check_rgb(light_term(s, l, settings()), k.cm * s.specular_color + 0.7 * s.color, tol);
    }
  }
  // The eye beyond 90° from r: cos α < 0, no highlight (not a negative one).
  s.m = 1;
  s.e = -0.5 * r + std::sqrt(0.75) * t;
  BOOST_TEST((specular_term(s, l, settings()) == 0).all());

  // A point light at (4, 1, 4) from (1, 1, 0): l = (0.6, 0, 0.8), the eye on its mirror
  // (−0.6, 0, 0.8): cos α = 1. Linear: 0.5 · 2 · S / 7; InverseSquare: 0.5 · 2 · S / 25.
  s.m = 50;
  s.e = {-0.6, 0, 0.8};
  const LightSample lp = sample_light(point_light({4, 1, 4}, 2), s.p);
  check_rgb(specular_term(s, lp, settings()), s.specular_color / 7, 1e-13);
  check_rgb(specular_term(s, lp, settings(Attenuation::InverseSquare)), s.specular_color / 25, 1e-13);
}

BOOST_AUTO_TEST_CASE(fresnel_glass_published_values) {
  // Glass n = 1.5. Normal incidence: ((n − 1)/(n + 1))² = 0.04, both polarizations alike.
  BOOST_TEST(close(fresnel_dielectric(1, 1.5), 0.04));
  BOOST_TEST(close(fresnel_schlick(1, 1.5), 0.04));
  // 60°: cos t = √(2/3), so rs = (1 − √6)/(1 + √6), rp = (9 − 4√6)/(9 + 4√6):
  // Rs = 0.17657148808284048, Rp = 0.0018019375215850325 (published: 17.7 %, 0.18 %).
  const FresnelSP f60 = fresnel_dielectric_sp(0.5, 1.5);
  BOOST_TEST(close(f60.rs, 0.17657148808284048));
  BOOST_TEST(close(f60.rp, 0.0018019375215850325, 1e-13));  // rp is a difference: 9 − 4√6 ≈ −0.8
  BOOST_TEST(std::abs(f60.rs - 0.177) < 0.0005);
  BOOST_TEST(std::abs(f60.rp - 0.0018) < 0.00005);
  BOOST_TEST(close(fresnel_dielectric(0.5, 1.5), 0.08918671280221276, 1e-13));
  // Schlick at 60°: 0.04 + 0.96 · 0.5^5 = 0.07 (it underestimates the exact 0.0892).
  BOOST_TEST(close(fresnel_schlick(0.5, 1.5), 0.07));
  // Brewster's angle tan θB = 1.5 (56.31°): Rp = 0; Rs = sin²(θi − θt) = cos² 2θB = (5/13)².
  const double cos_b = 1 / std::sqrt(1 + 1.5 * 1.5);
  const FresnelSP fb = fresnel_dielectric_sp(cos_b, 1.5);
  BOOST_TEST(fb.rp < 1e-30);
  BOOST_TEST(close(fb.rs, 25.0 / 169));
  BOOST_TEST(close(fresnel_dielectric(cos_b, 1.5), 25.0 / 338));
  // Rp has its minimum there: a little off Brewster it is positive again on both sides.
  BOOST_TEST(fresnel_dielectric_sp(std::cos(56 * kDeg), 1.5).rp > 1e-6);
  BOOST_TEST(fresnel_dielectric_sp(std::cos(57 * kDeg), 1.5).rp > 1e-6);
  // Grazing incidence reflects everything.
  BOOST_TEST(close(fresnel_dielectric(0, 1.5), 1));
  BOOST_TEST(close(fresnel_schlick(0, 1.5), 1));
}

BOOST_AUTO_TEST_CASE(fresnel_total_internal_reflection) {
  // From glass into air: eta = 1/1.5; critical angle asin(1/1.5) = 41.81°.
  const double eta = 1 / 1.5;
  const double crit = std::asin(eta);
  for (double deg : {42.0, 45.0, 60.0, 89.0}) BOOST_TEST(fresnel_dielectric(std::cos(deg * kDeg), eta) == 1.0);
  // Below the critical angle it rises continuously to 1 (1 − F falls like √δ, δ the angle left).
  const double f3 = fresnel_dielectric(std::cos(crit - 1e-3), eta), f8 = fresnel_dielectric(std::cos(crit - 1e-8), eta);
  BOOST_TEST(f3 < 1.0);
  BOOST_TEST(f3 > fresnel_dielectric(std::cos(crit - 1e-2), eta));
  BOOST_TEST(f8 > f3);
  BOOST_TEST(f8 > 0.99);
  BOOST_TEST(close(fresnel_dielectric(1, eta), 0.04));               // the same F(0) from inside
  // Stokes: the reflectance is the same from both sides at corresponding angles — inside at
  // θt (cos = √(2/3)) as outside at 60°.
  BOOST_TEST(close(fresnel_dielectric(std::sqrt(2.0 / 3), eta), 0.08918671280221276, 1e-13));
}

BOOST_AUTO_TEST_CASE(k_psi_models) {
  SurfacePoint s = quad_point();
  s.kz = 0.6;
  s.refractive_index = 1.5;
  s.k_psi = Material::KPsi::Constant;
  BOOST_TEST(k_psi(s, 0.5) == 0.6);
  s.k_psi = Material::KPsi::Fresnel;
  BOOST_TEST(close(k_psi(s, 1), 0.6));                                     // k(0) = kz
  BOOST_TEST(close(k_psi(s, 0.5), 0.6 * 0.08918671280221276 / 0.04, 1e-13));  // 2.2297 kz
  s.k_psi = Material::KPsi::Schlick;
  BOOST_TEST(close(k_psi(s, 1), 0.6));
  BOOST_TEST(close(k_psi(s, 0.5), 0.6 * 1.75));  // 0.07 / 0.04
  // η = 1: F ≡ 0, nothing to scale by; k(ψ) stays kz.
  s.refractive_index = 1;
  BOOST_TEST(k_psi(s, 0.5) == 0.6);

  // Through the Phong term: sun at 60° (cos ψ = 0.5), eye on the mirror direction (cos α = 1):
  // k(ψ) · IZ · S = 0.6 · 2.2297 · 2 · S for Fresnel.
  s.refractive_index = 1.5;
  s.k_psi = Material::KPsi::Fresnel;
  s.m = 30;
  s.e = {-std::sin(60 * kDeg), 0, std::cos(60 * kDeg)};
  check_rgb(specular_term(s, sun_at(60 * kDeg), settings()), Rgb::Constant(1.2 * 0.08918671280221276 / 0.04), 1e-13);
}

BOOST_AUTO_TEST_CASE(torrance_sparrow_hand_values) {
  SurfacePoint s = quad_point();
  s.specular = Material::Specular::TorranceSparrow;
  s.kz = 0.5;
  s.roughness = 0.5;
  s.specular_color = {1, 0.9, 0.8};
  // l = e = n: h = n, D = 1/(π α²) = 4/π, G = 1, F = 1 (Constant):
  // kz · IZ · S · D / 4 = 0.5 · 2 · S / π.
  check_rgb(specular_term(s, sun_at(0), settings()), s.specular_color / kPi);
  BOOST_TEST(close(beckmann(1, 0.5), 4 / kPi));
  // l at 60°, e its mirror: h = n, G = min(1, 2·0.5/0.5, 2·0.5/0.5) = 1; ÷ 4 (n·e) = 2:
  // 0.5 · 2 · S · (4/π) / 2 = 2 S / π; Fresnel glass: × F(β = 60°) = 0.0891867.
  s.e = {-std::sin(60 * kDeg), 0, std::cos(60 * kDeg)};
  check_rgb(specular_term(s, sun_at(60 * kDeg), settings()), 2 * s.specular_color / kPi, 1e-13);
  s.k_psi = Material::KPsi::Fresnel;
  s.refractive_index = 1.5;
  check_rgb(specular_term(s, sun_at(60 * kDeg), settings()), 0.08918671280221276 * 2 * s.specular_color / kPi,
            1e-13);
  // l at 80°, e = n: h at 40°, D = exp(−tan² 40°/α²)/(π α² cos⁴ 40°) = 0.22119117101918973,
  // G = 2 (n·h)(n·l)/(e·h) = 2 cos 80° = 0.34729635533386083 (shadowing), n·e = 1:
  // kz · IZ · D · G / 4 = 0.019204721881748325 · S (F = 1, Constant).
  s.k_psi = Material::KPsi::Constant;
  s.e = {0, 0, 1};
  check_rgb(specular_term(s, sun_at(80 * kDeg), settings()), 0.019204721881748325 * s.specular_color, 1e-13);
  // specular_term = brdf · (n·l) · IZ · S / a.
  const LightSample l80 = sun_at(80 * kDeg);
  check_rgb(specular_term(s, l80, settings()),
            torrance_sparrow_brdf(s, l80.l) * l80.l.z() * 2 * s.specular_color, 1e-13);
  // The eye below the surface: zero (no division by n·e ≤ 0).
  s.e = {0.6, 0, -0.8};
  BOOST_TEST((specular_term(s, sun_at(30 * kDeg), settings()) == 0).all());
  BOOST_TEST(torrance_sparrow_brdf(s, sun_at(30 * kDeg).l) == 0);
}

BOOST_AUTO_TEST_CASE(beckmann_normalization) {
  // ∫ D(h) (n·h) dω = 2π ∫_0^{π/2} D(θ) cos θ sin θ dθ = 1 (D depends on θ alone, so the azimuth
  // integrates to 2π exactly). Midpoint rule at 4000 and 8000 cells, extrapolated (Quadrature).
  const double wrong[] = {kPi, 1 / kPi};  // what a missing or extra π would give
  for (double a : {0.05, 0.1, 0.3, 0.6, 1.0}) {
    auto integral = [a](int n) {
      const double h = 0.5 * kPi / n;
      double sum = 0;
      for (int i = 0; i < n; ++i) {
        const double th = (i + 0.5) * h;
        sum += beckmann(std::cos(th), a) * std::cos(th) * std::sin(th);
      }
      return 2 * kPi * sum * h;
    };
    const Quadrature q(integral(4000), integral(8000));
    BOOST_TEST_MESSAGE("Beckmann σ = " << a << ": ∫D(n·h)dω = " << std::setprecision(13) << q.value
                                       << " (midpoint 8000: " << q.fine << ", error bound " << std::setprecision(2)
                                       << q.err << ")");
    BOOST_TEST(q.err < 1e-5);  // the resolution is fine enough for the check to mean something
    BOOST_CHECK_MESSAGE(std::abs(q.value - 1) <= q.err, "σ = " << a << ": " << std::setprecision(17) << q.value);
    for (double w : wrong) BOOST_TEST(std::abs(q.value - w) > 0.1);
  }
  BOOST_TEST(beckmann(0, 0.3) == 0);
  BOOST_TEST(beckmann(-0.5, 0.3) == 0);
}

BOOST_AUTO_TEST_CASE(v_groove_projected_area) {
  // The key step of the furnace bound (docs/lighting.md): for V-grooves the masking
  // G1(o, h) = min(1, 2 (n·h)(n·o)/(o·h)) satisfies ∫ D(h) G1(o, h) max(0, o·h) dω_h = n·o for any
  // isotropic D: a facet h and its groove's other facet h' = 2(n·h)n − h together contribute
  // 2(n·h)(n·o) whichever of them faces o — every ray entering the opening hits one of the two.
  // Midpoint rule in (θh, φh) at 200 × 400 and 400 × 800 cells (φh ∈ [0, π], doubled), extrapolated.
  for (double a : {0.1, 0.3, 1.0})
    for (double deg : {0.0, 40.0, 75.0}) {
      const Vec3 o = polar(deg * kDeg, 0);
      auto integral = [&](int n) {
        const int np = 2 * n;
        const double dt = 0.5 * kPi / n, dp = kPi / np;
        double sum = 0;
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < np; ++j) {
            const double th = (i + 0.5) * dt;
            const Vec3 h = polar(th, (j + 0.5) * dp);
            const double oh = o.dot(h);
            if (oh <= 0) continue;
            const double g1 = std::min(1.0, 2 * h.z() * o.z() / oh);
            sum += beckmann(h.z(), a) * g1 * oh * std::sin(th);
          }
        return 2 * sum * dt * dp;
      };
      const Quadrature q(integral(200), integral(400));
      BOOST_TEST_MESSAGE("V-groove σ = " << a << ", θo = " << deg << "°: ∫D G1 (o·h)⁺ dω / (n·o) = "
                                         << std::setprecision(9) << q.value / o.z() << " (± " << std::setprecision(2)
                                         << q.err / o.z() << ")");
      BOOST_TEST(q.err < 1e-3);
      BOOST_CHECK_MESSAGE(std::abs(q.value - o.z()) <= q.err, "σ = " << a << ", θo = " << deg);
    }
}

BOOST_AUTO_TEST_CASE(white_furnace) {
  // Perfect-mirror facets (F = 1, kz = 1, kr = 0). Derived bounds (docs/lighting.md):
  //   albedo(l) = ∫ f(l, e)(n·e) dω_e = (1/(n·l)) ∫_{n·e > 0} D G (l·h) dω_h ≤
  //               (1/(n·l)) ∫ D G1(l, h) (l·h)⁺ dω_h = 1    (G ≤ G1(l, h), V-groove identity);
  //   at normal incidence G = 1 wherever θh ≤ 30° (G1(e, h) = 2 cos 2θh ≥ 1), so the loss to
  //   masking and to e below the horizon is at most the Beckmann mass beyond 30°:
  //   1 − albedo(n) ≤ exp(−tan² 30° / σ²) = exp(−1/(3 σ²)).
  // Quadrature over e: midpoint in (θe, φe) at 128 × 256 and 256 × 512 cells, extrapolated.
  std::ostringstream table;
  table << "white furnace (F = 1): directional albedo ± quadrature error bound\n"
        << "  σ     θl = 0°              30°                  60°                  80°\n";
  for (double a : {0.05, 0.1, 0.3, 0.6, 1.0}) {
    table << "  " << std::setw(4) << std::left << a << std::right;
    for (double deg : {0.0, 30.0, 60.0, 80.0}) {
      const Vec3 l = polar(deg * kDeg, 0);
      const Quadrature q(albedo(a, l, 128), albedo(a, l, 256));
      table << "  " << std::fixed << std::setprecision(6) << q.value << " ± " << std::setprecision(1)
            << std::scientific << q.err << std::defaultfloat;
      BOOST_TEST_CONTEXT("σ = " << a << ", θl = " << deg << "°: albedo " << std::setprecision(12) << q.value
                                << " ± " << q.err) {
        BOOST_TEST(q.err < 1e-3);
        BOOST_TEST(q.value <= 1 + q.err);
        if (deg == 0) BOOST_TEST(q.value >= 1 - std::exp(-1 / (3 * a * a)) - q.err);
        if (deg == 0 && a <= 0.1) BOOST_TEST(q.value >= 1 - 1e-3);
      }
    }
    table << "\n";
  }
  BOOST_TEST_MESSAGE(table.str());
}

BOOST_AUTO_TEST_CASE(torrance_sparrow_reciprocity) {
  // f(l, e) = f(e, l): D(h), G and F(β) are symmetric in l and e (e·h = l·h), and so is
  // 1/(4 (n·l)(n·e)). Random pairs in the upper hemisphere, fixed seed, each Fresnel choice.
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (auto kp : {Material::KPsi::Constant, Material::KPsi::Fresnel, Material::KPsi::Schlick})
    for (double a : {0.1, 0.4, 0.9})
      for (int k = 0; k < 50; ++k) {
        SurfacePoint s = mirror_facets(a);
        s.k_psi = kp;
        s.refractive_index = 1.5;
        const Vec3 l = polar(std::acos(u(rng)), 2 * kPi * u(rng));
        const Vec3 e = polar(std::acos(u(rng)), 2 * kPi * u(rng));
        s.e = e;
        const double f_le = torrance_sparrow_brdf(s, l);
        s.e = l;
        const double f_el = torrance_sparrow_brdf(s, e);
        if (f_le > 1e-300) ++checked;
        BOOST_CHECK_MESSAGE(close(f_le, f_el, 1e-12), "α = " << a << ": " << f_le << " vs " << f_el);
      }
  BOOST_TEST(checked > 400);  // most pairs have a non-zero value: the test compares something
}

BOOST_AUTO_TEST_CASE(light_behind_the_surface) {
  SurfacePoint s = quad_point();
  s.kz = 0.5;
  s.roughness = 0.4;
  const Light below = point_light({1, 1, -3}, 5);
  const LightSample sun_grazing = sun_at(90 * kDeg);  // n·l = 6e-17 or 0: no light worth a term
  for (auto spec : {Material::Specular::Phong, Material::Specular::TorranceSparrow}) {
    s.specular = spec;
    for (const Vec3& e : {Vec3{0, 0, 1}, Vec3{0, 0.6, 0.8}}) {
      s.e = e;
      const LightSample l = sample_light(below, s.p);
      BOOST_TEST((diffuse_term(s, l, settings()) == 0).all());
      BOOST_TEST((specular_term(s, l, settings()) == 0).all());
      BOOST_TEST((light_term(s, l, settings()) == 0).all());
      BOOST_TEST((light_term(s, sun_at(120 * kDeg), settings()) == 0).all());
      BOOST_TEST((light_term(s, sun_grazing, settings()) < 1e-15).all());
    }
  }
}

BOOST_AUTO_TEST_CASE(kz_zero_is_exactly_zero_specular) {
  // kz = 0 returns before any evaluation: even a NaN exponent / roughness does not leak.
  SurfacePoint s = quad_point();
  s.kz = 0;
  s.m = std::nan("");
  s.roughness = std::nan("");
  s.e = {-std::sin(60 * kDeg), 0, std::cos(60 * kDeg)};  // on the mirror direction
  const LightSample l = sun_at(60 * kDeg);
  for (auto spec : {Material::Specular::Phong, Material::Specular::TorranceSparrow}) {
    s.specular = spec;
    BOOST_TEST((specular_term(s, l, settings()) == 0).all());
    BOOST_TEST((light_term(s, l, settings()) == diffuse_term(s, l, settings())).all());
  }
  BOOST_TEST(torrance_sparrow_brdf(s, l.l) == 0);
}

BOOST_AUTO_TEST_CASE(sums_over_lit_lights) {
  SurfacePoint s = quad_point();
  s.kz = 0.4;
  s.m = 20;
  s.e = {0, 0.6, 0.8};
  const LightingSettings set = settings();
  const std::vector<LightSample> lights{sun_at(30 * kDeg, {1, 0.9, 0.7}),
                                        sample_light(point_light({1, -2, 5}, 4), s.p),
                                        sample_light(point_light({-3, 1, 2}, 2), s.p)};
  std::vector<Rgb> terms;
  for (const auto& l : lights) {
    terms.push_back(light_term(s, l, set));
    BOOST_TEST((terms.back() > 0.01).all());  // each light adds something visible
  }
  const Rgb amb = ambient_term(s, set);
  for (int mask = 0; mask < 8; ++mask) {
    std::vector<char> lit(3);
    Rgb want = amb;
    for (int k = 0; k < 3; ++k) {
      lit[k] = (mask >> k) & 1;
      if (lit[k]) want += terms[k];
    }
    BOOST_TEST_CONTEXT("lit mask " << mask) { check_rgb(shade::shade(s, lights, lit, set), want); }
  }
  BOOST_TEST((shade::shade(s, lights, {0, 0, 0}, set) == amb).all());
  BOOST_TEST((shade::shade(s, lights, {}, set) == amb).all());  // missing flags are 0
  check_rgb(shade::shade(s, lights, {1}, set), amb + terms[0]);
}

BOOST_AUTO_TEST_CASE(flat_shading_is_shade_with_kz_zero) {
  // render/shading.h's face_shade (the SVG / PNG writers' flat formula) at the face's centroid
  // equals shade() with kz = 0: tilted quad on the plane z = x/4 + y/3, a sun, a point light in
  // front and one behind the face, every lit subset. The two sum in different orders: ≤ 1e-12.
  Material mat;
  mat.kt = 0.2;
  mat.kr = 0.7;
  mat.color = {0.8, 0.6, 0.4};
  Scene scene;
  add_mesh(scene, test::polygons({{{0, 0, 0}, {4, 0, 1}, {4, 3, 2}, {0, 3, 1}}}), mat);
  scene.lights.push_back(sun_from_direction({1, 2, 5}));
  scene.lights.push_back(point_light({2, 1, 6}, 3));
  scene.lights.back().color = {1, 0.8, 0.6};
  scene.lights.push_back(point_light({2, 1, -5}, 2));
  const double It = 0.5, d0 = 2;
  BOOST_TEST_REQUIRE(scene.faces.size() == 1u);
  const Face& f = scene.faces[0];
  const shading::FaceShade flat = shading::face_shade(scene, f, {0, 1, 2}, It, d0);

  const Vec3d nd{to_double(f.normal.x()), to_double(f.normal.y()), to_double(f.normal.z())};
  const Vec3d c = shading::centroid(f, nd);
  SurfacePoint s = surface_from(mat);
  s.p = {c[0], c[1], c[2]};
  s.n = Vec3(nd[0], nd[1], nd[2]).normalized();
  s.e = s.n;
  LightingSettings set;
  set.ambient = It;
  set.d0 = d0;
  std::vector<LightSample> samples;
  for (const Light& l : scene.lights) samples.push_back(sample_light(l, s.p));
  for (int mask = 0; mask < 8; ++mask) {
    const std::vector<char> lit{char(mask & 1), char((mask >> 1) & 1), char((mask >> 2) & 1)};
    const shading::Rgb want = flat.rgb(lit);
    BOOST_TEST_CONTEXT("lit mask " << mask) { check_rgb(shade::shade(s, samples, lit, set), {want[0], want[1], want[2]}, 1e-12); }
  }
  // The two lit lights do add (the comparison is not of ambient terms only).
  BOOST_TEST(flat.rgb({1, 1, 0})[0] > flat.rgb({0, 0, 0})[0] + 0.1);
}

BOOST_AUTO_TEST_SUITE_END()
