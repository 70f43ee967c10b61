// shade/lighting.h — the lecture's lighting models at one surface point, in double precision.
//
// Inputs: a surface point (position, unit normal n facing the viewer's side, unit vector e toward
// the eye, the material's coefficients there after textures), the lights as samples (unit l
// toward the light, its distance, IZ·colour) and the scene's settings (It, d0, attenuation).
// Output: linear RGB radiance (no clamping, no gamma: the renderer exposes, tone-maps and encodes).
// The terms, with the lecture's symbols (docs/lighting.md derives each):
//   ambient   kt·It·C
//   diffuse   kr·IZ·C·max(0, n·l)/a,  a = 1 for a sun; a = r² (Attenuation::InverseSquare) or
//             d + d0 (Attenuation::Linear, the lecture's practical form) for a point light;
//   Phong     kz·k(ψ)/kz·IZ·S·cos^m α / a, cos α = max(0, r·e), r the mirror direction of l about n,
//             m ∈ [1, 200]; k(ψ) = kz (Material::KPsi::Constant) or kz·F(ψ)/F(0) with F the
//             unpolarized Fresnel reflectance (KPsi::Fresnel) or Schlick's approximation
//             (KPsi::Schlick) for refractive_index, ψ the angle of incidence (between n and l);
//   Torrance–Sparrow (Material::Specular::TorranceSparrow): kz·IZ·S·F(β)·D(h)·G/(4·(n·e)) / a,
//             h = (l + e)/|l + e|, D the Beckmann distribution of microfacet slopes with rms slope
//             `roughness`, G the masking / shadowing term min(1, 2(n·h)(n·e)/(e·h), 2(n·h)(n·l)/(e·h)),
//             F the Fresnel reflectance at the angle β between l and h (per Material::k_psi:
//             1 for Constant, i.e. ideal mirror facets scaled by kz; exact or Schlick, not divided
//             by F(0)); energy-checked (white furnace: the hemispherical integral of the BRDF·cos
//             ≤ 1, docs/lighting.md);
//   C = Material::color (after textures), S = Material::specular_color. Light terms are zero where
//   n·l ≤ 0 (the light is behind the surface), so a light adds nothing to a face turned away.
// Skip what a material does not use: no specular evaluation where kz = 0.
// A light adds only where the exact map says lit: the caller passes the lit flags; `light_term`
// is the term of one light without that switch, for Gouraud's per-light interpolation.
#pragma once

#include "sciagraph/core/scene.h"

#include <Eigen/Core>

#include <vector>

namespace sciagraph::shade {

using Vec3 = Eigen::Vector3d;
using Rgb = Eigen::Array3d;

/// How a point light's terms fall off with distance.
enum class Attenuation {
  Linear,        ///< divide by d + d0 (the lecture's practical form; default)
  InverseSquare  ///< divide by r² (the physical law)
};

struct LightingSettings {
  double ambient = 1.0;  ///< It
  double d0 = 1.0;       ///< offset of d + d0, scene units (>= 0)
  Attenuation attenuation = Attenuation::Linear;
};

/// A light as seen from one surface point.
struct LightSample {
  Vec3 l{0, 0, 1};          ///< unit vector toward the light
  double distance = 0;      ///< to a point light; ignored for a sun
  bool sun = true;
  Rgb radiance{1, 1, 1};    ///< IZ · light colour
};

/// A light in doubles, for the shading and tracing threads (they must not touch exact numbers:
/// Epeck's lazy numbers are not thread-safe in this build, and even a copy changes a reference
/// count): converted once in the calling thread by light_in_doubles.
struct LightD {
  bool sun = true;
  Vec3 l{0, 0, 1};         ///< suns: unit vector toward the sun
  Vec3 position{0, 0, 0};  ///< point lights
  Rgb radiance{1, 1, 1};   ///< IZ · light colour
};
LightD light_in_doubles(const Light& light);

/// The light seen from point p (unit l, distance, IZ·colour); the second form reads doubles only.
LightSample sample_light(const Light& light, const Vec3& p);
LightSample sample_light(const LightD& light, const Vec3& p);

/// The material at one surface point (textures already applied by shade/texture.h).
struct SurfacePoint {
  Vec3 p{0, 0, 0};      ///< position, scene units
  Vec3 n{0, 0, 1};      ///< unit shading normal, on the viewer's side of the face
  Vec3 e{0, 0, 1};      ///< unit vector toward the eye
  Rgb color{0.8, 0.8, 0.8};
  double kt = 0.2, kr = 0.7, kz = 0, m = 10, kp = 0;
  double refractive_index = 1.0, roughness = 0.3;
  Rgb specular_color{1, 1, 1};
  Material::Specular specular = Material::Specular::Phong;
  Material::KPsi k_psi = Material::KPsi::Constant;
};

/// The surface point's material fields from `mat` (coefficients, colours, models); p, n, e unset.
SurfacePoint surface_from(const Material& mat);

/// Unpolarized Fresnel reflectance of a dielectric of index `eta` (outside 1) at incidence
/// cos_i ∈ [0, 1]; 1 under total internal reflection (eta < 1 past the critical angle).
double fresnel_dielectric(double cos_i, double eta);
/// The two polarizations apart: Rs (s, perpendicular to the plane of incidence) and Rp (p,
/// parallel; 0 at Brewster's angle tan i = eta); fresnel_dielectric = (Rs + Rp)/2.
struct FresnelSP {
  double rs = 0, rp = 0;
};
FresnelSP fresnel_dielectric_sp(double cos_i, double eta);
/// Schlick's approximation F0 + (1 − F0)(1 − cos_i)^5, F0 = ((eta − 1)/(eta + 1))².
double fresnel_schlick(double cos_i, double eta);
/// The lecture's k(ψ) for a material: kz (Constant) or kz·F(ψ)/F(0) (Fresnel / Schlick); kz
/// when F(0) = 0 (refractive_index 1 reflects nothing, so there is no angular shape to scale).
double k_psi(const SurfacePoint& s, double cos_psi);

/// Beckmann distribution of microfacet normals with rms slope `roughness`, at cos δ = n·h
/// (normalized: ∫ D(h) (n·h) dω = 1 over the hemisphere); 0 for cos δ ≤ 0 or roughness ≤ 0
/// (an ideal mirror's distribution is a Dirac peak, no function).
double beckmann(double cos_delta, double roughness);

/// The Torrance–Sparrow BRDF kz·F(β)·D(h)·G/(4·(n·l)·(n·e)) for unit l toward the light and the
/// point's n, e (scalar: without IZ, S, a); 0 where n·l ≤ 0 or n·e ≤ 0. F(β) follows
/// Material::k_psi: 1 for Constant (ideal mirror facets), fresnel_dielectric or fresnel_schlick
/// (not divided by F(0), so F ≤ 1 and the white furnace albedo ≤ 1). specular_term of a
/// TorranceSparrow material is this · (n·l) · IZ · S / a.
double torrance_sparrow_brdf(const SurfacePoint& s, const Vec3& l);

/// kt·It·C.
Rgb ambient_term(const SurfacePoint& s, const LightingSettings& set);
/// Diffuse plus specular term of one light (no lit/shadow switch; zero where n·l ≤ 0).
Rgb light_term(const SurfacePoint& s, const LightSample& light, const LightingSettings& set);
/// Idem, the diffuse and the specular part apart (Gouraud interpolates both; tests check each).
/// specular_term is also zero for kz = 0 (returned before any evaluation) and, for
/// Torrance–Sparrow, where n·e ≤ 0; for Phong where r·e ≤ 0.
Rgb diffuse_term(const SurfacePoint& s, const LightSample& light, const LightingSettings& set);
Rgb specular_term(const SurfacePoint& s, const LightSample& light, const LightingSettings& set);

/// ambient_term + Σ light_term over the lights flagged lit (lit[k] for lights[k]; missing = 0).
Rgb shade(const SurfacePoint& s, const std::vector<LightSample>& lights, const std::vector<char>& lit,
          const LightingSettings& set);

}  // namespace sciagraph::shade
