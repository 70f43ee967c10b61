// Raster back end: pixel counts against exact areas, flat-shading colours against the formula of
// raster.h (hand-computed bytes), even-odd holes and islands, painter's order and culling in the
// six drawing projections, the fit shared with the SVG, and the PNG round trip (read back with
// libpng).
//
// The base scene: a 10 x 10 ground quad on z = 0, material kt = 0.2, kr = 0.6, colour
// (1, 0.6, 0.2); plan view, width 140 = 2 x 20 px margin + 10 units x 10 px, so 1 unit = 10 px
// and ground point (x, y) is at pixel (20 + 10 x, 20 + 10 (10 − y)).
// Colours (byte = round(255 v)): ambient only 0.2 C = (51, 30.6, 10.2) -> (51, 31, 10); lit by
// a vertical sun 0.8 C = (204, 122.4, 40.8) -> (204, 122, 41).
#include "support.h"
#include "io/writer_fixtures.h"

#include "sciagraph/io/png.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/render/drawing.h"
#include "sciagraph/render/raster.h"
#include "sciagraph/view/camera.h"

#include <boost/test/unit_test.hpp>

#include <png.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace sciagraph;
namespace fs = std::filesystem;

namespace {

using Rgb = std::array<std::uint8_t, 3>;

const Rgb kShadow{51, 31, 10};
const Rgb kLit{204, 122, 41};
const Rgb kWhite{255, 255, 255};


Material ground_material() {
  Material m;
  m.name = "test";
  m.kt = 0.2;
  m.kr = 0.6;
  m.color = {1.0, 0.6, 0.2};
  return m;
}

Scene ground_scene() {
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10), ground_material());
  return s;
}

RasterOptions plan140() {
  RasterOptions o;
  o.view = "plan";
  o.width = 140;
  return o;
}

// Pixel of ground point (x, y) in the plan view of the base scene (10 px per unit).
std::array<int, 2> plan_pixel(const Image& img, double x, double y) {
  return {static_cast<int>(std::floor((x - img.u0) * img.scale)),
          static_cast<int>(std::floor((-y - img.w0) * img.scale))};
}
Rgb plan_at(const Image& img, double x, double y) {
  const auto p = plan_pixel(img, x, y);
  return img.at(p[0], p[1]);
}

long long count(const Image& img, const Rgb& c) {
  long long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) == c;
  return n;
}

Polygon2 chart_poly(const Face& f, const std::vector<std::array<double, 2>>& xy, bool ccw = true) {
  Polygon2 p;
  for (const auto& q : xy) p.push_back(f.chart(Point3(q[0], q[1], 0)));
  if ((p.orientation() == CGAL::COUNTERCLOCKWISE) != ccw) p.reverse_orientation();
  return p;
}

std::vector<std::array<double, 2>> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A hand-made map of the ground (face 0) for light `light`: the given lit and shadow pieces.
OcclusionMap ground_map(const Scene& s, int light, std::vector<PolygonWithHoles2> lit,
                     std::vector<PolygonWithHoles2> shadow) {
  OcclusionMap m;
  m.light = light;
  m.faces.resize(s.faces.size());
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    m.faces[i].exposed = {PolygonWithHoles2(s.faces[i].polygon)};
    m.faces[i].area = s.faces[i].area();
  }
  m.faces[0].exposed = std::move(lit);
  m.faces[0].hidden = std::move(shadow);
  return m;
}

OcclusionMap all_lit(const Scene& s, int light) {
  return ground_map(s, light, {PolygonWithHoles2(s.faces[0].polygon)}, {});
}

double ring_length(const std::vector<std::array<double, 2>>& r) {
  double l = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& a = r[k];
    const auto& b = r[(k + 1) % r.size()];
    l += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  return l;
}

using test::slurp;

// Read a PNG with libpng's simplified API as 8-bit RGB.
bool read_png_rgb(const std::string& path, int& w, int& h, std::vector<std::uint8_t>& rgb) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGB;
  w = static_cast<int>(img.width);
  h = static_cast<int>(img.height);
  rgb.assign(PNG_IMAGE_SIZE(img), 0);
  const bool ok = png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr) != 0;
  png_image_free(&img);
  return ok;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(raster)

// (a) + (b) through the light pass: a 2 x 2 sheet at z = 1, facing down (culled in the plan), casts
// its exact 2 x 2 shadow under a vertical sun; its edges fall on pixel edges, so the count is exact.
BOOST_AUTO_TEST_CASE(vertical_sun_square_shadow) {
  Scene s = ground_scene();
  add_mesh(s, test::polygons({{{4, 3, 1}, {4, 5, 1}, {6, 5, 1}, {6, 3, 1}}}, "sheet"), ground_material());
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const std::vector<OcclusionMap> maps{compute_shadows(s, 0)};
  BOOST_REQUIRE(maps[0].faces[0].hidden_area.planar == FT(4));
  BOOST_REQUIRE(maps[0].faces[1].state == FaceState::TurnedAway);

  const Image img = rasterize_shadows(s, maps, plan140());
  BOOST_CHECK_EQUAL(img.width, 140);
  BOOST_CHECK_EQUAL(img.height, 140);
  BOOST_CHECK_CLOSE(img.scale, 10.0, 1e-9);
  BOOST_REQUIRE_EQUAL(img.rgb.size(), 140u * 140u * 3u);

  const double ppu = img.scale, area = 4, perimeter = 8;
  const long long shadow_px = count(img, kShadow), lit_px = count(img, kLit);
  BOOST_CHECK_LE(std::abs(shadow_px - area * ppu * ppu), perimeter * ppu);
  BOOST_CHECK_EQUAL(shadow_px, 400);  // pixel-aligned: exact
  BOOST_CHECK_EQUAL(lit_px, 10000 - 400);
  BOOST_CHECK_EQUAL(count(img, kWhite), 140 * 140 - 10000);  // the margin

  BOOST_CHECK(plan_at(img, 5, 4) == kShadow);
  BOOST_CHECK(plan_at(img, 4.05, 4.95) == kShadow);
  BOOST_CHECK(plan_at(img, 3.95, 4) == kLit);
  BOOST_CHECK(plan_at(img, 1, 1) == kLit);
  BOOST_CHECK(plan_at(img, 9.95, 9.95) == kLit);
  BOOST_CHECK(img.at(5, 5) == kWhite);
  BOOST_CHECK(img.at(139, 139) == kWhite);
}

// (a) A shadow whose edges cut pixels anywhere: the count is within perimeter × ppu of area × ppu².
BOOST_AUTO_TEST_CASE(slanted_shadow_count_within_boundary_tolerance) {
  Scene s = ground_scene();
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const Face& g = s.faces[0];
  const std::vector<std::array<double, 2>> tri{{1.13, 1.37}, {8.71, 2.29}, {4.43, 7.91}};
  const std::vector<std::array<double, 2>> quad{{6.05, 6.1}, {9.3, 7.7}, {8.8, 9.6}, {5.9, 8.45}};
  PolygonWithHoles2 lit(g.polygon);
  lit.add_hole(chart_poly(g, tri, false));
  lit.add_hole(chart_poly(g, quad, false));
  const std::vector<PolygonWithHoles2> shadow{PolygonWithHoles2(chart_poly(g, tri)),
                                              PolygonWithHoles2(chart_poly(g, quad))};
  const double area = to_double(sciagraph::area(shadow));
  const double perimeter = ring_length(tri) + ring_length(quad);
  const Image img = rasterize_shadows(s, {ground_map(s, 0, {lit}, shadow)}, plan140());
  const double ppu = img.scale;
  const long long shadow_px = count(img, kShadow), lit_px = count(img, kLit);
  BOOST_TEST_MESSAGE("shadow pixels " << shadow_px << ", exact " << area * ppu * ppu);
  BOOST_CHECK_LE(std::abs(shadow_px - area * ppu * ppu), perimeter * ppu);
  BOOST_CHECK_LE(std::abs(lit_px - (100 - area) * ppu * ppu), perimeter * ppu);
  BOOST_CHECK_EQUAL(shadow_px + lit_px, 10000);  // no gap, no other colour on the ground
  BOOST_CHECK(plan_at(img, 4.5, 3.5) == kShadow);
  BOOST_CHECK(plan_at(img, 7.5, 8) == kShadow);
  BOOST_CHECK(plan_at(img, 8, 5) == kLit);
  BOOST_CHECK(plan_at(img, 1, 9) == kLit);
}

// (b) The lit colour by the formula: C · (kt·It + Σ kr·IZ·Lc·max(0, n̂·l̂) / a), bytes by hand.
BOOST_AUTO_TEST_CASE(flat_shading_formula) {
  auto lit_colour = [](Scene s, RasterOptions o = plan140()) {
    std::vector<OcclusionMap> maps;
    for (int l = 0; l < static_cast<int>(s.lights.size()); ++l) maps.push_back(all_lit(s, l));
    return plan_at(rasterize_shadows(s, maps, o), 2.5, 7.5);
  };
  {  // vertical sun: n̂·l̂ = 1 -> 0.8 C
    Scene s = ground_scene();
    s.lights.push_back(sun_from_direction({0, 0, 1}));
    BOOST_CHECK(lit_colour(s) == kLit);
  }
  {  // sun toward (0, 3, 4): n̂·l̂ = 0.8 -> 0.68 C = (173.4, 104.04, 34.68)
    Scene s = ground_scene();
    s.lights.push_back(sun_from_direction({0, 3, 4}));
    BOOST_CHECK(lit_colour(s) == (Rgb{173, 104, 35}));
  }
  {  // sun below the horizon: max(0, ·) -> ambient only
    Scene s = ground_scene();
    s.lights.push_back(sun_from_direction({0, 1, -1}));
    BOOST_CHECK(lit_colour(s) == kShadow);
  }
  {  // coloured sun Lc = (1, 0.25, 0): (0.8, 0.6 (0.2 + 0.15), 0.2 · 0.2) = (204, 53.55, 10.2)
    Scene s = ground_scene();
    Light sun = sun_from_direction({0, 0, 1});
    sun.color = {1, 0.25, 0};
    s.lights.push_back(sun);
    BOOST_CHECK(lit_colour(s) == (Rgb{204, 54, 10}));
  }
  {  // point light IZ = 5 at 4 above the centroid (5, 5, 0): 0.6 · 5 / (4 + 1) = 0.6 -> 0.8 C
    Scene s = ground_scene();
    s.lights.push_back(point_light({5, 5, 4}, 5.0));
    BOOST_CHECK(lit_colour(s) == kLit);
    RasterOptions o = plan140();
    o.d0 = 4;  // 0.6 · 5 / 8 = 0.375 -> 0.575 C = (146.6, 87.975, 29.325)
    BOOST_CHECK(lit_colour(s, o) == (Rgb{147, 88, 29}));
    o.d0 = 0;  // 0.6 · 5 / 4 = 0.75 -> 0.95 C = (242.25, 145.35, 48.45)
    BOOST_CHECK(lit_colour(s, o) == (Rgb{242, 145, 48}));
  }
  {  // point light off axis: at (5, 8, 4), d = 5, n̂·l̂ = 0.8: 0.6 · 5 · 0.8 / 6 = 0.4 -> 0.6 C
    Scene s = ground_scene();
    s.lights.push_back(point_light({5, 8, 4}, 5.0));
    BOOST_CHECK(lit_colour(s) == (Rgb{153, 92, 31}));  // (153, 91.8, 30.6)
  }
  {  // two lights add, then clamp: 0.2 + 0.6 + 0.6 = 1.4 -> (255, 214.2, 71.4)
    Scene s = ground_scene();
    s.lights.push_back(sun_from_direction({0, 0, 1}));
    s.lights.push_back(point_light({5, 5, 4}, 5.0));
    BOOST_CHECK(lit_colour(s) == (Rgb{255, 214, 71}));
  }
  {  // ambient It = 2 in shadow: 0.4 C = (102, 61.2, 20.4)
    Scene s = ground_scene();
    s.lights.push_back(sun_from_direction({0, 0, 1}));
    RasterOptions o = plan140();
    o.ambient = 2;
    const Image img = rasterize_shadows(s, {ground_map(s, 0, {}, {PolygonWithHoles2(s.faces[0].polygon)})}, o);
    BOOST_CHECK(plan_at(img, 5, 5) == (Rgb{102, 61, 20}));
  }
  {  // no map: ambient only
    Scene s = ground_scene();
    s.lights.push_back(sun_from_direction({0, 0, 1}));
    BOOST_CHECK(plan_at(rasterize_shadows(s, {}, plan140()), 5, 5) == kShadow);
  }
}

// (b) with several maps: each light's term only where that map's lit pieces cover the centre.
BOOST_AUTO_TEST_CASE(two_maps_overlap) {
  Scene s = ground_scene();
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  s.lights.push_back(point_light({5, 5, 4}, 5.0));
  const Face& g = s.faces[0];
  // Light 0 lights x < 5, light 1 lights y < 5.
  const OcclusionMap m0 = ground_map(s, 0, {PolygonWithHoles2(chart_poly(g, rect(0, 0, 5, 10)))},
                                  {PolygonWithHoles2(chart_poly(g, rect(5, 0, 10, 10)))});
  const OcclusionMap m1 = ground_map(s, 1, {PolygonWithHoles2(chart_poly(g, rect(0, 0, 10, 5)))},
                                  {PolygonWithHoles2(chart_poly(g, rect(0, 5, 10, 10)))});
  const Image img = rasterize_shadows(s, {m0, m1}, plan140());
  BOOST_CHECK(plan_at(img, 2, 2) == (Rgb{255, 214, 71}));  // both
  BOOST_CHECK(plan_at(img, 2, 8) == kLit);                 // sun only
  BOOST_CHECK(plan_at(img, 8, 2) == kLit);                 // lamp only
  BOOST_CHECK(plan_at(img, 8, 8) == kShadow);              // neither
  BOOST_CHECK_EQUAL(count(img, Rgb{255, 214, 71}), 2500);
  BOOST_CHECK_EQUAL(count(img, kLit), 5000);
  BOOST_CHECK_EQUAL(count(img, kShadow), 2500);
}

// (c) Even-odd: a lit piece with two holes, one holding a lit island, leaves the holes unlit.
BOOST_AUTO_TEST_CASE(holes_and_islands) {
  Scene s = ground_scene();
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const Face& g = s.faces[0];
  PolygonWithHoles2 frame(g.polygon);
  frame.add_hole(chart_poly(g, rect(1, 1, 5, 5), false));  // 16
  frame.add_hole(chart_poly(g, rect(6, 6, 9, 8), false));  // 6
  PolygonWithHoles2 island(chart_poly(g, rect(2, 2, 3, 4)));  // 2, inside the first hole
  const Image img = rasterize_shadows(s, {ground_map(s, 0, {frame, island}, {})}, plan140());
  BOOST_CHECK(plan_at(img, 0.5, 0.5) == kLit);
  BOOST_CHECK(plan_at(img, 4, 4) == kShadow);   // in the first hole
  BOOST_CHECK(plan_at(img, 2.5, 3) == kLit);    // on the island
  BOOST_CHECK(plan_at(img, 7.5, 7) == kShadow); // in the second hole
  BOOST_CHECK(plan_at(img, 5.5, 5.5) == kLit);  // between the holes
  BOOST_CHECK_EQUAL(count(img, kShadow), (16 - 2 + 6) * 100);
  BOOST_CHECK_EQUAL(count(img, kLit), (100 - 16 - 6 + 2) * 100);
  // A hole's rows: lit, unlit, lit again (the island), unlit, lit.
  const int row = plan_pixel(img, 0, 3)[1];
  std::string runs;
  Rgb prev{0, 0, 0};
  for (int x = 0; x < img.width; ++x) {
    const Rgb c = img.at(x, row);
    if (c != prev) runs += c == kLit ? 'L' : c == kShadow ? 'S' : c == kWhite ? 'W' : '?';
    prev = c;
  }
  BOOST_CHECK_EQUAL(runs, "WLSLSLW");
}

// Culling and the painter's order in the six drawing projections: a box on the ground under a
// vertical sun.
BOOST_AUTO_TEST_CASE(projections_cull_and_order) {
  Scene s = ground_scene();
  Material brick;
  brick.kt = 0.4;
  brick.kr = 0.6;
  brick.color = {0.2, 0.4, 1.0};
  add_mesh(s, test::box(4, 4, 0, 6, 6, 2, "box"), brick);
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const std::vector<OcclusionMap> maps{compute_shadows(s, 0)};
  const Rgb top{51, 102, 255};  // C · (0.4 + 0.6)
  const Rgb wall{20, 41, 102};  // C · 0.4 = (20.4, 40.8, 102): the walls are edge-on to the sun
  // Plan: the top over the ground and over the box's own footprint shadow.
  {
    const Image img = rasterize_shadows(s, maps, plan140());
    BOOST_CHECK(plan_at(img, 5, 5) == top);
    BOOST_CHECK(plan_at(img, 2, 2) == kLit);
    BOOST_CHECK_EQUAL(count(img, top), 400);
    BOOST_CHECK_EQUAL(count(img, kShadow), 0);  // the footprint shadow lies under the top
    BOOST_CHECK_EQUAL(count(img, wall), 0);     // walls are edge-on in the plan: culled
  }
  // Elevations: one wall faces the viewer, the ground is edge-on; 2 x 2 units of wall colour.
  for (const char* v : {"front", "back", "left", "right"}) {
    BOOST_TEST_CONTEXT("view " << v) {
      RasterOptions o;
      o.view = v;
      o.width = 140;
      const Image img = rasterize_shadows(s, maps, o);
      BOOST_CHECK_EQUAL(img.width, 140);
      BOOST_CHECK_EQUAL(count(img, wall), static_cast<long long>(std::lround(4 * img.scale * img.scale)));
      BOOST_CHECK(img.at(70, img.height / 2) == wall);
      BOOST_CHECK_EQUAL(count(img, kLit) + count(img, kShadow) + count(img, top), 0);
    }
  }
  // Oblique from the south-west, above: ground, top, south and west walls; the top over the rest.
  {
    RasterOptions o;
    o.view = "oblique";
    o.width = 400;
    const Image img = rasterize_shadows(s, maps, o);
    const double c = std::sqrt(0.5);
    // Top centre (5, 5, 2) -> screen (5 + 2c, −(5 + 2c)).
    const int px = static_cast<int>((5 + 2 * c - img.u0) * img.scale);
    const int py = static_cast<int>((-(5 + 2 * c) - img.w0) * img.scale);
    BOOST_CHECK(img.at(px, py) == top);
    BOOST_CHECK_GT(count(img, wall), 0);
    BOOST_CHECK_GT(count(img, kLit), 0);
    BOOST_CHECK_CLOSE(static_cast<double>(count(img, top)), 4 * img.scale * img.scale,
                      100.0 * 8 * img.scale / (4 * img.scale * img.scale));
  }
}

// The fit is the SVG's: same width, same scale; pixel x of the PNG = SVG user unit x.
BOOST_AUTO_TEST_CASE(lines_up_with_svg) {
  test::TempDir tmp("sciagraph_raster_");
  Scene s = ground_scene();
  add_mesh(s, test::box(4, 4, 0, 6, 7, 2, "box"));
  s.lights.push_back(sun_from_direction({1, -2, 3}));
  const std::vector<OcclusionMap> maps{compute_shadows(s, 0)};
  for (const char* v : {"plan", "front", "oblique"}) {
    for (double scale : {0.0, 37.0}) {
      BOOST_TEST_CONTEXT("view " << v << " scale " << scale) {
        io::SvgOptions so;
        so.view = v;
        so.width = 613;
        so.scale = scale;
        const std::string path = tmp.file(std::string(v) + ".svg");
        io::write_shadows_svg(path, s, maps, so);
        std::smatch m;
        const std::string svg = slurp(path);
        BOOST_REQUIRE(std::regex_search(svg, m, std::regex("data-scale=\"([^\"]*)\"")));
        RasterOptions ro;
        ro.view = v;
        ro.width = 613;
        ro.scale = scale;
        const Image img = rasterize_shadows(s, maps, ro);
        BOOST_CHECK_CLOSE(img.scale, std::stod(m[1].str()), 1e-4);
        if (scale == 0) BOOST_CHECK_EQUAL(img.width, 613);
        // The first face outline of the SVG starts where the image maps that face's first vertex.
        BOOST_REQUIRE(std::regex_search(svg, m, std::regex("<g id=\"face-([0-9]+)\" class=\"face\"")));
        const Face& f = s.faces.at(std::stoul(m[1].str()));
        BOOST_REQUIRE(std::regex_search(svg, m, std::regex("class=\"face-outline\" d=\"M([-0-9.]+) ([-0-9.]+)")));
        const double x = to_double(f.vertices[0].x()), y = to_double(f.vertices[0].y()),
                     z = to_double(f.vertices[0].z()), c = std::sqrt(0.5);
        const std::string view = v;
        const double u = view == "oblique" ? x + c * z : x;
        const double w = view == "plan" ? -y : view == "front" ? -z : -(y + c * z);
        BOOST_CHECK_SMALL(std::stod(m[1].str()) - (u - img.u0) * img.scale, 2e-3);
        BOOST_CHECK_SMALL(std::stod(m[2].str()) - (w - img.w0) * img.scale, 2e-3);
      }
    }
  }
}

// The drawing projections are the named views of view/camera.h (one table): each parses from its
// view's name, looks along its view's direction (the direction projects to a point and goes away
// from the viewer; a face turned toward the viewer is drawn), and the camera preset of that name
// looks the same way. The unknown-name messages list the table's names.
BOOST_AUTO_TEST_CASE(projections_are_the_named_views) {
  using drawing::Projection;
  const Scene s = ground_scene();
  int drawn = 0;
  for (const NamedView& nv : named_views()) drawn += nv.drawing;
  BOOST_CHECK_EQUAL(drawn, 6);
  for (const Projection p : {Projection::Plan, Projection::Front, Projection::Back, Projection::Left,
                             Projection::Right, Projection::Oblique}) {
    const NamedView& nv = drawing::named_view(p);
    BOOST_TEST_CONTEXT(nv.name) {
      BOOST_CHECK(nv.drawing);
      BOOST_CHECK(drawing::parse_projection(nv.name) == p);
      BOOST_CHECK_EQUAL(drawing::projection_caption(p), nv.caption);
      const Vec3d& d = nv.direction;
      const auto q = drawing::project(p, d[0], d[1], d[2]);
      BOOST_CHECK_SMALL(q[0], 1e-15);
      BOOST_CHECK_SMALL(q[1], 1e-15);
      BOOST_CHECK_GT(drawing::depth(p, d[0], d[1], d[2]), 0.0);
      BOOST_CHECK_LT(drawing::facing_sign(p, Vector3(-d[0], -d[1], -d[2])), 0);
      const CameraSpec c = camera_preset(nv.name, s);
      BOOST_CHECK(c.type == CameraSpec::Type::Parallel);
      BOOST_CHECK(c.direction == d);
    }
  }
  try {
    drawing::parse_projection("isometric");
    BOOST_ERROR("isometric has no drawing");
  } catch (const InputError& e) {
    BOOST_CHECK(std::string(e.what()).find("unknown view 'isometric' (plan, front, back, left, right, oblique)") !=
                std::string::npos);
  }
  try {
    camera_preset("sideways", s);
    BOOST_ERROR("no InputError");
  } catch (const InputError& e) {
    BOOST_CHECK(std::string(e.what()).find(
                    "unknown camera (plan, front, back, left, right, isometric, oblique, perspective)") !=
                std::string::npos);
  }
}

// (d) write_png, read back with libpng: the same bytes.
BOOST_AUTO_TEST_CASE(png_round_trip) {
  test::TempDir tmp("sciagraph_raster_");
  Scene s = ground_scene();
  add_mesh(s, test::box(4, 4, 0, 6, 7, 2, "box"));
  s.lights.push_back(sun_from_direction({1, -2, 3}));
  s.lights.push_back(point_light({2, 2, 5}, 20.0));
  const std::vector<OcclusionMap> maps = compute_all_shadows(s);
  RasterOptions o;
  o.view = "oblique";
  o.width = 321;
  const Image img = rasterize_shadows(s, maps, o);
  const std::string path = tmp.file("oblique.png");
  io::write_png(path, img);
  int w = 0, h = 0;
  std::vector<std::uint8_t> back;
  BOOST_REQUIRE(read_png_rgb(path, w, h, back));
  BOOST_CHECK_EQUAL(w, img.width);
  BOOST_CHECK_EQUAL(h, img.height);
  BOOST_REQUIRE_EQUAL(back.size(), img.rgb.size());
  BOOST_CHECK(back == img.rgb);
  BOOST_CHECK_GT(count(img, kWhite), 0);
  BOOST_CHECK_LT(count(img, kWhite), static_cast<long long>(w) * h);

  // Every byte value, odd sizes.
  Image g;
  g.width = 7;
  g.height = 37;
  for (int k = 0; k < g.width * g.height * 3; ++k) g.rgb.push_back(static_cast<std::uint8_t>((k * 37) % 256));
  const std::string gpath = tmp.file("bytes.png");
  io::write_png(gpath, g);
  BOOST_REQUIRE(read_png_rgb(gpath, w, h, back));
  BOOST_CHECK_EQUAL(w, 7);
  BOOST_CHECK_EQUAL(h, 37);
  BOOST_CHECK(back == g.rgb);
}

BOOST_AUTO_TEST_CASE(errors) {
  Scene s = ground_scene();
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const std::vector<OcclusionMap> maps{all_lit(s, 0)};
  const Image img = rasterize_shadows(s, maps, plan140());

  const std::string bad = "/nonexistent_sciagraph_dir/x.png";
  try {
    io::write_png(bad, img);
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.file(), bad);
    BOOST_CHECK(std::string(e.what()).find("cannot write") != std::string::npos);
  }
  BOOST_CHECK(!fs::exists(bad));

  Image broken = img;
  broken.rgb.pop_back();
  BOOST_CHECK_THROW(io::write_png("/tmp/never.png", broken), std::invalid_argument);
  BOOST_CHECK_THROW(io::write_png("/tmp/never.png", Image{}), std::invalid_argument);

  RasterOptions o = plan140();
  o.view = "xyz";
  try {
    rasterize_shadows(s, maps, o);
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.element(), "view");
  }
  o = plan140();
  o.d0 = -1;
  BOOST_CHECK_THROW(rasterize_shadows(s, maps, o), InputError);
  o = plan140();
  o.ambient = std::nan("");
  BOOST_CHECK_THROW(rasterize_shadows(s, maps, o), InputError);
  o = plan140();
  o.scale = 1e6;  // 1e7 x 1e7 pixels
  try {
    rasterize_shadows(s, maps, o);
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.element(), "raster size");
    BOOST_CHECK(std::string(e.what()).find("10000040 x 10000040 pixels") != std::string::npos);
  }
  o.scale = std::numeric_limits<double>::infinity();
  BOOST_CHECK_THROW(rasterize_shadows(s, maps, o), InputError);

  OcclusionMap wrong = maps[0];
  wrong.faces.pop_back();
  BOOST_CHECK_THROW(rasterize_shadows(s, {wrong}, plan140()), std::invalid_argument);
  wrong = maps[0];
  wrong.light = 3;
  BOOST_CHECK_THROW(rasterize_shadows(s, {wrong}, plan140()), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
