// The POV-Ray export (trace/povray.h): the written file read back by the test and, when `povray`
// is on PATH, rendered by POV-Ray itself.
//  * mesh2 vertex / face counts = the scene's traced triangles (counted here from the faces);
//  * the camera vectors, pushed through POV-Ray's perspective / orthographic ray formula
//    (tracepixel.cpp: direction + x0·right + y0·up, x0 = (i + ½)/W − ½, y0 = ½ − (j + ½)/H), put a
//    3D point on the pixel the exact camera puts it (Camera::image, Camera::to_pixel);
//  * the poly coefficients of a tilted torus, read in POV-Ray's documented quartic order (the
//    table of the quartic object, written out below, not pov_poly_order), reproduce Q;
//  * a point light's fade gives 1/(d + d0) at every distance; a sphere preset is a POV sphere;
//    a planar checker is POV's checker with the same cells and colours;
//  * POV-Ray renders the lecture scene at 32×24, and an asymmetric scene with the red box on the
//    side (and at the pixel) the camera says.
#include "sciagraph/trace/povray.h"

#include "support.h"

#include "sciagraph/io/png.h"
#include "sciagraph/io/scene_json.h"
#include "sciagraph/shade/pixel_camera.h"
#include "sciagraph/shade/texture.h"
#include "sciagraph/view/camera.h"

#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::trace;

namespace {

using V = Eigen::Vector3d;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The vector after `key` ("location <a, b, c>").
V vector_after(const std::string& text, const std::string& key) {
  const std::regex re(key + R"(\s*<([^,>]+),([^,>]+),([^,>]+)>)");
  std::smatch m;
  BOOST_REQUIRE_MESSAGE(std::regex_search(text, m, re), "no " << key << " vector in the file");
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

// Sum of the counts that open every `key { N` block.
long long sum_counts(const std::string& text, const std::string& key) {
  const std::regex re(key + R"(\s*\{\s*(\d+))");
  long long s = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    s += std::stoll((*it)[1]);
  return s;
}

struct PovCamera {
  bool ortho = false;
  V location, direction, right, up;
};

PovCamera read_camera(const std::string& text) {
  const auto at = text.find("camera {");
  BOOST_REQUIRE(at != std::string::npos);
  const std::string block = text.substr(at, text.find('}', at) - at);
  PovCamera c;
  c.ortho = block.find("orthographic") != std::string::npos;
  c.location = vector_after(block, "location");
  c.direction = vector_after(block, "direction");
  c.right = vector_after(block, "right");
  c.up = vector_after(block, "up");
  return c;
}

// POV-Ray's ray through screen point (x0, y0) hits X: solve for (x0, y0) and map to pixel points
// (px, py) = ((x0 + ½)·W, (½ − y0)·H) (the inverse of tracepixel.cpp's formula).
std::array<double, 2> pov_pixel(const PovCamera& c, const V& X, int W, int H) {
  Eigen::Matrix3d A;
  V b;
  if (!c.ortho) {
    // X − L = t·(D + x0·R + y0·U): unknowns (t, t·x0, t·y0).
    A << c.direction, c.right, c.up;
    const V s = A.colPivHouseholderQr().solve(X - c.location);
    return {(s[1] / s[0] + 0.5) * W, (0.5 - s[2] / s[0]) * H};
  }
  // X − L = x0·R + y0·U + t·D.
  A << c.right, c.up, c.direction;
  const V s = A.colPivHouseholderQr().solve(X - c.location);
  return {(s[0] + 0.5) * W, (0.5 - s[1]) * H};
}

std::string temp_pov(const test::TempDir& dir, const Scene& scene, const Camera& cam, const TraceOptions& opt = {}) {
  const std::string path = dir.file("scene.pov");
  write_povray(path, scene, cam, opt);
  return path;
}

// The scene written with the default camera; the file's text.
std::string exported(const Scene& scene) {
  const Camera cam = make_camera(CameraSpec{});
  test::TempDir dir("povray");
  return slurp(temp_pov(dir, scene, cam));
}

// The first match of `pattern` in `text` (which must outlive the match).
std::smatch require_match(const std::string& text, const std::string& pattern) {
  std::smatch m;
  BOOST_REQUIRE_MESSAGE(std::regex_search(text, m, std::regex(pattern)), "no match of " << pattern);
  return m;
}

bool have_povray() { return std::system("command -v povray > /dev/null 2>&1") == 0; }

// Run POV-Ray on the .ini next to `pov` (extra options appended); its PNG.
io::LoadedImage run_povray(const std::string& pov, const std::string& extra) {
  const std::string stem = pov.substr(0, pov.size() - 4);
  const std::string cmd = "povray " + stem + ".ini +WT1 " + extra + " > " + stem + ".log 2>&1";
  const int rc = std::system(cmd.c_str());
  BOOST_REQUIRE_MESSAGE(rc == 0, "povray failed: " << cmd << "\n" << slurp(stem + ".log"));
  return io::read_png(stem + ".png");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(trace_povray)

BOOST_AUTO_TEST_CASE(lecture_scene_mesh_counts_and_render) {
  io::SceneFile sf = io::read_scene(std::string(SCIAGRAPH_DATA_DIR) + "/scenes/lecture.json");
  const Scene& scene = sf.scene;
  const Camera cam = make_camera(camera_preset("perspective", scene, 32, 24), &scene);
  test::TempDir dir("povray");
  const std::string pov = temp_pov(dir, scene, cam);
  const std::string text = slurp(pov);

  // The traced triangles, counted from the faces: n − 2 per convex face, its triangulation else.
  long long triangles = 0, meshes = 0;
  for (const Mesh& m : scene.meshes) {
    if (m.surface >= 0 || m.face_count == 0) continue;
    ++meshes;
    for (int f = m.first_face; f < m.first_face + m.face_count; ++f) {
      const Face& face = scene.faces[static_cast<std::size_t>(f)];
      triangles += face.triangles.empty() ? static_cast<long long>(face.vertices.size()) - 2
                                          : static_cast<long long>(face.triangles.size());
    }
  }
  BOOST_REQUIRE_GT(triangles, 0);
  BOOST_TEST(sum_counts(text, "face_indices") == triangles);
  BOOST_TEST(sum_counts(text, "vertex_vectors") == 3 * triangles);
  long long mesh2 = 0;
  for (std::size_t at = text.find("mesh2 {"); at != std::string::npos; at = text.find("mesh2 {", at + 1)) ++mesh2;
  BOOST_TEST(mesh2 == meshes);
  // One parallel light per sun of the scene.
  long long parallel = 0;
  for (std::size_t at = text.find(" parallel "); at != std::string::npos; at = text.find(" parallel ", at + 1))
    ++parallel;
  BOOST_TEST(parallel == static_cast<long long>(scene.lights.size()));
  const std::string ini = slurp(dir.file("scene.ini"));
  BOOST_TEST(ini.find("Width=32\n") != std::string::npos);
  BOOST_TEST(ini.find("Height=24\n") != std::string::npos);
  BOOST_TEST(ini.find("Version=3.7\n") != std::string::npos);
  BOOST_TEST(text.find("max_trace_level 6 ") != std::string::npos);  // max_depth 5 + the primary level

  if (!have_povray()) {
    BOOST_TEST_MESSAGE("povray not on PATH: the POV-Ray render of the lecture scene is skipped");
    return;
  }
  const io::LoadedImage img = run_povray(pov, "");
  BOOST_TEST(img.width == 32);
  BOOST_TEST(img.height == 24);
}

BOOST_AUTO_TEST_CASE(camera_vectors_map_points_to_pixels) {
  Scene scene;
  add_mesh(scene, test::box(0, 0, 0, 1, 1, 1));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 2);
  for (const bool parallel : {false, true}) {
    CameraSpec spec;
    spec.width = 320;
    spec.height = 200;
    if (parallel) {
      spec.type = CameraSpec::Type::Parallel;
      spec.direction = {-0.4, 0.9, -0.5};
      spec.ortho_height = 3;
    } else {
      spec.eye = {3.5, -7, 4.25};
      spec.target = {0.5, 1, 0.25};
      spec.fov_deg = 40;
    }
    const Camera cam = make_camera(spec, &scene);
    test::TempDir dir("povray-camera");
    const PovCamera pc = read_camera(slurp(temp_pov(dir, scene, cam)));
    BOOST_TEST(pc.ortho == parallel);
    for (int n = 0; n < 50; ++n) {
      const V X(u(rng), u(rng), u(rng));
      const auto want = cam.to_pixel(cam.image(Point3(X.x(), X.y(), X.z())));
      const auto got = pov_pixel(pc, X, spec.width, spec.height);
      // Doubles of the camera (17 digits written) through a 3×3 solve: ~1e-13 of the image.
      BOOST_TEST(std::abs(got[0] - want[0]) < 1e-9 * spec.width);
      BOOST_TEST(std::abs(got[1] - want[1]) < 1e-9 * spec.height);
    }
    // Handedness: a point to the camera's right (r = f × up, right-handed scene) lands right of
    // the image centre, one above it above the centre (pixel y grows downwards).
    const shade::PixelCamera px(cam, 1);
    const V mid = parallel ? V(0.5, 0.5, 0.5) : V(0.5, 1, 0.25);
    const auto r = pov_pixel(pc, mid + 0.1 * px.r.normalized(), spec.width, spec.height);
    const auto c = pov_pixel(pc, mid, spec.width, spec.height);
    const auto up = pov_pixel(pc, mid + 0.1 * px.u.normalized(), spec.width, spec.height);
    BOOST_TEST(r[0] > c[0] + 1);
    BOOST_TEST(up[1] < c[1] - 1);
  }
}

BOOST_AUTO_TEST_CASE(torus_poly_in_pov_quartic_order) {
  // POV-Ray's quartic table (documentation of `quartic`, A1 … A35), the order poly uses.
  const char* table[35] = {"x4",   "x3y",  "x3z", "x3",  "x2y2", "x2yz", "x2y", "x2z2", "x2z",
                           "x2",   "xy3",  "xy2z", "xy2", "xyz2", "xyz",  "xy",  "xz3",  "xz2",
                           "xz",   "x",    "y4",  "y3z", "y3",  "y2z2", "y2z", "y2",  "yz3",
                           "yz2",  "yz",   "y",   "z4",  "z3",  "z2",  "z",    ""};
  auto exps = [](const std::string& s) {
    std::array<int, 3> e{0, 0, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int v = s[i] - 'x';
      e[static_cast<std::size_t>(v)] += (i + 1 < s.size() && std::isdigit(s[i + 1])) ? s[++i] - '0' : 1;
    }
    return e;
  };
  const auto order = pov_poly_order(4);
  BOOST_REQUIRE_EQUAL(order.size(), 35u);
  for (int a = 0; a < 35; ++a) BOOST_TEST((order[static_cast<std::size_t>(a)] == exps(table[a])), "A" << a + 1);

  // Torus centre c, unit axis a, radii R > r: Q = (|q|² + R² − r²)² − 4R²(|q|² − (q·a)²), q = p − c,
  // expanded here into terms by polynomial products (exponent triple → coefficient).
  using P = std::map<std::array<int, 3>, double>;
  auto mul = [](const P& f, const P& g) {
    P h;
    for (const auto& [e, c] : f)
      for (const auto& [e2, c2] : g) h[{e[0] + e2[0], e[1] + e2[1], e[2] + e2[2]}] += c * c2;
    return h;
  };
  auto add = [](P f, const P& g, double s) {
    for (const auto& [e, c] : g) f[e] += s * c;
    return f;
  };
  const V c(0.75, -1.25, 2), a = V(1, 2, 2) / 3;
  const double R = 2, r = 0.5;
  auto mono = [](int i, int j, int k, double v) {
    P f;
    f[{i, j, k}] = v;
    return f;
  };
  const P q[3] = {add(mono(1, 0, 0, 1), mono(0, 0, 0, -c.x()), 1), add(mono(0, 1, 0, 1), mono(0, 0, 0, -c.y()), 1),
                  add(mono(0, 0, 1, 1), mono(0, 0, 0, -c.z()), 1)};
  P q2, qa;
  for (int i = 0; i < 3; ++i) {
    q2 = add(q2, mul(q[i], q[i]), 1);
    qa = add(qa, q[i], a[i]);
  }
  const P s = add(q2, mono(0, 0, 0, R * R - r * r), 1);
  const P Q = add(mul(s, s), add(q2, mul(qa, qa), -1), -4 * R * R);

  Scene scene;
  AlgebraicSurface torus;
  torus.name = "torus";
  torus.kind = "torus";
  for (const auto& [e, k] : Q) torus.terms.push_back({e[0], e[1], e[2], k});
  scene.surfaces.push_back(torus);
  const std::string text = exported(scene);
  const std::smatch m = require_match(text, R"(poly \{ 4, <([^>]*)> sturm)");
  std::vector<double> A;
  {
    std::stringstream list(m[1].str());
    for (std::string item; std::getline(list, item, ',');) A.push_back(std::stod(item));
  }
  BOOST_REQUIRE_EQUAL(A.size(), 35u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n = 0; n < 200; ++n) {
    const V p = c + V(u(rng), u(rng), u(rng));
    double pov = 0, scale = 0;
    for (int k = 0; k < 35; ++k) {
      const auto e = exps(table[k]);
      const double t = A[static_cast<std::size_t>(k)] * std::pow(p.x(), e[0]) * std::pow(p.y(), e[1]) * std::pow(p.z(), e[2]);
      pov += t;
      scale += std::abs(t);
    }
    const V qq = p - c;
    const double w = qq.squaredNorm() + R * R - r * r;
    const double want = w * w - 4 * R * R * (qq.squaredNorm() - std::pow(qq.dot(a), 2));
    // 35 terms of magnitude ≤ scale, each within a few ulp (coefficients written with 17 digits):
    // the sum is within ~100 ulp of scale.
    BOOST_TEST(std::abs(pov - want) <= 1e-13 * scale, "at point " << n << ": " << pov << " vs " << want);
  }
}

BOOST_AUTO_TEST_CASE(point_light_fade_and_sphere_preset) {
  Scene scene;
  add_mesh(scene, test::ground(-5, -5, 5, 5));
  scene.d0 = 1.5;
  scene.lights.push_back(point_light({1, 2, 3}, 10, "lamp"));
  AlgebraicSurface ball;
  ball.kind = "sphere";
  // |p − (1, 2, 3)|² − 2² = x² + y² + z² − 2x − 4y − 6z + 10
  ball.terms = {{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {1, 0, 0, -2}, {0, 1, 0, -4}, {0, 0, 1, -6}, {0, 0, 0, 10}};
  ball.material.mirror = 0.5;
  ball.material.kp = 0.25;
  ball.material.refractive_index = 1.5;
  scene.surfaces.push_back(ball);
  const std::string text = exported(scene);
  const std::smatch m =
      require_match(text, R"(light_source \{ <[^>]*>, rgb <([^,]+),[^>]*> fade_distance (\S+) fade_power (\d))");
  const double colour = std::stod(m[1]), f = std::stod(m[2]);
  const int p = std::stoi(m[3]);
  BOOST_TEST(p == 1);
  for (double d : {0.0, 0.5, 1.5, 7.0, 100.0}) {
    const double pov = colour * 2 / (1 + std::pow(d / f, p));  // POV-Ray's fade
    BOOST_TEST(std::abs(pov - 10 / (d + 1.5)) <= 1e-14 * 10, "d = " << d);
  }
  BOOST_TEST(text.find("sphere { <1, 2, 3>, 2") != std::string::npos);
  // Reflection (1 − kp)·μ = 0.375 … (1 − kp)·μ + kp = 0.625 with Fresnel; interior ior 1.5.
  BOOST_TEST(text.find("reflection { 0.375, 0.625 fresnel on }") != std::string::npos);
  BOOST_TEST(text.find("interior { ior 1.5 }") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(planar_checker_as_pov_checker) {
  // POV's checker at the inverse of the written transform (scale S, then translate t: the pattern
  // is evaluated at (p − t)/S) picks colour 2 exactly where shade::checker's weight is 1.
  Scene scene;
  Material floor;
  TextureSpec t;
  t.source = "checker";
  t.mapping = "planar";
  t.scale = {0.5, 2};
  t.offset = {0.25, -0.75};
  floor.textures.push_back(t);
  add_mesh(scene, test::ground(-5, -5, 5, 5), floor);
  const std::string text = exported(scene);
  const std::smatch m =
      require_match(text, R"(checker rgbt <([^,]+),[^>]*>, rgbt <([^,]+),[^>]*> scale <([^>]*)> translate <([^>]*)>)");
  // Colour 1 = C·color_a (where the weight is 0), colour 2 = C·color_b (red channels).
  BOOST_TEST(std::stod(m[1]) == floor.color[0] * t.color_a[0]);
  BOOST_TEST(std::stod(m[2]) == floor.color[0] * t.color_b[0]);
  V S, T;
  {
    std::stringstream a(m[3].str()), b(m[4].str());
    std::string item;
    for (int k = 0; k < 3; ++k) {
      std::getline(a, item, ',');
      S[k] = std::stod(item);
      std::getline(b, item, ',');
      T[k] = std::stod(item);
    }
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int n = 0; n < 500; ++n) {
    const V p(u(rng), u(rng), n % 2 ? 0.0 : -1e-9);  // on the floor, and a hair below it
    const V q = (p - T).cwiseQuotient(S);
    const long long parity =
        static_cast<long long>(std::floor(q.x()) + std::floor(q.y()) + std::floor(q.z())) & 1;
    const double w = shade::checker(t.scale[0] * p.x() + t.offset[0], t.scale[1] * p.y() + t.offset[1]);
    BOOST_TEST(static_cast<double>(parity) == w, "at (" << p.x() << ", " << p.y() << ")");
  }
}

BOOST_AUTO_TEST_CASE(povray_puts_the_box_where_the_camera_says) {
  if (!have_povray()) {
    BOOST_TEST_MESSAGE("povray not on PATH: the handedness render is skipped");
    return;
  }
  // A red box right of the view centre, seen from the south (−y) with z up: a mirrored export
  // would put it in the left half, where the black box is.
  Scene scene;
  Material red;
  red.color = {1, 0, 0};
  red.kt = 1;
  red.kr = 0;
  add_mesh(scene, test::box(1.5, -0.5, -0.5, 2.5, 0.5, 0.5, "red"), red);
  // A black box as far left, so that the parallel camera (centred on the scene) has the red box
  // right of its centre too.
  Material black;
  black.kt = black.kr = 0;
  add_mesh(scene, test::box(-2.5, -0.5, -0.5, -1.5, 0.5, 0.5, "black"), black);
  for (const bool parallel : {false, true}) {
    CameraSpec spec;
    spec.eye = {0, -10, 0};
    spec.target = {0, 0, 0};
    spec.up = {0, 0, 1};
    spec.fov_deg = 40;
    if (parallel) {  // POV's orthographic camera, its location moved back behind the scene
      spec.type = CameraSpec::Type::Parallel;
      spec.direction = {0, 1, 0};
      spec.ortho_height = 6;
    }
    spec.width = 64;
    spec.height = 48;
    const Camera cam = make_camera(spec, &scene);
    test::TempDir dir("povray-hand");
    TraceOptions opt;
    opt.background = {0, 0, 0};
    const io::LoadedImage img = run_povray(temp_pov(dir, scene, cam, opt), "");
    BOOST_REQUIRE_EQUAL(img.width, 64);
    const auto at = cam.to_pixel(cam.image(Point3(2, -0.5, 0)));  // the front face's centre
    const int x = static_cast<int>(at[0]), y = static_cast<int>(at[1]);
    BOOST_TEST_CONTEXT((parallel ? "parallel" : "perspective")) {
      BOOST_TEST(x > 32);
      BOOST_TEST(img.at(x, y, 0) > 0.9f);
      BOOST_TEST(img.at(x, y, 1) < 0.1f);
      BOOST_TEST(img.at(64 - 1 - x, y, 0) < 0.1f);  // the mirrored pixel is the black box
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
