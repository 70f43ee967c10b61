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

/// The textures of a scene, loaded once: images read and mip-mapped, specs resolved.
class Textures {
 public:
  /// Reads every image named by the scene's materials (meshes' and Scene::materials).
  /// \throws InputError naming the file and the material's texture (TextureSpec::where) when an
  /// image is missing or unreadable, or a source / mapping / target is unknown.
  explicit Textures(const Scene& scene);
  ~Textures();
  Textures(const Textures&) = delete;
  Textures& operator=(const Textures&) = delete;

  /// Does `mat` have any texture? (The renderer skips apply() otherwise.)
  static bool any(const Material& mat) { return !mat.textures.empty(); }
  /// Apply the textures of `mat` at `q` to `s` (colour, kr, kz, kp multiplied; normal bumped).
  void apply(const Material& mat, const TextureQuery& q, SurfacePoint& s) const;

  /// Number of images loaded, texels in all their levels (for the summary).
  int images() const;
  long long texels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sciagraph::shade
