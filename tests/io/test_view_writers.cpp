// The view writers (io/view.h) and rasterize_view (raster.h) on a hand-made visible map and depth
// order (independent of the view pass and of the depth-order algorithm).
//
// Scene (face index = face_id):
//   0: ground, the quad [0,4]² on z = 0, mesh 0, kt 0.25, kr 0.6, colour (0.5, 0.7, 0.4)
//   1: roof, the quad [1,2]² on z = 1, mesh 1, default material
// Lights: 0 "sun" toward (−1, 0, 1); 1 "lamp", a point light at (10, 10, 5).
// The roof's shadow under the sun is [2,3] × [1,2] on the ground (the roof shifted by +1 in x).
// The plan camera (parallel, looking down −z, north up) is fitted to the scene with a window 5
// units high: image point (x, y) = (X, Y). Regions of the hand-made map:
//   0: ground minus [1,3] × [1,2] (one hole: under the roof, and the shadow), lit by both
//   1: ground [2,3] × [1,2], in the sun's shadow, lit by the lamp
//   2: roof, lit by both
// Expected colours are computed here from the formula of raster.h, independently of the writers.
#include "support.h"
#include "io/writer_fixtures.h"
#include "io/svg_common.h"

#include "sciagraph/view/camera.h"
#include "sciagraph/view/depth_order.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/io/json.h"
#include "sciagraph/render/raster.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace sciagraph;

namespace {

using test::all_matches;
using test::attr;
using test::element;
using test::make_fs;
using test::path_points;
using test::slurp;
using test::square;

PolygonWithHoles2 to_image(const Camera& cam, const Face& f, const PolygonWithHoles2& chart) {
  auto ring = [&](const Polygon2& r) {
    Polygon2 out;
    for (const auto& p : r.container()) out.push_back(cam.image(f.lift(p)));
    return out;
  };
  PolygonWithHoles2 out(ring(chart.outer_boundary()));
  for (auto h = chart.holes_begin(); h != chart.holes_end(); ++h) out.add_hole(ring(*h));
  return out;
}

// Expected colour bytes of the formula: C · (kt·It + Σ lit diffuse), It = 1, d0 = 1.
std::string expected_hex(const Material& m, double diffuse_sum) {
  char buf[8];
  auto b = [](double v) { return v <= 0 ? 0 : v >= 1 ? 255 : static_cast<int>(std::lround(v * 255.0)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(m.color[0] * (m.kt + diffuse_sum)),
                b(m.color[1] * (m.kt + diffuse_sum)), b(m.color[2] * (m.kt + diffuse_sum)));
  return buf;
}

struct Fixture {
  Scene scene;
  Camera camera;
  VisibleMap map;
  DepthOrder order;
  Material grass, roof_mat;
  // Diffuse terms: ground under the sun / lamp, roof under the sun / lamp.
  double g_sun = 0, g_lamp = 0, r_sun = 0, r_lamp = 0;
};

Fixture make_fixture() {
  Fixture fx;
  Scene& s = fx.scene;
  fx.grass.name = "grass";
  fx.grass.kt = 0.25;
  fx.grass.kr = 0.6;
  fx.grass.color = {0.5, 0.7, 0.4};
  RawMesh ground = test::ground(0, 0, 4, 4);
  ground.name = "ground";
  add_mesh(s, ground, fx.grass);
  RawMesh roof = test::ground(1, 1, 2, 2, 1);
  roof.name = "roof";
  add_mesh(s, roof, fx.roof_mat);
  s.lights.push_back(sun_from_direction({-1, 0, 1}, "sun"));
  s.lights.push_back(point_light({10, 10, 5}, 1.0, "lamp"));
  BOOST_REQUIRE_EQUAL(s.faces.size(), 2u);
  const Face &G = s.faces[0], &R = s.faces[1];

  // Expected diffuse terms: sun at 45° on horizontal faces; the lamp from the centroid.
  fx.g_sun = fx.grass.kr * std::sqrt(0.5);
  fx.r_sun = fx.roof_mat.kr * std::sqrt(0.5);
  {
    const double lx = 8, ly = 8, lz = 5, d = std::sqrt(lx * lx + ly * ly + lz * lz);
    fx.g_lamp = fx.grass.kr * (lz / d) / (d + 1);
  }
  {
    const double lx = 8.5, ly = 8.5, lz = 4, d = std::sqrt(lx * lx + ly * ly + lz * lz);
    fx.r_lamp = fx.roof_mat.kr * (lz / d) / (d + 1);
  }

  CameraSpec c;
  c.type = CameraSpec::Type::Parallel;
  c.direction = {0, 0, -1};
  c.up = {0, 1, 0};
  c.ortho_height = 5;
  c.width = 500;
  c.height = 500;
  fx.camera = make_camera(c, &s);

  // The visible map.
  VisibleMap& m = fx.map;
  m.faces.resize(2);
  {
    PolygonWithHoles2 g(G.polygon);
    g.add_hole(square(G, 1, 1, 2, 2, 0, false));
    m.faces[0].visible = {g};
    m.faces[0].visible_area = ExactArea{FT(15), 1};
    m.faces[1].visible = {PolygonWithHoles2(R.polygon)};
    m.faces[1].visible_area = ExactArea{FT(1), 1};
  }
  auto region = [&](int face, std::vector<char> lit, PolygonWithHoles2 chart) {
    VisibleRegion r;
    r.face = face;
    r.lit = std::move(lit);
    r.area = ExactArea{area(chart), s.faces[face].area_scale_sq()};
    r.image = to_image(fx.camera, s.faces[face], chart);
    r.chart = std::move(chart);
    m.regions.push_back(std::move(r));
  };
  {
    PolygonWithHoles2 g(G.polygon);
    g.add_hole(square(G, 1, 1, 3, 2, 0, false));
    region(0, {1, 1}, g);
    region(0, {0, 1}, PolygonWithHoles2(square(G, 2, 1, 3, 2, 0)));
    region(1, {1, 1}, PolygonWithHoles2(R.polygon));
  }
  // Light maps: the sun shadows [2,3] x [1,2] of the ground (occluder: the roof).
  OcclusionMap m0, m1;
  m0.light = 0;
  m1.light = 1;
  {
    PolygonWithHoles2 lit(G.polygon);
    lit.add_hole(square(G, 2, 1, 3, 2, 0, false));
    m0.faces.push_back(make_fs(G, FaceState::Facing, {lit}, {PolygonWithHoles2(square(G, 2, 1, 3, 2, 0))}, {1}));
    m0.faces.push_back(make_fs(R, FaceState::Facing, {PolygonWithHoles2(R.polygon)}, {}));
    m1.faces.push_back(make_fs(G, FaceState::Facing, {PolygonWithHoles2(G.polygon)}, {}));
    m1.faces.push_back(make_fs(R, FaceState::Facing, {PolygonWithHoles2(R.polygon)}, {}));
  }
  m.shadows = {m0, m1};
  m.from_eye = m1;
  m.from_eye.light = -1;

  // Depth order: the roof hides part of the ground; ground first.
  fx.order.pieces = {{0, G.polygon}, {1, R.polygon}};
  fx.order.edges = {{1, 0}};
  fx.order.order = {0, 1};
  return fx;
}

// The depth order with the ground split at x = 2 (pieces 0 west, 1 east; 2 the roof, above both),
// drawn in `order`.
void split_ground(Fixture& fx, std::vector<int> order) {
  const Face& G = fx.scene.faces[0];
  fx.order.pieces = {{0, square(G, 0, 0, 2, 4, 0)}, {0, square(G, 2, 0, 4, 4, 0)}, {1, fx.scene.faces[1].polygon}};
  fx.order.edges = {{2, 0}, {2, 1}};
  fx.order.order = std::move(order);
  fx.order.splits = 1;
}

std::string px(const Fixture& fx, double x, double y, double z) {
  const auto p = fx.camera.to_pixel(fx.camera.image(Point3(x, y, z)));
  return io::svg_common::num(p[0]) + " " + io::svg_common::num(p[1]);  // as the writers format numbers
}

}  // namespace

BOOST_AUTO_TEST_SUITE(view_writers)

BOOST_AUTO_TEST_CASE(map_svg_regions_layers_colours) {
  test::TempDir tmp("sciagraph_view_writers_");
  const Fixture fx = make_fixture();
  const std::string path = tmp.file("view.svg");
  io::ViewSvgOptions opt;
  opt.title = "view test";
  io::write_view_svg(path, fx.scene, fx.camera, fx.map, opt);
  const std::string svg = slurp(path);
  BOOST_REQUIRE(svg.rfind("<?xml", 0) == 0);
  BOOST_CHECK(svg.find("</svg>") != std::string::npos);
  const auto vb = all_matches(svg, "viewBox=\"([^\"]*)\"");
  BOOST_REQUIRE_EQUAL(vb.size(), 1u);
  BOOST_CHECK_EQUAL(vb[0], "0 0 500 500");

  // One path per region, with its data.
  const auto regions = all_matches(svg, "(<path [^>]*class=\"region[^>]*>)");
  BOOST_REQUIRE_EQUAL(regions.size(), 3u);
  const std::string r0 = element(svg, "region-0"), r1 = element(svg, "region-1"), r2 = element(svg, "region-2");
  BOOST_REQUIRE(!r0.empty() && !r1.empty() && !r2.empty());
  for (const auto& r : {r0, r1, r2}) BOOST_CHECK_EQUAL(attr(r, "fill-rule"), "evenodd");
  BOOST_CHECK_EQUAL(attr(r0, "data-face-id"), "0");
  BOOST_CHECK_EQUAL(attr(r1, "data-face-id"), "0");
  BOOST_CHECK_EQUAL(attr(r2, "data-face-id"), "1");
  BOOST_CHECK_EQUAL(attr(r0, "data-mesh-id"), "0");
  BOOST_CHECK_EQUAL(attr(r2, "data-mesh-id"), "1");
  BOOST_CHECK_EQUAL(attr(r0, "data-lit"), "1,1");
  BOOST_CHECK_EQUAL(attr(r1, "data-lit"), "0,1");
  BOOST_CHECK_EQUAL(attr(r2, "data-lit"), "1,1");
  BOOST_CHECK_EQUAL(attr(r1, "class"), "region lit shadow-0 lit-1");
  BOOST_CHECK_EQUAL(attr(r0, "class"), "region lit lit-0 lit-1");

  // Geometry: the holed region has two rings with the exact corners, in pixels.
  const std::string d0 = attr(r0, "d");
  BOOST_CHECK_EQUAL(std::count(d0.begin(), d0.end(), 'M'), 2);
  BOOST_CHECK_EQUAL(std::count(d0.begin(), d0.end(), 'Z'), 2);
  for (const auto& v : {px(fx, 0, 0, 0), px(fx, 4, 0, 0), px(fx, 4, 4, 0), px(fx, 0, 4, 0), px(fx, 1, 1, 0),
                        px(fx, 3, 1, 0), px(fx, 3, 2, 0), px(fx, 1, 2, 0)})
    BOOST_CHECK_MESSAGE(d0.find(v) != std::string::npos, "vertex " << v << " in " << d0);
  // The plan camera is fitted: (2, 2) is the centre of the 500 x 500 image, 100 px per unit.
  BOOST_CHECK_EQUAL(px(fx, 2, 2, 0), "250 250");
  BOOST_CHECK_EQUAL(px(fx, 3, 1, 7), "350 350");
  const std::string d1 = attr(r1, "d");
  BOOST_CHECK_EQUAL(std::count(d1.begin(), d1.end(), 'M'), 1);
  for (const char* v : {"250 350", "350 350", "350 250", "250 250"})
    BOOST_CHECK_MESSAGE(d1.find(v) != std::string::npos, "vertex " << v << " in " << d1);

  // Flat shading: ambient + diffuse of the lights that light the region.
  BOOST_CHECK_EQUAL(attr(r0, "fill"), expected_hex(fx.grass, fx.g_sun + fx.g_lamp));
  BOOST_CHECK_EQUAL(attr(r1, "fill"), expected_hex(fx.grass, fx.g_lamp));
  BOOST_CHECK_EQUAL(attr(r2, "fill"), expected_hex(fx.roof_mat, fx.r_sun + fx.r_lamp));
  BOOST_CHECK_NE(attr(r0, "fill"), attr(r1, "fill"));

  // Layers per mesh, groups per face, in order.
  const auto m0 = svg.find("id=\"mesh-0\""), m1 = svg.find("id=\"mesh-1\"");
  BOOST_REQUIRE(m0 != std::string::npos && m1 != std::string::npos);
  BOOST_CHECK_LT(m0, svg.find("id=\"face-0\""));
  BOOST_CHECK_LT(svg.find("id=\"face-0\""), svg.find("id=\"region-0\""));
  BOOST_CHECK_LT(svg.find("id=\"region-1\""), m1);
  BOOST_CHECK_LT(m1, svg.find("id=\"region-2\""));
  BOOST_CHECK_EQUAL(attr(element(svg, "mesh-1"), "data-mesh"), "roof");

  // Visible edges: the ground's visible part has two rings (outer, hole under the roof); no
  // hidden edges unless asked.
  const std::string e0 = element(svg, "edge-0"), e1 = element(svg, "edge-1");
  BOOST_REQUIRE(!e0.empty() && !e1.empty());
  const std::string ed = attr(e0, "d");
  BOOST_CHECK_EQUAL(std::count(ed.begin(), ed.end(), 'M'), 2);
  BOOST_CHECK(ed.find(px(fx, 2, 2, 0)) != std::string::npos);
  BOOST_CHECK(ed.find(px(fx, 3, 2, 0)) == std::string::npos);  // a shadow boundary is not an edge
  BOOST_CHECK(svg.find("hidden-edge") == std::string::npos);
  BOOST_CHECK_LT(svg.find("id=\"region-2\""), svg.find("id=\"edges\""));

  // Ids are unique; the legend names the lights.
  const auto idv = all_matches(svg, "\\sid=\"([^\"]*)\"");
  const std::set<std::string> ids(idv.begin(), idv.end());
  BOOST_CHECK_EQUAL(ids.size(), idv.size());
  BOOST_CHECK(svg.find(">view test</text>") != std::string::npos);
  BOOST_CHECK(svg.find("light 0: sun (sun, toward -1, 0, 1)") != std::string::npos);
  BOOST_CHECK(svg.find("light 1: lamp (point light at 10, 10, 5)") != std::string::npos);
  BOOST_CHECK(svg.find("3 regions on 2 of 2 faces") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(map_svg_hidden_edges) {
  test::TempDir tmp("sciagraph_view_writers_");
  const Fixture fx = make_fixture();
  io::ViewSvgOptions opt;
  opt.hidden_edges = true;
  opt.legend = false;
  const std::string path = tmp.file("view.svg");
  io::write_view_svg(path, fx.scene, fx.camera, fx.map, opt);
  const std::string svg = slurp(path);
  // Every face's full outline, dashed, between the regions and the visible edges.
  const std::string layer = element(svg, "hidden-edges");
  BOOST_REQUIRE(!layer.empty());
  BOOST_CHECK(!attr(layer, "stroke-dasharray").empty());
  BOOST_CHECK_EQUAL(attr(layer, "fill"), "none");
  const std::string h0 = attr(element(svg, "hidden-edge-0"), "d"), h1 = attr(element(svg, "hidden-edge-1"), "d");
  BOOST_CHECK_EQUAL(std::count(h0.begin(), h0.end(), 'M'), 1);
  BOOST_CHECK_EQUAL(std::count(h0.begin(), h0.end(), 'Z'), 1);
  BOOST_CHECK(h0.find(px(fx, 4, 4, 0)) != std::string::npos);
  for (const auto& v : {px(fx, 1, 1, 1), px(fx, 2, 1, 1), px(fx, 2, 2, 1), px(fx, 1, 2, 1)})
    BOOST_CHECK(h1.find(v) != std::string::npos);
  BOOST_CHECK_LT(svg.find("id=\"region-2\""), svg.find("id=\"hidden-edges\""));
  BOOST_CHECK_LT(svg.find("id=\"hidden-edges\""), svg.find("id=\"edges\""));
  BOOST_CHECK(svg.find("id=\"legend\"") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(painter_svg_order_and_shadows) {
  test::TempDir tmp("sciagraph_view_writers_");
  Fixture fx = make_fixture();
  const std::string path = tmp.file("painter.svg");
  io::write_painter_svg(path, fx.scene, fx.camera, fx.order, fx.map.shadows);
  const std::string svg = slurp(path);
  const std::string map_path = tmp.file("view.svg");
  io::write_view_svg(map_path, fx.scene, fx.camera, fx.map);
  const std::string map = slurp(map_path);
  BOOST_CHECK_EQUAL(all_matches(svg, "viewBox=\"([^\"]*)\"").at(0), "0 0 500 500");

  // The ground is drawn whole, then its shadow on top, then the roof.
  const std::string g = element(svg, "piece-0-fill"), cell = element(svg, "piece-0-cell-0"),
                    r = element(svg, "piece-1-fill");
  BOOST_REQUIRE(!g.empty() && !cell.empty() && !r.empty());
  BOOST_CHECK_LT(svg.find("id=\"piece-0-fill\""), svg.find("id=\"piece-0-cell-0\""));
  BOOST_CHECK_LT(svg.find("id=\"piece-0-cell-0\""), svg.find("id=\"piece-1-fill\""));
  BOOST_CHECK(svg.find("piece-0-cell-1") == std::string::npos);
  BOOST_CHECK(svg.find("piece-1-cell-0") == std::string::npos);
  BOOST_CHECK_EQUAL(attr(element(svg, "piece-0"), "data-order"), "0");
  BOOST_CHECK_EQUAL(attr(element(svg, "piece-1"), "data-order"), "1");
  BOOST_CHECK_EQUAL(attr(element(svg, "piece-0"), "data-split"), "0");
  const std::string gd = attr(g, "d");
  BOOST_CHECK_EQUAL(std::count(gd.begin(), gd.end(), 'M'), 1);  // whole: no hole
  for (const auto& v : {px(fx, 0, 0, 0), px(fx, 4, 0, 0), px(fx, 4, 4, 0), px(fx, 0, 4, 0)})
    BOOST_CHECK(gd.find(v) != std::string::npos);
  const std::string cd = attr(cell, "d");
  for (const char* v : {"250 350", "350 350", "350 250", "250 250"}) BOOST_CHECK(cd.find(v) != std::string::npos);
  BOOST_CHECK_EQUAL(attr(cell, "data-lit"), "0,1");
  BOOST_CHECK_EQUAL(attr(g, "data-lit"), "1,1");

  // The same colours as the map.
  BOOST_CHECK_EQUAL(attr(g, "fill"), attr(element(map, "region-0"), "fill"));
  BOOST_CHECK_EQUAL(attr(cell, "fill"), attr(element(map, "region-1"), "fill"));
  BOOST_CHECK_EQUAL(attr(r, "fill"), attr(element(map, "region-2"), "fill"));

  // Outlines are edges: the ground's whole outline, closed.
  const std::string ge = attr(element(svg, "piece-0-edge"), "d");
  BOOST_CHECK_EQUAL(std::count(ge.begin(), ge.end(), 'Z'), 1);

  // The order is obeyed: reversed, the roof comes first.
  fx.order.order = {1, 0};
  io::write_painter_svg(path, fx.scene, fx.camera, fx.order, fx.map.shadows);
  const std::string rev = slurp(path);
  BOOST_CHECK_LT(rev.find("id=\"piece-1-fill\""), rev.find("id=\"piece-0-fill\""));
  BOOST_CHECK_EQUAL(attr(element(rev, "piece-1"), "data-order"), "0");
}

BOOST_AUTO_TEST_CASE(painter_svg_split_pieces) {
  test::TempDir tmp("sciagraph_view_writers_");
  Fixture fx = make_fixture();
  // The ground split at x = 2: the shadow [2,3] x [1,2] lies in the east piece only.
  split_ground(fx, {0, 1, 2});
  const std::string path = tmp.file("painter.svg");
  io::write_painter_svg(path, fx.scene, fx.camera, fx.order, fx.map.shadows);
  const std::string svg = slurp(path);
  BOOST_CHECK_EQUAL(attr(element(svg, "piece-0"), "data-split"), "1");
  BOOST_CHECK(svg.find("piece-0-cell-0") == std::string::npos);
  const std::string cell = element(svg, "piece-1-cell-0");
  BOOST_REQUIRE(!cell.empty());
  const auto pts = path_points(attr(cell, "d"));
  BOOST_CHECK_EQUAL(pts.size(), 4u);
  for (const char* v : {"250 350", "350 350", "350 250", "250 250"})
    BOOST_CHECK(attr(cell, "d").find(v) != std::string::npos);
  // The split line x = 2 is not an edge: the west piece's edge path is one open run of 3 sides.
  const std::string e = attr(element(svg, "piece-0-edge"), "d");
  BOOST_CHECK_EQUAL(std::count(e.begin(), e.end(), 'M'), 1);
  BOOST_CHECK_EQUAL(std::count(e.begin(), e.end(), 'L'), 3);
  BOOST_CHECK_EQUAL(std::count(e.begin(), e.end(), 'Z'), 0);
}

BOOST_AUTO_TEST_CASE(painter_svg_clips_behind_the_eye) {
  test::TempDir tmp("sciagraph_view_writers_");
  Fixture fx = make_fixture();
  // A perspective eye standing on the ground plane's inside, 0.5 above it, looking north: the
  // ground's south part (y < 1) is behind the eye and must be clipped before projecting.
  CameraSpec c;
  c.type = CameraSpec::Type::Perspective;
  c.eye = {2, 1, 0.5};
  c.target = {2, 5, 0.3};
  c.up = {0, 0, 1};
  c.fov_deg = 60;
  c.width = 400;
  c.height = 300;
  fx.camera = make_camera(c);
  fx.order.pieces = {{0, fx.scene.faces[0].polygon}};
  fx.order.edges.clear();
  fx.order.order = {0};
  const std::string path = tmp.file("painter.svg");
  io::ViewSvgOptions opt;
  opt.hidden_edges = true;
  io::write_painter_svg(path, fx.scene, fx.camera, fx.order, fx.map.shadows, opt);
  const std::string svg = slurp(path);
  for (const std::string id : {"piece-0-fill", "piece-0-cell-0", "hidden-edge-0"}) {
    const std::string d = attr(element(svg, id), "d");
    BOOST_TEST_CONTEXT(id << ": " << d) {
      const auto pts = path_points(d);
      BOOST_CHECK_GE(pts.size(), 3u);
      for (const auto& p : pts) {
        BOOST_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]));
        BOOST_CHECK(p[0] >= -0.01 && p[0] <= 400.01 && p[1] >= -0.01 && p[1] <= 300.01);
      }
    }
  }
  // The ground's clipped outline reaches the bottom of the window (it runs on under the eye) and
  // the window's border is not an edge.
  const auto fill = path_points(attr(element(svg, "piece-0-fill"), "d"));
  BOOST_CHECK(std::any_of(fill.begin(), fill.end(), [](const auto& p) { return std::abs(p[1] - 300) < 0.01; }));
  const auto edge = path_points(attr(element(svg, "piece-0-edge"), "d"));
  for (const auto& p : edge) BOOST_CHECK_LT(p[1], 299.99);
}

BOOST_AUTO_TEST_CASE(vtp_cells_and_arrays) {
  test::TempDir tmp("sciagraph_view_writers_");
  const Fixture fx = make_fixture();
  const std::string path = tmp.file("view.vtp");
  io::write_view_vtp(path, fx.scene, fx.map);
  const vtkSmartPointer<vtkPolyData> pd = test::read_vtp(path);
  vtkCellData* cd = pd->GetCellData();
  auto* face_id = vtkIntArray::SafeDownCast(cd->GetArray("face_id"));
  auto* mesh_id = vtkIntArray::SafeDownCast(cd->GetArray("mesh_id"));
  auto* lit = vtkIntArray::SafeDownCast(cd->GetArray("lit"));
  auto* lit0 = vtkIntArray::SafeDownCast(cd->GetArray("lit_0"));
  auto* lit1 = vtkIntArray::SafeDownCast(cd->GetArray("lit_1"));
  auto* va = vtkDoubleArray::SafeDownCast(cd->GetArray("visible_area"));
  BOOST_REQUIRE(face_id && mesh_id && lit && lit0 && lit1 && va);
  BOOST_CHECK(cd->GetArray("lit_2") == nullptr);
  const vtkIdType n = pd->GetNumberOfCells();
  BOOST_CHECK_EQUAL(va->GetNumberOfTuples(), n);
  auto* names = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("light_names"));
  BOOST_REQUIRE(names);
  BOOST_REQUIRE_EQUAL(names->GetNumberOfValues(), 2);
  BOOST_CHECK_EQUAL(names->GetValue(1), "lamp");

  std::map<std::array<int, 3>, double> sum;  // (face_id, lit_0, lit_1) -> area
  std::map<std::array<int, 3>, int> count;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < n; ++c) {
    const std::array<int, 3> key{face_id->GetValue(c), lit0->GetValue(c), lit1->GetValue(c)};
    sum[key] += va->GetValue(c);
    count[key]++;
    BOOST_CHECK_EQUAL(lit->GetValue(c), lit0->GetValue(c));
    BOOST_CHECK_EQUAL(mesh_id->GetValue(c), face_id->GetValue(c));
    pd->GetCellPoints(c, ids);
    BOOST_REQUIRE_GE(ids->GetNumberOfIds(), 3);
    double a2 = 0;
    const vtkIdType k = ids->GetNumberOfIds();
    for (vtkIdType j = 0; j < k; ++j) {
      double p[3], q[3];
      pd->GetPoint(ids->GetId(j), p);
      pd->GetPoint(ids->GetId((j + 1) % k), q);
      BOOST_CHECK_EQUAL(p[2], face_id->GetValue(c) == 1 ? 1.0 : 0.0);  // lifted onto the face
      a2 += p[0] * q[1] - q[0] * p[1];
    }
    BOOST_CHECK_GT(a2, 0.0);  // counter-clockwise from the front (above)
    BOOST_CHECK_CLOSE(a2 / 2, va->GetValue(c), 1e-9);
  }
  // The holed region is split into several hole-free cells; the others are one cell each.
  BOOST_CHECK_GE((count[{0, 1, 1}]), 2);
  BOOST_CHECK_EQUAL((count[{0, 0, 1}]), 1);
  BOOST_CHECK_EQUAL((count[{1, 1, 1}]), 1);
  BOOST_CHECK_CLOSE((sum[{0, 1, 1}]), 14.0, 1e-9);
  BOOST_CHECK_CLOSE((sum[{0, 0, 1}]), 1.0, 1e-9);
  BOOST_CHECK_CLOSE((sum[{1, 1, 1}]), 1.0, 1e-9);
  BOOST_CHECK_EQUAL(sum.size(), 3u);

  // Without lights: no lit arrays.
  VisibleMap m = fx.map;
  m.shadows.clear();
  for (auto& r : m.regions) r.lit.clear();
  io::write_view_vtp(path, fx.scene, m);
  const vtkSmartPointer<vtkPolyData> pd2 = test::read_vtp(path);
  BOOST_CHECK(pd2->GetCellData()->GetArray("lit") == nullptr);
  BOOST_CHECK(pd2->GetCellData()->GetArray("face_id") != nullptr);
  BOOST_CHECK_EQUAL(pd2->GetNumberOfCells(), n);
}

BOOST_AUTO_TEST_CASE(depth_order_json_fields) {
  test::TempDir tmp("sciagraph_view_writers_");
  Fixture fx = make_fixture();
  split_ground(fx, {1, 0, 2});
  fx.order.cycles = {{0, 1}};
  fx.order.resolved = true;
  const std::string path = tmp.file("depth_order.json");
  io::write_depth_order_json(path, fx.scene, fx.order, fx.map.shadows);
  const auto j = nlohmann::json::parse(slurp(path));
  const auto& d = j.at("depth_order");
  BOOST_CHECK_EQUAL(d.at("pieces").get<int>(), 3);
  BOOST_REQUIRE_EQUAL(d.at("nodes").size(), 3u);
  BOOST_CHECK_EQUAL(d["nodes"][0]["face"].get<int>(), 0);
  BOOST_CHECK_EQUAL(d["nodes"][0]["face_id"].get<int>(), 0);
  BOOST_CHECK_EQUAL(d["nodes"][0]["split"].get<bool>(), true);
  BOOST_CHECK_EQUAL(d["nodes"][1]["split"].get<bool>(), true);
  BOOST_CHECK_EQUAL(d["nodes"][2]["split"].get<bool>(), false);
  BOOST_CHECK_EQUAL(d["nodes"][2]["face_id"].get<int>(), 1);
  BOOST_CHECK_EQUAL(d["nodes"][2]["mesh_id"].get<int>(), 1);
  BOOST_CHECK(d.at("edges") == nlohmann::json::parse("[[2,0],[2,1]]"));
  BOOST_CHECK(d.at("order") == nlohmann::json::parse("[1,0,2]"));
  BOOST_CHECK(d.at("cycles") == nlohmann::json::parse("[[0,1]]"));
  BOOST_CHECK(d.at("cycle_face_ids") == nlohmann::json::parse("[[0,1]]"));
  BOOST_CHECK_EQUAL(d.at("splits").get<int>(), 1);
  BOOST_CHECK_EQUAL(d.at("resolved").get<bool>(), true);
  // Light occlusion graphs: the roof shadows the ground under the sun; nothing under the lamp.
  BOOST_REQUIRE_EQUAL(j.at("lights").size(), 2u);
  BOOST_CHECK_EQUAL(j["lights"][0]["name"].get<std::string>(), "sun");
  BOOST_CHECK_EQUAL(j["lights"][0]["type"].get<std::string>(), "sun");
  BOOST_CHECK(j["lights"][0]["edges"] == nlohmann::json::parse("[[1,0]]"));
  BOOST_CHECK(j["lights"][0]["face_edges"] == nlohmann::json::parse("[[1,0]]"));
  BOOST_CHECK_EQUAL(j["lights"][1]["type"].get<std::string>(), "point");
  BOOST_CHECK(j["lights"][1]["edges"].empty());
  // Key order is the writer's (ordered_json): depth_order before lights.
  const std::string text = slurp(path);
  BOOST_CHECK_LT(text.find("\"depth_order\""), text.find("\"lights\": ["));
}

BOOST_AUTO_TEST_CASE(rasterize_view_colours) {
  const Fixture fx = make_fixture();
  const Image img = rasterize_view(fx.scene, fx.camera, fx.map);
  BOOST_REQUIRE_EQUAL(img.width, 500);
  BOOST_REQUIRE_EQUAL(img.height, 500);
  auto at = [&](double x, double y, double z) {
    const auto p = fx.camera.to_pixel(fx.camera.image(Point3(x, y, z)));
    return img.at(static_cast<int>(p[0]), static_cast<int>(p[1]));
  };
  using test::hex;
  BOOST_CHECK_EQUAL(hex(at(0.5, 0.5, 0)), expected_hex(fx.grass, fx.g_sun + fx.g_lamp));
  BOOST_CHECK_EQUAL(hex(at(2.5, 1.5, 0)), expected_hex(fx.grass, fx.g_lamp));
  BOOST_CHECK_EQUAL(hex(at(1.5, 1.5, 1)), expected_hex(fx.roof_mat, fx.r_sun + fx.r_lamp));
  BOOST_CHECK_EQUAL(hex(at(4.3, 4.3, 0)), "#ffffff");  // outside the ground: background
  // Pixel count of the shadow region: 1 unit² = 100 x 100 pixels, exactly (edges on pixel lines).
  const std::array<std::uint8_t, 3> shadow = at(2.5, 1.5, 0);
  long long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) == shadow;
  BOOST_CHECK_EQUAL(n, 100 * 100);
}

BOOST_AUTO_TEST_CASE(errors) {
  test::TempDir tmp("sciagraph_view_writers_");
  const Fixture fx = make_fixture();
  const std::string bad = "/nonexistent_sciagraph_dir/x";
  using test::expect_cannot_write;
  expect_cannot_write([&](const std::string& p) { io::write_view_svg(p, fx.scene, fx.camera, fx.map); }, bad + ".svg");
  expect_cannot_write(
      [&](const std::string& p) { io::write_painter_svg(p, fx.scene, fx.camera, fx.order, fx.map.shadows); },
      bad + ".painter.svg");
  expect_cannot_write([&](const std::string& p) { io::write_view_vtp(p, fx.scene, fx.map); }, bad + ".vtp");
  expect_cannot_write(
      [&](const std::string& p) { io::write_depth_order_json(p, fx.scene, fx.order, fx.map.shadows); },
      bad + ".json");
  // Inputs that do not match the scene.
  VisibleMap m = fx.map;
  m.regions[0].face = 7;
  BOOST_CHECK_THROW(io::write_view_svg(tmp.file("x.svg"), fx.scene, fx.camera, m), std::invalid_argument);
  BOOST_CHECK_THROW(io::write_view_vtp(tmp.file("x.vtp"), fx.scene, m), std::invalid_argument);
  BOOST_CHECK_THROW(rasterize_view(fx.scene, fx.camera, m), std::invalid_argument);
  DepthOrder d = fx.order;
  d.order.push_back(5);
  BOOST_CHECK_THROW(io::write_painter_svg(tmp.file("x.svg"), fx.scene, fx.camera, d, fx.map.shadows),
                    std::invalid_argument);
  BOOST_CHECK_THROW(io::write_depth_order_json(tmp.file("x.json"), fx.scene, d, fx.map.shadows),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
