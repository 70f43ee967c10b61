// The raster back end (shade/render.h): pixel values against hand-computed ones, coverage weights,
// shadow states against the exact oracle, Gouraud's linearity, Phong's highlight, Mach bands,
// crease angles, supersampling against analytic coverage, encoding.
//
// Scenes are seen by a plan camera (parallel, looking down −z, north up) over the ground square
// [0, 10]² at 100 × 100 pixels: pixel (i, j) covers x ∈ [i/10, (i+1)/10], y ∈ [10 − (j+1)/10,
// 10 − j/10], so e = +z everywhere and pixel centres are at x = (i + ½)/10, y = 10 − (j + ½)/10.
#include "support.h"

#include "sciagraph/io/png.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/shade/lighting.h"
#include "sciagraph/shade/normals.h"
#include "sciagraph/shade/render.h"
#include "sciagraph/shade/texture.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace sciagraph;

namespace {

Material quad_material() {
  Material m;
  m.kt = 0.2;
  m.kr = 0.6;
  m.kz = 0.3;
  m.m = 10;
  m.color = {1.0, 0.6, 0.2};
  return m;
}

// A constant-1 material: every pixel's value is its coverage (kt·It·C = 1, nothing else).
Material unit_material() {
  Material m;
  m.kt = 1;
  m.kr = 0;
  m.kz = 0;
  m.color = {1, 1, 1};
  return m;
}

Camera plan_camera(const Scene& s, int w = 100, int h = 100, double height = 10) {
  CameraSpec c;
  c.type = CameraSpec::Type::Parallel;
  c.direction = {0, 0, -1};
  c.up = {0, 1, 0};
  c.ortho_height = height;
  c.width = w;
  c.height = h;
  return make_camera(c, &s);
}

shade::RenderOptions linear_options(shade::Shading sh = shade::Shading::Phong) {
  shade::RenderOptions o;
  o.shading = sh;
  o.srgb = false;
  o.background = {0, 0, 0};
  o.threads = 2;
  return o;
}

shade::LinearImage render(const Scene& s, const Camera& cam, const shade::RenderOptions& o,
                          shade::RenderStats* st = nullptr) {
  const VisibleMap vm = compute_visibility(s, cam);
  return shade::render(s, cam, vm, o, nullptr, st);
}

// The scene of the shadow tests: the ground and a box [4.02, 6.02]² × [0, 2] under the sun
// (1, 0.5, 2): its shadow's edges miss every pixel centre (2j − k = 39.7 has no integer solution
// on the slanted edges; the others lie at x, y ∈ {3.02, 3.52, 5.02, 5.52, ...}).
Scene shadow_scene(const Material& m) {
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10), m);
  add_mesh(s, test::box(4.02, 4.02, 0, 6.02, 6.02, 2), m);
  s.lights.push_back(sun_from_direction({1, 0.5, 2}));
  return s;
}

// Pixel centre (i, j) on the ground plane, and whether the box top hides it.
Point3 ground_point(int i, int j) { return Point3((i + 0.5) / 10, 10 - (j + 0.5) / 10, 0); }
bool under_box(int i, int j) {
  const double x = (i + 0.5) / 10, y = 10 - (j + 0.5) / 10;
  return x > 4.02 && x < 6.02 && y > 4.02 && y < 6.02;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(shade_render)

// One lit quad: kt = 0.2, kr = 0.6, kz = 0.3, m = 10, C = (1, 0.6, 0.2), white specular, sun
// toward (0, −3, 4): n·l = 0.8, r = (0, 0.6, 0.8), cos α = r·e = 0.8, cos^10 α = 0.1073741824.
// I = C (0.2 + 0.48) + 0.3 · 0.1073741824 = (0.712212, 0.440212, 0.168212); sRGB bytes
// 255 · (1.055 I^(1/2.4) − 0.055) = (219.53, 177.10, 113.98) → (220, 177, 114).
BOOST_AUTO_TEST_CASE(one_lit_quad_every_method) {
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10), quad_material());
  s.lights.push_back(sun_from_direction({0, -3, 4}));
  const Camera cam = plan_camera(s);
  const double spec = 0.3 * std::pow(0.8, 10);
  const double want[3] = {0.68 + spec, 0.408 + spec, 0.136 + spec};
  for (auto sh : {shade::Shading::Flat, shade::Shading::Gouraud, shade::Shading::Phong}) {
    shade::RenderOptions o = linear_options(sh);
    const shade::LinearImage img = render(s, cam, o);
    for (int c = 0; c < 3; ++c) BOOST_TEST(std::abs(img.at(50, 50)[c] - want[c]) < 1e-6);
    o.srgb = true;
    const shade::EncodedImage e = shade::encode(img, o);
    const std::size_t k = (50 * 100 + 50) * 3;
    BOOST_TEST(e.samples[k] == 220);
    BOOST_TEST(e.samples[k + 1] == 177);
    BOOST_TEST(e.samples[k + 2] == 114);
  }
}

// A point light 4 above (5, 5): at pixel (50, 50), centre (5.05, 4.95, 0), d = √(0.005 + 16),
// n·l = 4/d; linear attenuation kr·C·(n·l)/(d + d0), d0 = 1, and r² attenuation kr·C·(n·l)/d².
BOOST_AUTO_TEST_CASE(point_light_attenuation) {
  Scene s;
  Material m = quad_material();
  m.kz = 0;
  add_mesh(s, test::ground(0, 0, 10, 10), m);
  s.lights.push_back(point_light({5, 5, 4}, 2.0));
  const Camera cam = plan_camera(s);
  const double d = std::sqrt(0.05 * 0.05 * 2 + 16), cosine = 4 / d;
  shade::RenderOptions o = linear_options(shade::Shading::Phong);
  shade::LinearImage img = render(s, cam, o);
  BOOST_TEST(std::abs(img.at(50, 50)[0] - (0.2 + 0.6 * 2 * cosine / (d + 1))) < 1e-6);
  BOOST_TEST(std::abs(img.at(50, 50)[1] - 0.6 * (0.2 + 0.6 * 2 * cosine / (d + 1))) < 1e-6);
  s.d0 = 3;
  img = render(s, cam, o);
  BOOST_TEST(std::abs(img.at(50, 50)[0] - (0.2 + 0.6 * 2 * cosine / (d + 3))) < 1e-6);
  // The flat method evaluates the light at the face's centroid (5, 5, 0): d = 4.
  o.shading = shade::Shading::Flat;
  img = render(s, cam, o);
  BOOST_TEST(std::abs(img.at(10, 90)[0] - (0.2 + 0.6 * 2 * 1.0 / (4 + 3))) < 1e-6);
}

// Coverage: with a constant-1 material and a black background a pixel's linear value is its
// coverage. A square [0.25, 9.75]² has edges through pixel middles: those pixels are ½ covered,
// corners ¼; inside, where the ground's two triangles and the shadow's regions meet, the weights
// of the regions sum to 1.
BOOST_AUTO_TEST_CASE(coverage_weights_sum_to_one) {
  Scene s;
  add_mesh(s, test::polygons({{{0.25, 0.25, 0}, {9.75, 0.25, 0}, {9.75, 9.75, 0}},
                              {{0.25, 0.25, 0}, {9.75, 9.75, 0}, {0.25, 9.75, 0}}}),
           unit_material());
  add_mesh(s, test::box(4.02, 4.02, 0, 6.02, 6.02, 2), unit_material());
  s.lights.push_back(sun_from_direction({1, 0.5, 2}));
  const Camera cam = plan_camera(s, 100, 100, 10);
  // The fit centres the window on the scene: the square's centre (5, 5) is the image's centre.
  const shade::LinearImage img = render(s, cam, linear_options());
  double worst = 0;
  for (int j = 3; j < 97; ++j)
    for (int i = 3; i < 97; ++i) worst = std::max(worst, std::abs(static_cast<double>(img.at(i, j)[0]) - 1.0));
  BOOST_TEST_MESSAGE("coverage inside: max |sum − 1| = " << worst);
  BOOST_TEST(worst < 1e-5);
  BOOST_TEST(std::abs(img.at(2, 50)[0] - 0.5) < 1e-6);   // left edge through the pixel's middle
  BOOST_TEST(std::abs(img.at(50, 97)[0] - 0.5) < 1e-6);  // bottom edge
  BOOST_TEST(std::abs(img.at(2, 2)[0] - 0.25) < 1e-6);   // corner
  BOOST_TEST(img.at(1, 50)[0] == 0.0f);                  // outside
}

// A pixel centre in a shadow region is never lit: with centre samples every pixel whose centre the
// exact oracle puts in the shadow has exactly the ambient colour, every lit one the lit colour;
// with analytic coverage a pixel whose four corners and centre are all in shadow (the shadow is
// convex there) too.
BOOST_AUTO_TEST_CASE(shadow_states_match_the_oracle) {
  Material m = quad_material();
  m.kz = 0;
  const Scene s = shadow_scene(m);
  const Camera cam = plan_camera(s);
  const Face& g = s.faces[0];
  const double lit = 0.2 + 0.6 * 2 / std::sqrt(5.25);  // n·l = 2/|(1, 0.5, 2)|
  for (auto aa : {shade::Antialias::None, shade::Antialias::Analytic}) {
    shade::RenderOptions o = linear_options(shade::Shading::Phong);
    o.antialias = aa;
    const shade::LinearImage img = render(s, cam, o);
    long long shadow = 0, lit_px = 0, bad = 0;
    for (int j = 0; j < 100; ++j)
      for (int i = 0; i < 100; ++i) {
        if (under_box(i, j)) continue;
        const bool in_shadow = oracle_in_shadow(s, 0, g.chart(ground_point(i, j)), s.lights[0]);
        if (aa == shade::Antialias::Analytic) {
          // Only pixels wholly on one side: the oracle at the four corners agrees with the centre.
          bool same = true;
          for (double dx : {-0.0499, 0.0499})
            for (double dy : {-0.0499, 0.0499}) {
              const Point3 q((i + 0.5) / 10 + dx, 10 - (j + 0.5) / 10 + dy, 0);
              same = same && oracle_in_shadow(s, 0, g.chart(q), s.lights[0]) == in_shadow &&
                     !(CGAL::to_double(q.x()) > 4.0 && CGAL::to_double(q.x()) < 6.04 &&
                       CGAL::to_double(q.y()) > 4.0 && CGAL::to_double(q.y()) < 6.04);
            }
          if (!same) continue;
        }
        const double want = in_shadow ? 0.2 : lit;
        (in_shadow ? shadow : lit_px)++;
        if (std::abs(img.at(i, j)[0] - want) > 1e-6) ++bad;
      }
    BOOST_TEST_MESSAGE((aa == shade::Antialias::None ? "centres" : "analytic") << ": " << shadow << " shadow, "
                                                                                 << lit_px << " lit pixels checked");
    BOOST_TEST(shadow > 200);
    BOOST_TEST(lit_px > 5000);
    BOOST_TEST(bad == 0);
  }
}

// Gouraud: intensity is linear along a scanline inside a face (second differences vanish), and
// the light's term switches exactly at the shadow boundary: shadow pixels get the interpolated
// ambient term only.
BOOST_AUTO_TEST_CASE(gouraud_linear_along_a_scanline) {
  // A roof: two quads meeting at the ridge x = 5, z = 1, slopes ±0.2 (dihedral 22.6° < crease).
  Scene s;
  Material m = quad_material();
  m.kz = 0;
  add_mesh(s, test::polygons({{{0, 0, 0}, {5, 0, 1}, {5, 10, 1}, {0, 10, 0}}, {{5, 0, 1}, {10, 0, 0}, {10, 10, 0}, {5, 10, 1}}}),
           m);
  s.lights.push_back(sun_from_direction({2, 0.3, 1}));
  const Camera cam = plan_camera(s);
  const shade::LinearImage img = render(s, cam, linear_options(shade::Shading::Gouraud));
  double worst = 0, span = 0;
  for (int i = 2; i < 47; ++i) {
    const double a = img.at(i - 1, 50)[0], b = img.at(i, 50)[0], c = img.at(i + 1, 50)[0];
    worst = std::max(worst, std::abs(a - 2 * b + c));
    span = std::max(span, std::abs(c - a));
  }
  BOOST_TEST_MESSAGE("Gouraud second difference " << worst << ", first difference up to " << span);
  BOOST_TEST(span > 1e-3);  // the intensity does change along the row (vertex normals differ)
  BOOST_TEST(worst < 1e-5);

  // Shadow switch: the box's shadow on the ground; ground corners all have the face normal, so
  // shadow pixels are exactly kt·It·C and lit ones exactly the lit value.
  const Scene t = shadow_scene(m);
  const shade::LinearImage g = render(t, plan_camera(t), [] {
    auto o = linear_options(shade::Shading::Gouraud);
    o.antialias = shade::Antialias::None;
    return o;
  }());
  long long bad = 0;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      if (under_box(i, j)) continue;
      const bool in_shadow = oracle_in_shadow(t, 0, t.faces[0].chart(ground_point(i, j)), t.lights[0]);
      const double want = in_shadow ? 0.2 : 0.2 + 0.6 * 2 / std::sqrt(5.25);
      if (std::abs(g.at(i, j)[0] - want) > 1e-6) ++bad;
    }
  BOOST_TEST(bad == 0);
}

// A point light close above the middle of a large shiny quad: Phong finds the highlight (α ≈ 0
// at the centre: kz/(d + d0) = 1/3 of specular), Gouraud interpolates the corners' intensities,
// where cos α = 2/√54 and cos^50 α ≈ 4e-29, and misses it.
BOOST_AUTO_TEST_CASE(phong_highlight_gouraud_misses) {
  Scene s;
  Material m = quad_material();
  m.kr = 0.2;
  m.kz = 1;
  m.m = 50;
  m.color = {1, 1, 1};
  add_mesh(s, test::ground(0, 0, 10, 10), m);
  s.lights.push_back(point_light({5, 5, 2}, 1.0));
  const Camera cam = plan_camera(s);
  const shade::LinearImage ph = render(s, cam, linear_options(shade::Shading::Phong));
  const shade::LinearImage go = render(s, cam, linear_options(shade::Shading::Gouraud));
  const double p = ph.at(50, 50)[0], g = go.at(50, 50)[0];
  BOOST_TEST_MESSAGE("centre: Phong " << p << ", Gouraud " << g);
  BOOST_TEST(p - g > 0.25);
  // Gouraud at the centre: the corners' diffuse terms interpolated (corner: n·l = 2/√54, d = √54).
  const double corner = 0.2 + 0.2 * (2 / std::sqrt(54.0)) / (std::sqrt(54.0) + 1);
  BOOST_TEST(std::abs(g - corner) < 0.01);
}

// Mach bands: a tessellated sphere flat-shaded shows intensity jumps at its facets' edges;
// Gouraud's vertex normals remove them. Measured as the largest step between neighbouring pixels
// well inside the silhouette.
BOOST_AUTO_TEST_CASE(mach_bands_flat_vs_gouraud) {
  std::vector<std::vector<Vec3d>> faces;
  const int nu = 24, nv = 12;
  auto P = [](int iu, int iv) {
    const double u = 2 * M_PI * iu / nu, v = M_PI * iv / nv;
    return Vec3d{5 + 4 * std::sin(v) * std::cos(u), 5 + 4 * std::sin(v) * std::sin(u), 4 * std::cos(v)};
  };
  for (int iu = 0; iu < nu; ++iu)
    for (int iv = 0; iv < nv; ++iv) {
      const Vec3d a = P(iu, iv), b = P(iu, iv + 1), c = P(iu + 1, iv + 1), d = P(iu + 1, iv);
      if (iv == 0)
        faces.push_back({a, b, c});
      else if (iv == nv - 1)
        faces.push_back({a, b, d});
      else
        faces.push_back({a, b, c, d});
    }
  Scene s;
  Material m = quad_material();
  m.kz = 0;
  m.color = {1, 1, 1};
  add_mesh(s, test::polygons(faces, "sphere"), m);
  s.lights.push_back(sun_from_direction({0.3, -0.4, 1}));
  const Camera cam = plan_camera(s, 200, 200, 10);
  double step[2] = {0, 0};
  int k = 0;
  for (auto sh : {shade::Shading::Flat, shade::Shading::Gouraud}) {
    const shade::LinearImage img = render(s, cam, linear_options(sh));
    for (int j = 60; j < 140; ++j)
      for (int i = 60; i < 139; ++i) step[k] = std::max(step[k], static_cast<double>(std::abs(img.at(i + 1, j)[0] - img.at(i, j)[0])));
    ++k;
  }
  BOOST_TEST_MESSAGE("largest neighbour step: flat " << step[0] << ", Gouraud " << step[1]);
  BOOST_TEST(step[0] > 0.03);
  BOOST_TEST(step[1] < step[0] / 4);
}

// A crease angle keeps a cube flat: every face of a box under Gouraud / Phong at crease 30° has
// the flat method's colour at every pixel; at crease 100° the edges smooth and pixels differ.
BOOST_AUTO_TEST_CASE(crease_keeps_a_cube_flat) {
  Scene s;
  add_mesh(s, test::box(2, 2, 0, 8, 8, 6), quad_material());
  s.lights.push_back(sun_from_direction({0.3, -0.5, 1}));
  CameraSpec c;
  c.type = CameraSpec::Type::Parallel;
  c.direction = {1, 1, -1};
  c.up = {0, 0, 1};
  c.width = c.height = 120;
  const Camera cam = make_camera(c, &s);
  auto o = linear_options(shade::Shading::Flat);
  o.antialias = shade::Antialias::None;
  const shade::LinearImage flat = render(s, cam, o);
  for (auto sh : {shade::Shading::Gouraud, shade::Shading::Phong}) {
    o.shading = sh;
    o.crease_deg = 30;
    const shade::LinearImage sharp = render(s, cam, o);
    o.crease_deg = 100;
    const shade::LinearImage smooth = render(s, cam, o);
    double d_sharp = 0, d_smooth = 0;
    for (std::size_t k = 0; k < flat.rgb.size(); ++k) {
      d_sharp = std::max(d_sharp, static_cast<double>(std::abs(sharp.rgb[k] - flat.rgb[k])));
      d_smooth = std::max(d_smooth, static_cast<double>(std::abs(smooth.rgb[k] - flat.rgb[k])));
    }
    BOOST_TEST_MESSAGE(shade::to_string(sh) << ": crease 30 differs from flat by " << d_sharp << ", crease 100 by "
                                            << d_smooth);
    // Flat lights a face at its centroid with the light's term there; for a sun with a parallel
    // camera every point of a flat face has that value (specular too: r·e constant).
    BOOST_TEST(d_sharp < 1e-5);
    BOOST_TEST(d_smooth > 0.05);
  }
}

// Vertex normals: a cube's corners keep their faces' normals below 90°, and average three at 91°.
BOOST_AUTO_TEST_CASE(vertex_normals_crease) {
  Scene s;
  add_mesh(s, test::box(0, 0, 0, 1, 1, 1), Material{});
  const shade::VertexNormals sharp = shade::vertex_normals(s, 89);
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (const auto& n : sharp.corner[f]) BOOST_TEST((n - sharp.face[f]).norm() < 1e-12);
  const shade::VertexNormals smooth = shade::vertex_normals(s, 91);
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (const auto& n : smooth.corner[f]) {
      // The mean of three orthogonal unit normals: every component ±1/√3.
      for (int c = 0; c < 3; ++c) BOOST_TEST(std::abs(std::abs(n[c]) - 1 / std::sqrt(3.0)) < 1e-12);
    }
  BOOST_TEST(sharp.complex_faces == 0);
  BOOST_CHECK_THROW(shade::vertex_normals(s, 181), std::invalid_argument);
}

// Supersampling against analytic coverage on a tilted square: with n × n samples a pixel's
// coverage of one straight edge is off by at most about 1/n (a column or row of samples).
BOOST_AUTO_TEST_CASE(analytic_against_supersampling) {
  Scene s;
  const double c = std::cos(0.3), sn = std::sin(0.3);
  std::vector<Vec3d> q;
  for (auto [x, y] : {std::pair{-3.0, -3.0}, {3.0, -3.0}, {3.0, 3.0}, {-3.0, 3.0}})
    q.push_back({5 + c * x - sn * y, 5 + sn * x + c * y, 0});
  add_mesh(s, test::polygons({q}), unit_material());
  add_mesh(s, test::polygons({{{0, 0, -1}, {10, 0, -1}, {10, 10, -1}, {0, 10, -1}}}), [] {
    Material m;
    m.kt = 0;
    m.kr = 0;
    return m;
  }());
  const Camera cam = plan_camera(s, 100, 100, 10);
  auto o = linear_options(shade::Shading::Flat);
  const shade::LinearImage exact = render(s, cam, o);
  o.antialias = shade::Antialias::Supersample;
  o.samples = 16;
  const shade::LinearImage ss = render(s, cam, o);
  double worst = 0, sum = 0, total_a = 0, total_s = 0;
  for (std::size_t k = 0; k < exact.rgb.size(); k += 3) {
    const double d = std::abs(exact.rgb[k] - ss.rgb[k]);
    worst = std::max(worst, d);
    sum += d;
    total_a += exact.rgb[k];
    total_s += ss.rgb[k];
  }
  BOOST_TEST_MESSAGE("ss16 vs analytic: max " << worst << ", total coverage " << total_a << " vs " << total_s
                                              << " (area 36 units² = 3600 px)");
  BOOST_TEST(worst <= 1.0 / 16 + 1e-6);
  BOOST_TEST(std::abs(total_a - 3600) < 1e-2);  // the exact area, to float rounding
  BOOST_TEST(std::abs(total_s - 3600) < 3600 * 0.01);
}

// Encoding: sRGB of ½ is 0.735357 → 188 (8 bits), 48192 (16 bits); exposure scales first;
// Reinhard maps the white point to 1; a 16-bit PNG has bit depth 16 in its header.
BOOST_AUTO_TEST_CASE(encoding) {
  shade::LinearImage img;
  img.width = 4;
  img.height = 1;
  img.rgb = {0, 0, 0, 0.5f, 0.5f, 0.5f, 1, 1, 1, 4, 4, 4};
  shade::RenderOptions o;
  shade::EncodedImage e = shade::encode(img, o);
  BOOST_TEST(e.samples[0] == 0);
  BOOST_TEST(e.samples[3] == 188);
  BOOST_TEST(e.samples[6] == 255);
  BOOST_TEST(e.samples[9] == 255);
  o.bits = 16;
  e = shade::encode(img, o);
  BOOST_TEST(e.samples[3] == 48192);
  BOOST_TEST(e.samples[6] == 65535);
  o.bits = 8;
  o.exposure = 0.5;
  e = shade::encode(img, o);
  BOOST_TEST(e.samples[6] == 188);
  o.exposure = 1;
  o.tone_map = shade::ToneMap::Reinhard;
  o.white = 4;
  e = shade::encode(img, o);
  BOOST_TEST(e.samples[9] == 255);                     // L = white → 1
  BOOST_TEST(e.samples[6] < 255);                      // L = 1 → (1 + 1/16)/2 = 0.53125
  BOOST_TEST(e.samples[6] == std::lround(shade::srgb_encode(0.53125) * 255));
  BOOST_TEST(std::abs(shade::srgb_decode(shade::srgb_encode(0.2)) - 0.2) < 1e-12);
  // The table-driven quantization equals round(top · encode(v)) at 20,001 values, 8 and 16 bits.
  shade::LinearImage ramp;
  ramp.width = 20001;
  ramp.height = 1;
  for (int k = 0; k < ramp.width; ++k)
    for (int c = 0; c < 3; ++c) ramp.rgb.push_back(static_cast<float>(k / 20000.0));
  for (int bits : {8, 16}) {
    shade::RenderOptions q;
    q.bits = bits;
    const shade::EncodedImage r = shade::encode(ramp, q);
    const double top = bits == 16 ? 65535 : 255;
    long long differ = 0;
    for (int k = 0; k < ramp.width; ++k)
      differ += r.samples[3 * k] != std::lround(shade::srgb_encode(ramp.rgb[3 * k]) * top);
    BOOST_TEST(differ == 0);
  }

  test::TempDir dir("shade-png16");
  o = shade::RenderOptions{};
  o.bits = 16;
  e = shade::encode(img, o);
  io::write_png16(dir.file("a.png"), e.width, e.height, e.samples, true);
  std::ifstream in(dir.file("a.png"), std::ios::binary);
  std::string head(26, '\0');
  in.read(head.data(), 26);
  BOOST_TEST(static_cast<int>(static_cast<unsigned char>(head[24])) == 16);  // IHDR bit depth
  BOOST_TEST(static_cast<int>(static_cast<unsigned char>(head[25])) == 2);   // colour type RGB
}

// Transparency: two panes over a white ground (kt = 1, no lights: every shade is kt·C). Pane A at
// z = 1 over [2, 6]², C = 0.5, kp = 0.25; pane B at z = 2 over [4, 8]², C = 0.2, kp = 0.5. With
// I = kp·Ib + (1 − kp)·I0 composited back to front: A alone 0.25 + 0.375 = 0.625, B alone
// 0.5 + 0.1 = 0.6, both 0.5 · 0.625 + 0.1 = 0.4125, neither 1. Without transparency the panes are
// opaque: 0.5 and 0.2.
BOOST_AUTO_TEST_CASE(transparency_composites_back_to_front) {
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10), unit_material());
  Material a = unit_material(), b = unit_material();
  a.color = {0.5, 0.5, 0.5};
  a.kp = 0.25;
  b.color = {0.2, 0.2, 0.2};
  b.kp = 0.5;
  add_mesh(s, test::ground(2, 2, 6, 6, 1), a);
  add_mesh(s, test::ground(4, 4, 8, 8, 2), b);
  const Camera cam = plan_camera(s);
  const auto o = linear_options(shade::Shading::Flat);
  const VisibleMap vm = compute_visibility(s, cam);
  BOOST_TEST(vm.overlays.size() == 2u);
  const shade::LinearImage img = shade::render(s, cam, vm, o);
  // Pixel (i, j) centre: x = (i + ½)/10, y = 10 − (j + ½)/10.
  BOOST_TEST(std::abs(img.at(30, 70)[0] - 0.625) < 1e-6);  // (3.05, 2.95): A only
  BOOST_TEST(std::abs(img.at(70, 30)[0] - 0.6) < 1e-6);    // (7.05, 6.95): B only
  BOOST_TEST(std::abs(img.at(50, 50)[0] - 0.4125) < 1e-6); // (5.05, 4.95): both
  BOOST_TEST(std::abs(img.at(10, 10)[0] - 1.0) < 1e-6);    // neither
  ViewOptions opaque;
  opaque.transparency = false;
  const VisibleMap vo = compute_visibility(s, cam, opaque);
  BOOST_TEST(vo.overlays.empty());
  auto o2 = o;
  o2.transparency = false;
  const shade::LinearImage im2 = shade::render(s, cam, vo, o2);
  BOOST_TEST(std::abs(im2.at(30, 70)[0] - 0.5) < 1e-6);
  BOOST_TEST(std::abs(im2.at(50, 50)[0] - 0.2) < 1e-6);

  // view.svg draws the overlays after the regions, back to front, with opacity 1 − kp.
  test::TempDir dir("shade-overlays");
  io::write_view_svg(dir.file("view.svg"), s, cam, vm);
  std::ifstream in(dir.file("view.svg"));
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto regions = svg.find("<g id=\"regions\">"), layer = svg.find("<g id=\"overlays\">");
  const auto first = svg.find("id=\"overlay-0\""), second = svg.find("id=\"overlay-1\"");
  BOOST_TEST((regions != std::string::npos && layer != std::string::npos && regions < layer));
  BOOST_TEST((first != std::string::npos && second != std::string::npos && layer < first && first < second));
  BOOST_TEST(svg.find("opacity=\"0.75\"", first) < second);   // pane A (kp 0.25) first, the far one
  BOOST_TEST(svg.find("opacity=\"0.5\"", second) != std::string::npos);
  io::write_view_vtp(dir.file("view.vtp"), s, vm);
  std::ifstream v(dir.file("view.vtp"));
  const std::string vtp((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  BOOST_TEST(vtp.find("Name=\"overlay\"") != std::string::npos);
  BOOST_TEST(vtp.find("Name=\"kp\"") != std::string::npos);
}

// Light through glass: a pane (kp = 0.5) at z = 1 over [2, 6]² under the sun (1, 0, 1) throws its
// shadow on [1, 5] × [2, 6]; where that shadow is not under the pane, the ground (kr = 1) shows
// kr·(n·l)·kp = 0.5/√2 with the option, 0 without.
BOOST_AUTO_TEST_CASE(light_through_glass) {
  Scene s;
  Material g;
  g.kt = 0;
  g.kr = 1;
  g.color = {1, 1, 1};
  add_mesh(s, test::ground(0, 0, 10, 10), g);
  Material p = g;
  p.kp = 0.5;
  add_mesh(s, test::ground(2, 2, 6, 6, 1), p);
  s.lights.push_back(sun_from_direction({1, 0, 1}));
  const Camera cam = plan_camera(s);
  ViewOptions vo;
  vo.light_through = true;
  const auto o = linear_options(shade::Shading::Phong);
  const shade::LinearImage through = shade::render(s, cam, compute_visibility(s, cam, vo), o);
  const shade::LinearImage full = shade::render(s, cam, compute_visibility(s, cam), o);
  // Pixel (15, 60): centre (1.55, 3.95), in the pane's shadow, not under the pane.
  BOOST_TEST(std::abs(through.at(15, 60)[0] - 0.5 / std::sqrt(2.0)) < 1e-6);
  BOOST_TEST(full.at(15, 60)[0] == 0.0f);
  BOOST_TEST(std::abs(full.at(80, 60)[0] - 1 / std::sqrt(2.0)) < 1e-6);  // lit ground
}

// Bump maps change shading, never shadows: a box on a ground whose material has a strong noise
// bump gives the same exact visible map (regions, lit flags, exact areas ==) as without the bump,
// while the pictures differ (Phong sees the perturbed normals) — and the shadow pixels stay exactly
// the ambient term, which no normal changes.
BOOST_AUTO_TEST_CASE(bumps_change_shading_not_the_map) {
  Material plain = quad_material();
  plain.kz = 0;
  Material bumpy = plain;
  TextureSpec bump;
  bump.target = "bump";
  bump.source = "noise";
  bump.mapping = "solid";
  bump.scale = {3, 3};
  bump.strength = 0.3;
  bump.where = "test bump";
  bumpy.textures.push_back(bump);
  const Scene a = shadow_scene(plain), b = shadow_scene(bumpy);
  const Camera cam = plan_camera(a);
  const VisibleMap ma = compute_visibility(a, cam), mb = compute_visibility(b, cam);
  BOOST_REQUIRE(ma.regions.size() == mb.regions.size());
  for (std::size_t k = 0; k < ma.regions.size(); ++k) {
    BOOST_TEST(ma.regions[k].face == mb.regions[k].face);
    BOOST_TEST(ma.regions[k].lit == mb.regions[k].lit);
    BOOST_TEST((ma.regions[k].area == mb.regions[k].area));
    BOOST_TEST((ma.regions[k].image == mb.regions[k].image));
  }
  auto o = linear_options(shade::Shading::Phong);
  o.antialias = shade::Antialias::None;
  const shade::Textures tex(b);
  const shade::LinearImage ia = shade::render(a, cam, ma, o), ib = shade::render(b, cam, mb, o, &tex);
  long long changed = 0, shadow_same = 0, shadow = 0;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      if (under_box(i, j)) continue;
      changed += std::abs(ia.at(i, j)[0] - ib.at(i, j)[0]) > 1e-3;
      if (oracle_in_shadow(b, 0, b.faces[0].chart(ground_point(i, j)), b.lights[0])) {
        ++shadow;
        shadow_same += std::abs(ib.at(i, j)[0] - 0.2) < 1e-6;
      }
    }
  BOOST_TEST_MESSAGE("bumps changed " << changed << " pixels; " << shadow_same << " of " << shadow
                                       << " shadow pixels are the ambient term");
  BOOST_TEST(changed > 3000);
  BOOST_TEST(shadow_same == shadow);
}

BOOST_AUTO_TEST_CASE(bad_options) {
  int n = 0;
  BOOST_CHECK_THROW(shade::parse_shading("smooth", "--shading"), InputError);
  BOOST_CHECK_THROW(shade::parse_antialias("ss1", n, "--antialias"), InputError);
  BOOST_CHECK_THROW(shade::parse_antialias("ss17", n, "--antialias"), InputError);
  BOOST_TEST((shade::parse_antialias("ss4", n) == shade::Antialias::Supersample));
  BOOST_TEST(n == 4);
  BOOST_CHECK_THROW(shade::parse_tone_map("aces", "--tone-map"), InputError);
  try {
    shade::parse_shading("smooth", "--shading");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()).find("--shading") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("smooth") != std::string::npos);
  }
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10), quad_material());
  const Camera cam = plan_camera(s);
  const VisibleMap vm = compute_visibility(s, cam);
  shade::RenderOptions o;
  o.exposure = 0;
  BOOST_CHECK_THROW(shade::render(s, cam, vm, o), InputError);
  o = shade::RenderOptions{};
  o.bits = 12;
  BOOST_CHECK_THROW(shade::render(s, cam, vm, o), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
