#include "support.h"

#include "sciagraph/generate.h"

#include <boost/test/unit_test.hpp>

#include <unistd.h>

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

RawMesh polygons(const std::vector<std::vector<Vec3d>>& faces, std::string name) {
  return make_polygons(faces, name);
}

Scene random_city(int n, unsigned seed, double extent) { return generate_city(n, seed, extent); }

void check_partition(const Scene& scene, const ShadowMap& map) {
  BOOST_REQUIRE_EQUAL(map.faces.size(), scene.faces.size());
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    const FaceShadow& fs = map.faces[i];
    const FT fa = f.polygon.area();
    BOOST_TEST_CONTEXT("face " << i << " (id " << f.face_id << ")") {
      BOOST_CHECK(fs.area.planar == fa);
      BOOST_CHECK(fs.lit_area.planar + fs.shadow_area.planar == fa);
      BOOST_CHECK(fs.lit_area.planar == area(fs.lit));
      BOOST_CHECK(fs.shadow_area.planar == area(fs.shadow));
      BOOST_CHECK(CGAL::is_positive(area(fs.lit)) || fs.lit.empty());
      const Region face{PolygonWithHoles2(f.polygon)};
      BOOST_CHECK(union_area({fs.lit, fs.shadow, face}) == fa);  // nothing outside the face
      BOOST_CHECK(intersection_area(fs.lit, fs.shadow) == 0);
      if (fs.state != FaceState::Lit) BOOST_CHECK(fs.lit.empty());
    }
  }
}

CheckCounts check_oracle(const Scene& scene, const ShadowMap& map, int per_face, unsigned seed) {
  std::mt19937 rng(seed);
  CheckCounts c;
  const Light& light = scene.lights[map.light];
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    for (const Point2& p : sample_face(scene.faces[i], per_face, rng)) {
      ++c.points;
      const int in_shadow = locate(map.faces[i].shadow, p);
      const int in_lit = locate(map.faces[i].lit, p);
      if (in_shadow == 0 || in_lit == 0) { ++c.on_boundary; continue; }
      BOOST_TEST_CONTEXT("face " << i << " point " << p) {
        BOOST_CHECK((in_shadow == 1) != (in_lit == 1));  // exactly one of the two
        const bool oracle = oracle_in_shadow(scene, static_cast<int>(i), p, light);
        if (oracle != (in_shadow == 1)) ++c.disagreements;
        BOOST_CHECK_EQUAL(oracle, in_shadow == 1);
      }
    }
  }
  return c;
}

std::vector<ShadowMap> check_scene(const Scene& scene, int per_face, unsigned seed) {
  std::vector<ShadowMap> maps;
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    maps.push_back(compute_shadows(scene, static_cast<int>(l)));
    check_partition(scene, maps.back());
    const CheckCounts c = check_oracle(scene, maps.back(), per_face, seed + static_cast<unsigned>(l));
    BOOST_CHECK_EQUAL(c.disagreements, 0);
    BOOST_CHECK_LT(c.on_boundary, c.points / 10 + 1);
  }
  return maps;
}

}  // namespace sciagraph::test
