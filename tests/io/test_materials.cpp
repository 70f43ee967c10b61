// Tests of the input side of materials and textures (suite materials_io): the scene file's
// material keys (shading models, k(ψ), textures), per-face materials and UVs, "shading"; OBJ `vt`,
// `mtllib`, `usemtl` and the .mtl mapping (io/mtl.cpp); add_mesh carrying them onto the faces
// (Face::material, Face::uv), also through a mirroring transform and a triangulated face.
#include "sciagraph/io/mesh.h"
#include "sciagraph/io/png.h"
#include "sciagraph/io/scene_json.h"

#include "io/mesh_readers.h"
#include "support.h"

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace fs = std::filesystem;
using namespace sciagraph;

namespace {

const std::string kData = SCIAGRAPH_DATA_DIR;

std::string write(const test::TempDir& t, const std::string& name, const std::string& content) {
  std::ofstream(t.file(name), std::ios::binary) << content;
  return t.file(name);
}

// A 2 × 2 PNG (io::write_png), a texture file that exists.
std::string write_texture(const test::TempDir& t, const std::string& name) {
  Image img;
  img.width = img.height = 2;
  img.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  io::write_png(t.file(name), img);
  return t.file(name);
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// The message of the InputError f throws (a failure, and "", when it throws none).
template <class F>
std::string input_error(F&& f) {
  std::string msg;
  BOOST_CHECK_EXCEPTION(f(), InputError, [&](const InputError& e) { return !(msg = e.what()).empty(); });
  return msg;
}

#define CHECK_CONTAINS(msg, part)                                                                            \
  BOOST_CHECK_MESSAGE(std::string(msg).find(part) != std::string::npos, "message '" << (msg) << "' lacks '" \
                                                                                    << (part) << "'")

// Every face's corner k has the UV given for its vertex f.vidx[k] (by mesh vertex index).
void check_corner_uvs(const Scene& s, const std::map<int, std::array<double, 2>>& uv_of_vertex) {
  for (const Face& f : s.faces) {
    BOOST_REQUIRE_EQUAL(f.uv.size(), f.vertices.size());
    for (std::size_t k = 0; k < f.vidx.size(); ++k) {
      const auto it = uv_of_vertex.find(f.vidx[k]);
      BOOST_REQUIRE(it != uv_of_vertex.end());
      BOOST_CHECK(f.uv[k] == it->second);
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(materials_io)

// Every new key of the scene file read back with its value (==: the doubles as written).
BOOST_AUTO_TEST_CASE(scene_file_material_keys) {
  test::TempDir t("materials_io");
  const std::string png = write_texture(t, "brick.png");
  fs::create_directories(t.dir / "tex");
  write_texture(t, "tex/bump.png");
  const std::string scene = write(t, "scene.json", R"({
    "shading": {"ambient": 0.25, "d0": 3.5, "attenuation": "inverse-square"},
    "materials": {
      "brick": {"kr": 0.6, "color": [0.6, 0.3, 0.2], "specular": "torrance-sparrow", "k_psi": "schlick",
                "roughness": 0.15, "specular_color": [1, 0.9, 0.8], "two_sided": true, "refractive_index": 1.5,
                "textures": [
                  {"target": "color", "source": "brick.png", "mapping": "uv", "scale": [2, 4], "offset": [0.5, 0.25]},
                  {"target": "bump", "source": "tex/../tex/bump.png", "strength": 0.02, "scale": 3}
                ]},
      "wood": {"kz": 0.3, "k_psi": "fresnel",
               "textures": [{"source": "wood", "axis_origin": [1, 2, 0], "color_a": [0.6, 0.4, 0.2],
                             "color_b": [0.3, 0.2, 0.1], "scale": 0.5}]},
      "tiles": {"textures": [{"source": "checker", "mapping": "box", "target": "kr"}]}
    },
    "meshes": [{"name": "wall", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "faces": [[0,1,2,3]],
                "material": "brick"},
               {"name": "floor", "vertices": [[0,0,-1],[1,0,-1],[1,1,-1]], "faces": [[0,1,2]], "material": "wood"},
               {"name": "tiles", "vertices": [[0,0,-2],[1,0,-2],[1,1,-2]], "faces": [[0,1,2]],
                "material": {"textures": [{"source": "marble", "mapping": "solid", "target": "kz"}],
                             "specular": "phong", "k_psi": "constant"}}]
  })");
  const io::SceneFile sf = io::read_scene(scene);
  BOOST_CHECK_EQUAL(sf.scene.ambient, 0.25);
  BOOST_CHECK_EQUAL(sf.scene.d0, 3.5);
  BOOST_CHECK_EQUAL(sf.shading.attenuation, "inverse-square");
  BOOST_REQUIRE_EQUAL(sf.scene.meshes.size(), 3u);

  const Material& b = sf.scene.meshes[0].material;
  BOOST_CHECK_EQUAL(b.name, "brick");
  BOOST_CHECK(b.specular == Material::Specular::TorranceSparrow);
  BOOST_CHECK(b.k_psi == Material::KPsi::Schlick);
  BOOST_CHECK_EQUAL(b.roughness, 0.15);
  BOOST_CHECK(b.specular_color == (Vec3d{1, 0.9, 0.8}));
  BOOST_CHECK(b.two_sided);
  BOOST_CHECK_EQUAL(b.refractive_index, 1.5);
  BOOST_REQUIRE_EQUAL(b.textures.size(), 2u);
  const TextureSpec& c = b.textures[0];
  BOOST_CHECK_EQUAL(c.target, "color");
  BOOST_CHECK_EQUAL(c.source, absolute(png));  // relative to the scene file, stored absolute
  BOOST_CHECK(fs::path(c.source).is_absolute());
  BOOST_CHECK_EQUAL(c.mapping, "uv");
  BOOST_CHECK((c.scale == std::array<double, 2>{2, 4}));
  BOOST_CHECK((c.offset == std::array<double, 2>{0.5, 0.25}));
  BOOST_CHECK_EQUAL(c.where, "materials.brick.textures[0]");
  const TextureSpec& bump = b.textures[1];
  BOOST_CHECK_EQUAL(bump.target, "bump");
  BOOST_CHECK_EQUAL(bump.source, absolute(t.file("tex/bump.png")));  // normalized
  BOOST_CHECK_EQUAL(bump.strength, 0.02);
  BOOST_CHECK((bump.scale == std::array<double, 2>{3, 3}));  // a number scales both axes
  BOOST_CHECK_EQUAL(bump.where, "materials.brick.textures[1]");

  const Material& w = sf.scene.meshes[1].material;
  BOOST_CHECK(w.specular == Material::Specular::Phong);  // the default
  BOOST_CHECK(w.k_psi == Material::KPsi::Fresnel);
  BOOST_CHECK_EQUAL(w.kz, 0.3);
  BOOST_REQUIRE_EQUAL(w.textures.size(), 1u);
  BOOST_CHECK_EQUAL(w.textures[0].source, "wood");
  BOOST_CHECK_EQUAL(w.textures[0].mapping, "solid");  // a 3D texture's default mapping
  BOOST_CHECK_EQUAL(w.textures[0].target, "color");
  BOOST_CHECK(w.textures[0].axis_origin == (Vec3d{1, 2, 0}));
  BOOST_CHECK(w.textures[0].color_a == (Vec3d{0.6, 0.4, 0.2}));
  BOOST_CHECK(w.textures[0].color_b == (Vec3d{0.3, 0.2, 0.1}));
  BOOST_CHECK((w.textures[0].scale == std::array<double, 2>{0.5, 0.5}));

  const Material& m = sf.scene.meshes[2].material;
  BOOST_REQUIRE_EQUAL(m.textures.size(), 1u);
  BOOST_CHECK_EQUAL(m.textures[0].source, "marble");
  BOOST_CHECK_EQUAL(m.textures[0].target, "kz");
  BOOST_CHECK_EQUAL(m.textures[0].where, "meshes[2].material.textures[0]");
}

// Without "shading" the Scene keeps its defaults; the writers' and rasters' defaults are these.
BOOST_AUTO_TEST_CASE(scene_file_shading_defaults) {
  const io::SceneFile sf =
      io::parse_scene(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]]}]})", "s.json", ".");
  BOOST_CHECK_EQUAL(sf.scene.ambient, 1.0);
  BOOST_CHECK_EQUAL(sf.scene.d0, 1.0);
  BOOST_CHECK_EQUAL(sf.shading.attenuation, "linear");
  BOOST_CHECK(sf.scene.meshes[0].material.textures.empty());
}

// Bad values of the new keys: one-line errors naming the key path.
BOOST_AUTO_TEST_CASE(scene_file_material_errors) {
  auto parse = [](const std::string& material) {
    return input_error([&] {
      io::parse_scene(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]], "material": )" +
                          material + "}]}",
                      "s.json", ".");
    });
  };
  CHECK_CONTAINS(parse(R"({"specular": "blinn"})"),
                 "s.json: meshes[0].material.specular: unknown specular model 'blinn' (expected \"phong\" or \"torrance-sparrow\")");
  CHECK_CONTAINS(parse(R"({"roughness": 0})"), "meshes[0].material.roughness: value 0 out of range (0, 1]");
  CHECK_CONTAINS(parse(R"({"specular_color": [1, 2, 0]})"), "meshes[0].material.specular_color[1]: value 2 out of range [0, 1]");
  CHECK_CONTAINS(parse(R"({"textures": {"source": "checker"}})"), "meshes[0].material.textures: expected an array, got an object");
  CHECK_CONTAINS(parse(R"({"textures": [{"target": "color"}]})"), "meshes[0].material.textures[0]: texture without \"source\"");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "checker", "target": "kd"}]})"),
                 "meshes[0].material.textures[0].target: unknown texture target 'kd'");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "checker", "mapping": "solid"}]})"),
                 "meshes[0].material.textures[0].mapping: the solid mapping is for the 3D textures");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "marble", "mapping": "uv"}]})"),
                 "textures[0].mapping: 'marble' is a 3D solid texture");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "bricks", "scale": [1, 0]}]})"),
                 "meshes[0].material.textures[0].scale[1]: zero texture scale");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "bricks", "offset": [1]}]})"),
                 "textures[0].offset: expected 2 numbers [ou, ov], got 1");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "bricks", "colour_a": [1, 1, 1]}]})"),
                 "meshes[0].material.textures[0].colour_a: unknown key");
  CHECK_CONTAINS(parse(R"({"textures": [{"source": "no_such.png"}]})"), "meshes[0].material.textures[0].source: texture file '");
  const std::string shading = input_error([] {
    io::parse_scene(R"({"shading": {"attenuation": "quadratic"}, "meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]]}]})",
                    "s.json", ".");
  });
  CHECK_CONTAINS(shading, "s.json: shading.attenuation: unknown attenuation 'quadratic' (expected \"linear\" or \"inverse-square\")");
  CHECK_CONTAINS(input_error([] {
                   io::parse_scene(R"({"shading": {"d0": -1}, "meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]]}]})",
                                   "s.json", ".");
                 }),
                 "shading.d0: value -1 out of range: must be >= 0");
}

// face_materials: a name (one Scene::materials entry however often it is used), an object, null
// (the mesh's material); uv per vertex onto each face's corners.
BOOST_AUTO_TEST_CASE(scene_file_face_materials_and_uv) {
  const io::SceneFile sf = io::parse_scene(R"({
    "materials": {"red": {"color": [1, 0, 0], "kz": 0.5}},
    "meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[2,0,0],[2,1,0],[3,0,0]],
                "faces": [[0,1,2,3], [1,4,5,2], [4,6,5], [0,3,2]],
                "uv": [[0,0],[0.5,0],[0.5,1],[0,1],[1,0],[1,1],[1.5,0.1]],
                "material": {"name": "base", "kr": 0.4},
                "face_materials": ["red", {"name": "blue", "color": [0, 0, 1]}, null, "red"]}]
  })", "s.json", ".");
  const Scene& s = sf.scene;
  BOOST_REQUIRE_EQUAL(s.faces.size(), 4u);
  BOOST_REQUIRE_EQUAL(s.materials.size(), 2u);  // red once, blue
  BOOST_CHECK_EQUAL(s.faces[0].material, 0);
  BOOST_CHECK_EQUAL(s.faces[1].material, 1);
  BOOST_CHECK_EQUAL(s.faces[2].material, -1);
  BOOST_CHECK_EQUAL(s.faces[3].material, 0);
  BOOST_CHECK_EQUAL(s.material_of(s.faces[0]).name, "red");
  BOOST_CHECK_EQUAL(s.material_of(s.faces[0]).kz, 0.5);
  BOOST_CHECK(s.material_of(s.faces[1]).color == (Vec3d{0, 0, 1}));
  BOOST_CHECK_EQUAL(s.material_of(s.faces[2]).name, "base");
  BOOST_CHECK_EQUAL(s.material_of(s.faces[2]).kr, 0.4);
  check_corner_uvs(s, {{0, {0, 0}}, {1, {0.5, 0}}, {2, {0.5, 1}}, {3, {0, 1}}, {4, {1, 0}}, {5, {1, 1}}, {6, {1.5, 0.1}}});
  BOOST_CHECK((s.faces[2].uv == std::vector<std::array<double, 2>>{{1, 0}, {1.5, 0.1}, {1, 1}}));

  // Errors: count, entry type, unknown name, uv on a file mesh.
  const std::string mesh = R"("vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]])";
  auto err = [&](const std::string& extra) {
    return input_error([&] { io::parse_scene(R"({"meshes": [{)" + mesh + ", " + extra + "}]}", "s.json", "."); });
  };
  CHECK_CONTAINS(err(R"("face_materials": [null, null])"), "s.json: meshes[0].face_materials: 2 entries for 1 faces");
  CHECK_CONTAINS(err(R"("face_materials": [3])"),
                 "meshes[0].face_materials[0]: expected a material object, the name of one in \"materials\" or null, got an integer");
  CHECK_CONTAINS(err(R"("face_materials": ["steel"])"), "meshes[0].face_materials[0]: unknown material 'steel'");
  CHECK_CONTAINS(err(R"("face_materials": [{"kzz": 1}])"), "meshes[0].face_materials[0].kzz: unknown key");
  CHECK_CONTAINS(err(R"("uv": [[0, 0], [1, 0], [1]])"), "meshes[0].uv[2]: expected 2 numbers [u, v], got 1");
  CHECK_CONTAINS(input_error([&] {
                   io::parse_scene(R"({"meshes": [{"file": "meshes/cube.obj", "uv": [[0, 0]]}]})", "s.json", kData);
                 }),
                 "meshes[0].uv: only for inline meshes");
}

// A mirroring transform reverses every face: each corner keeps its texture coordinates.
BOOST_AUTO_TEST_CASE(scene_file_uv_through_a_mirror) {
  const io::SceneFile sf = io::parse_scene(R"({
    "meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "faces": [[0,1,2,3]],
                "uv": [[0.1,0.2],[0.9,0.2],[0.9,0.8],[0.1,0.8]], "transform": {"scale": [-1, 1, 1]}}]
  })", "s.json", ".");
  const Face& f = sf.scene.faces.at(0);
  BOOST_CHECK(f.vidx == (std::vector<int>{3, 2, 1, 0}));
  check_corner_uvs(sf.scene, {{0, {0.1, 0.2}}, {1, {0.9, 0.2}}, {2, {0.9, 0.8}}, {3, {0.1, 0.8}}});
  BOOST_CHECK(f.vertices[0] == Point3(0, 1, 0) && f.vertices[1] == Point3(-1, 1, 0));  // mirrored: x -> -x
}

// The .mtl mapping (docs/formats.md): each statement's effect on the Material.
BOOST_AUTO_TEST_CASE(mtl_mapping) {
  test::TempDir t("materials_io");
  const std::string kd = write_texture(t, "kd.png");
  write_texture(t, "bump map.png");
  write_texture(t, "spec.png");
  write_texture(t, "alpha.png");
  const std::string mtl = write(t, "m.mtl",
                                "# materials\n"
                                "newmtl brick\n"
                                "  Kd 0.6 0.3 0.2\n"
                                "Ka 0.3 0.3 0.6\n"
                                "Ks 0.5 0.25 0.1   # a comment\n"
                                "Ns 500\n"
                                "d 0.25\n"
                                "Ni 1.5\n"
                                "illum 2\n"
                                "Ke 0 0 0\n"
                                "map_Kd -s 2 3 1 -o 0.5 0.25 -clamp on kd.png\n"
                                "map_bump -bm 0.1 bump map.png\n"
                                "MAP_KS -mm 0 1 spec.png\n"
                                "map_d -imfchan m alpha.png\n"
                                "\n"
                                "newmtl matte\n"
                                "Kd 0.5\n"
                                "Ks 0.4 0.4 0.4\n"
                                "illum 1\n"
                                "Tr 0.4\n"
                                "Ns 0\n"
                                "newmtl defaults\n");
  const std::vector<Material> ms = io::meshr::read_mtl(mtl);
  BOOST_REQUIRE_EQUAL(ms.size(), 3u);
  const Material& b = ms[0];
  BOOST_CHECK_EQUAL(b.name, "brick");
  BOOST_CHECK(b.color == (Vec3d{0.6, 0.3, 0.2}));
  BOOST_CHECK_EQUAL(b.kr, 1.0);
  BOOST_CHECK_EQUAL(b.kt, (0.3 + 0.3 + 0.6) / 3);
  BOOST_CHECK_EQUAL(b.kz, 0.5);  // max(Ks)
  BOOST_CHECK(b.specular_color == (Vec3d{1, 0.25 / 0.5, 0.1 / 0.5}));
  BOOST_CHECK_EQUAL(b.m, 200.0);  // Ns 500 clamped
  BOOST_CHECK_EQUAL(b.kp, 0.75);  // 1 − d
  BOOST_CHECK_EQUAL(b.refractive_index, 1.5);
  BOOST_REQUIRE_EQUAL(b.textures.size(), 4u);
  BOOST_CHECK_EQUAL(b.textures[0].target, "color");
  BOOST_CHECK_EQUAL(b.textures[0].mapping, "uv");
  BOOST_CHECK_EQUAL(b.textures[0].source, absolute(kd));
  BOOST_CHECK((b.textures[0].scale == std::array<double, 2>{2, 3}));
  BOOST_CHECK((b.textures[0].offset == std::array<double, 2>{0.5, 0.25}));
  BOOST_CHECK_EQUAL(b.textures[0].where, mtl + ": line 11");
  BOOST_CHECK_EQUAL(b.textures[1].target, "bump");
  BOOST_CHECK_EQUAL(b.textures[1].strength, 0.1);
  BOOST_CHECK_EQUAL(b.textures[1].source, absolute(t.file("bump map.png")));  // a name with a space
  BOOST_CHECK_EQUAL(b.textures[2].target, "kz");
  BOOST_CHECK_EQUAL(b.textures[3].target, "opacity");
  const Material& m = ms[1];
  BOOST_CHECK(m.color == (Vec3d{0.5, 0.5, 0.5}));  // Kd r = r r r
  BOOST_CHECK_EQUAL(m.kz, 0.0);                    // illum 1: no highlight, whatever Ks says
  BOOST_CHECK_EQUAL(m.kp, 0.4);                    // Tr
  BOOST_CHECK_EQUAL(m.m, 1.0);                     // Ns 0 clamped
  const Material& d = ms[2];
  const Material def;
  BOOST_CHECK_EQUAL(d.name, "defaults");
  BOOST_CHECK(d.color == def.color);
  BOOST_CHECK_EQUAL(d.kr, def.kr);
  BOOST_CHECK_EQUAL(d.kz, def.kz);
  BOOST_CHECK(d.textures.empty());

  // Malformed statements: the .mtl file and its line.
  auto err = [&](const std::string& text) {
    const std::string p = write(t, "bad.mtl", text);
    return input_error([&] { io::meshr::read_mtl(p); });
  };
  CHECK_CONTAINS(err("Kd 1 1 1\n"), "bad.mtl: line 1: 'Kd' before the first newmtl");
  CHECK_CONTAINS(err("newmtl a\nKd 1 1\n"), "bad.mtl: line 2: Kd needs 1 or 3 values (r [g b]), got 2");
  CHECK_CONTAINS(err("newmtl a\nKs 0.5 1.5 0\n"), "bad.mtl: line 2: Ks value 1.5 out of range [0, 1]");
  CHECK_CONTAINS(err("newmtl a\nKd spectral x.rfl\n"), "line 2: Kd spectral colours are not supported");
  CHECK_CONTAINS(err("newmtl a\nd 1.5\n"), "bad.mtl: line 2: d value 1.5 out of range [0, 1]");
  CHECK_CONTAINS(err("newmtl a\nNi 0\n"), "bad.mtl: line 2: Ni value 0 out of range: must be > 0");
  CHECK_CONTAINS(err("newmtl a\nillum 12\n"), "bad.mtl: line 2: illum needs one integer in [0, 10], got '12'");
  CHECK_CONTAINS(err("newmtl a\nnewmtl b\nnewmtl a\n"), "bad.mtl: line 3: material 'a' defined twice (first at line 1)");
  CHECK_CONTAINS(err("newmtl a\nmap_Kd -s kd.png\n"), "bad.mtl: line 2: texture option -s needs a number");
  CHECK_CONTAINS(err("newmtl a\nmap_Kd -o 1\n"), "bad.mtl: line 2: map_Kd without a file name");
  CHECK_CONTAINS(err("newmtl a\nmap_Kd missing.png\n"), "bad.mtl: line 2: texture file '" + absolute(t.file("missing.png")) + "' not found");
  CHECK_CONTAINS(err("newmtl a\nmap_Kd -zz 1 kd.png\n"), "bad.mtl: line 2: unknown texture option '-zz'");
}

// An OBJ with vt, mtllib and usemtl: RawMesh fields, then the faces after add_mesh (a non-planar
// quad triangulated: each triangle's corners keep their vt).
BOOST_AUTO_TEST_CASE(obj_uv_and_materials) {
  test::TempDir t("materials_io");
  fs::create_directories(t.dir / "lib");
  write_texture(t, "lib/wall.png");
  write(t, "lib/a.mtl", "newmtl wall\nKd 0.9 0.8 0.7\nmap_Kd wall.png\n");  // relative to the .mtl
  write(t, "b.mtl", "newmtl roof\nKd 0.5 0.1 0.1\nKs 0.2 0.2 0.2\nNs 50\n");
  const std::string obj = write(t, "house.obj",
                                "mtllib lib/a.mtl b.mtl\n"
                                "v 0 0 0\nv 1 0 0\nv 1 1 1\nv 0 1 0\n"  // 1-4: a non-planar quad
                                "v 2 0 0\nv 3 0 0\nv 3 1 0\n"           // 5-7
                                "vt 0.1 0.2\nvt 0.9 0.2 0\nvt 0.9 0.8\nvt 0.1 0.8\nvt 0.3\n"
                                "vn 0 0 1\n"
                                "f 5 6 7\n"                              // before any usemtl, no vt
                                "usemtl roof\n"
                                "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                                "usemtl wall\n"
                                "f 5/-1 6/1 7/2\n"                       // relative vt: -1 = the 5th
                                "f 5//1 6//1 7//1\n"                     // v//vn: no vt
                                "usemtl roof\n"
                                "f 5/5 6/1 7\n");                        // some corners without vt: none
  const RawMesh raw = io::read_mesh(obj);
  BOOST_REQUIRE_EQUAL(raw.faces.size(), 5u);
  BOOST_REQUIRE_EQUAL(raw.materials.size(), 2u);  // in order of first use
  BOOST_CHECK_EQUAL(raw.materials[0].name, "roof");
  BOOST_CHECK_EQUAL(raw.materials[1].name, "wall");
  BOOST_CHECK((raw.face_material == std::vector<int>{-1, 0, 1, 1, 0}));
  BOOST_REQUIRE_EQUAL(raw.face_uv.size(), 5u);
  BOOST_CHECK(raw.face_uv[0].empty());
  BOOST_CHECK((raw.face_uv[1] == std::vector<std::array<double, 2>>{{0.1, 0.2}, {0.9, 0.2}, {0.9, 0.8}, {0.1, 0.8}}));
  BOOST_CHECK((raw.face_uv[2] == std::vector<std::array<double, 2>>{{0.3, 0}, {0.1, 0.2}, {0.9, 0.2}}));
  BOOST_CHECK(raw.face_uv[3].empty());
  BOOST_CHECK(raw.face_uv[4].empty());
  BOOST_CHECK((raw.face_lines == std::vector<int>{15, 17, 19, 20, 22}));
  BOOST_REQUIRE_EQUAL(raw.materials[1].textures.size(), 1u);
  BOOST_CHECK_EQUAL(raw.materials[1].textures[0].source, absolute(t.file("lib/wall.png")));

  Scene s;
  Material mesh_material;
  mesh_material.name = "mesh";
  add_mesh(s, raw, mesh_material);
  BOOST_CHECK_EQUAL(s.triangulated_faces, 1);
  BOOST_REQUIRE_EQUAL(s.faces.size(), 6u);  // the quad became two triangles
  BOOST_REQUIRE_EQUAL(s.materials.size(), 2u);
  int quad_parts = 0;
  const std::array<std::array<double, 2>, 4> quad_uv{{{0.1, 0.2}, {0.9, 0.2}, {0.9, 0.8}, {0.1, 0.8}}};
  for (const Face& f : s.faces) {
    const Material& m = s.material_of(f);
    if (f.face_id == 0) {
      BOOST_CHECK_EQUAL(f.material, -1);
      BOOST_CHECK_EQUAL(m.name, "mesh");
      BOOST_CHECK(f.uv.empty());
    } else if (f.face_id == 1) {
      ++quad_parts;
      BOOST_CHECK_EQUAL(m.name, "roof");
      BOOST_CHECK(m.color == (Vec3d{0.5, 0.1, 0.1}));
      BOOST_CHECK_EQUAL(m.kz, 0.2);
      BOOST_CHECK_EQUAL(m.m, 50.0);
      BOOST_REQUIRE_EQUAL(f.vertices.size(), 3u);
      BOOST_REQUIRE_EQUAL(f.uv.size(), 3u);
      for (std::size_t k = 0; k < 3; ++k) BOOST_CHECK(f.uv[k] == quad_uv[static_cast<std::size_t>(f.vidx[k])]);
    } else if (f.face_id == 2) {
      BOOST_CHECK_EQUAL(m.name, "wall");
      BOOST_CHECK((f.uv == std::vector<std::array<double, 2>>{{0.3, 0}, {0.1, 0.2}, {0.9, 0.2}}));
    } else if (f.face_id == 3) {
      BOOST_CHECK_EQUAL(m.name, "wall");
      BOOST_CHECK(f.uv.empty());
    } else {
      BOOST_CHECK_EQUAL(m.name, "roof");
      BOOST_CHECK(f.uv.empty());
    }
  }
  BOOST_CHECK_EQUAL(quad_parts, 2);

  // Errors naming the OBJ line.
  auto err = [&](const std::string& text) {
    const std::string p = write(t, "bad.obj", text);
    return input_error([&] { io::read_mesh(p); });
  };
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  CHECK_CONTAINS(err(tri + "usemtl wall\nf 1 2 3\n"), "bad.obj: line 4: unknown material 'wall' (no mtllib in the file)");
  CHECK_CONTAINS(err("mtllib b.mtl\n" + tri + "usemtl wall\nf 1 2 3\n"),
                 "bad.obj: line 5: unknown material 'wall' (not in the material libraries: ");
  CHECK_CONTAINS(err("mtllib b.mtl b.mtl\n" + tri + "f 1 2 3\n"), "bad.obj: line 1: material 'roof' of ");
  CHECK_CONTAINS(err(tri + "mtllib\nf 1 2 3\n"), "bad.obj: line 4: mtllib without a file name");
  CHECK_CONTAINS(err(tri + "usemtl\nf 1 2 3\n"), "bad.obj: line 4: usemtl without a material name");
  CHECK_CONTAINS(err(tri + "vt\nf 1 2 3\n"), "bad.obj: line 4: texture coordinate has 0 values (1 to 3: u [v [w]])");
  CHECK_CONTAINS(err(tri + "vt 0 0\nf 1/0 2/1 3/1\n"), "bad.obj: line 5: texture coordinate index 0 (OBJ indices start at 1)");
  CHECK_CONTAINS(err(tri + "vt 0 0\nf 1/-2 2/1 3/1\n"),
                 "bad.obj: line 5: relative texture coordinate index -2 out of range (1 texture coordinates defined so far)");
  CHECK_CONTAINS(err(tri + "vt 0 0\nf 1/x 2/1 3/1\n"), "bad.obj: line 5: malformed texture coordinate index '1/x'");
  CHECK_CONTAINS(err("mtllib lib/../b.mtl\nmtllib ../nowhere/x.mtl\n" + tri + "f 1 2 3\n"), "bad.obj: line 2: material library '");
  // An error inside a library names the .mtl file and its line.
  write(t, "broken.mtl", "newmtl a\nKd 0.5 0.5 x\n");
  CHECK_CONTAINS(err("mtllib broken.mtl\n" + tri + "f 1 2 3\n"), "broken.mtl: line 2: malformed number 'x' (colour value)");
}

// data/meshes/two_materials.obj through a scene file: usemtl materials per face, the scene's
// material for none, vt onto the corners.
BOOST_AUTO_TEST_CASE(obj_in_a_scene_file) {
  const io::SceneFile sf = io::parse_scene(
      R"({"meshes": [{"file": "meshes/two_materials.obj", "material": {"name": "scene", "kr": 0.3},
                      "face_materials": [null, {"name": "override", "kz": 0.9}]}]})",
      "s.json", kData);
  const Scene& s = sf.scene;
  BOOST_REQUIRE_EQUAL(s.faces.size(), 2u);
  const Material& brick = s.material_of(s.faces[0]);  // null keeps the file's usemtl
  BOOST_CHECK_EQUAL(brick.name, "brick");
  BOOST_CHECK(brick.color == (Vec3d{0.6, 0.3, 0.2}));
  BOOST_CHECK_EQUAL(brick.kt, (0.1 + 0.1 + 0.1) / 3);  // mean(Ka)
  BOOST_CHECK_EQUAL(brick.kz, 0.0);
  BOOST_CHECK_EQUAL(s.material_of(s.faces[1]).name, "override");
  BOOST_CHECK_EQUAL(s.material_of(s.faces[1]).kz, 0.9);
  check_corner_uvs(s, {{0, {0, 0}}, {1, {1, 0}}, {2, {2, 0}}, {3, {0, 1}}, {4, {1, 1}}, {5, {2, 1}}});

  const RawMesh raw = io::read_mesh(kData + "/meshes/two_materials.obj");
  BOOST_REQUIRE_EQUAL(raw.materials.size(), 2u);
  const Material& glass = raw.materials[1];
  BOOST_CHECK_EQUAL(glass.name, "glass");
  BOOST_CHECK_EQUAL(glass.kz, 0.5);
  BOOST_CHECK(glass.specular_color == (Vec3d{1, 1, 1}));
  BOOST_CHECK_EQUAL(glass.m, 120.0);
  BOOST_CHECK_EQUAL(glass.kp, 1 - 0.2);
  BOOST_CHECK_EQUAL(glass.refractive_index, 1.5);
}

BOOST_AUTO_TEST_SUITE_END()
