// baselines.h — the floating-point shadow methods users would otherwise pick, in the project so
// that the exact pipeline can be measured against them (`sciagraph bench`, docs/benchmarks.md).
//
// Contract. Every method reads the scene's faces once as doubles (FloatScene) and answers, for
// one light, two questions with the exact pipeline's semantics (shadows.h): the 3D shadow area of
// every face, and whether a given point of a face is in shadow (attached shadow counts: a
// one-sided face turned away from the light, or edge-on, is wholly in shadow). Nothing here is
// exact, and nothing here throws for a geometric reason unless the method itself does (the
// floating-point polygon pipeline records CGAL's exceptions instead of passing them on).
// - shadow mapping: a depth map rendered from the light at resolution R (a sun: one orthographic
//   map fitted to the scene; a point light: a cube map of six R×R maps), read with a constant and
//   a slope-scaled depth bias, as a rasterizer does. Areas: the map read at about one sample per
//   texel the face covers (grid cell centres in the face's chart).
// - ray-sampled shadows: G×G grid samples per face (cell centres over the face's chart bounding
//   box that lie in the face), one shadow ray each through a BVH over the scene's triangles:
//   Embree when the build found it (SCIAGRAPH_HAS_EMBREE), else the project's own BVH. Area =
//   face area × shadowed fraction.
// - the polygon pipeline on a floating-point kernel (CGAL Epick, or Simple_cartesian<double>):
//   the exact pipeline's algorithm (cast the occluding part of each candidate face onto the
//   receiver's plane, join, intersect with the receiver) with doubles. CGAL's failed
//   preconditions and other exceptions are caught per receiver and counted; that receiver's area
//   is NaN. (A crash or a hang is not caught here: `sciagraph bench` runs risky cases in a child
//   process.)
#pragma once

#include "sciagraph/core/scene.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sciagraph::baselines {

/// A face as doubles. `tris` index `v` (a fan for a convex face, the exact triangulation else).
struct FloatFace {
  std::vector<Vec3d> v;               ///< corners: the outer ring (counter-clockwise seen from the
                                      ///< front), then the holes' vertices (Face::corner)
  int ring = 0;                       ///< the outer ring's vertex count (v[0 .. ring))
  std::vector<int> ring_ends;         ///< end of each ring in v (outer first, then the holes)
  bool holes = false;                 ///< the face has holes
  Vec3d n{0, 0, 1};                   ///< unit normal (front side)
  double d = 0;                       ///< plane: n·x + d = 0
  double area = 0;                    ///< 3D area
  int axis = 2, ua = 0, ub = 1;       ///< chart axes, as Face
  std::vector<std::array<int, 3>> tris;
  bool two_sided = false;
  int mesh_id = 0;
  std::array<double, 6> bbox{};       ///< xmin ymin zmin xmax ymax zmax
};

struct FloatScene {
  std::vector<FloatFace> faces;  ///< parallel to Scene::faces
  std::array<double, 6> bbox{};  ///< of all faces
};

/// The scene rounded once to doubles (the exact scene's faces, in order).
FloatScene to_float(const Scene& scene);

/// A light as doubles: unit direction toward the sun, or the point light's position.
struct FloatLight {
  bool sun = true;
  Vec3d dir{0, 0, 1};
  Vec3d pos{0, 0, 0};
};
FloatLight to_float(const Light& light);

/// Cell centres of a g×g grid over face f's chart bounding box that lie strictly inside the
/// face, lifted to its plane (each stands for the same area).
std::vector<Vec3d> grid_points(const FloatFace& f, int g);

/// A floating-point shadow method (see the contract). Use: run() once per light, then ask.
class Method {
 public:
  virtual ~Method() = default;
  /// "shadow-map", "ray-sampled", "float-epick", "float-cartesian".
  virtual std::string name() const = 0;
  /// The parameter as printed: "R=1024", "G=16", "" — and as a number (R, G, 0) for plots.
  virtual std::string parameter() const = 0;
  virtual double parameter_value() const = 0;
  /// Compute everything for one light (what the benchmark times). The method keeps what it
  /// needs: `fs` may go away after run().
  virtual void run(const Scene& scene, const FloatScene& fs, const Light& light) = 0;
  /// Per face, the estimated 3D shadow area; NaN where the method gave no answer.
  virtual const std::vector<double>& shadow_areas() const = 0;
  /// Is point p (on face `face`'s plane, inside it) in shadow? \pre run() was called.
  virtual bool in_shadow(int face, const Vec3d& p) const = 0;
  /// Exceptions caught during run() (the float polygon pipeline), with the first messages.
  virtual long long exceptions() const { return 0; }
  virtual std::vector<std::string> messages() const { return {}; }
  /// Engine detail for reports ("embree 3.13", "bvh", "epick", …).
  virtual std::string engine() const { return ""; }
};

struct ShadowMapOptions {
  int resolution = 1024;      ///< R: texels per side (per cube face for a point light)
  double constant_bias = 1.0; ///< in texel sizes (world units of one texel, at the face for a cube map)
  double slope_bias = 1.0;    ///< × texel size × tan(angle between the face normal and the light)
};
std::unique_ptr<Method> make_shadow_map(const ShadowMapOptions& opt = {});

/// G×G samples per face; `embree` false forces the project's own BVH.
std::unique_ptr<Method> make_ray_sampled(int grid, bool embree = true);
/// True when this build has Embree (the CMake option SCIAGRAPH_EMBREE found libembree3).
bool have_embree();

enum class FloatKernel { Epick, Cartesian };
std::unique_ptr<Method> make_float_pipeline(FloatKernel kernel);

}  // namespace sciagraph::baselines
