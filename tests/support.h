// Test support: small exact scene builders, fixed-seed random scenes, rational point sampling,
// and the checks every light-pass test repeats (partition of each face, the exact oracle).
#pragma once

#include "sciagraph/polygons.h"
#include "sciagraph/scene.h"
#include "sciagraph/selftest.h"
#include "sciagraph/shadows.h"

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
/// Any polygon list as an open mesh.
RawMesh polygons(const std::vector<std::vector<Vec3d>>& faces, std::string name = "polys");

/// Deterministic city of n boxes on a ground quad (bench and tests share it).
Scene random_city(int n, unsigned seed, double extent = 0);

// Random rational points of a face: sciagraph::sample_face (selftest.h), shared with the library's
// selftest.

struct CheckCounts {
  long long points = 0, on_boundary = 0, disagreements = 0;
};

/// For every face: lit_area + shadow_area == area exactly, union(lit, shadow) == face and
/// lit ∩ shadow has zero area (exact Booleans), areas match the polygons. BOOST_CHECKs inside.
void check_partition(const Scene& scene, const ShadowMap& map);

/// At `per_face` sampled points of every face: the map's classification equals the oracle's.
CheckCounts check_oracle(const Scene& scene, const ShadowMap& map, int per_face, unsigned seed);

/// Full check of every light of a scene: partition + oracle; returns the maps.
std::vector<ShadowMap> check_scene(const Scene& scene, int per_face = 6, unsigned seed = 1);

}  // namespace sciagraph::test
