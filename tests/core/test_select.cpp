// scene.h's city attributes (add_mesh: semantics interned, object type and parents, face paths in
// messages) and core/select.h (faces chosen by id, type, semantic, box): suite face_select.
#include "support.h"

#include "sciagraph/core/select.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

// A building part "b-0" (parent "b") of two faces — a flat roof quad at z = 3 over [0,2]², a
// non-planar quad (one corner lifted) over [2,4] × [0,2] — and a building "c" with one wall face
// over x = 10, y in [0, 2].
Scene city() {
  Scene s;
  RawMesh part = polygons({{{0, 0, 3}, {2, 0, 3}, {2, 2, 3}, {0, 2, 3}},
                           {{2, 0, 3}, {4, 0, 3}, {4, 2, 4}, {2, 2, 3}}},
                          "b-0");
  part.source = "t.city.json";
  part.object_type = "BuildingPart";
  part.parents = {"b"};
  part.semantics = {"RoofSurface", "RoofSurface"};
  part.face_paths = {"CityObjects[\"b-0\"].geometry[0].boundaries[0][0]",
                     "CityObjects[\"b-0\"].geometry[0].boundaries[0][1]"};
  add_mesh(s, part);
  RawMesh wall = polygons({{{10, 0, 0}, {10, 2, 0}, {10, 2, 3}, {10, 0, 3}}}, "c");
  wall.object_type = "Building";
  wall.semantics = {"WallSurface"};
  add_mesh(s, wall);
  return s;
}

std::vector<char> pick(const Scene& s, const std::string& text) {
  return select_faces(s, parse_face_selectors(text, "--receivers"), "--receivers");
}

std::string error_of(const Scene& s, const std::string& text) {
  try {
    pick(s, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(face_select)

BOOST_AUTO_TEST_CASE(add_mesh_carries_city_attributes) {
  const Scene s = city();
  // The non-planar quad is triangulated: 1 + 2 + 1 faces, both pieces keep the quad's semantic.
  BOOST_REQUIRE_EQUAL(s.faces.size(), 4u);
  BOOST_CHECK(s.semantics == (std::vector<std::string>{"RoofSurface", "WallSurface"}));
  BOOST_CHECK_EQUAL(s.faces[0].semantic, 0);
  BOOST_CHECK(s.faces[1].face_id == 1 && s.faces[2].face_id == 1 && s.faces[2].part == 1);
  BOOST_CHECK_EQUAL(s.faces[1].semantic, 0);
  BOOST_CHECK_EQUAL(s.faces[2].semantic, 0);
  BOOST_CHECK_EQUAL(s.faces[3].semantic, 1);
  BOOST_CHECK_EQUAL(s.meshes[0].object_type, "BuildingPart");
  BOOST_CHECK(s.meshes[0].parents == std::vector<std::string>{"b"});
  BOOST_CHECK_EQUAL(s.meshes[1].object_type, "Building");
  // The triangulation's diagnostic names the surface by its JSON path, not "face 1".
  BOOST_REQUIRE_EQUAL(s.diagnostics.size(), 1u);
  BOOST_CHECK_EQUAL(s.diagnostics[0].where, "t.city.json: CityObjects[\"b-0\"].geometry[0].boundaries[0][1]");
  // A plain mesh: no semantic, no type.
  Scene p;
  add_mesh(p, box(0, 0, 0, 1, 1, 1));
  BOOST_CHECK(p.semantics.empty());
  BOOST_CHECK(std::all_of(p.faces.begin(), p.faces.end(), [](const Face& f) { return f.semantic == -1; }));
  BOOST_CHECK(p.meshes[0].object_type.empty());
}

BOOST_AUTO_TEST_CASE(selectors_choose_faces) {
  const Scene s = city();
  using M = std::vector<char>;
  BOOST_CHECK(pick(s, "id:b") == (M{1, 1, 1, 0}));  // a parent's id chooses its parts
  BOOST_CHECK(pick(s, "id:b-0") == (M{1, 1, 1, 0}));
  BOOST_CHECK(pick(s, "id:c") == (M{0, 0, 0, 1}));
  BOOST_CHECK(pick(s, "type:Building") == (M{0, 0, 0, 1}));  // literal: not the BuildingPart
  BOOST_CHECK(pick(s, "semantic:RoofSurface") == (M{1, 1, 1, 0}));
  BOOST_CHECK(pick(s, "id:b,id:c") == (M{1, 1, 1, 1}));                       // one kind: any
  BOOST_CHECK(pick(s, "type:BuildingPart,semantic:RoofSurface") == (M{1, 1, 1, 0}));  // kinds: all
  // Boxes meet faces by their exact x, y extent, closed: x = 2 touches the flat roof and both
  // triangles of the non-planar quad; x in [4, 9.5] touches only the quad's triangles at x = 4.
  BOOST_CHECK(pick(s, "box:0,0,1,1") == (M{1, 0, 0, 0}));
  BOOST_CHECK(pick(s, "box:2,0,2,2") == (M{1, 1, 1, 0}));
  BOOST_CHECK(pick(s, "box:4,-1,9.5,3") == (M{0, 1, 1, 0}));
  BOOST_CHECK(pick(s, "box:10,2,11,5") == (M{0, 0, 0, 1}));
  BOOST_CHECK(pick(s, "box:0,0,1,1,semantic:RoofSurface") == (M{1, 0, 0, 0}));  // a box, then a selector
}

BOOST_AUTO_TEST_CASE(bad_selectors_are_clear_errors) {
  const Scene s = city();
  const auto has = [&](const std::string& text, const std::string& part) {
    const std::string e = error_of(s, text);
    BOOST_CHECK_MESSAGE(e.find(part) != std::string::npos, "'" << text << "': '" << e << "' lacks '" << part << "'");
  };
  has("kind:x", "--receivers kind:x: unknown selector kind 'kind' in 'kind:x' (expected id:ID, type:TYPE");
  has("RoofSurface", "'RoofSurface' is not a selector");
  has("id:", "'id:': empty name");
  has("id:a,,id:b", "empty selector");
  has("box:0,0,1", "'box:0,0,1': a box needs four numbers XMIN,YMIN,XMAX,YMAX");
  has("box:0,0,x,1", "'x' is not a finite number");
  has("box:1,0,0,1", "XMIN > XMAX or YMIN > YMAX");
  has("id:nope", "--receivers id:nope: no mesh or CityObject \"nope\" in the scene (nor a parent of one)");
  has("type:Bridge", "no face of object type \"Bridge\" (types in the scene: Building, BuildingPart)");
  has("semantic:Door", "no face with semantic \"Door\" (semantics in the scene: RoofSurface, WallSurface)");
  has("box:100,100,101,101", "no face meets the box (the scene's extent in scene coordinates: x 0 .. 10");
  has("box:0,0,1,1,id:c", "no face matches them all");
}

BOOST_AUTO_TEST_SUITE_END()
