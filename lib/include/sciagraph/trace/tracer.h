// trace/tracer.h — the lecture's ray tracer: rays from the eye through the pixel centres, at each
// hit a reflected and a transmitted ray (the binary ray tree), shadow rays toward the lights.
//
// Input: the scene (faces, algebraic surfaces, lights, materials), the exact camera (its lines of
// sight in doubles, shade/pixel_camera.h: the same pixel centres as the raster back end), an
// acceleration structure (trace/accel.h) and TraceOptions. At a hit the surface point is shaded
// with the raster back end's lighting models and textures (shade/lighting.h, shade/texture.h:
// one implementation): ambient + Σ over lights of the light's term, each scaled by its shadow
// ray's transmission — 0 behind an opaque face, the product of kp of the transparent faces
// crossed otherwise. Then the tree: a material with kp (transparency), refractive index r and
// mirror coefficient μ gives
//   I = (1 − kp)·((1 − μ)·I0 + μ·I_r) + kp·(F·I_r + (1 − F)·I_t),
// I0 the local shading, I_r the reflected ray's radiance (mirror direction of the ray about the
// normal), I_t the transmitted ray's (Snell: sin φ = r·sin η on entering, 1/r on leaving, by the
// side of the face the ray arrives from), F the unpolarized Fresnel reflectance at the interface
// (shade/lighting.h fresnel_dielectric; F = 0 for r = 1, so a thin sheet of r = 1 is the
// lecture's I = kp·Ib + (1 − kp)·I0; F = 1 under total internal reflection). The weights sum to 1,
// so a pixel is bounded by the scene's largest local radiance. Each ray carries its weight (the
// product of the weights down the tree); a branch is cast only while depth < max_depth and its
// weight ≥ min_weight; pruned branches add their weight to the pixel's pruned bound. Rays that
// leave the scene take the background (linear light). n×n supersampling averages n² rays per
// pixel at the centres of an n×n subgrid. Secondary rays skip their origin face / drop the
// surface's root at t = 0 (trace/accel.h): no epsilon, no acne.
// Output: a linear-light image (shade/render.h LinearImage, encoded by shade::encode), and per
// pixel centre the primary hit's face and its lit flags per light (for the cross-validation with
// the exact visible-face map, trace/crosscheck.h); the statistics (rays per tree level, shadow
// rays, pruned branches by depth and by weight, total internal reflections). Threads: rows in
// bands over `threads` (0 = every core); only doubles are read while tracing.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/shade/render.h"
#include "sciagraph/trace/accel.h"

#include <cstdint>
#include <vector>

namespace sciagraph {
struct Camera;
}

namespace sciagraph::shade {
class Textures;
}

namespace sciagraph::trace {

struct TraceOptions {
  int samples = 1;           ///< n: n×n rays per pixel (1 = the pixel centre)
  int max_depth = 5;         ///< tree levels below the primary ray (0 = primary rays only)
  double min_weight = 1e-3;  ///< branches of smaller weight are not cast
  AccelKind accel = default_accel();
  int threads = 0;           ///< 0 = every core
  bool textures = true;
  bool record = true;        ///< keep the primary hits (face, lit flags) per pixel
  /// The scene's It and d0 unless overridden (< 0 = the scene's), point-light attenuation.
  double ambient = -1, d0 = -1;
  shade::Attenuation attenuation = shade::Attenuation::Linear;
  std::array<std::uint8_t, 3> background{255, 255, 255};  ///< sRGB bytes
};

struct TraceStats {
  std::vector<long long> rays_per_level;  ///< [0] primary, [1] their children, …
  long long shadow_rays = 0;
  long long pruned_depth = 0, pruned_weight = 0;  ///< branches not cast
  long long total_internal_reflections = 0;
  long long surface_hits = 0, face_hits = 0, misses = 0;  ///< all rays of the tree
  double max_pruned_weight = 0;   ///< largest pruned weight of a pixel (sum over its rays / n²)
  double max_local_radiance = 0;  ///< bound on any ray's radiance (max over materials, lights)
  AccelCounters accel;
  int threads = 1;
  double seconds_build = 0, seconds_trace = 0, seconds_total = 0;
  long long rays() const;  ///< all rays of the trees (no shadow rays)
};

struct TraceResult {
  shade::LinearImage image;
  /// Per pixel (row-major) the face its centre's primary ray hits (-1: none, or the back of a
  /// one-sided face, which the exact view pass shows as nothing; -2: an algebraic surface), and
  /// bit l set when light l lights that point (the exact passes' rule: a one-sided face only on
  /// its front, a two-sided one on either side; shadow ray unblocked or transmitted > 0).
  std::vector<int> face;
  std::vector<std::uint32_t> lit;
  std::vector<float> pruned;  ///< per pixel: the pruned weight bound (sum of pruned weights / n²)
  TraceStats stats;
};

/// Trace the scene (see the contract). `textures` may be null. \throws InputError on bad options.
TraceResult trace(const Scene& scene, const Camera& camera, const TraceOptions& opt,
                  const shade::Textures* textures = nullptr);

/// One vertex of a ray's path (transmitted_path).
struct PathPoint {
  Vec3 p{0, 0, 0};      ///< the hit point
  Vec3 d_out{0, 0, 0};  ///< unit direction of the ray leaving it
  int face = -1, surface = -1;
  bool tir = false;     ///< totally reflected there (no transmitted ray)
};
/// The transmitted branch of one ray through the scene, for tests and explanations: from o along d,
/// at each hit the tracer's transmitted ray (Snell, as trace() refracts), or its reflected ray
/// under total internal reflection, up to `max_hits` hits; stops where the ray leaves the scene or
/// hits an opaque face (kp = 0: that hit is the last point, d_out its incoming direction).
std::vector<PathPoint> transmitted_path(const Scene& scene, const Vec3& o, const Vec3& d, int max_hits,
                                        AccelKind accel = default_accel());

/// Mirror direction of unit d about unit n (either side).
Vec3 reflect(const Vec3& d, const Vec3& n);
/// Snell refraction of unit d at a surface with unit normal n (facing the incoming side, d·n < 0)
/// from index n1 into n2: false under total internal reflection.
bool refract(const Vec3& d, const Vec3& n, double n1, double n2, Vec3& out);

}  // namespace sciagraph::trace
