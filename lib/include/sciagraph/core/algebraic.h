// algebraic.h — algebraic surfaces as the rest of the pipeline sees them: presets expanded into
// polynomial terms, and tessellations into meshes (the exact passes, view and render draw these;
// the ray tracer intersects the polynomial itself, trace/surfaces.h).
//
// Presets (scene files' "surfaces", io/scene_json.h), each Q < 0 inside:
//   sphere   centre c, radius r:            |p − c|² − r²
//   cylinder axis through c along unit a, radius r: |p − c|² − ((p − c)·a)² − r² (unbounded)
//   cone     apex c, unit axis a, half-angle θ: cos²θ·|p − c|² − ((p − c)·a)² (both nappes,
//            unbounded)
//   torus    centre c, axis +z (or a), radii R > r: (|p − c|² + R² − r²)² − 4R²|(p − c)_⊥|², ⊥ = the part perpendicular to the axis
//   steiner  Steiner's Roman surface scaled by s about c: x²y² + y²z² + z²x² − s·xyz (x, y, z
//            relative to c)
// Tessellation: sphere and torus by their parametrizations; the others (cylinder, cone, steiner,
// any polynomial) by marching tetrahedra over a grid on the surface's bounded box, the vertices
// placed on Q = 0 by bisection along the cell edges; triangles oriented outward (∇Q); a triangle
// whose centroid leaves the surface's Bound is dropped (a bounding sphere, a box cutting a
// parametric surface). The mesh's
// Mesh::surface names the surface; its faces are the tessellation, not the surface.
#pragma once

#include "sciagraph/core/scene.h"

#include <array>
#include <string>

namespace sciagraph {

/// Terms of a preset (see the contract), equal monomials merged, zero coefficients dropped.
/// \throws InputError on bad parameters (no file or element: the caller anchors it, as the scene
/// reader does at "surfaces[k]").
std::vector<AlgebraicSurface::Term> sphere_terms(const Vec3d& c, double r);
std::vector<AlgebraicSurface::Term> cylinder_terms(const Vec3d& c, const Vec3d& axis, double r);
std::vector<AlgebraicSurface::Term> cone_terms(const Vec3d& apex, const Vec3d& axis, double half_angle_deg);
std::vector<AlgebraicSurface::Term> torus_terms(const Vec3d& c, const Vec3d& axis, double R, double r);
std::vector<AlgebraicSurface::Term> steiner_terms(const Vec3d& c, double s);

/// Q(p) in doubles.
double evaluate_surface(const AlgebraicSurface& s, const Vec3d& p);

/// The box a surface is tessellated (and traced) in: its Bound, else the preset's natural box
/// (sphere, torus, steiner), else `fallback`.
std::array<double, 6> surface_box(const AlgebraicSurface& s, const std::array<double, 6>& fallback);

/// Tessellation of `s` (see the contract) as a RawMesh named after it, `resolution` cells along
/// the box's longest side (parametric presets: segments around). \throws InputError when the
/// tessellation is empty (no zero of Q in the box).
RawMesh tessellate(const AlgebraicSurface& s, const std::array<double, 6>& box, int resolution = 48);

}  // namespace sciagraph
