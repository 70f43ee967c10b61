// Test support: small exact scene builders, fixed-seed random scenes, rational point sampling,
// and the checks every light-pass test repeats (partition of each face, the exact oracle).
#pragma once

#include "sciagraph/core/polygons.h"
#include "sciagraph/core/scene.h"
#include "sciagraph/check/invariants.h"
#include "sciagraph/core/generate.h"
#include "sciagraph/light/occlusion.h"

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace sciagraph::test {

/// A fresh temporary directory for output files, removed afterwards; set
/// SCIAGRAPH_TEST_OUTPUT_DIR to keep the files (to look at an SVG, or open a .vtp in ParaView).
struct TempDir {
  std::filesystem::path dir;
  bool keep = false;
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

/// Axis-aligned box, closed, outward faces counter-clockwise seen from outside.
RawMesh box(double x0, double y0, double z0, double x1, double y1, double z1, std::string name = "box");
/// Quad (x0,y0)-(x1,y1) at height z, normal +z (or -z when down).
RawMesh ground(double x0, double y0, double x1, double y1, double z = 0, bool down = false);
/// A cube of 12 triangles, [x0, x0 + e] × [y0, y0 + e] × [z0, z0 + e], outward, its corner
/// (x0 + e, y0 + e, z0 + e) moved to `corner`: still closed and consistently oriented; pushed down
/// through the bottom face, it intersects itself.
RawMesh triangulated_cube(double x0, double y0, double z0, double e, Vec3d corner, std::string name = "cube");
/// Any polygon list as an open mesh.
RawMesh polygons(const std::vector<std::vector<Vec3d>>& faces, std::string name = "polys");

/// Deterministic city of n boxes on a ground quad (bench and tests share it).
Scene random_city(int n, unsigned seed, double extent = 0);

struct CheckCounts {
  long long points = 0, on_boundary = 0, disagreements = 0;
};

/// The map invariants (check/invariants.h) with `per_face` oracle samples per face: each
/// violation and each disagreement with the oracle is a BOOST_ERROR; fewer than a tenth (+1)
/// of the samples may fall on map boundaries.
CheckCounts check_map(const Scene& scene, const OcclusionMap& map, int per_face, unsigned seed);

/// check_map for every light of a scene (seed + light index); returns the maps.
std::vector<OcclusionMap> check_scene(const Scene& scene, int per_face = 6, unsigned seed = 1);

}  // namespace sciagraph::test
