// core/generate.h — deterministic generated scenes (benchmarks, tests, `sciagraph` demos) and
// random exact sample points of faces (the oracle checks).
//
// Outputs RawMesh / Scene values built from doubles that are exact in binary (the generator
// draws from std::mt19937 and rounds to multiples of 1/64, so every run on every machine gives the
// same exact scene). Nothing here is approximate once built.
#pragma once

#include "sciagraph/core/scene.h"

#include <random>
#include <vector>

namespace sciagraph {

/// Axis-aligned box; faces counter-clockwise seen from outside: bottom (if any), top, then the
/// walls -y, +x, +y, -x. Without the bottom it is "roof + 4 walls", capped by its base.
RawMesh make_box(double x0, double y0, double z0, double x1, double y1, double z1,
                 bool bottom = true, const std::string& name = "box");

/// Quad (x0,y0)-(x1,y1) at height z, normal +z (or -z when `down`).
RawMesh make_quad(double x0, double y0, double x1, double y1, double z = 0, bool down = false,
                  const std::string& name = "quad");

/// An open mesh of the given polygons, each with its own vertices (no sharing).
RawMesh make_polygons(const std::vector<std::vector<Vec3d>>& faces, const std::string& name = "polygons");

/// A city of n random boxes (roof + 4 walls, sizes 4..20, heights 3..40) on one ground quad
/// (face 0), spread over extent × extent (0: 30·sqrt(n)). 5n + 1 faces. No lights.
Scene generate_city(int n, unsigned seed = 1, double extent = 0, bool bottoms = false);

/// A "realistic" city for stress and bench: what real LoD2 data has and boxes lack.
struct RealisticCityOptions {
  int buildings = 100;     ///< building sites (each one of the kinds below)
  unsigned seed = 1;
  bool triangulate = false;  ///< every polygon fan-triangulated (as converted LoD2 data is)
  bool one_mesh = false;     ///< all buildings in one mesh (else one mesh per building part)
};

/// Building sites on a grid of 40 × 40 plots on a ground quad (face 0), each one of: a row of
/// 2–5 gabled houses sharing walls (coplanar touching walls of different parts, stepped eaves);
/// an L-shaped building of two overlapping boxes (faces inside the other part); a courtyard
/// block of four boxes touching along wall segments; a hipped-roof house; a gabled house with a
/// lean-to against its south wall. Sizes and heights random, on the grid of multiples of 1/64
/// (exact in binary, the same scene on every machine). Parts are closed solids without a bottom
/// (capped by the ground), faces counter-clockwise seen from outside. No lights.
Scene generate_realistic_city(const RealisticCityOptions& opt);

/// Random rational points strictly inside face f's chart polygon: random integer barycentric
/// weights over its triangulation (a fan when convex), so the points are exact and almost never
/// on lattice lines. Deterministic for a given generator state.
std::vector<Point2> sample_face(const Face& f, int count, std::mt19937& rng);

/// Random rational points strictly inside a convex piece without holes (a fan over its non-zero
/// triangles, integer barycentric weights); none for a piece with holes or not convex.
std::vector<Point2> sample_piece(const PolygonWithHoles2& piece, int count, std::mt19937& rng);

}  // namespace sciagraph
