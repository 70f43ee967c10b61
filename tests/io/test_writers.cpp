// Writers: .vtp (read back with VTK), SVG (as text), summary.json (nlohmann), on a hand-made scene
// and hand-made shadow maps (independent of the light pass).
//
// Scene (face index: face_id):
//   0: ground, 4 x 4 quad on z = 0
//   1..6: cube [1,2] x [1,2] x [0,1]: bottom, top, south, east, north, west
//   7: roof, quad (0,5,0) (2,5,0) (2,6,1) (0,6,1): normal (0,-1,1), area 2 sqrt(2) (irrational)
//   8, 9: a warped quad near x = 10, triangulated into two parts with face_id 8
// Light 0 "sun" (toward (-1,-1,1)): the cube casts the hexagon (1,1) (2,1) (3,2) (3,3) (2,3) (1,2)
// on the ground, so the ground's lit piece is a square with a hexagonal hole (16 - 3 = 13).
// Light 1 "lamp": the cube top is split at x = 4/3: lit 1/3, shadow 2/3 (not a double).
#include "sciagraph/io/json.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/core/scene.h"
#include "sciagraph/light/occlusion.h"
#include "sciagraph/render/raster.h"

#include "support.h"
#include "io/writer_fixtures.h"

#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace sciagraph;
namespace fs = std::filesystem;

namespace {

using test::all_matches;
using test::attr;
using test::chart_poly;
using test::chart_poly_exact;
using test::make_fs;
using test::slurp;
using test::whole_lit;
using test::whole_shadow;

const std::vector<std::array<double, 3>> kHexagon{{1, 1, 0}, {2, 1, 0}, {3, 2, 0},
                                                  {3, 3, 0}, {2, 3, 0}, {1, 2, 0}};

struct Fixture {
  Scene scene;
  std::vector<OcclusionMap> maps;
  bool extras = true;
};

// A mesh called `name`, from the file "<name>.test".
RawMesh raw_mesh(const std::string& name, std::vector<Vec3d> vertices, std::vector<std::vector<int>> faces) {
  RawMesh m;
  m.name = name;
  m.source = name + ".test";
  m.vertices = std::move(vertices);
  m.faces = std::move(faces);
  return m;
}

// extras: the irrational roof and the triangulated warped quad.
Fixture make_fixture(bool extras) {
  Fixture fx;
  fx.extras = extras;
  Scene& s = fx.scene;

  Material grass;
  grass.color = {0.55, 0.75, 0.45};
  add_mesh(s, raw_mesh("ground", {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}, {{0, 1, 2, 3}}), grass);
  RawMesh cube = raw_mesh("cube", {{1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1}},
                          {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}});
  cube.closed = true;
  Material brick;
  brick.color = {0.85, 0.55, 0.4};
  add_mesh(s, cube, brick);
  if (extras) {
    add_mesh(s, raw_mesh("roof", {{0, 5, 0}, {2, 5, 0}, {2, 6, 1}, {0, 6, 1}}, {{0, 1, 2, 3}}));
    add_mesh(s, raw_mesh("warped", {{10, 0, 0}, {11, 0, 0}, {11, 1, 0.5}, {10, 1, 0}}, {{0, 1, 2, 3}}));
  }
  s.lights.push_back(sun_from_direction({-1, -1, 1}, "sun"));
  s.lights.push_back(point_light({3, 3, 5}, 1.0, "lamp"));

  const auto& F = s.faces;
  const int n = static_cast<int>(F.size());
  BOOST_REQUIRE_EQUAL(n, extras ? 10 : 7);

  // Light 0: the sun.
  OcclusionMap m0;
  m0.light = 0;
  m0.faces.resize(n);
  {
    PolygonWithHoles2 lit(chart_poly(F[0], {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}));
    lit.add_hole(chart_poly(F[0], kHexagon, /*ccw=*/false));
    PolygonWithHoles2 sh(chart_poly(F[0], kHexagon));
    std::vector<int> occ{2, 3, 6};
    if (extras) occ.push_back(9);
    m0.faces[0] = make_fs(F[0], FaceState::Facing, {lit}, {sh}, occ);
  }
  m0.faces[1] = whole_shadow(F[1]);  // bottom
  m0.faces[2] = whole_lit(F[2]);     // top
  m0.faces[3] = whole_lit(F[3]);     // south
  m0.faces[4] = whole_shadow(F[4]);  // east
  m0.faces[5] = whole_shadow(F[5]);  // north
  m0.faces[6] = whole_lit(F[6]);     // west
  for (int i = 7; i < n; ++i) m0.faces[i] = whole_lit(F[i]);
  m0.stats.receivers = 42;
  m0.stats.candidate_pairs = 17;
  m0.stats.seconds_total = 0.25;

  // Light 1: the lamp; the cube top split at x = 4/3 (exact, not a double).
  OcclusionMap m1;
  m1.light = 1;
  m1.faces.resize(n);
  for (int i = 0; i < n; ++i) m1.faces[i] = whole_lit(F[i]);
  m1.faces[1] = whole_shadow(F[1]);
  {
    const FT x = FT(4) / FT(3);
    PolygonWithHoles2 lit(chart_poly_exact(F[2], {Point3(1, 1, 1), Point3(x, 1, 1), Point3(x, 2, 1), Point3(1, 2, 1)}));
    PolygonWithHoles2 sh(chart_poly_exact(F[2], {Point3(x, 1, 1), Point3(2, 1, 1), Point3(2, 2, 1), Point3(x, 2, 1)}));
    m1.faces[2] = make_fs(F[2], FaceState::Facing, {lit}, {sh}, {7});
  }
  fx.maps = {m0, m1};

  // The fixture itself: lit + shadow = area, exactly, everywhere.
  for (const auto& m : fx.maps)
    for (const auto& f : m.faces) BOOST_REQUIRE(f.exposed_area.planar + f.hidden_area.planar == f.area.planar);
  return fx;
}

// shadows.svg of `maps` with `opt`, written to a temporary file and read back.
std::string shadows_svg(const Scene& scene, const std::vector<OcclusionMap>& maps, const io::SvgOptions& opt = {}) {
  test::TempDir tmp("sciagraph_writers_");
  const std::string path = tmp.file("shadows.svg");
  io::write_shadows_svg(path, scene, maps, opt);
  return slurp(path);
}

bool close_rel(double a, double b, double rel = 1e-12) {
  return std::abs(a - b) <= rel * std::max({std::abs(a), std::abs(b), 1e-300});
}

// Is (x, y) strictly inside the (convex, counter-clockwise) hexagon?
bool inside_hexagon(double x, double y) {
  for (std::size_t i = 0; i < kHexagon.size(); ++i) {
    const auto& a = kHexagon[i];
    const auto& b = kHexagon[(i + 1) % kHexagon.size()];
    if ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) <= 1e-12) return false;
  }
  return true;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(writers)

BOOST_AUTO_TEST_CASE(vtp_cells_and_arrays) {
  test::TempDir tmp("sciagraph_writers_");
  const Fixture fx = make_fixture(true);
  const std::string path = tmp.file("shadows.vtp");
  io::write_shadows_vtp(path, fx.scene, fx.maps);

  const vtkSmartPointer<vtkPolyData> pd = test::read_vtp(path);
  auto* face_id = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("face_id"));
  auto* part = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("part"));
  auto* mesh_id = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("mesh_id"));
  auto* light_id = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("light_id"));
  auto* lit = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("lit"));
  auto* area = vtkDoubleArray::SafeDownCast(pd->GetCellData()->GetArray("area"));
  BOOST_REQUIRE(face_id && part && mesh_id && light_id && lit && area);
  const vtkIdType n = pd->GetNumberOfCells();
  BOOST_REQUIRE_EQUAL(face_id->GetNumberOfTuples(), n);
  BOOST_REQUIRE_EQUAL(area->GetNumberOfTuples(), n);

  auto* names = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("light_names"));
  BOOST_REQUIRE(names);
  BOOST_REQUIRE_EQUAL(names->GetNumberOfValues(), 2);
  BOOST_CHECK_EQUAL(names->GetValue(0), "sun");
  BOOST_CHECK_EQUAL(names->GetValue(1), "lamp");

  // Per (face_id, light, lit): number of cells and summed area.
  std::map<std::array<int, 3>, int> count;
  std::map<std::array<int, 3>, double> sum;
  std::map<std::pair<int, int>, double> face_sum;  // (face_id, light)
  std::set<std::pair<int, int>> parts_of_8;
  vtkNew<vtkIdList> ids;
  int holed_cells = 0;
  for (vtkIdType c = 0; c < n; ++c) {
    const int fid = face_id->GetValue(c), l = light_id->GetValue(c), li = lit->GetValue(c);
    BOOST_REQUIRE(li == 0 || li == 1);
    BOOST_REQUIRE(l == 0 || l == 1);
    count[{fid, l, li}]++;
    sum[{fid, l, li}] += area->GetValue(c);
    face_sum[{fid, l}] += area->GetValue(c);
    if (fid == 8) parts_of_8.insert({part->GetValue(c), l});

    pd->GetCellPoints(c, ids);
    BOOST_REQUIRE_GE(ids->GetNumberOfIds(), 3);
    if (fid == 0) {
      BOOST_CHECK_EQUAL(mesh_id->GetValue(c), 0);
      // Ground cells: on z = 0, counter-clockwise seen from above (the face's front), area as stored.
      double a2 = 0, cx = 0, cy = 0;
      const vtkIdType k = ids->GetNumberOfIds();
      for (vtkIdType j = 0; j < k; ++j) {
        double p[3], q[3];
        pd->GetPoint(ids->GetId(j), p);
        pd->GetPoint(ids->GetId((j + 1) % k), q);
        BOOST_CHECK_EQUAL(p[2], 0.0);
        a2 += p[0] * q[1] - q[0] * p[1];
        cx += p[0];
        cy += p[1];
      }
      BOOST_CHECK_GT(a2, 0.0);
      BOOST_CHECK(close_rel(a2 / 2, area->GetValue(c)));
      if (l == 0 && li == 1) {
        ++holed_cells;
        // Hole-free and convex cells of the holed piece: the vertex average lies inside the cell,
        // and must not lie in the hole.
        BOOST_CHECK(!inside_hexagon(cx / k, cy / k));
      }
    }
    if (fid >= 1 && fid <= 6) BOOST_CHECK_EQUAL(mesh_id->GetValue(c), 1);
  }

  // The ground's lit piece has a hole: several hole-free cells, 13 in all.
  BOOST_CHECK_GE(holed_cells, 2);
  BOOST_CHECK_EQUAL(count[(std::array<int, 3>{0, 0, 1})], holed_cells);
  BOOST_CHECK(close_rel(sum[{0, 0, 1}], 13.0));
  BOOST_CHECK_EQUAL(count[(std::array<int, 3>{0, 0, 0})], 1);
  BOOST_CHECK(close_rel(sum[{0, 0, 0}], 3.0));
  // Every other piece is one cell: 11 pieces for light 0 (ground's shadow included), 11 for light 1.
  BOOST_CHECK_EQUAL(n, holed_cells + 10 + 11);
  // Cube top under the lamp: 1/3 lit, 2/3 shadow.
  BOOST_CHECK_EQUAL(count[(std::array<int, 3>{2, 1, 1})], 1);
  BOOST_CHECK_EQUAL(count[(std::array<int, 3>{2, 1, 0})], 1);
  BOOST_CHECK(close_rel(sum[{2, 1, 1}], 1.0 / 3.0));
  BOOST_CHECK(close_rel(sum[{2, 1, 0}], 2.0 / 3.0));
  // Attached faces: shadow cells only.
  BOOST_CHECK_EQUAL(count[(std::array<int, 3>{4, 0, 0})], 1);
  BOOST_CHECK_EQUAL(count[(std::array<int, 3>{4, 0, 1})], 0);
  // The roof: 2 sqrt(2). The warped quad: two parts, both face_id 8.
  BOOST_CHECK(close_rel(face_sum[{7, 0}], 2.0 * std::sqrt(2.0)));
  BOOST_CHECK_EQUAL(parts_of_8.size(), 4u);

  // Sum of cell areas per face and light = the exact face area.
  for (std::size_t m = 0; m < fx.maps.size(); ++m) {
    std::map<int, double> expected;
    for (std::size_t i = 0; i < fx.scene.faces.size(); ++i)
      expected[fx.scene.faces[i].face_id] += fx.maps[m].faces[i].area.value();
    for (const auto& [fid, a] : expected) {
      BOOST_TEST_CONTEXT("face_id " << fid << " light " << m) {
        BOOST_CHECK(close_rel(face_sum[{fid, static_cast<int>(m)}], a));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(vtp_unwritable_path) {
  const Fixture fx = make_fixture(false);
  test::expect_cannot_write([&](const std::string& p) { io::write_shadows_vtp(p, fx.scene, fx.maps); },
                            "/nonexistent_sciagraph_dir/x.vtp");
}

BOOST_AUTO_TEST_CASE(svg_plan) {
  const Fixture fx = make_fixture(true);
  io::SvgOptions opt;
  opt.view = "plan";
  opt.scale = 100;  // 100 px per unit: screen = (20 + 100 x, 20 + 100 (6 - y))
  opt.title = "writers test";
  const std::string svg = shadows_svg(fx.scene, fx.maps, opt);
  BOOST_REQUIRE(!svg.empty());
  BOOST_CHECK(svg.rfind("<?xml", 0) == 0);
  BOOST_CHECK(svg.find("</svg>") != std::string::npos);

  // viewBox: the drawing spans x in [0, 11] (1100 px) plus two 20 px margins.
  const auto vb = all_matches(svg, "viewBox=\"([^\"]*)\"");
  BOOST_REQUIRE_EQUAL(vb.size(), 1u);
  BOOST_CHECK(vb[0].rfind("0 0 1140 ", 0) == 0);

  // One path per piece of every face seen from above: ground (0), top (2), roof (7), warped (8, x2).
  // Light 0: ground 2 + top 1 + roof 1 + warped 2; light 1: ground 1 + top 2 + roof 1 + warped 2.
  const auto pieces = all_matches(svg, "(<path [^>]*class=\"piece [^>]*>)");
  BOOST_CHECK_EQUAL(pieces.size(), 12u);
  std::map<std::string, int> per_face;
  for (const auto& p : pieces) {
    BOOST_CHECK(p.find("fill-rule=\"evenodd\"") != std::string::npos);
    per_face[attr(p, "data-face-id")]++;
    BOOST_CHECK(!attr(p, "data-light-id").empty());
    BOOST_CHECK(!attr(p, "data-mesh-id").empty());
  }
  BOOST_CHECK_EQUAL(per_face.size(), 4u);
  BOOST_CHECK_EQUAL(per_face["0"], 3);
  BOOST_CHECK_EQUAL(per_face["2"], 3);
  BOOST_CHECK_EQUAL(per_face["7"], 2);
  BOOST_CHECK_EQUAL(per_face["8"], 4);
  // Walls and the bottom are culled in the plan.
  for (const char* culled : {"id=\"face-1\"", "id=\"face-3\"", "id=\"face-4\"", "id=\"face-5\"", "id=\"face-6\""})
    BOOST_CHECK(svg.find(culled) == std::string::npos);

  // The ground's lit piece: outer ring and the hexagonal hole, with the expected coordinates.
  std::string holed;
  for (const auto& p : pieces)
    if (attr(p, "id") == "face-0-light-0-lit-0") holed = p;
  BOOST_REQUIRE(!holed.empty());
  const std::string d = attr(holed, "d");
  BOOST_CHECK_EQUAL(std::count(d.begin(), d.end(), 'M'), 2);
  BOOST_CHECK_EQUAL(std::count(d.begin(), d.end(), 'Z'), 2);
  for (const char* v : {"20 620", "420 620", "420 220", "20 220",           // outer (0,0) (4,0) (4,4) (0,4)
                        "120 520", "220 520", "320 420", "320 320", "220 320", "120 420"})  // hole
    BOOST_CHECK_MESSAGE(d.find(v) != std::string::npos, "vertex " << v << " in " << d);

  // Ids are unique.
  const auto idv = all_matches(svg, "\\sid=\"([^\"]*)\"");
  const std::set<std::string> ids(idv.begin(), idv.end());
  BOOST_CHECK_EQUAL(ids.size(), idv.size());
  BOOST_CHECK(ids.count("faces") && ids.count("legend") && ids.count("scale-bar"));

  // Back to front: in the plan the cube top (z = 1) is drawn after the ground (z = 0).
  BOOST_CHECK_LT(svg.find("id=\"face-0\""), svg.find("id=\"face-2\""));
  BOOST_CHECK_LT(svg.find("id=\"face-9\""), svg.find("id=\"face-2\""));

  // Legend: title, both lights, swatches, face count; a scale bar of a round length.
  BOOST_CHECK(svg.find(">writers test</text>") != std::string::npos);
  BOOST_CHECK(svg.find("light 0: sun (sun") != std::string::npos);
  BOOST_CHECK(svg.find("light 1: lamp (point light at 3, 3, 5)") != std::string::npos);
  BOOST_CHECK(svg.find(">lit</text>") != std::string::npos);
  BOOST_CHECK(svg.find(">shadow</text>") != std::string::npos);
  BOOST_CHECK(svg.find("5 of 10 faces drawn") != std::string::npos);
  const auto bar = all_matches(svg, "id=\"scale-bar\" data-length=\"([^\"]*)\"");
  BOOST_REQUIRE_EQUAL(bar.size(), 1u);
  BOOST_CHECK_EQUAL(bar[0], "2");  // a fifth of 1100 px is 2.2 units -> 2
}

BOOST_AUTO_TEST_CASE(svg_front_and_oblique) {
  const Fixture fx = make_fixture(true);
  io::SvgOptions opt;
  opt.view = "front";
  const std::string svg = shadows_svg(fx.scene, fx.maps, opt);
  // Seen from the south: the cube's south wall (3) and the roof (7); the ground is edge-on.
  BOOST_CHECK(svg.find("id=\"face-3\"") != std::string::npos);
  BOOST_CHECK(svg.find("id=\"face-7\"") != std::string::npos);
  BOOST_CHECK(svg.find("id=\"face-0\"") == std::string::npos);
  BOOST_CHECK(svg.find("id=\"face-5\"") == std::string::npos);
  // The roof (y up to 6) is farther than the south wall (y = 1): drawn first.
  BOOST_CHECK_LT(svg.find("id=\"face-7\""), svg.find("id=\"face-3\""));
  // Width fitted to the default 1000 px.
  const auto vb = all_matches(svg, "viewBox=\"([^\"]*)\"");
  BOOST_REQUIRE_EQUAL(vb.size(), 1u);
  BOOST_CHECK(vb[0].rfind("0 0 1000 ", 0) == 0);

  // Oblique from the south-west, looking down: roofs, south and west walls; not north, east, bottom.
  opt.view = "oblique";
  const std::string ob = shadows_svg(fx.scene, fx.maps, opt);
  for (int i : {0, 2, 3, 6, 7}) BOOST_CHECK(ob.find("id=\"face-" + std::to_string(i) + "\"") != std::string::npos);
  for (int i : {1, 4, 5}) BOOST_CHECK(ob.find("id=\"face-" + std::to_string(i) + "\"") == std::string::npos);
}

// shadows.svg has shadows.png's colours, region by region (one formula, render/shading.h): at
// pixel centres more than 1.5 px from every path edge (closer, the SVG's 3-decimal coordinates and
// the raster's sampling may disagree), the fill of the SVG's topmost filled path is the PNG's pixel.
// Plan and oblique; both lights (the lamp's cells repaint light 0's pieces), light 0 alone, and
// no light (ambient only).
BOOST_AUTO_TEST_CASE(svg_colours_are_the_pngs) {
  const Fixture fx = make_fixture(true);
  struct Fill {
    std::string id, colour;
    std::vector<test::PathRing> rings;
  };
  const std::vector<std::vector<OcclusionMap>> cases{fx.maps, {fx.maps[0]}, {}};
  for (const char* view : {"plan", "oblique"}) {
    for (std::size_t c = 0; c < cases.size(); ++c) {
      BOOST_TEST_CONTEXT("view " << view << ", " << cases[c].size() << " map(s)") {
        io::SvgOptions so;
        so.view = view;
        so.scale = 60;
        RasterOptions ro;
        ro.view = view;
        ro.scale = 60;
        const Image img = rasterize_shadows(fx.scene, cases[c], ro);
        std::vector<Fill> fills;  // document order: later paths paint over earlier ones
        for (const std::string& e : all_matches(shadows_svg(fx.scene, cases[c], so), "(<path [^>]*>)")) {
          const std::string fill = attr(e, "fill");
          if (fill.empty() || fill == "none") continue;
          fills.push_back({attr(e, "id"), fill, test::path_rings(attr(e, "d"))});
        }
        BOOST_REQUIRE(!fills.empty());
        std::set<std::string> ids, colours;
        long long checked = 0, wrong = 0;
        for (int y = 0; y < img.height; y += 2)
          for (int x = 0; x < img.width; x += 2) {
            const double cx = x + 0.5, cy = y + 0.5;
            const Fill* top = nullptr;
            double near = std::numeric_limits<double>::infinity();
            for (const Fill& f : fills) {
              if (test::inside_even_odd(f.rings, cx, cy)) top = &f;
              near = std::min(near, test::distance_to_edges(f.rings, cx, cy));
            }
            if (!top || near < 1.5) continue;
            ++checked;
            ids.insert(top->id);
            colours.insert(top->colour);
            const std::string png = test::hex(img.at(x, y));
            if (png != top->colour && ++wrong <= 5)
              BOOST_ERROR("pixel (" << x << ", " << y << "): PNG " << png << ", SVG " << top->id << " " << top->colour);
          }
        BOOST_CHECK_EQUAL(wrong, 0);
        BOOST_CHECK_GT(checked, 1000);
        BOOST_CHECK_GE(colours.size(), 3u);
        if (c == 0 && std::string(view) == "plan") {
          // The ground under both lights: the lamp's cells, lit by both and in the sun's shadow;
          // the cube top: lit by both where the lamp reaches (x < 4/3), else light 0's lit piece.
          for (const char* id : {"face-0-light-1-cell-0", "face-0-light-1-cell-1", "face-2-light-1-cell-0",
                                 "face-2-light-0-lit-0"})
            BOOST_CHECK_MESSAGE(ids.count(id), id << " sampled");
        }
      }
    }
  }
}

// Several lights: light 1's group keeps its pieces unfilled and repaints, opaque, the cells of the
// face it reaches, split by light 0 (data-lit for lights 0..1).
BOOST_AUTO_TEST_CASE(svg_further_lights_repaint_cells) {
  const Fixture fx = make_fixture(true);
  const std::string svg = shadows_svg(fx.scene, fx.maps);
  using test::element;
  // Light 0 paints; light 1's pieces are kept for selection only.
  BOOST_CHECK_NE(attr(element(svg, "face-0-light-0-shadow-0"), "fill"), "none");
  BOOST_CHECK_EQUAL(attr(element(svg, "face-2-light-1-shadow-0"), "fill"), "none");
  BOOST_CHECK_EQUAL(attr(element(svg, "face-2-light-1-lit-0"), "fill"), "none");
  // The ground: light 1 reaches all of it, so both of light 0's cells are repainted.
  const std::string g0 = element(svg, "face-0-light-1-cell-0"), g1 = element(svg, "face-0-light-1-cell-1");
  BOOST_CHECK_EQUAL(attr(g0, "data-lit"), "1,1");
  BOOST_CHECK_EQUAL(attr(g0, "class"), "cell lit lit-0 lit-1");
  BOOST_CHECK_EQUAL(attr(g1, "data-lit"), "0,1");
  const std::string d0 = attr(g0, "d");
  BOOST_CHECK_EQUAL(std::count(d0.begin(), d0.end(), 'M'), 2);  // the square with the hexagon as a hole
  BOOST_CHECK(element(svg, "face-0-light-1-cell-2").empty());
  // The cube top: light 1 reaches x < 4/3 only; the cell is that part (one cell), not the face.
  BOOST_CHECK_EQUAL(attr(element(svg, "face-2-light-1-cell-0"), "data-lit"), "1,1");
  BOOST_CHECK(element(svg, "face-2-light-1-cell-1").empty());
  BOOST_CHECK_NE(attr(element(svg, "face-2-light-1-cell-0"), "fill"), attr(element(svg, "face-2-light-0-lit-0"), "fill"));
  // Ids stay unique.
  const auto idv = all_matches(svg, "\\sid=\"([^\"]*)\"");
  BOOST_CHECK_EQUAL(std::set<std::string>(idv.begin(), idv.end()).size(), idv.size());
}

BOOST_AUTO_TEST_CASE(svg_errors) {
  test::TempDir tmp("sciagraph_writers_");
  const Fixture fx = make_fixture(false);
  io::SvgOptions opt;
  opt.view = "xyz";
  try {
    io::write_shadows_svg(tmp.file("x.svg"), fx.scene, fx.maps, opt);
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.element(), "view");
    BOOST_CHECK(std::string(e.what()).find("unknown view 'xyz' (plan, front, back, left, right, oblique)") !=
                std::string::npos);
  }
  BOOST_CHECK(!fs::exists(tmp.file("x.svg")));
  opt.view = "plan";
  test::expect_cannot_write([&](const std::string& p) { io::write_shadows_svg(p, fx.scene, fx.maps, opt); },
                            "/nonexistent_sciagraph_dir/x.svg");
}

BOOST_AUTO_TEST_CASE(json_summary) {
  test::TempDir tmp("sciagraph_writers_");
  const Fixture fx = make_fixture(true);
  const std::string path = tmp.file("summary.json");
  io::write_summary_json(path, fx.scene, fx.maps);
  const auto j = nlohmann::json::parse(slurp(path));

  BOOST_CHECK_EQUAL(j["scene"]["faces"].get<int>(), 10);
  BOOST_CHECK_EQUAL(j["scene"]["meshes"].get<int>(), 4);
  BOOST_CHECK_EQUAL(j["scene"]["input_faces"].get<int>(), 9);
  BOOST_CHECK_EQUAL(j["scene"]["dropped_faces"].get<int>(), 0);
  BOOST_CHECK_EQUAL(j["scene"]["triangulated_faces"].get<int>(), 1);
  BOOST_REQUIRE_GE(j["diagnostics"].size(), 1u);
  BOOST_CHECK(j["diagnostics"][0]["where"].get<std::string>().find("warped.test") != std::string::npos);
  BOOST_CHECK(j["diagnostics"][0]["what"].get<std::string>().find("triangulated") != std::string::npos);

  BOOST_REQUIRE_EQUAL(j["lights"].size(), 2u);
  const auto& l0 = j["lights"][0];
  BOOST_CHECK_EQUAL(l0["name"].get<std::string>(), "sun");
  BOOST_CHECK_EQUAL(l0["type"].get<std::string>(), "sun");
  BOOST_CHECK(l0["direction"] == nlohmann::json::array({-1.0, -1.0, 1.0}));
  BOOST_CHECK(l0["direction_exact"] == nlohmann::json::array({"-1", "-1", "1"}));
  BOOST_CHECK_EQUAL(l0["stats"]["receivers"].get<int>(), 42);
  BOOST_CHECK_EQUAL(l0["stats"]["candidate_pairs"].get<int>(), 17);
  BOOST_CHECK_EQUAL(l0["stats"]["seconds_total"].get<double>(), 0.25);
  // The roof and the warped triangles are irrational: no exact total, and a note saying so.
  BOOST_CHECK(l0["totals"]["area_exact"].is_null());
  BOOST_CHECK(l0["totals"].contains("total_exact_note"));
  double expected_total = 0;
  for (const auto& f : fx.maps[0].faces) expected_total += f.area.value();
  BOOST_CHECK(close_rel(l0["totals"]["area"].get<double>(), expected_total));
  BOOST_CHECK(close_rel(l0["totals"]["area"].get<double>(),
                        l0["totals"]["lit_area"].get<double>() + l0["totals"]["shadow_area"].get<double>(), 1e-14));
  const auto& l1 = j["lights"][1];
  BOOST_CHECK_EQUAL(l1["type"].get<std::string>(), "point");
  BOOST_CHECK(l1["position"] == nlohmann::json::array({3.0, 3.0, 5.0}));

  const auto& faces = j["faces"];
  BOOST_REQUIRE_EQUAL(faces.size(), 10u);
  const auto& g = faces[0];
  BOOST_CHECK_EQUAL(g["face_id"].get<int>(), 0);
  BOOST_CHECK_EQUAL(g["mesh"].get<std::string>(), "ground");
  const auto& g0 = g["per_light"][0];
  BOOST_CHECK_EQUAL(g0["light"].get<int>(), 0);
  BOOST_CHECK_EQUAL(g0["state"].get<std::string>(), "lit");
  BOOST_CHECK_EQUAL(g0["area_exact"].get<std::string>(), "16");
  BOOST_CHECK_EQUAL(g0["lit_area_exact"].get<std::string>(), "13");
  BOOST_CHECK_EQUAL(g0["shadow_area_exact"].get<std::string>(), "3");
  BOOST_CHECK_EQUAL(g0["lit_area"].get<double>(), 13.0);
  // Occluders as face ids: scene faces 2, 3, 6 and 9 (the second part of the warped face 8).
  BOOST_CHECK(g0["occluders"] == nlohmann::json::array({2, 3, 6, 8}));

  const auto& top1 = faces[2]["per_light"][1];
  BOOST_CHECK_EQUAL(top1["light"].get<int>(), 1);
  BOOST_CHECK_EQUAL(top1["area_exact"].get<std::string>(), "1");
  BOOST_CHECK_EQUAL(top1["lit_area_exact"].get<std::string>(), "1/3");
  BOOST_CHECK_EQUAL(top1["shadow_area_exact"].get<std::string>(), "2/3");
  BOOST_CHECK(top1["occluders"] == nlohmann::json::array({7}));
  BOOST_CHECK_EQUAL(faces[1]["per_light"][0]["state"].get<std::string>(), "attached");
  BOOST_CHECK_EQUAL(faces[1]["per_light"][0]["shadow_area_exact"].get<std::string>(), "1");

  BOOST_CHECK_EQUAL(faces[7]["mesh"].get<std::string>(), "roof");
  BOOST_CHECK_EQUAL(faces[7]["per_light"][0]["area_exact"].get<std::string>(), "2*sqrt(2)");
  BOOST_CHECK(close_rel(faces[7]["per_light"][0]["area"].get<double>(), 2 * std::sqrt(2.0)));
  BOOST_CHECK_EQUAL(faces[8]["face_id"].get<int>(), 8);
  BOOST_CHECK_EQUAL(faces[9]["face_id"].get<int>(), 8);
  BOOST_CHECK_EQUAL(faces[8]["part"].get<int>(), 0);
  BOOST_CHECK_EQUAL(faces[9]["part"].get<int>(), 1);
  BOOST_CHECK_EQUAL(faces[9]["mesh_id"].get<int>(), 3);

  // lit + shadow = area for every face and light.
  for (const auto& f : faces)
    for (const auto& p : f["per_light"])
      BOOST_CHECK(close_rel(p["lit_area"].get<double>() + p["shadow_area"].get<double>(), p["area"].get<double>(), 1e-14));
}

BOOST_AUTO_TEST_CASE(json_exact_totals) {
  test::TempDir tmp("sciagraph_writers_");
  const Fixture fx = make_fixture(false);  // ground and cube only: every area is rational
  const std::string path = tmp.file("summary.json");
  io::write_summary_json(path, fx.scene, fx.maps);
  const auto j = nlohmann::json::parse(slurp(path));
  const auto& t0 = j["lights"][0]["totals"];
  BOOST_CHECK_EQUAL(t0["area_exact"].get<std::string>(), "22");
  BOOST_CHECK_EQUAL(t0["lit_area_exact"].get<std::string>(), "16");
  BOOST_CHECK_EQUAL(t0["shadow_area_exact"].get<std::string>(), "6");
  BOOST_CHECK(!t0.contains("total_exact_note"));
  const auto& t1 = j["lights"][1]["totals"];
  BOOST_CHECK_EQUAL(t1["area_exact"].get<std::string>(), "22");
  BOOST_CHECK_EQUAL(t1["lit_area_exact"].get<std::string>(), "61/3");
  BOOST_CHECK_EQUAL(t1["shadow_area_exact"].get<std::string>(), "5/3");
  BOOST_CHECK(close_rel(t1["lit_area"].get<double>(), 61.0 / 3.0));
  BOOST_CHECK(j["diagnostics"].empty());

  test::expect_cannot_write([&](const std::string& p) { io::write_summary_json(p, fx.scene, fx.maps); },
                            "/nonexistent_sciagraph_dir/s.json");
}

BOOST_AUTO_TEST_SUITE_END()
