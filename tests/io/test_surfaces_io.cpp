// Scene files' "surfaces" (io/scene_json.h, docs/formats.md): presets and polynomials read,
// bounded, tessellated into meshes marked by Mesh::surface; the material key "mirror" and the
// .mtl illum models with ray-traced reflection; the bundled ray-tracing scenes (suite surfaces_io).
#include "sciagraph/core/algebraic.h"
#include "sciagraph/io/scene_json.h"

#include "io/mesh_readers.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

using namespace sciagraph;

namespace {

const std::string kData = SCIAGRAPH_DATA_DIR;

// A unit box mesh [0,1]³ scaled to [−2,2]×[−2,2]×[0,3] and `surfaces` as the scene's surfaces.
std::string scene_with(const std::string& surfaces, const std::string& extra = "") {
  return R"({"meshes": [{"name": "room",
      "vertices": [[-2,-2,0],[2,-2,0],[2,2,0],[-2,2,0],[-2,-2,3],[2,-2,3],[2,2,3],[-2,2,3]],
      "faces": [[0,3,2,1],[4,5,6,7],[0,1,5,4],[1,2,6,5],[2,3,7,6],[3,0,4,7]]}],
    "surfaces": )" + surfaces + extra + "}";
}

io::SceneFile parse(const std::string& text) { return io::parse_scene(text, "s.json", ""); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  BOOST_ERROR("expected InputError for " << text);
  return "";
}

#define CHECK_ERROR(text, part)                                                              \
  do {                                                                                       \
    const std::string m_ = error_of(text);                                                   \
    BOOST_CHECK_MESSAGE(m_.find(part) != std::string::npos, "message '" << m_ << "' lacks '" << part << "'"); \
  } while (0)

}  // namespace

BOOST_AUTO_TEST_SUITE(surfaces_io)

BOOST_AUTO_TEST_CASE(every_type_is_read_bounded_and_tessellated) {
  const io::SceneFile sf = parse(scene_with(R"([
    {"name": "ball", "type": "sphere", "centre": [0, 0, 1], "radius": 0.5, "material": {"kp": 0.9, "refractive_index": 1.5}},
    {"type": "cylinder", "centre": [1, 1, 0], "axis": [0, 0, 2], "radius": 0.3,
     "bound": {"box": [[0.5, 0.5, 0], [1.5, 1.5, 1]]}, "tessellation": 8},
    {"name": "cone", "type": "cone", "apex": [-1, 1, 1], "axis": [0, 0, 1], "half_angle_deg": 20,
     "bound": {"sphere": {"centre": [-1, 1, 0.5], "radius": 0.5}}, "tessellation": 8},
    {"name": "ring", "type": "torus", "centre": [0, -1, 1], "major_radius": 0.6, "minor_radius": 0.2, "tessellation": 16},
    {"name": "roman", "type": "steiner", "centre": [1, -1, 1], "scale": 1, "material": {"mirror": 0.5}, "tessellation": 8},
    {"name": "cyl2", "type": "cylinder", "centre": [-1, -1, 0], "radius": 0.2, "tessellation": 8},
    {"name": "poly", "type": "polynomial", "terms": [[2,0,0,1],[0,2,0,1],[0,0,2,0.5],[0,0,2,0.5],[0,0,0,-0.04],[1,1,1,0]],
     "bound": {"box": [[-0.5,-0.5,-0.5],[0.5,0.5,0.5]]}, "tessellation": 8}
  ])"));
  const Scene& s = sf.scene;
  BOOST_REQUIRE_EQUAL(s.surfaces.size(), 7u);
  BOOST_REQUIRE_EQUAL(s.meshes.size(), 8u);
  for (std::size_t k = 0; k < s.surfaces.size(); ++k) {
    const AlgebraicSurface& a = s.surfaces[k];
    BOOST_TEST_CONTEXT(a.name) {
      BOOST_REQUIRE_GE(a.mesh, 1);
      const Mesh& m = s.meshes[static_cast<std::size_t>(a.mesh)];
      BOOST_CHECK_EQUAL(m.surface, static_cast<int>(k));
      BOOST_CHECK_EQUAL(m.name, a.name);
      BOOST_CHECK_GT(m.face_count, 0);
      BOOST_CHECK(a.bound != AlgebraicSurface::Bound::None);  // every surface is bounded for the tracer
      BOOST_CHECK_EQUAL(a.where, "surfaces[" + std::to_string(k) + "]");
    }
  }
  BOOST_CHECK_EQUAL(s.meshes[0].surface, -1);
  BOOST_CHECK_EQUAL(s.surfaces[1].name, "surface1");  // the default name
  BOOST_CHECK_EQUAL(s.surfaces[0].kind, "sphere");
  // Presets fill their Bound with their box: the sphere's c ± r.
  BOOST_CHECK(s.surfaces[0].bound == AlgebraicSurface::Bound::Box);
  BOOST_CHECK_CLOSE(s.surfaces[0].box_lo[2], 0.5, 1e-9);
  BOOST_CHECK_CLOSE(s.surfaces[0].box_hi[0], 0.5, 1e-9);
  BOOST_CHECK_EQUAL(s.surfaces[0].material.kp, 0.9);
  BOOST_CHECK_EQUAL(s.meshes[static_cast<std::size_t>(s.surfaces[0].mesh)].material.refractive_index, 1.5);
  BOOST_CHECK_EQUAL(s.surfaces[4].material.mirror, 0.5);
  // A bound from the file is kept.
  BOOST_CHECK(s.surfaces[2].bound == AlgebraicSurface::Bound::Sphere);
  BOOST_CHECK_EQUAL(s.surfaces[2].radius, 0.5);
  BOOST_CHECK(s.surfaces[1].box_hi == (Vec3d{1.5, 1.5, 1}));
  // An unbounded cylinder without a bound: the scene's box (the meshes', [−2,2]²×[0,3]).
  BOOST_CHECK(s.surfaces[5].bound == AlgebraicSurface::Bound::Box);
  BOOST_CHECK(s.surfaces[5].box_lo == (Vec3d{-2, -2, 0}));
  BOOST_CHECK(s.surfaces[5].box_hi == (Vec3d{2, 2, 3}));
  // Polynomial terms: equal monomials merged (z² twice), zeros dropped (xyz): x² + y² + z² − 0.04.
  BOOST_CHECK_EQUAL(s.surfaces[6].terms.size(), 4u);
  BOOST_CHECK_EQUAL(s.surfaces[6].degree(), 2);
  BOOST_CHECK_SMALL(evaluate_surface(s.surfaces[6], {0.2, 0, 0}), 1e-15);
  // The tessellation's vertices are on the surface: the torus's (parametric) at a few ulps.
  const Mesh& ring = s.meshes[static_cast<std::size_t>(s.surfaces[3].mesh)];
  for (const Point3& p : ring.vertices)
    BOOST_CHECK_SMALL(evaluate_surface(s.surfaces[3], {CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                                       CGAL::to_double(p.z())}),
                      1e-12);
  BOOST_CHECK(ring.closed);  // add_mesh's verdict: the parametric torus is watertight
}

BOOST_AUTO_TEST_CASE(material_mirror_and_mtl_illum) {
  const io::SceneFile sf = parse(scene_with("[]", R"(, "materials": {"m": {"mirror": 0.9}})"));
  BOOST_CHECK(sf.scene.surfaces.empty());
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "material": {"mirror": 1.5}}])"),
              "surfaces[0].material.mirror: value 1.5 out of range [0, 1]");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "material": "steel"}])"),
              "surfaces[0].material: unknown material 'steel'");
  const auto mats = io::meshr::parse_mtl("t.mtl",
                                         "newmtl a\nKs 0.2 0.7 0.4\nillum 3\n"
                                         "newmtl b\nKs 0.2 0.7 0.4\nillum 2\n"
                                         "newmtl c\nKs 0.6 0.1 0.1\nillum 7\n"
                                         "newmtl d\nillum 5\n");
  BOOST_REQUIRE_EQUAL(mats.size(), 4u);
  BOOST_CHECK_EQUAL(mats[0].mirror, 0.7);  // max component of Ks
  BOOST_CHECK_EQUAL(mats[1].mirror, 0.0);  // illum 2: no ray-traced reflection
  BOOST_CHECK_EQUAL(mats[2].mirror, 0.6);
  BOOST_CHECK_EQUAL(mats[3].mirror, 0.0);  // no Ks
}

BOOST_AUTO_TEST_CASE(errors_name_the_key) {
  CHECK_ERROR(scene_with(R"([{"type": "torus", "major_radius": 1, "minor_radius": 0.2}, {"type": "torus", "major_radius": 1, "minor_radius": 1}])"),
              "s.json: surfaces[1].minor_radius: value 1 must be less than major_radius 1");
  CHECK_ERROR(scene_with(R"([{"type": "polynomial", "terms": [[5, 4, 0, 1]]}])"), "surfaces[0].terms[0]: term of degree 9 (at most 8)");
  CHECK_ERROR(scene_with(R"([{"type": "polynomial", "terms": [[-1, 0, 0, 1]]}])"), "surfaces[0].terms[0][0]: value -1 out of range [0, 8]");
  CHECK_ERROR(scene_with(R"([{"type": "polynomial", "terms": [[0, 0, 0, 1]]}])"), "surfaces[0].terms: the polynomial is constant");
  CHECK_ERROR(scene_with(R"([{"type": "polynomial", "terms": [[1, 0, 0]]}])"), "surfaces[0].terms[0]: expected a term [i, j, k, c]");
  CHECK_ERROR(scene_with(R"([{"type": "cylinder", "axis": [0, 0, 0], "radius": 1}])"), "surfaces[0].axis: zero vector");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": "1"}])"), "surfaces[0].radius: expected a number, got a string");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "colour": 1}])"), "surfaces[0].colour: unknown key");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "axis": [0, 0, 1]}])"),
              "surfaces[0].axis: not a key of a sphere (only of: cylinder, cone, torus)");
  CHECK_ERROR(scene_with(R"([{"type": "ellipsoid"}])"), "surfaces[0].type: unknown surface type 'ellipsoid'");
  CHECK_ERROR(scene_with(R"([{"type": "sphere"}])"), "surfaces[0]: a sphere needs \"radius\"");
  CHECK_ERROR(scene_with(R"([{"type": "cone", "half_angle_deg": 90}])"), "surfaces[0].half_angle_deg: value 90 out of range (0, 90)");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "bound": {"box": [[0,0,0],[1,0,1]]}}])"),
              "surfaces[0].bound.box[1][1]: the box's maximum 0 is not above its minimum 0");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "bound": {"box": [[0,0,0],[1,1,1]], "sphere": {"centre": [0,0,0], "radius": 1}}}])"),
              "surfaces[0].bound: give one of \"box\" and \"sphere\"");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "radius": 1, "tessellation": 2}])"), "surfaces[0].tessellation: value 2 out of range [4, 512]");
  CHECK_ERROR(scene_with(R"([{"type": "sphere", "centre": [9, 9, 9], "radius": 1, "bound": {"box": [[-1,-1,-1],[1,1,1]]}}])"),
              "surfaces[0]: the tessellation of surface 'surface0' is empty");
  // Unbounded, and the scene's box is flat (a ground plane only) or absent.
  CHECK_ERROR(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]]}],
                  "surfaces": [{"type": "cone", "half_angle_deg": 30}]})",
              "surfaces[0]: an unbounded cone needs a \"bound\": the scene's box (of its meshes) is flat along z");
  CHECK_ERROR(R"({"surfaces": [{"type": "polynomial", "terms": [[1,0,0,1]]}]})",
              "surfaces[0]: an unbounded polynomial needs a \"bound\"");
  // A scene of surfaces only is a scene.
  BOOST_CHECK_EQUAL(parse(R"({"surfaces": [{"type": "sphere", "radius": 1, "tessellation": 8}]})").scene.meshes.size(), 1u);
}

// The bundled ray-tracing scenes load, have their surfaces, and stay small once tessellated.
BOOST_AUTO_TEST_CASE(bundled_scenes) {
  const struct {
    const char* name;
    std::size_t surfaces;
  } scenes[] = {{"gallery", 6}, {"glass", 1}, {"water", 1}, {"mirrors", 2}};
  for (const auto& sc : scenes) {
    BOOST_TEST_CONTEXT(sc.name) {
      const io::SceneFile sf = io::read_scene(kData + "/scenes/" + sc.name + ".json");
      BOOST_CHECK_EQUAL(sf.scene.surfaces.size(), sc.surfaces);
      BOOST_CHECK_LT(sf.scene.faces.size(), 2000u);
      BOOST_CHECK_EQUAL(sf.scene.lights.size(), 2u);
    }
  }
  // The gallery's polynomial is of degree 6; the glass has r = 1.5, the water 1.33, the mirrors 0.9.
  const Scene g = io::read_scene(kData + "/scenes/gallery.json").scene;
  BOOST_CHECK_EQUAL(g.surfaces.back().degree(), 6);
  const Scene gl = io::read_scene(kData + "/scenes/glass.json").scene;
  BOOST_CHECK_EQUAL(gl.surfaces[0].material.refractive_index, 1.5);
  BOOST_CHECK_EQUAL(gl.surfaces[0].material.kp, 0.9);
  const Scene w = io::read_scene(kData + "/scenes/water.json").scene;
  bool water = false;
  for (const Mesh& m : w.meshes) water = water || (m.material.refractive_index == 1.33 && m.material.kp > 0);
  BOOST_CHECK(water);
  const Scene mi = io::read_scene(kData + "/scenes/mirrors.json").scene;
  int mirrors = 0;
  for (const Mesh& m : mi.meshes) mirrors += m.material.mirror == 0.9;
  BOOST_CHECK_EQUAL(mirrors, 2);
}

BOOST_AUTO_TEST_SUITE_END()
