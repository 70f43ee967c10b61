// trace/surfaces.h — rays against the scene's algebraic surfaces (Scene::surfaces).
//
// Input: the surfaces (core/scene.h AlgebraicSurface: terms c_ijk, a bound) and rays o + t·d in
// doubles. The ray is substituted into Q and expanded exactly as the lecture writes it,
// Σ c_ijk (x_o + t x_d)^i (y_o + t y_d)^j (z_o + t z_d)^k, by binomial expansion of each factor and
// polynomial products (degree ≤ 8), to a polynomial in t; its smallest root inside the bound's
// parameter interval (the ray clipped to the box / sphere first) is the hit (trace/roots.h).
// A secondary ray that starts on surface k has the root t = 0 dropped by deflation
// (origin_on_surface), not by offsetting t by an epsilon; a tmin at which Q is zero within its
// rounding (a previous hit) is a root at the excluded end. Before the expansion the direction is
// made unit and the origin moved to the start of the clipped interval (far origins keep their
// digits); the returned t is in the caller's units. Normal: the gradient ∇Q at the point,
// normalized (outward: Q < 0 is inside). Thread-safe: const after construction.
// Output: t and the unit normal; a bounding box and a bounding sphere per surface (for the BVHs
// and the lecture's bounding-sphere test).
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/trace/roots.h"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of Vec3 wherever the stage is used

#include <array>
#include <vector>

namespace sciagraph::trace {

using Vec3 = Eigen::Vector3d;

/// Q(o + t·d) as a polynomial in t (degree ≤ the surface's degree; exact expansion in doubles).
Poly ray_polynomial(const AlgebraicSurface& s, const Vec3& o, const Vec3& d);
/// Q(p) and ∇Q(p).
double evaluate(const AlgebraicSurface& s, const Vec3& p);
Vec3 gradient(const AlgebraicSurface& s, const Vec3& p);

class SurfaceSet {
 public:
  /// `scene_box` (xmin ymin zmin xmax ymax zmax) bounds surfaces without a bound of their own
  /// whose preset is unbounded (cylinder, cone, a user polynomial): they are traced inside it.
  SurfaceSet(const std::vector<AlgebraicSurface>& surfaces, const std::array<double, 6>& scene_box);
  int size() const { return static_cast<int>(surfaces_.size()); }
  const AlgebraicSurface& surface(int k) const { return surfaces_[static_cast<std::size_t>(k)]; }
  /// Axis-aligned box enclosing the traced part of surface k.
  const std::array<double, 6>& box(int k) const { return boxes_[static_cast<std::size_t>(k)]; }
  /// Bounding sphere of the traced part of surface k (centre, radius).
  const Vec3& sphere_centre(int k) const { return centres_[static_cast<std::size_t>(k)]; }
  double sphere_radius(int k) const { return radii_[static_cast<std::size_t>(k)]; }

  /// The smallest t in (tmin, tmax] with Q_k(o + t·d) = 0 inside surface k's bound; false if none.
  /// origin_on_surface: o lies on surface k (a secondary ray from it): the root at 0 is deflated.
  bool intersect(int k, const Vec3& o, const Vec3& d, double tmin, double tmax, bool origin_on_surface,
                 double& t, RootStats* stats = nullptr) const;
  /// Unit outward normal ∇Q/|∇Q| at p (on surface k); (0,0,1) where the gradient vanishes.
  Vec3 normal(int k, const Vec3& p) const;

 private:
  std::vector<AlgebraicSurface> surfaces_;
  std::vector<std::array<double, 6>> boxes_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
};

}  // namespace sciagraph::trace
