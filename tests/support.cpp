#include "support.h"

#include "sciagraph/core/generate.h"

#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <array>
#include <cstdlib>

namespace sciagraph::test {

TempDir::TempDir(const std::string& prefix) {
  if (const char* d = std::getenv("SCIAGRAPH_TEST_OUTPUT_DIR"); d && *d) {
    dir = d;
    keep = true;
  } else {
    dir = std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()));
  }
  std::filesystem::create_directories(dir);
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!keep) std::filesystem::remove_all(dir, ec);
}

RawMesh box(double x0, double y0, double z0, double x1, double y1, double z1, std::string name) {
  return make_box(x0, y0, z0, x1, y1, z1, true, name);
}

RawMesh ground(double x0, double y0, double x1, double y1, double z, bool down) {
  return make_quad(x0, y0, x1, y1, z, down, "ground");
}

RawMesh triangulated_cube(double x0, double y0, double z0, double e, Vec3d corner, std::string name) {
  RawMesh m;
  m.name = m.source = name;
  for (int i = 0; i < 8; ++i) m.vertices.push_back({x0 + e * (i & 1), y0 + e * ((i >> 1) & 1), z0 + e * ((i >> 2) & 1)});
  m.vertices[7] = corner;
  for (const auto& q : std::vector<std::array<int, 4>>{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
    m.faces.push_back({q[0], q[1], q[2]});
    m.faces.push_back({q[0], q[2], q[3]});
  }
  return m;
}

RawMesh polygons(const std::vector<std::vector<Vec3d>>& faces, std::string name) {
  return make_polygons(faces, name);
}

Scene random_city(int n, unsigned seed, double extent) { return generate_city(n, seed, extent); }

CheckCounts check_map(const Scene& scene, const OcclusionMap& map, int per_face, unsigned seed) {
  std::mt19937 rng(seed);
  MapCheck mc;
  mc.on_failure = [](const std::string& m) { BOOST_ERROR(m); };
  mc.on_disagreement = [](const std::string& m) { BOOST_ERROR(m); };
  const Light& light = scene.lights.at(static_cast<std::size_t>(map.light));
  check_map(scene, map, light, MapCheckOptions{per_face, 0, true}, rng, "light " + std::to_string(map.light), mc);
  return {mc.points, mc.on_boundary, mc.disagreements};
}

std::vector<OcclusionMap> check_scene(const Scene& scene, int per_face, unsigned seed) {
  std::vector<OcclusionMap> maps;
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    maps.push_back(compute_shadows(scene, static_cast<int>(l)));
    const CheckCounts c = check_map(scene, maps.back(), per_face, seed + static_cast<unsigned>(l));
    BOOST_CHECK_EQUAL(c.disagreements, 0);
  }
  return maps;
}

}  // namespace sciagraph::test
