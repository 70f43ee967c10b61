// Tests of io/cityjson.h and io/geojson.h: suites cityjson, geojson.
//
// The expected counts of the real samples were derived independently of this reader, by a
// short Python script over the JSON (the same rules: highest LoD per object, consecutive and
// closing repeats removed, rings with < 3 distinct vertices or exactly zero vector area dropped;
// the script is quoted in data/cityjson/README.md), and cross-checked with the shared
// SUMMARY.json (surfaces per LoD, holes, semantic labels). Exactness of the frame is checked on
// every vertex of every sample with GMP rationals.
#include "support.h"

#include "sciagraph/io/cityjson.h"
#include "sciagraph/io/geojson.h"

#include <boost/test/unit_test.hpp>

#include <gmpxx.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace sciagraph;

namespace {

const std::string kDir = std::string(SCIAGRAPH_DATA_DIR) + "/cityjson/";

using Tally = std::map<std::string, int>;

std::string print(const Tally& t) {
  std::string s = "{";
  for (const auto& [k, v] : t) s += " " + (k.empty() ? std::string("(none)") : k) + ":" + std::to_string(v);
  return s + " }";
}

// Diagnostics whose message contains `part`.
int count_diag(const std::vector<Diagnostic>& ds, const std::string& part) {
  return static_cast<int>(std::count_if(ds.begin(), ds.end(), [&](const Diagnostic& d) {
    return d.what.find(part) != std::string::npos;
  }));
}
bool has_diag(const std::vector<Diagnostic>& ds, const std::string& where_end, const std::string& what) {
  return std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
    return d.what == what && d.where.size() >= where_end.size() &&
           d.where.compare(d.where.size() - where_end.size(), where_end.size(), where_end) == 0;
  });
}
std::string dump(const std::vector<Diagnostic>& ds, std::size_t max = 12) {
  std::string s;
  for (std::size_t i = 0; i < ds.size() && i < max; ++i) s += "\n  " + ds[i].where + ": " + ds[i].what;
  return s;
}

template <class F>
std::string input_error(F&& f, std::string* element = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (element) *element = e.element();
    return e.what();
  }
  BOOST_ERROR("expected InputError, nothing was thrown");
  return "";
}

struct Expected {
  int objects, objects_with_surfaces, surfaces, holes, surfaces_with_holes, vertex_refs;
  Tally types, semantics;
  int diagnostics;
  Tally diag_kinds;  // message fragment -> count
  int meshes, mesh_vertices, one_mesh_vertices;
  Vec3d origin;
};

struct Counts {
  int with_surfaces = 0, holes = 0, with_holes = 0, refs = 0;
  Tally types, semantics;
};

Counts count(const io::CityModel& m) {
  Counts c;
  for (const auto& o : m.objects) {
    c.types[o.type]++;
    c.with_surfaces += o.surface_count > 0;
  }
  for (const auto& s : m.surfaces) {
    c.semantics[s.semantic]++;
    c.holes += static_cast<int>(s.rings.size()) - 1;
    c.with_holes += s.rings.size() > 1;
    for (const auto& r : s.rings) c.refs += static_cast<int>(r.size());
  }
  return c;
}

const char* kDiagKinds[] = {"fewer than 3 distinct vertices", "zero area (exactly)",
                            "repeated consecutive vertices removed", "visits a vertex twice", "skipped",
                            "no surface geometry with LoD", "materials and textures",
                            "the coordinates of an earlier vertex", "oriented inward"};

void check_counts(const io::CityModel& m, const Expected& e) {
  const Counts c = count(m);
  BOOST_TEST_CONTEXT(m.source << dump(m.diagnostics)) {
    BOOST_CHECK_EQUAL(m.objects.size(), static_cast<std::size_t>(e.objects));
    BOOST_CHECK_EQUAL(c.with_surfaces, e.objects_with_surfaces);
    BOOST_CHECK_EQUAL(m.surfaces.size(), static_cast<std::size_t>(e.surfaces));
    BOOST_CHECK_EQUAL(c.holes, e.holes);
    BOOST_CHECK_EQUAL(c.with_holes, e.surfaces_with_holes);
    BOOST_CHECK_EQUAL(c.refs, e.vertex_refs);
    BOOST_CHECK_MESSAGE(c.types == e.types, "types " << print(c.types) << " != " << print(e.types));
    BOOST_CHECK_MESSAGE(c.semantics == e.semantics, "semantics " << print(c.semantics) << " != " << print(e.semantics));
    BOOST_CHECK_EQUAL(m.diagnostics.size(), static_cast<std::size_t>(e.diagnostics));
    for (const char* k : kDiagKinds) {
      const auto it = e.diag_kinds.find(k);
      BOOST_CHECK_MESSAGE(count_diag(m.diagnostics, k) == (it == e.diag_kinds.end() ? 0 : it->second),
                          "diagnostics '" << k << "': " << count_diag(m.diagnostics, k));
    }
    for (int k = 0; k < 3; ++k) BOOST_CHECK_EQUAL(m.origin[k], e.origin[k]);
    const std::vector<RawMesh> per = io::to_meshes(m);
    BOOST_CHECK_EQUAL(per.size(), static_cast<std::size_t>(e.meshes));
    std::size_t verts = 0, faces = 0, holes = 0;
    for (const RawMesh& r : per) {
      verts += r.vertices.size();
      faces += r.faces.size();
      BOOST_CHECK_EQUAL(r.holes.size(), r.faces.size());
      BOOST_CHECK_EQUAL(r.semantics.size(), r.faces.size());
      BOOST_CHECK_EQUAL(r.face_paths.size(), r.faces.size());
      BOOST_CHECK(!r.object_type.empty());
      for (const auto& h : r.holes) holes += h.size();
    }
    BOOST_CHECK_EQUAL(verts, static_cast<std::size_t>(e.mesh_vertices));
    BOOST_CHECK_EQUAL(faces, m.surfaces.size());
    BOOST_CHECK_EQUAL(holes, static_cast<std::size_t>(e.holes));
    const std::vector<RawMesh> one = io::to_meshes(m, {true});
    BOOST_REQUIRE_EQUAL(one.size(), 1u);
    BOOST_CHECK_EQUAL(one[0].vertices.size(), static_cast<std::size_t>(e.one_mesh_vertices));
  }
}

// Every vertex: local + origin is the file's number exactly, and the FrameMap at the real
// origin maps local to (file · scale + translate) − offset exactly (GMP rationals).
void check_frame_exact(const io::CityModel& m) {
  std::ifstream in(m.source);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& vs = j["vertices"];
  BOOST_REQUIRE_EQUAL(vs.size(), m.vertices.size());
  const Vec3d off = io::real_origin(m);
  const io::FrameMap f = io::local_to_real(m, off);
  BOOST_CHECK(f.exact);
  int bad_local = 0, bad_real = 0;
  for (std::size_t i = 0; i < vs.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const mpq_class file = vs[i][k].is_number_float() ? mpq_class(vs[i][k].get<double>())
                                                        : mpq_class(vs[i][k].get<long>());
      const mpq_class local(m.vertices[i][k]);
      if (local + mpq_class(m.origin[k]) != file) ++bad_local;
      const mpq_class real = file * mpq_class(m.scale[k]) + mpq_class(m.translate[k]);
      const mpq_class mapped = mpq_class(f.transform.A[4 * k]) * local + mpq_class(f.transform.t[k]) + mpq_class(off[k]);
      if (mapped != real) ++bad_real;
    }
  BOOST_CHECK_EQUAL(bad_local, 0);
  BOOST_CHECK_EQUAL(bad_real, 0);
}

io::CityModel read(const std::string& name, const std::string& lod = "") {
  io::CityReadOptions opt;
  opt.lod = lod;
  return io::read_cityjson(kDir + name, opt);
}

}  // namespace

// ============================================================================================
BOOST_AUTO_TEST_SUITE(cityjson)

BOOST_AUTO_TEST_CASE(tudelft_3dbag_lod22) {
  const io::CityModel m = read("3dbag_tudelft_tile5910_lod22.city.json");
  BOOST_CHECK_EQUAL(m.version, "1.1");
  BOOST_CHECK_EQUAL(m.crs, "https://www.opengis.net/def/crs/EPSG/0/7415");
  BOOST_CHECK(m.has_transform);
  BOOST_CHECK_EQUAL(m.vertices.size(), 39701u);
  // SUMMARY.json: 21,631 surfaces; 30 exteriors with < 3 distinct vertices (all WallSurface) are
  // dropped; its 10 "zero-area" rings are slivers by a tolerance, none exactly zero.
  check_counts(m, {862, 430, 21601, 107, 57, 120730,
                   {{"Building", 432}, {"BuildingPart", 430}},
                   {{"GroundSurface", 430}, {"WallSurface", 19513}, {"RoofSurface", 1658}},
                   52,
                   {{"fewer than 3 distinct vertices", 30}, {"repeated consecutive vertices removed", 22}},
                   430, 39723, 39701, {-351275, -657168, -2292}});
  check_frame_exact(m);
  const std::string obj = "CityObjects[\"NL.IMBAG.Pand.0503100000019275-0\"].geometry[0].boundaries[0]";
  BOOST_CHECK(has_diag(m.diagnostics, obj + "[90][0]",
                       "exterior ring has fewer than 3 distinct vertices [5554, 5554, 5555]: surface dropped"));
  BOOST_CHECK(has_diag(m.diagnostics, obj + "[86][0]", "repeated consecutive vertices removed (4 -> 3 vertices)"));
  int parents = 0, children = 0, lod22 = 0;
  for (const auto& o : m.objects) {
    parents += static_cast<int>(o.parents.size());
    children += static_cast<int>(o.children.size());
    lod22 += o.lod_text == "2.2" && o.lod == 2.2;
  }
  BOOST_CHECK_EQUAL(parents, 430);
  BOOST_CHECK_EQUAL(children, 430);
  BOOST_CHECK_EQUAL(lod22, 430);
  // The explicit LoD gives the same; LoD 1.2 gives nothing, with one diagnostic per part.
  BOOST_CHECK_EQUAL(read("3dbag_tudelft_tile5910_lod22.city.json", "2.2").surfaces.size(), 21601u);
  const io::CityModel none = read("3dbag_tudelft_tile5910_lod22.city.json", "1.2");
  BOOST_CHECK_EQUAL(none.surfaces.size(), 0u);
  BOOST_CHECK_EQUAL(count_diag(none.diagnostics, "no surface geometry with LoD 1.2 (it has LoD 2.2)"), 430);
}

BOOST_AUTO_TEST_CASE(tudelft_3dbag_type_filter) {
  io::CityReadOptions opt;
  opt.types = {"Building"};
  const io::CityModel b = io::read_cityjson(kDir + "3dbag_tudelft_tile5910_lod22.city.json", opt);
  BOOST_CHECK_EQUAL(b.objects.size(), 862u);
  BOOST_CHECK_EQUAL(b.surfaces.size(), 0u);  // the geometry is on the BuildingParts
  BOOST_CHECK_EQUAL(std::count_if(b.objects.begin(), b.objects.end(), [](auto& o) { return o.selected; }), 432);
  opt.types = {"BuildingPart"};
  BOOST_CHECK_EQUAL(io::read_cityjson(kDir + "3dbag_tudelft_tile5910_lod22.city.json", opt).surfaces.size(), 21601u);
}

BOOST_AUTO_TEST_CASE(helsinki_v10_raw_floats) {
  const io::CityModel m = read("helsinki_88bldg_lod1_lod2.city.json");
  BOOST_CHECK_EQUAL(m.version, "1.0");
  BOOST_CHECK(!m.has_transform);
  BOOST_CHECK_EQUAL(m.crs, "");
  // Default: LoD 2 of every building (SUMMARY: 812 LoD2 surfaces, Ground 88, Roof 224, Wall 500).
  check_counts(m, {88, 88, 812, 0, 0, 3814, {{"Building", 88}},
                   {{"GroundSurface", 88}, {"RoofSurface", 224}, {"WallSurface", 500}}, 0, {},
                   88, 1271, 1271, {25512520, 6686001, 21}});
  check_frame_exact(m);
  // x ≈ 2.55e7: the local x of vertex 0 is the exact difference of two doubles.
  BOOST_CHECK(mpq_class(m.vertices[0][0]) + mpq_class(25512520) == mpq_class(m.vertices[0][0] + 25512520.0));
  for (const auto& o : m.objects) BOOST_CHECK_EQUAL(o.lod_text, "2");
  // LoD 1: 87 buildings at 1, one at 1.2 (a diagnostic); no semantics at LoD 1.
  const io::CityModel l1 = read("helsinki_88bldg_lod1_lod2.city.json", "1");
  check_counts(l1, {88, 87, 647, 0, 0, 2838, {{"Building", 88}}, {{"", 647}}, 1,
                    {{"no surface geometry with LoD", 1}}, 87, 946, 946, {25512520, 6686001, 21}});
  BOOST_CHECK_EQUAL(read("helsinki_88bldg_lod1_lod2.city.json", "1.2").surfaces.size(), 6u);  // 653 − 647
}

BOOST_AUTO_TEST_CASE(plateau_v20_multisurface_and_solid) {
  const io::CityModel m = read("plateau_tokyo_minato_2bldg.city.json");
  BOOST_CHECK_EQUAL(m.version, "2.0");
  BOOST_CHECK_EQUAL(m.crs, "http://www.opengis.net/def/crs/EPSG/0/6677");
  check_counts(m, {4, 4, 198, 0, 0, 802, {{"Building", 2}, {"BuildingInstallation", 2}},
                   {{"GroundSurface", 2}, {"RoofSurface", 16}, {"WallSurface", 25}, {"", 155}}, 4,
                   {{"oriented inward", 4}}, 4, 247, 244, {68632, 219847, 0}});
  check_frame_exact(m);
  int ms = 0, solid = 0;
  for (const auto& s : m.surfaces) (s.type == io::CityGeometryType::MultiSurface ? ms : solid)++;
  // SUMMARY: 157 MultiSurface surfaces = 155 at LoD 2 (the installations, no semantics) + 2 at LoD 0.
  BOOST_CHECK_EQUAL(ms, 155);
  BOOST_CHECK_EQUAL(solid, 43);
  const io::CityModel l1 = read("plateau_tokyo_minato_2bldg.city.json", "1");
  check_counts(l1, {4, 2, 20, 0, 0, 96, {{"Building", 2}, {"BuildingInstallation", 2}}, {{"", 20}}, 4,
                    {{"no surface geometry with LoD", 2}, {"oriented inward", 2}}, 2, 32, 32, {68632, 219847, 0}});
  // PLATEAU's solids are inside out, and so are its two BuildingInstallations (closed
  // MultiSurfaces; count_expected.py finds the same shells): every ring of each is reversed, so
  // that the exact scene sees outward faces (else a closed mesh's back faces, skipped as
  // occluders, would be its front: the exact map disagreed with the oracle on 22 % of points).
  BOOST_CHECK(has_diag(m.diagnostics, "CityObjects[\"bldg_ae456d21-3425-4a03-813d-c06e999bd1b8\"].geometry[2].boundaries[0]",
                       "shell oriented inward (negative signed volume): its 9 surfaces reversed"));
  BOOST_CHECK(has_diag(m.diagnostics,
                       "CityObjects[\"bldg_f40ad798-d23b-4d45-a3b3-6028f4920c03_BuildingInstallation_1060\"].geometry[0].boundaries",
                       "closed surface set oriented inward (negative signed volume): its 34 surfaces reversed"));
  // 220 surfaces over all LoDs (SUMMARY): 198 + 20 + LoD 0.
  BOOST_CHECK_EQUAL(read("plateau_tokyo_minato_2bldg.city.json", "0").surfaces.size(), 2u);
}

BOOST_AUTO_TEST_CASE(more_samples) {
  const io::CityModel dh = read("DH_01_subs.city.json");
  check_counts(dh, {12, 9, 70, 0, 0, 288, {{"Building", 4}, {"BuildingPart", 8}},
                    {{"WallSurface", 48}, {"RoofSurface", 13}, {"GroundSurface", 9}}, 1, {{"materials and textures", 1}},
                    9, 92, 92, {0, 0, 0}});
  BOOST_CHECK(has_diag(dh.diagnostics, "DH_01_subs.city.json: appearance", "not read (materials and textures are ignored)"));
  check_frame_exact(dh);
  const io::CityModel two = read("twobuildings.city.json");
  check_counts(two, {2, 2, 462, 0, 0, 1386, {{"Building", 2}},
                     {{"GroundSurface", 16}, {"WallSurface", 230}, {"RoofSurface", 216}}, 2,
                     {{"fewer than 3 distinct vertices", 2}}, 2, 255, 255, {0, 0, 0}});
  BOOST_CHECK(has_diag(two.diagnostics, "CityObjects[\"Building_2\"].geometry[0].boundaries[226][0]",
                       "exterior ring has fewer than 3 distinct vertices [82, 140, 82]: surface dropped"));
  check_frame_exact(two);
  const io::CityModel cube = read("cube.json");
  check_counts(cube, {1, 1, 6, 0, 0, 24, {{"Building", 1}}, {{"", 6}}, 0, {}, 1, 8, 8, {0, 0, 0}});
  check_frame_exact(cube);
}

BOOST_AUTO_TEST_CASE(hole_multisurface_null_semantics_repeats) {
  const io::CityModel m = read("edge_hole_semantics.city.json");
  check_counts(m, {1, 1, 3, 1, 1, 16, {{"Building", 1}}, {{"RoofSurface", 2}, {"", 1}}, 6,
                   {{"fewer than 3 distinct vertices", 2}, {"zero area (exactly)", 1},
                    {"repeated consecutive vertices removed", 2}, {"the coordinates of an earlier vertex", 1}},
                   1, 10, 10, {1000, 2000, 5000}});
  check_frame_exact(m);
  BOOST_CHECK_EQUAL(m.merged_vertices, 1);
  const std::string b = "CityObjects[\"roofs\"].geometry[0].boundaries";
  BOOST_CHECK(has_diag(m.diagnostics, b + "[0][2]", "hole has fewer than 3 distinct vertices [8, 8, 9]: hole dropped"));
  BOOST_CHECK(has_diag(m.diagnostics, b + "[1][0]", "repeated consecutive vertices removed (5 -> 4 vertices)"));
  BOOST_CHECK(has_diag(m.diagnostics, b + "[2][0]",
                       "exterior ring has fewer than 3 distinct vertices [1, 1, 2]: surface dropped"));
  BOOST_CHECK(has_diag(m.diagnostics, b + "[3][0]", "exterior ring has zero area (exactly): surface dropped"));
  BOOST_CHECK(has_diag(m.diagnostics, b + "[4][0]", "repeated consecutive vertices removed (5 -> 4 vertices)"));
  BOOST_REQUIRE_EQUAL(m.surfaces.size(), 3u);
  const io::CitySurface& s0 = m.surfaces[0];
  BOOST_CHECK(s0.rings == (std::vector<std::vector<int>>{{0, 1, 2, 3}, {4, 7, 6, 5}}));
  BOOST_CHECK_EQUAL(s0.semantic, "RoofSurface");
  BOOST_CHECK_EQUAL(s0.path, b + "[0]");
  BOOST_CHECK(s0.type == io::CityGeometryType::MultiSurface && s0.shell == -1 && s0.solid == -1);
  BOOST_CHECK(m.surfaces[1].rings == (std::vector<std::vector<int>>{{0, 1, 10, 11}}));
  BOOST_CHECK_EQUAL(m.surfaces[1].semantic, "");  // null value
  BOOST_CHECK(m.surfaces[2].rings == (std::vector<std::vector<int>>{{4, 5, 6, 7}}));  // 13 merged into 4
  BOOST_CHECK_EQUAL(m.surfaces[2].index, 4);
  // Local integers: vertex 0 is (1000, 2000, 5000) − origin.
  BOOST_CHECK(m.vertices[0] == (Vec3d{0, 0, 0}));
  BOOST_CHECK(m.vertices[6] == (Vec3d{7000, 7000, 0}));
  // The mesh: exterior rings as faces, the holes in RawMesh::holes, on the same coordinates;
  // per face its semantic and its surface's JSON path.
  const std::vector<RawMesh> cm = io::to_meshes(m);
  BOOST_REQUIRE_EQUAL(cm.size(), 1u);
  const RawMesh& mesh = cm[0];
  BOOST_CHECK_EQUAL(mesh.name, "roofs");
  BOOST_CHECK_EQUAL(mesh.object_type, "Building");
  BOOST_REQUIRE_EQUAL(mesh.faces.size(), 3u);
  BOOST_REQUIRE_EQUAL(mesh.holes.size(), 3u);
  BOOST_REQUIRE_EQUAL(mesh.holes[0].size(), 1u);
  BOOST_CHECK(mesh.holes[1].empty());
  const auto& hole = mesh.holes[0][0];
  BOOST_REQUIRE_EQUAL(hole.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) BOOST_CHECK(mesh.vertices[hole[k]] == m.vertices[s0.rings[1][k]]);
  for (std::size_t k = 0; k < 4; ++k) BOOST_CHECK(mesh.vertices[mesh.faces[0][k]] == m.vertices[s0.rings[0][k]]);
  BOOST_CHECK(mesh.semantics == (std::vector<std::string>{"RoofSurface", "", "RoofSurface"}));
  BOOST_CHECK_EQUAL(mesh.face_paths[2], b + "[4]");
  // The frame: real = local · 0.001 + (origin · 0.001 + translate), exact at the real origin.
  const io::FrameMap f = io::local_to_real(m, io::real_origin(m));
  BOOST_CHECK(f.exact);
  BOOST_CHECK(!io::local_to_real(m).exact);  // 1000 · 0.001 + 85000.25 is not a double
  BOOST_CHECK(f.transform.A == (std::array<double, 9>{0.001, 0, 0, 0, 0.001, 0, 0, 0, 0.001}));
}

BOOST_AUTO_TEST_CASE(holes_reach_the_exact_scene) {
  // The roof's hole (4..8 × 5..9 m) stays a hole of the exact face: area 10 × 10 − 4 × 4 in the
  // local frame (mm); surface 4 fills it (a "window", the other way round). Overhead sun: the
  // ground below gets the roof's ring and the window as shadow, nothing through.
  const io::CityModel m = read("edge_hole_semantics.city.json");
  const std::vector<RawMesh> cm = io::to_meshes(m);
  BOOST_REQUIRE_EQUAL(cm[0].holes.size(), cm[0].faces.size());
  BOOST_CHECK_EQUAL(cm[0].holes[0].size(), 1u);
  Scene s;
  add_mesh(s, test::ground(-5000, -5000, 25000, 25000, -1000));
  RawMesh roofs = cm[0];
  roofs.lenient = true;
  add_mesh(s, roofs);
  const Face& roof = s.faces[1];
  BOOST_REQUIRE(roof.has_holes());
  BOOST_CHECK(roof.area().planar == FT(10000) * 10000 - FT(4000) * 4000);
  BOOST_CHECK(!roof.contains(Point2(5000, 5000)));  // inside the hole (local 3000..7000 × 3000..7000)
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  s.lights.push_back(sun_from_direction({1, 1, 2}));
  const auto maps = test::check_scene(s, 10);
  BOOST_CHECK(maps[0].faces[0].hidden_area.planar == FT(10000) * 10000);  // ring + window
  // Without the window the hole lets the overhead sun through.
  roofs.faces.pop_back();
  roofs.holes.pop_back();
  if (!roofs.semantics.empty()) roofs.semantics.pop_back();
  if (!roofs.face_paths.empty()) roofs.face_paths.pop_back();
  Scene t;
  add_mesh(t, test::ground(-5000, -5000, 25000, 25000, -1000));
  add_mesh(t, roofs);
  t.lights.push_back(sun_from_direction({0, 0, 1}));
  const auto m2 = test::check_scene(t, 10);
  BOOST_CHECK(m2[0].faces[0].hidden_area.planar == FT(10000) * 10000 - FT(4000) * 4000);
}

BOOST_AUTO_TEST_CASE(plateau_solids_are_turned_outward_and_the_map_is_right) {
  // Every PLATEAU solid is inside out (rings clockwise seen from outside: negative volume). As
  // given, the map disagreed with the oracle at 138 of 633 points under a sun (roofs facing down,
  // ground surfaces up); turned outward, 0 — under a sun and a point light 30 m above the roofs.
  const io::CityModel m = read("plateau_tokyo_minato_2bldg.city.json");
  const io::FrameMap f = io::local_to_real(m, io::real_origin(m));
  Scene s;
  int reversed = 0;
  for (RawMesh raw : io::to_meshes(m)) {
    raw.lenient = true;
    add_mesh(s, raw, Material{}, f.transform);
  }
  for (const auto& d : m.diagnostics) reversed += d.what.find("negative signed volume") != std::string::npos;
  BOOST_CHECK(reversed >= 2);  // the reader turns the shells (solids and closed installations)
  CGAL::Bbox_3 b;
  for (const auto& face : s.faces)
    for (const auto& p : face.vertices) b += p.bbox();
  s.lights.push_back(sun_from_direction({0.4, -0.7, 0.6}));
  s.lights.push_back(point_light({(b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, b.zmax() + 30}));
  test::check_scene(s, 3);
}

BOOST_AUTO_TEST_CASE(solid_shells_are_oriented) {
  // A 4-unit cube given inside out (every ring clockwise seen from outside) with a 2-unit void
  // given outward: both shells are reversed, so that the exterior faces point out of the solid and
  // the void's into the void. The same cube given right is left alone.
  const auto cube = [](int base, bool outward) {
    const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    std::string s = "[";
    for (int k = 0; k < 6; ++k) {
      s += k ? ", [[" : "[[";
      for (int i = 0; i < 4; ++i) s += (i ? ", " : "") + std::to_string(base + f[k][outward ? i : 3 - i]);
      s += "]]";
    }
    return s + "]";
  };
  std::string verts;
  for (int c : {0, 1})
    for (int k = 0; k < 8; ++k) {
      const int lo = c ? 1 : 0, hi = c ? 3 : 4;
      const int x = (k == 1 || k == 2 || k == 5 || k == 6) ? hi : lo, y = (k == 2 || k == 3 || k == 6 || k == 7) ? hi : lo,
                z = k >= 4 ? hi : lo;
      verts += std::string(verts.empty() ? "" : ", ") + "[" + std::to_string(x) + ", " + std::to_string(y) + ", " +
               std::to_string(z) + "]";
    }
  const auto model = [&](bool ext_outward, bool void_outward) {
    return io::parse_cityjson(R"({"type": "CityJSON", "version": "2.0", "transform": {"scale": [1, 1, 1], "translate": [0, 0, 0]},
        "CityObjects": {"b": {"type": "Building", "geometry": [{"type": "Solid", "lod": "1", "boundaries": [)" +
                                  cube(0, ext_outward) + ", " + cube(8, void_outward) +
                                  R"(]}]}}, "vertices": [)" + verts + "]}",
                              "shells.city.json");
  };
  const io::CityModel wrong = model(false, true);
  BOOST_TEST_CONTEXT(dump(wrong.diagnostics)) {
    BOOST_CHECK_EQUAL(wrong.diagnostics.size(), 2u);
    BOOST_CHECK(has_diag(wrong.diagnostics, "CityObjects[\"b\"].geometry[0].boundaries[0]",
                         "shell oriented inward (negative signed volume): its 6 surfaces reversed"));
    BOOST_CHECK(has_diag(wrong.diagnostics, "CityObjects[\"b\"].geometry[0].boundaries[1]",
                         "interior shell (a void) oriented outward (positive signed volume): its 6 surfaces reversed"));
  }
  const io::CityModel right = model(true, false);
  BOOST_CHECK(right.diagnostics.empty());
  BOOST_REQUIRE_EQUAL(wrong.surfaces.size(), 12u);
  Scene s;
  add_mesh(s, io::to_meshes(wrong)[0]);
  BOOST_REQUIRE_EQUAL(s.faces.size(), 12u);
  BOOST_CHECK(CGAL::is_negative(s.faces[0].normal.z()));  // exterior bottom: down, out of the solid
  BOOST_CHECK(CGAL::is_positive(s.faces[1].normal.z()));  // exterior top: up
  BOOST_CHECK(CGAL::is_positive(s.faces[6].normal.z()));  // the void's bottom: up, into the void
  BOOST_CHECK(CGAL::is_negative(s.faces[7].normal.z()));  // the void's top: down
  for (std::size_t i = 0; i < 12; ++i) BOOST_CHECK(wrong.surfaces[i].rings == right.surfaces[i].rings);
}

BOOST_AUTO_TEST_CASE(composite_solid_parents_instances) {
  const io::CityModel m = read("edge_composite_solid.city.json");
  check_counts(m, {3, 1, 16, 0, 0, 60, {{"Building", 1}, {"BuildingPart", 1}, {"CityFurniture", 1}},
                   {{"GroundSurface", 2}, {"RoofSurface", 2}, {"WallSurface", 7}, {"", 5}}, 2,
                   {{"skipped", 2}}, 1, 18, 18, {0, 0, 0}});
  check_frame_exact(m);
  BOOST_CHECK(has_diag(m.diagnostics, "CityObjects[\"house\"].geometry[0]", "MultiPoint skipped (no surfaces)"));
  BOOST_CHECK(has_diag(m.diagnostics, "CityObjects[\"lamp\"].geometry[0]",
                       "GeometryInstance skipped (geometry templates are not read)"));
  BOOST_CHECK(m.objects[0].children == (std::vector<std::string>{"wing", "lamp"}));
  BOOST_CHECK(m.objects[1].parents == (std::vector<std::string>{"house"}));
  BOOST_CHECK_EQUAL(m.objects[1].lod_text, "1.3");
  BOOST_CHECK_EQUAL(m.objects[1].first_surface, 0);
  BOOST_CHECK_EQUAL(m.objects[1].surface_count, 16);
  int solid1 = 0, void_shell = 0;
  for (const auto& s : m.surfaces) {
    BOOST_CHECK(s.type == io::CityGeometryType::CompositeSolid);
    solid1 += s.solid == 1;
    void_shell += s.solid == 1 && s.shell == 1;
  }
  BOOST_CHECK_EQUAL(solid1, 10);
  BOOST_CHECK_EQUAL(void_shell, 4);
  BOOST_CHECK_EQUAL(m.surfaces[9].semantic, "");      // solid 1, shell 0, surface 3: null value
  BOOST_CHECK_EQUAL(m.surfaces[12].semantic, "");     // shell 1: values null
  BOOST_CHECK_EQUAL(m.surfaces[7].semantic, "RoofSurface");
  const io::FrameMap f = io::local_to_real(m);       // scale (0.5, 0.5, 0.25), translate exact
  BOOST_CHECK(f.exact);
  BOOST_CHECK(f.transform.t == (Vec3d{100, 200, 0}));
}

BOOST_AUTO_TEST_CASE(lod_selection_v10_numbers) {
  BOOST_CHECK(io::is_cityjson(kDir + "edge_lod_v10.json"));  // by content ("type": "CityJSON")
  const io::CityModel m = read("edge_lod_v10.json");
  BOOST_CHECK_EQUAL(m.crs, "urn:ogc:def:crs:EPSG::3879");
  // Highest per object: A has two geometries at LoD 2 (both read), B only 1.2.
  check_counts(m, {2, 2, 12, 0, 0, 42, {{"Building", 2}}, {{"", 12}}, 0, {}, 2, 13, 13,
                   {25512520, 6686001, 21}});
  check_frame_exact(m);
  BOOST_CHECK_EQUAL(m.objects[0].lod_text, "2");
  BOOST_CHECK_EQUAL(m.objects[1].lod_text, "1.2");
  BOOST_CHECK_EQUAL(m.objects[1].lod, 1.2);
  // 25512520.073 − 25512520 is exact: the local value is the double nearest 0.073 on x's grid.
  BOOST_CHECK(mpq_class(m.vertices[0][0]) == mpq_class(25512520.073) - mpq_class(25512520));
  BOOST_CHECK(io::local_to_real(m).transform.t == (Vec3d{25512520, 6686001, 21}));
  BOOST_CHECK(io::local_to_real(m).exact);
  const io::CityModel l1 = read("edge_lod_v10.json", "1");
  BOOST_CHECK_EQUAL(l1.surfaces.size(), 6u);
  BOOST_CHECK(has_diag(l1.diagnostics, "CityObjects[\"B\"]", "no surface geometry with LoD 1 (it has LoD 1.2)"));
  const io::CityModel l12 = read("edge_lod_v10.json", "1.2");
  BOOST_CHECK_EQUAL(l12.surfaces.size(), 2u);
  BOOST_CHECK(has_diag(l12.diagnostics, "CityObjects[\"A\"]", "no surface geometry with LoD 1.2 (it has LoD 1, 2, 2)"));
  BOOST_CHECK_EQUAL(read("edge_lod_v10.json", "2").surfaces.size(), 10u);
  BOOST_CHECK_EQUAL(read("edge_lod_v10.json", "2.0").surfaces.size(), 10u);  // compared as numbers
  const std::string msg = input_error([] { read("edge_lod_v10.json", "two"); });
  BOOST_CHECK(msg.find("option lod: LoD \"two\" is not a number") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(recognition) {
  BOOST_CHECK(io::is_cityjson(kDir + "cube.json"));  // "type" after "CityObjects"
  BOOST_CHECK(io::is_cityjson(kDir + "twobuildings.city.json"));
  BOOST_CHECK(io::is_cityjson("/nonexistent/x.CITY.JSON"));  // by name
  BOOST_CHECK(!io::is_cityjson(std::string(SCIAGRAPH_DATA_DIR) + "/scenes/lecture.json"));
  BOOST_CHECK(!io::is_cityjson(kDir + "edge_footprints.geojson"));
  BOOST_CHECK(!io::is_cityjson(kDir + "SUMMARY.json"));
  BOOST_CHECK(!io::is_cityjson("/nonexistent/x.json"));
  BOOST_CHECK(io::is_geojson(kDir + "edge_footprints.geojson"));
  BOOST_CHECK(!io::is_geojson(kDir + "cube.json"));
  BOOST_CHECK(!io::is_geojson(std::string(SCIAGRAPH_DATA_DIR) + "/scenes/lecture.json"));
}

BOOST_AUTO_TEST_CASE(error_paths) {
  std::string el;
  input_error([] { io::read_cityjson(std::string(SCIAGRAPH_DATA_DIR) + "/bad/vertex_index_range.city.json"); }, &el);
  BOOST_CHECK_EQUAL(el, "CityObjects[\"NL.IMBAG.Pand.0503100000031316\"].geometry[0].boundaries[0][2][0][2]");
  input_error([] { io::parse_cityjson(R"({"type": "CityJSON", "version": "2.0", "CityObjects": {"a b": {"type": 3}},
                                          "vertices": []})", "t.json"); }, &el);
  BOOST_CHECK_EQUAL(el, "CityObjects[\"a b\"].type");
  // Raw coordinates are taken exactly: an integer beyond 2^53 would round.
  const std::string big = input_error([] { io::parse_cityjson(R"({"type": "CityJSON", "version": "1.0",
      "CityObjects": {}, "vertices": [[9007199254740993, 0, 0]]})", "t.json"); });
  BOOST_CHECK(big.find("t.json: vertices[0][0]: integer 9007199254740993 is not exact as a double") != std::string::npos);
  const std::string msg = input_error([] { io::read_cityjson(kDir + "no_such_file.city.json"); });
  BOOST_CHECK(msg.find("no_such_file.city.json: file not found") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

// ============================================================================================
BOOST_AUTO_TEST_SUITE(geojson)

namespace {

Vec3d newell(const RawMesh& m, const std::vector<int>& f) {
  Vec3d n{0, 0, 0};
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3d& a = m.vertices[f[i]];
    const Vec3d& b = m.vertices[f[(i + 1) % f.size()]];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

bool inside_ring(const std::vector<std::array<double, 2>>& r, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
    if ((r[i][1] > y) != (r[j][1] > y) &&
        x < (r[j][0] - r[i][0]) * (y - r[i][1]) / (r[j][1] - r[i][1]) + r[i][0])
      in = !in;
  return in;
}

// The footprint (exterior minus holes) of a top face, in local x, y.
bool inside_footprint(const RawMesh& m, std::size_t top_face, double x, double y) {
  const std::vector<int>& top = m.faces[top_face];
  const auto ring = [&](const std::vector<int>& idx) {
    std::vector<std::array<double, 2>> r;
    for (int v : idx) r.push_back({m.vertices[v][0], m.vertices[v][1]});
    return r;
  };
  if (!inside_ring(ring(top), x, y)) return false;
  for (const auto& h : m.holes[top_face])
    if (inside_ring(ring(h), x, y)) return false;
  return true;
}

// Bottom down, top up, every wall outward: a step along the wall's normal from its middle
// leaves the footprint, a step against it enters.
void check_orientation(const io::GeoModel& g) {
  for (std::size_t mi = 0; mi < g.meshes.size(); ++mi) {
    const RawMesh& m = g.meshes[mi];
    for (std::size_t fi = 0; fi < m.faces.size(); ++fi) {
      const io::GeoFace& rec = g.faces[mi][fi];
      const Vec3d n = newell(m, m.faces[fi]);
      BOOST_TEST_CONTEXT("mesh " << m.name << " face " << fi) {
        if (rec.part == io::PrismPart::Bottom) BOOST_CHECK(n[0] == 0 && n[1] == 0 && n[2] < 0);
        if (rec.part == io::PrismPart::Top || rec.part == io::PrismPart::Ground)
          BOOST_CHECK(n[0] == 0 && n[1] == 0 && n[2] > 0);
        if (rec.part != io::PrismPart::Wall) continue;
        BOOST_CHECK_EQUAL(n[2], 0);
        // The top face of this polygon precedes its walls.
        std::size_t t = fi;
        while (g.faces[mi][t].part != io::PrismPart::Top || g.faces[mi][t].polygon != rec.polygon ||
               g.faces[mi][t].feature != rec.feature)
          --t;
        const Vec3d& a = m.vertices[m.faces[fi][0]];
        const Vec3d& b = m.vertices[m.faces[fi][1]];
        const double len = std::hypot(n[0], n[1]), cx = (a[0] + b[0]) / 2, cy = (a[1] + b[1]) / 2;
        const double ex = 1e-3 * n[0] / len, ey = 1e-3 * n[1] / len;
        BOOST_CHECK(!inside_footprint(m, t, cx + ex, cy + ey));
        BOOST_CHECK(inside_footprint(m, t, cx - ex, cy - ey));
      }
    }
  }
}

std::size_t total_faces(const io::GeoModel& g) {
  std::size_t n = 0;
  for (const auto& m : g.meshes) n += m.faces.size();
  return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(footprints_default) {
  const io::GeoModel g = io::read_geojson(kDir + "edge_footprints.geojson");
  BOOST_TEST_CONTEXT(dump(g.diagnostics)) {
    BOOST_CHECK_EQUAL(g.crs, "urn:ogc:def:crs:EPSG::28992");
    BOOST_CHECK_EQUAL(g.features.size(), 7u);
    BOOST_CHECK_EQUAL(g.meshes.size(), 3u);  // court, 17, shed
    BOOST_CHECK_EQUAL(g.meshes[1].name, "17");
    BOOST_CHECK_EQUAL(total_faces(g), 31u);   // 10 + (10 + 5) + 6
    BOOST_CHECK_EQUAL(g.reversed_rings, 2);   // court's hole, 17's first exterior
    BOOST_CHECK(g.origin == (Vec3d{85000, 446000, 0}));
    BOOST_CHECK_EQUAL(g.diagnostics.size(), 8u);
    const std::string f = "features";
    BOOST_CHECK(has_diag(g.diagnostics, f + "[2].geometry", "Point geometry: feature skipped (not a polygon)"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[3].properties", "no \"height\" property: feature skipped"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[4].geometry", "null geometry: feature skipped (not a polygon)"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[5].geometry.coordinates[0]",
                         "ring not closed (first and last positions differ): closed implicitly"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[5].geometry.coordinates[0]",
                         "repeated consecutive positions removed (5 -> 4 positions)"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[5].geometry.coordinates[0][3]",
                         "positions have a third coordinate: ignored (prisms stand on the ground level)"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[6].geometry.coordinates[0]",
                         "exterior ring has zero area (exactly): polygon dropped"));
    BOOST_CHECK(has_diag(g.diagnostics, f + "[6].geometry", "no polygon left: feature skipped"));
    const io::GeoFeature& court = g.features[0];
    BOOST_CHECK(court.extruded && court.id == "court" && court.polygons == 1 && court.holes == 1);
    BOOST_CHECK_EQUAL(nlohmann::json::parse(court.properties)["name"], "courtyard block");
    const io::GeoFeature& f17 = g.features[1];
    BOOST_CHECK(f17.extruded && f17.polygons == 2 && f17.holes == 1 && f17.height == 7.5);
    BOOST_CHECK(!g.features[3].extruded);
    // Faces of the courtyard: bottom, top, 4 exterior walls, 4 hole walls; the holes in the table.
    const auto& cf = g.faces[0];
    BOOST_REQUIRE_EQUAL(cf.size(), 10u);
    BOOST_CHECK(cf[0].part == io::PrismPart::Bottom && cf[1].part == io::PrismPart::Top);
    BOOST_CHECK_EQUAL(g.meshes[0].holes[0].size(), 1u);
    BOOST_CHECK_EQUAL(g.meshes[0].holes[1].size(), 1u);
    BOOST_CHECK(g.meshes[0].holes[2].empty());
    BOOST_CHECK_EQUAL(g.meshes[0].object_type, "Footprint");
    BOOST_CHECK_EQUAL(g.meshes[0].semantics[0], "GroundSurface");
    BOOST_CHECK_EQUAL(g.meshes[0].semantics[1], "RoofSurface");
    BOOST_CHECK_EQUAL(g.meshes[0].semantics[2], "WallSurface");
    BOOST_CHECK_EQUAL(g.meshes[0].face_paths[1], "features[0].geometry.coordinates[0] (top)");
    BOOST_CHECK_EQUAL(g.meshes[0].face_paths[2], "features[0].geometry.coordinates[0] (wall of edge 0)");
    BOOST_CHECK_EQUAL(std::count_if(cf.begin(), cf.end(), [](auto& r) { return r.ring == 1; }), 4);
    for (const auto& r : cf) BOOST_CHECK_EQUAL(r.feature, 0);
    // z: bottom 0, top = height exactly; x, y local and exact (85000.5 − 85000 = 0.5).
    const RawMesh& cm = g.meshes[0];
    BOOST_CHECK(cm.vertices[cm.faces[1][0]] == (Vec3d{0.5, 0.25, 10}));
    BOOST_CHECK(cm.vertices[cm.faces[0][0]][2] == 0);
    check_orientation(g);
    BOOST_CHECK(io::local_to_real(g).exact);
    BOOST_CHECK(io::local_to_real(g).transform.t == (Vec3d{85000, 446000, 0}));
  }
}

BOOST_AUTO_TEST_CASE(footprints_ground_attribute_plane_one_mesh) {
  io::GeoReadOptions opt;
  opt.ground = "base";
  opt.ground_plane = true;
  opt.margin = 2;
  opt.one_mesh = true;
  const io::GeoModel g = io::read_geojson(kDir + "edge_footprints.geojson", opt);
  BOOST_TEST_CONTEXT(dump(g.diagnostics)) {
    BOOST_CHECK_EQUAL(g.meshes.size(), 1u);
    BOOST_CHECK_EQUAL(total_faces(g), 15u + 6u + 1u);  // 17, shed, ground
    BOOST_CHECK_EQUAL(g.diagnostics.size(), 10u);
    BOOST_CHECK(has_diag(g.diagnostics, "features[0].properties", "no \"base\" property: feature skipped"));
    BOOST_CHECK(has_diag(g.diagnostics, "edge_footprints.geojson",
                         "1 feature: ground + height is not a double; the top is rounded to the nearest"));
    BOOST_CHECK(g.origin == (Vec3d{85030, 446000, 0}));
    const io::GeoFeature& f17 = g.features[1];
    BOOST_CHECK_EQUAL(f17.ground, 2.1);
    const RawMesh& m = g.meshes[0];
    const auto& recs = g.faces[0];
    BOOST_REQUIRE(recs.back().part == io::PrismPart::Ground);
    BOOST_CHECK_EQUAL(recs.back().feature, -1);
    const auto& q = m.faces.back();
    // Extent of 17 and shed (x 0.5 .. 55.5, y 0.25 .. 10.25 locally) grown by 2, at the lowest ground (0).
    BOOST_CHECK(m.vertices[q[0]] == (Vec3d{-1.5, -1.75, 0}));
    BOOST_CHECK(m.vertices[q[2]] == (Vec3d{57.5, 12.25, 0}));
    BOOST_CHECK(m.vertices[m.faces[1][0]][2] == 2.1 + 7.5);  // top of 17, rounded once
    check_orientation(g);
  }
  opt.margin = -1;
  const std::string msg = input_error([&] { io::read_geojson(kDir + "edge_footprints.geojson", opt); });
  BOOST_CHECK(msg.find("option margin: must be a finite number >= 0") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(lon_lat_warning_and_single_feature) {
  const std::string text = R"({"type": "Feature", "properties": {"h": 12},
    "geometry": {"type": "Polygon", "coordinates": [[[4.37, 52.0], [4.38, 52.0], [4.38, 52.01], [4.37, 52.0]]]}})";
  io::GeoReadOptions opt;
  opt.height = "h";
  const io::GeoModel g = io::parse_geojson(text, "one.geojson", opt);
  BOOST_CHECK_EQUAL(g.meshes.size(), 1u);
  BOOST_CHECK_EQUAL(total_faces(g), 5u);
  BOOST_CHECK_EQUAL(count_diag(g.diagnostics, "look like longitude/latitude"), 1);
  BOOST_CHECK_EQUAL(g.diagnostics.size(), 1u);
  BOOST_CHECK(g.origin == (Vec3d{4, 52, 0}));
  // 4.37 − 4 is exact (Sterbenz): the local x is the exact difference.
  BOOST_CHECK(mpq_class(g.meshes[0].vertices[0][0]) == mpq_class(4.37) - 4);
  check_orientation(g);
}

BOOST_AUTO_TEST_SUITE_END()
