// shade/lighting.cpp — the lecture's lighting models at one surface point (shade/lighting.h;
// docs/lighting.md derives each term and the white furnace bound of Torrance–Sparrow).
//
// Everything is double precision: shading is approximate by nature, and only the lit flags (from
// the exact map) decide whether a light contributes. The only guards are the ones the formulas
// need: a light behind the surface (n·l ≤ 0), an eye behind it (n·e ≤ 0, Torrance–Sparrow's
// 1/(n·e)), a zero attenuation distance, and F(0) = 0 of a refractive index 1 (k(ψ) = kz then).
#include "sciagraph/shade/lighting.h"

#include <algorithm>
#include <cmath>

namespace sciagraph::shade {

namespace {

constexpr double kPi = 3.14159265358979323846;

Rgb to_rgb(const Vec3d& v) { return {v[0], v[1], v[2]}; }

/// The divisor a of the light terms: 1 for a sun, d + d0 or r² for a point light.
double attenuation(const LightSample& light, const LightingSettings& set) {
  if (light.sun) return 1.0;
  if (set.attenuation == Attenuation::InverseSquare) return light.distance * light.distance;
  return light.distance + set.d0;
}

/// F(β) of the Torrance–Sparrow microfacets: 1 for KPsi::Constant (ideal mirrors, kz alone scales
/// the term), the exact unpolarized Fresnel reflectance or Schlick's approximation otherwise.
/// Not divided by F(0), unlike Phong's k(ψ): the microfacet BRDF stays energy-bounded (F ≤ 1).
double microfacet_fresnel(const SurfacePoint& s, double cos_beta) {
  switch (s.k_psi) {
    case Material::KPsi::Fresnel: return fresnel_dielectric(cos_beta, s.refractive_index);
    case Material::KPsi::Schlick: return fresnel_schlick(cos_beta, s.refractive_index);
    case Material::KPsi::Constant: break;
  }
  return 1.0;
}

/// F·D·G/4 of Torrance–Sparrow for unit l and the surface's n, e (both n·l > 0, n·e > 0).
double torrance_sparrow_numerator(const SurfacePoint& s, const Vec3& l, double nl, double ne) {
  const Vec3 sum = l + s.e;
  const double len = sum.norm();
  if (!(len > 0)) return 0.0;
  const Vec3 h = sum / len;
  const double nh = s.n.dot(h);
  const double eh = s.e.dot(h);  // = l·h = cos β
  if (!(nh > 0) || !(eh > 0)) return 0.0;
  const double g = std::min({1.0, 2.0 * nh * ne / eh, 2.0 * nh * nl / eh});
  return microfacet_fresnel(s, eh) * beckmann(nh, s.roughness) * g / 4.0;
}

}  // namespace

LightD light_in_doubles(const Light& light) {
  LightD out;
  out.sun = light.is_sun();
  out.radiance = light.intensity * to_rgb(light.color);
  if (out.sun) {
    const Vec3 d{to_double(light.direction.x()), to_double(light.direction.y()), to_double(light.direction.z())};
    const double len = d.norm();
    out.l = len > 0 ? Vec3(d / len) : Vec3(0, 0, 1);
  } else {
    out.position = {to_double(light.position.x()), to_double(light.position.y()), to_double(light.position.z())};
  }
  return out;
}

LightSample sample_light(const LightD& light, const Vec3& p) {
  LightSample out;
  out.radiance = light.radiance;
  out.sun = light.sun;
  if (light.sun) {
    out.l = light.l;
    out.distance = 0;
    return out;
  }
  const Vec3 d = light.position - p;
  out.distance = d.norm();
  // A light at p itself has no direction: l = +z, the header's default (d = 0 then).
  out.l = out.distance > 0 ? Vec3(d / out.distance) : Vec3(0, 0, 1);
  return out;
}

LightSample sample_light(const Light& light, const Vec3& p) { return sample_light(light_in_doubles(light), p); }

SurfacePoint surface_from(const Material& mat) {
  SurfacePoint s;
  s.color = to_rgb(mat.color);
  s.kt = mat.kt;
  s.kr = mat.kr;
  s.kz = mat.kz;
  s.m = mat.m;
  s.kp = mat.kp;
  s.refractive_index = mat.refractive_index;
  s.roughness = mat.roughness;
  s.specular_color = to_rgb(mat.specular_color);
  s.specular = mat.specular;
  s.k_psi = mat.k_psi;
  return s;
}

FresnelSP fresnel_dielectric_sp(double cos_i, double eta) {
  const double c = std::clamp(cos_i, 0.0, 1.0);
  const double sin_t2 = (1.0 - c * c) / (eta * eta);  // Snell: sin t = sin i / η
  if (sin_t2 >= 1.0) return {1.0, 1.0};              // total internal reflection
  const double t = std::sqrt(1.0 - sin_t2);
  const double rs = (c - eta * t) / (c + eta * t);
  const double rp = (eta * c - t) / (eta * c + t);
  return {rs * rs, rp * rp};
}

double fresnel_dielectric(double cos_i, double eta) {
  const FresnelSP f = fresnel_dielectric_sp(cos_i, eta);
  return 0.5 * (f.rs + f.rp);
}

double fresnel_schlick(double cos_i, double eta) {
  const double c = std::clamp(cos_i, 0.0, 1.0);
  const double r = (eta - 1.0) / (eta + 1.0);
  const double f0 = r * r;
  const double x = 1.0 - c;
  const double x2 = x * x;
  return f0 + (1.0 - f0) * x2 * x2 * x;
}

double k_psi(const SurfacePoint& s, double cos_psi) {
  double f = 0, f0 = 0;
  switch (s.k_psi) {
    case Material::KPsi::Constant: return s.kz;
    case Material::KPsi::Fresnel:
      f = fresnel_dielectric(cos_psi, s.refractive_index);
      f0 = fresnel_dielectric(1.0, s.refractive_index);
      break;
    case Material::KPsi::Schlick:
      f = fresnel_schlick(cos_psi, s.refractive_index);
      f0 = fresnel_schlick(1.0, s.refractive_index);
      break;
  }
  if (!(f0 > 0)) return s.kz;  // η = 1 reflects nothing at any angle: no shape to scale by
  return s.kz * f / f0;
}

double beckmann(double cos_delta, double roughness) {
  if (!(cos_delta > 0) || !(roughness > 0)) return 0.0;
  const double c2 = cos_delta * cos_delta;
  const double a2 = roughness * roughness;
  const double tan2 = (1.0 - c2) / c2;
  return std::exp(-tan2 / a2) / (kPi * a2 * c2 * c2);
}

double torrance_sparrow_brdf(const SurfacePoint& s, const Vec3& l) {
  const double nl = s.n.dot(l);
  const double ne = s.n.dot(s.e);
  if (!(nl > 0) || !(ne > 0) || s.kz == 0) return 0.0;
  return s.kz * torrance_sparrow_numerator(s, l, nl, ne) / (nl * ne);
}

Rgb ambient_term(const SurfacePoint& s, const LightingSettings& set) { return s.kt * set.ambient * s.color; }

Rgb diffuse_term(const SurfacePoint& s, const LightSample& light, const LightingSettings& set) {
  const double nl = s.n.dot(light.l);
  const double a = attenuation(light, set);
  if (!(nl > 0) || !(a > 0)) return Rgb::Zero();
  return (s.kr * nl / a) * light.radiance * s.color;
}

Rgb specular_term(const SurfacePoint& s, const LightSample& light, const LightingSettings& set) {
  if (s.kz == 0) return Rgb::Zero();  // skip what the material does not use
  const double nl = s.n.dot(light.l);
  const double a = attenuation(light, set);
  if (!(nl > 0) || !(a > 0)) return Rgb::Zero();
  double k = 0;
  if (s.specular == Material::Specular::TorranceSparrow) {
    const double ne = s.n.dot(s.e);
    if (!(ne > 0)) return Rgb::Zero();
    // f·(n·l) = kz·F·D·G/(4 (n·e)): the n·l of the BRDF cancels, so none is divided by.
    k = s.kz * torrance_sparrow_numerator(s, light.l, nl, ne) / ne;
  } else {
    const Vec3 r = 2.0 * nl * s.n - light.l;  // the lecture's z: l mirrored about n
    const double cos_alpha = r.dot(s.e);
    if (!(cos_alpha > 0)) return Rgb::Zero();
    k = k_psi(s, nl) * std::pow(cos_alpha, s.m);
  }
  return (k / a) * light.radiance * s.specular_color;
}

Rgb light_term(const SurfacePoint& s, const LightSample& light, const LightingSettings& set) {
  return diffuse_term(s, light, set) + specular_term(s, light, set);
}

Rgb shade(const SurfacePoint& s, const std::vector<LightSample>& lights, const std::vector<char>& lit,
          const LightingSettings& set) {
  Rgb sum = Rgb::Zero();
  for (std::size_t k = 0; k < lights.size() && k < lit.size(); ++k)
    if (lit[k]) sum += light_term(s, lights[k], set);
  return ambient_term(s, set) + sum;
}

}  // namespace sciagraph::shade
