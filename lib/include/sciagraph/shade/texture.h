// shade/texture.h — the lecture's textures χ: values of colour, kr / kz / kp and perturbed normals
// over a surface, from images or procedures (docs/textures.md).
//
// Inputs: the scene's materials' TextureSpecs (core/scene.h), image files (PNG, read once through
// io, stored linear: sRGB-decoded for "color", as is for the others), and per shaded point its
// position, geometric normal, the face (for its UVs) and the pixel's footprint in texture space.
// Output: the SurfacePoint (shade/lighting.h) with its colour / coefficients multiplied by the
// textures' values and its normal perturbed by bump maps. Coordinates: a face with vertex UVs
// (Face::uv) gets the affine map of its plane onto (u, v) fitted to them (exact for triangles and
// for any polygon whose UVs are affine in its plane); the other mappings (planar, box,
// cylindrical, spherical, solid) use the point's position. Images wrap (repeat); v points up in
// the image (row 0 is the top, v = 1). Filtering: bilinear within a level, trilinear between the
// levels of a mip-map pyramid (box-filtered halvings), the level from the footprint (the larger
// axis of the pixel's texture-space parallelogram, in texels); a texel centre is returned exactly
// at footprint ≤ 1. Procedural 2D: checker, bricks (with mortar); 3D solid textures: wood (rings
// around the z axis through axis_origin, perturbed by noise), marble (a sine of x plus
// turbulence), noise — improved Perlin noise (Perlin 2002), deterministic. Bumps (Blinn 1978): the
// height map's gradient along the surface's (u, v) tangents tilts the normal, scaled by
// TextureSpec::strength; shading only — the exact maps never see it.
// Skip what a material does not use: a material without textures costs one branch.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/shade/lighting.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace sciagraph::shade {

/// An image in linear values, rows top to bottom, `channels` (1 or 3) floats per texel, with its
/// mip-map pyramid (level 0 = the image).
struct TextureImage {
  struct Level {
    int width = 0, height = 0;
    std::vector<float> texels;
  };
  int channels = 3;
  std::vector<Level> levels;
  /// Bilinear sample of one level at (u, v) ∈ R² (wrapped), channel values in `out`.
  void bilinear(int level, double u, double v, float* out) const;
  /// Trilinear sample at a footprint of `texels` level-0 texels per pixel.
  void sample(double u, double v, double footprint_texels, float* out) const;
};

/// Build the pyramid of an image given at level 0 (each level a 2×2 box filter of the last; odd
/// sizes round up, edges wrap).
void build_mipmaps(TextureImage& img);

/// Improved Perlin noise (Perlin 2002) at a point, in [−1, 1]; noise(integer lattice point) = 0.
double perlin_noise(double x, double y, double z);
/// Σ_k |noise(2^k p)| / 2^k over `octaves`.
double turbulence(const Vec3& p, int octaves);

/// Where a face's point is in texture space: the affine map of the face's plane fitted to its
/// vertex UVs (valid = false when the face has none, or they are degenerate), with the surface
/// tangents ∂p/∂u, ∂p/∂v (for bumps).
struct FaceUv {
  bool valid = false;
  Eigen::Matrix<double, 2, 3> A = Eigen::Matrix<double, 2, 3>::Zero();  ///< uv = A·p + b
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  Vec3 dpdu = Vec3::Zero(), dpdv = Vec3::Zero();
  Eigen::Vector2d at(const Vec3& p) const { return A * p + b; }
};
FaceUv fit_face_uv(const Face& f);

/// What the renderer knows of a shaded point.
struct TextureQuery {
  Vec3 p{0, 0, 0};        ///< position on the face
  Vec3 n{0, 0, 1};        ///< unit geometric (or interpolated) normal, viewer's side
  const Face* face = nullptr;
  const FaceUv* uv = nullptr;  ///< the face's fitted UV map (may be invalid / null)
  /// Position change per pixel step in x and y (on the face's plane), for the footprint.
  Vec3 dpdx = Vec3::Zero(), dpdy = Vec3::Zero();
};

/// How a point gets its texture coordinates (TextureSpec::mapping). Definitions, d = p − axis_origin,
/// before scale and offset: Uv (u, v) = FaceUv::at(p) (falls back to Box without a valid FaceUv);
/// Planar (x, y); Box the two axes other than the face's dominant normal axis, in increasing
/// order ((y, z), (x, z) or (x, y)); Cylindrical (φ/2π, d_z) with φ = atan2(d_y, d_x) ∈ [0, 2π);
/// Spherical (φ/2π, 1/2 + asin(d_z/|d|)/π) (v = 1 at the +z pole); Solid (s_x, s_y) of the solid
/// coordinates s = scale[0]·(p − axis_origin) + (offset, 0) that the 3D textures use. Then
/// u ← scale[0]·u + offset[0], v ← scale[1]·v + offset[1] (not for Solid, scaled already).
enum class Mapping { Uv, Planar, Box, Cylindrical, Spherical, Solid };
/// The mapping named `name`. \throws InputError("", where, "unknown mapping ...").
Mapping parse_mapping(const std::string& name, const std::string& where = "");

/// (u, v) at q.p under a mapping with spec's scale / offset / axis_origin, and the Jacobian
/// J = ∂(u, v)/∂p (rows: the gradients of u and v in space; for Uv, A of the FaceUv).
struct MappedUv {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Zero();
};
MappedUv map_uv(Mapping mapping, const TextureSpec& spec, const TextureQuery& q);
/// The solid coordinates s = scale[0]·(p − axis_origin) + (offset[0], offset[1], 0).
Vec3 solid_coordinates(const TextureSpec& spec, const Vec3& p);

/// Procedural patterns: each the weight of TextureSpec::color_b (colour = (1−w)·color_a + w·color_b).
/// Checker: w = 1 where floor(u) + floor(v) is odd, else 0; box-filtered over a footprint of
/// (wu, wv) in (u, v) units (0: point sample), which averages to 1/2 over large footprints.
double checker(double u, double v, double wu = 0, double wv = 0);
/// Bricks 1 unit wide and 1/2 high in (u, v), odd rows offset by 1/2, mortar joints
/// kMortar wide (centred on the cell borders): w = 1 in mortar, 0 on a brick.
constexpr double kMortar = 1.0 / 16;
double bricks(double u, double v);
/// The bricks' height map: 0 in mortar, 1 on a brick farther than kMortar / 2 from its
/// mortar, smoothstep between (a bevel).
double bricks_height(double u, double v);
/// Wood at solid coordinates s: rings around the z axis, t = |(s_x, s_y)| + noise(s)/4,
/// w = (1 − cos 2πt)/2 (0 at ring centres t ∈ Z: color_a, 1 between: color_b).
double wood(const Vec3& s);
/// Marble: w = (1 + sin(2π s_x + 4·turbulence(s, 6)))/2.
double marble(const Vec3& s);
/// Noise: w = (1 + noise(s))/2.
double noise_pattern(const Vec3& s);

/// The bumped normal (Blinn 1978) of a surface with unit normal n under a height field H(u, v)
/// (scene units) with derivatives (H_u, H_v), the mapping's Jacobian J: the displaced surface
/// p + H·n has the normal n − ∇_s H, ∇_s H = P·Jᵀ·(H_u, H_v), P = I − n nᵀ; normalized. n itself
/// (exactly) when the gradient is zero.
Vec3 bump_normal(const Vec3& n, const Eigen::Matrix<double, 2, 3>& J, double Hu, double Hv);

/// The textures of a scene, loaded once: images read and mip-mapped, specs resolved.
class Textures {
 public:
  /// Reads every image named by the scene's materials (meshes' and Scene::materials).
  /// \throws InputError naming the file and the material's texture (TextureSpec::where) when an
  /// image is missing or unreadable, or a source / mapping / target is unknown. Specs are found
  /// again by address in apply(): the scene's materials must outlive this object unchanged.
  explicit Textures(const Scene& scene);
  ~Textures();
  Textures(const Textures&) = delete;
  Textures& operator=(const Textures&) = delete;

  /// Does `mat` have any texture? (The renderer skips apply() otherwise.)
  static bool any(const Material& mat) { return !mat.textures.empty(); }
  /// Apply the textures of `mat` at `q` to `s` (colour, kr, kz, kp multiplied; target "opacity"
  /// (an .mtl map_d) multiplies 1 − kp instead; normal bumped:
  /// s.n = the bumped q.n, bumps applied in turn). `mat` is one of the scene's materials or a copy
  /// of one (a texture not seen by the constructor is resolved on the fly; an image not loaded
  /// then is an InputError).
  void apply(const Material& mat, const TextureQuery& q, SurfacePoint& s) const;

  /// Number of images loaded, texels in all their levels (for the summary).
  int images() const;
  long long texels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sciagraph::shade
