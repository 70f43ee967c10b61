// Textures (shade/texture.h) and PNG input (io/png.h): suite shade_texture.
//
// Every expected value is derived by hand in the test: texel values of small images written
// here (or of data/textures/, made by scripts/make_textures.py from formulas), box filters of
// mip levels, the reference output of Perlin's improved noise, affine UV maps, the mappings'
// formulas at chosen points, and Blinn's bumped normal of a linear ramp.
// Tolerances: == where the arithmetic is exact (texel centres of power-of-two images, box
// filters of dyadic values, lattice points); otherwise a few float ulps (texels are floats,
// 6e-8 relative) or double rounding (1e-12), as noted at each check.
#include "support.h"

#include "sciagraph/io/png.h"
#include "sciagraph/shade/texture.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::shade;

namespace {

const std::string kTextures = std::string(SCIAGRAPH_DATA_DIR) + "/textures/";

// A one-level grey (channels = 1) or RGB image from texel values, rows top to bottom.
TextureImage image(int w, int h, std::vector<float> texels, int channels = 1) {
  TextureImage t;
  t.channels = channels;
  t.levels.push_back({w, h, std::move(texels)});
  return t;
}

float lookup(const TextureImage& t, int level, double u, double v) {
  float out[3];
  t.bilinear(level, u, v, out);
  return out[0];
}

double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// An 8-bit RGB image whose every texel is grey `value(x, y)`.
Image grey_image(int w, int h, int (*value)(int, int)) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.rgb[(static_cast<std::size_t>(y) * w + x) * 3 + c] = static_cast<std::uint8_t>(value(x, y));
  return img;
}

// The ground quad [0,10]² at z = 0 with the given textures on its mesh material.
Scene textured_ground(std::vector<TextureSpec> textures) {
  Scene scene;
  Material m;
  m.name = "textured";
  m.textures = std::move(textures);
  add_mesh(scene, test::ground(0, 0, 10, 10), m);
  return scene;
}

TextureSpec spec(const std::string& target, const std::string& source, const std::string& mapping) {
  TextureSpec t;
  t.target = target;
  t.source = source;
  t.mapping = mapping;
  t.where = "materials.textured.textures[0]";
  return t;
}

TextureQuery at_point(const Vec3& p, const Vec3& n = Vec3(0, 0, 1)) {
  TextureQuery q;
  q.p = p;
  q.n = n;
  return q;
}

SurfacePoint white() {
  SurfacePoint s;
  s.color = Rgb(1, 1, 1);
  s.kr = s.kz = s.kp = 1;
  return s;
}

std::string error_of(const Scene& scene) {
  try {
    Textures t(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A face of an open polygon mesh with per-corner UVs.
Face face_with_uv(const std::vector<Vec3d>& pts, const std::vector<std::array<double, 2>>& uv) {
  Scene scene;
  RawMesh raw = test::polygons({pts});
  raw.face_uv = {uv};
  add_mesh(scene, raw);
  BOOST_REQUIRE_EQUAL(scene.faces.size(), 1u);
  return scene.faces[0];
}

}  // namespace

BOOST_AUTO_TEST_SUITE(shade_texture)

// --- io::read_png ---------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(read_png_round_trip_8_bit) {
  test::TempDir tmp("sciagraph_texture_");
  Image img;
  img.width = 5;
  img.height = 3;
  for (int k = 0; k < 5 * 3 * 3; ++k) img.rgb.push_back(static_cast<std::uint8_t>((k * 37 + 11) % 256));
  io::write_png(tmp.file("a.png"), img);
  const io::LoadedImage r = io::read_png(tmp.file("a.png"));
  BOOST_TEST(r.width == 5);
  BOOST_TEST(r.height == 3);
  BOOST_TEST(r.channels == 3);
  BOOST_TEST(r.bit_depth == 8);
  BOOST_TEST(!r.linear);
  BOOST_REQUIRE_EQUAL(r.values.size(), img.rgb.size());
  for (std::size_t k = 0; k < img.rgb.size(); ++k) BOOST_TEST(r.values[k] == img.rgb[k] / 255.0f);
  BOOST_TEST(r.at(4, 2, 1) == img.rgb[(2 * 5 + 4) * 3 + 1] / 255.0f);
}

BOOST_AUTO_TEST_CASE(read_png_bundled_16_bit_and_pattern) {
  // scripts/make_textures.py: test_ramp16 texel (x, y) = 1024 x + 8 y (16-bit grey, untagged:
  // libpng reads it as linear, the stored values come back exactly).
  const io::LoadedImage ramp = io::read_png(kTextures + "test_ramp16.png");
  BOOST_TEST(ramp.width == 64);
  BOOST_TEST(ramp.height == 8);
  BOOST_TEST(ramp.channels == 1);
  BOOST_TEST(ramp.bit_depth == 16);
  BOOST_TEST(ramp.linear);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 64; x += 7) BOOST_TEST(ramp.at(x, y, 0) == (1024 * x + 8 * y) / 65535.0f);
  // test_pattern texel (x, y) = (4x, 4y, 255 on odd squares of an 8-texel checker), 8-bit RGB.
  const io::LoadedImage pat = io::read_png(kTextures + "test_pattern.png");
  BOOST_TEST(pat.channels == 3);
  BOOST_TEST(pat.at(10, 20, 0) == 40 / 255.0f);
  BOOST_TEST(pat.at(10, 20, 1) == 80 / 255.0f);
  BOOST_TEST(pat.at(10, 20, 2) == 1.0f);  // 10/8 + 20/8 = 1 + 2: odd
  BOOST_TEST(pat.at(17, 20, 2) == 0.0f);  // 2 + 2: even
}

BOOST_AUTO_TEST_CASE(read_png_missing_or_corrupt_names_the_file) {
  test::TempDir tmp("sciagraph_texture_");
  const std::string missing = tmp.file("nothing_here.png");
  try {
    io::read_png(missing);
    BOOST_ERROR("no error for a missing file");
  } catch (const InputError& e) {
    BOOST_TEST(e.file() == missing);
    BOOST_TEST(std::string(e.what()).find(missing + ": cannot read PNG") == 0u);
  }
  const std::string bad = tmp.file("bad.png");
  std::ofstream(bad) << "not a PNG at all";
  BOOST_CHECK_THROW(io::read_png(bad), InputError);
}

// --- filtering --------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(bilinear_exact_at_texel_centres_and_midpoints) {
  // 4 × 2 texels, values 1..8 (row 0 on top: v = 1 − (j + 1/2)/2).
  const TextureImage t = image(4, 2, {1, 2, 3, 4, 5, 6, 7, 8});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) BOOST_TEST(lookup(t, 0, (i + 0.5) / 4, 1 - (j + 0.5) / 2) == float(1 + i + 4 * j));
  // Half way between texels (1, 0) and (2, 0): their mean; the centre of four: the mean of four.
  BOOST_TEST(lookup(t, 0, 2.0 / 4, 0.75) == 2.5f);
  BOOST_TEST(lookup(t, 0, 2.0 / 4, 0.5) == (2 + 3 + 6 + 7) / 4.0f);
  // A quarter of the way: 3/4·t(0) + 1/4·t(1).
  BOOST_TEST(lookup(t, 0, 0.75 / 4, 0.75) == 1.25f);
  // A non-power-of-two width: centres within a float rounding of the texel.
  const TextureImage odd = image(3, 1, {0.25f, 0.5f, 0.75f});
  for (int i = 0; i < 3; ++i) BOOST_TEST(std::abs(lookup(odd, 0, (i + 0.5) / 3, 0.5) - 0.25f * (i + 1)) <= 1e-7f);
}

BOOST_AUTO_TEST_CASE(bilinear_wraps) {
  const TextureImage t = image(4, 2, {1, 2, 3, 4, 5, 6, 7, 8});
  for (double du : {1.0, -3.0, 17.0})
    for (double dv : {0.0, 2.0, -1.0}) BOOST_TEST(lookup(t, 0, 1.5 / 4 + du, 0.75 + dv) == 2.0f);
  // u = 0 lies half way between the last and the first column; v = 0 between the last and first row.
  BOOST_TEST(lookup(t, 0, 0.0, 0.75) == 2.5f);            // (4 + 1)/2
  BOOST_TEST(lookup(t, 0, 0.5 / 4, 0.0) == 3.0f);         // (5 + 1)/2
  BOOST_TEST(lookup(t, 0, 0.0, 1.0) == (4 + 1 + 8 + 5) / 4.0f);
}

BOOST_AUTO_TEST_CASE(mip_levels_are_box_filters) {
  TextureImage t = image(4, 4, {0, 1, 2, 3,  //
                                4, 5, 6, 7,  //
                                8, 9, 10, 11,  //
                                12, 13, 14, 15});
  build_mipmaps(t);
  BOOST_REQUIRE_EQUAL(t.levels.size(), 3u);
  BOOST_TEST(t.levels[1].width == 2);
  BOOST_TEST(t.levels[1].height == 2);
  // (0+1+4+5)/4, (2+3+6+7)/4, (8+9+12+13)/4, (10+11+14+15)/4
  BOOST_TEST(t.levels[1].texels == std::vector<float>({2.5f, 4.5f, 10.5f, 12.5f}), boost::test_tools::per_element());
  BOOST_TEST(t.levels[2].texels == std::vector<float>({7.5f}), boost::test_tools::per_element());
  // Odd sizes round up and wrap: 3 × 1 → 2 × 1: (a + b)/2 (rows repeat), (c + a)/2; then 1 × 1.
  TextureImage o = image(3, 1, {1, 2, 4});
  build_mipmaps(o);
  BOOST_REQUIRE_EQUAL(o.levels.size(), 3u);
  BOOST_TEST(o.levels[1].texels == std::vector<float>({1.5f, 2.5f}), boost::test_tools::per_element());
  BOOST_TEST(o.levels[2].texels == std::vector<float>({2.0f}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(footprint_selects_the_level) {
  // An 8 × 8 checker of single texels 0 / 1: level 1 and above are all 1/2.
  std::vector<float> v;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) v.push_back(float((i + j) % 2));
  TextureImage t = image(8, 8, v);
  build_mipmaps(t);
  float out[1];
  const double u = 3.5 / 8, vv = 1 - 0.5 / 8;  // texel (3, 0): 1
  for (double fp : {0.0, 0.5, 1.0}) {
    t.sample(u, vv, fp, out);
    BOOST_TEST(out[0] == 1.0f);  // level 0, exactly the texel
  }
  for (double fp : {2.0, 4.0, 8.0, 100.0}) {
    t.sample(u, vv, fp, out);
    BOOST_TEST(out[0] == 0.5f);  // the checker's mean
  }
  // Between levels 0 and 1: λ = log2(1.5), 1 + λ·(0.5 − 1).
  t.sample(u, vv, 1.5, out);
  BOOST_TEST(std::abs(out[0] - (1 - 0.5 * std::log2(1.5))) <= 1e-7);
}

// --- noise ------------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(perlin_noise_reference_lattice_range_continuity) {
  // The reference output of Perlin's ImprovedNoise.java: noise(3.14, 42, 7) = 0.13691995878400012
  // (the same arithmetic in the same order: equal to the last bit; 1e-15 leaves room for fma).
  BOOST_TEST(std::abs(perlin_noise(3.14, 42, 7) - 0.13691995878400012) <= 1e-15);
  BOOST_TEST(perlin_noise(0.5, 0.5, 0.5) == -0.25);  // hand-evaluated: the 8 corners' terms, fade(1/2) = 1/2
  for (int x : {-3, 0, 1, 7, 300})
    for (int y : {-1, 0, 5})
      for (int z : {0, 2, -256}) BOOST_TEST(perlin_noise(x, y, z) == 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-50, 50);
  double lo = 0, hi = 0;
  for (int k = 0; k < 20000; ++k) {
    const double x = d(rng), y = d(rng), z = d(rng);
    const double n = perlin_noise(x, y, z);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    BOOST_TEST(n == perlin_noise(x, y, z));  // deterministic
    // Continuity: |∇noise| is bounded (each corner term by |grad|·|d| ≤ √2·√3, with the fade's
    // slope 15/8): a step of 1e-7 changes it by at most 1e-7·(a bound of 20).
    BOOST_TEST(std::abs(perlin_noise(x + 1e-7, y, z - 1e-7) - n) <= 2e-6);
  }
  BOOST_TEST(lo >= -1.0);
  BOOST_TEST(hi <= 1.0);
  BOOST_TEST(hi - lo > 1.2);  // not a degenerate constant
  // Continuous across lattice planes (C² fade): both sides of x = 2 agree.
  BOOST_TEST(std::abs(perlin_noise(2 - 1e-9, 0.3, 0.7) - perlin_noise(2 + 1e-9, 0.3, 0.7)) <= 1e-8);
  // turbulence: Σ |noise(2^k p)|/2^k
  const Vec3 p(0.3, 1.7, -2.2);
  BOOST_TEST(turbulence(p, 1) == std::abs(perlin_noise(0.3, 1.7, -2.2)));
  BOOST_TEST(turbulence(p, 2) == std::abs(perlin_noise(0.3, 1.7, -2.2)) + std::abs(perlin_noise(0.6, 3.4, -4.4)) / 2);
  BOOST_TEST(turbulence(Vec3(1, 2, 3), 6) == 0.0);
}

// --- face UVs ---------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(fit_face_uv_exact_for_affine_uvs) {
  // uv = (p·a + 0.25, p·b − 1) restricted to each face's plane (affine there).
  const Vec3 a(0.5, -0.25, 0.75), b(0.125, 1, -0.5);
  auto uv_of = [&](const Vec3d& p) {
    const Vec3 v(p[0], p[1], p[2]);
    return std::array<double, 2>{v.dot(a) + 0.25, v.dot(b) - 1};
  };
  const std::vector<std::vector<Vec3d>> faces = {
      {{0, 0, 0}, {2, 0, 1}, {0.5, 3, 2}},                // a tilted triangle
      {{0, 0, 0}, {4, 0, 0}, {3, 2, 1}, {1, 2, 1}},       // a tilted trapezoid
  };
  for (const auto& pts : faces) {
    std::vector<std::array<double, 2>> uv;
    for (const auto& p : pts) uv.push_back(uv_of(p));
    const Face f = face_with_uv(pts, uv);
    const FaceUv m = fit_face_uv(f);
    BOOST_REQUIRE(m.valid);
    Vec3 c = Vec3::Zero();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec3 p(pts[k][0], pts[k][1], pts[k][2]);
      c += p / double(pts.size());
      BOOST_TEST(std::abs(m.at(p).x() - uv[k][0]) <= 1e-12);
      BOOST_TEST(std::abs(m.at(p).y() - uv[k][1]) <= 1e-12);
    }
    const Eigen::Vector2d mid = m.at(c);
    BOOST_TEST(std::abs(mid.x() - (c.dot(a) + 0.25)) <= 1e-12);  // an interior point too
    BOOST_TEST(std::abs(mid.y() - (c.dot(b) - 1)) <= 1e-12);
    // Tangents: a step along ∂p/∂u moves (u, v) by (1, 0), along ∂p/∂v by (0, 1), in the plane.
    const Eigen::Vector2d su = m.at(c + m.dpdu) - mid, sv = m.at(c + m.dpdv) - mid;
    BOOST_TEST(std::abs(su.x() - 1) <= 1e-12);
    BOOST_TEST(std::abs(su.y()) <= 1e-12);
    BOOST_TEST(std::abs(sv.x()) <= 1e-12);
    BOOST_TEST(std::abs(sv.y() - 1) <= 1e-12);
    const Vec3 n(to_double(f.normal.x()), to_double(f.normal.y()), to_double(f.normal.z()));
    BOOST_TEST(std::abs(m.dpdu.dot(n.normalized())) <= 1e-12);
    BOOST_TEST(std::abs(m.dpdv.dot(n.normalized())) <= 1e-12);
    BOOST_TEST((m.A * n.normalized()).norm() <= 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(fit_face_uv_invalid_without_or_with_degenerate_uvs) {
  const std::vector<Vec3d> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  BOOST_TEST(!fit_face_uv(face_with_uv(tri, {})).valid);
  BOOST_TEST(!fit_face_uv(face_with_uv(tri, {{{0, 0}}, {{1, 1}}, {{2, 2}}})).valid);  // on a line
  BOOST_TEST(!fit_face_uv(face_with_uv(tri, {{{3, 3}}, {{3, 3}}, {{3, 3}}})).valid);  // one point
  BOOST_TEST(fit_face_uv(face_with_uv(tri, {{{0, 0}}, {{1, 0}}, {{0, 1}}})).valid);
}

// --- mappings ---------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(mappings_at_known_points) {
  TextureSpec t;
  auto uv = [&](Mapping m, const Vec3& p, const Vec3& n = Vec3(0, 0, 1)) { return map_uv(m, t, at_point(p, n)).uv; };
  // planar: (x, y), then scale and offset
  BOOST_TEST(uv(Mapping::Planar, {1.5, 2.5, 7}) == Eigen::Vector2d(1.5, 2.5));
  t.scale = {2, 3};
  t.offset = {0.25, 0.5};
  BOOST_TEST(uv(Mapping::Planar, {1.5, 2.5, 7}) == Eigen::Vector2d(3.25, 8.0));
  t = TextureSpec();
  // box: the axes other than the normal's dominant one
  BOOST_TEST(uv(Mapping::Box, {1, 2, 3}, {0.1, -0.9, 0.2}) == Eigen::Vector2d(1, 3));
  BOOST_TEST(uv(Mapping::Box, {1, 2, 3}, {-0.8, 0.1, 0.1}) == Eigen::Vector2d(2, 3));
  BOOST_TEST(uv(Mapping::Box, {1, 2, 3}, {0, 0, -1}) == Eigen::Vector2d(1, 2));
  BOOST_TEST(uv(Mapping::Uv, {1, 2, 3}, {0.1, -0.9, 0.2}) == Eigen::Vector2d(1, 3));  // no UVs: box
  // cylindrical around (1, 1, 0): (φ/2π, d_z)
  t.axis_origin = {1, 1, 0};
  auto close = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() <= 1e-15; };
  BOOST_TEST(close(uv(Mapping::Cylindrical, {1, 2, 5}), {0.25, 5}));
  BOOST_TEST(close(uv(Mapping::Cylindrical, {0, 1, -2}), {0.5, -2}));
  BOOST_TEST(close(uv(Mapping::Cylindrical, {1, 0, 0}), {0.75, 0}));
  BOOST_TEST(close(uv(Mapping::Cylindrical, {3, 1, 1}), {0, 1}));
  // spherical around 0: (φ/2π, 1/2 + asin(d_z/|d|)/π)
  t.axis_origin = {0, 0, 0};
  BOOST_TEST(close(uv(Mapping::Spherical, {0, 0, 3}), {0, 1}));
  BOOST_TEST(close(uv(Mapping::Spherical, {2, 0, 0}), {0, 0.5}));
  BOOST_TEST(close(uv(Mapping::Spherical, {0, -1, 1}), {0.75, 0.75}));
  BOOST_TEST(close(uv(Mapping::Spherical, {-1, 0, -std::sqrt(3.0)}), {0.5, 0.5 - 1.0 / 3}));
  // The Jacobians against central differences (an independent evaluation), off the seams.
  for (Mapping m : {Mapping::Cylindrical, Mapping::Spherical, Mapping::Planar}) {
    t.scale = {2, 0.5};
    const Vec3 p(0.7, 1.3, 0.4);
    const MappedUv r = map_uv(m, t, at_point(p));
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      const Eigen::Vector2d fd = (map_uv(m, t, at_point(p + h * Vec3::Unit(k))).uv - map_uv(m, t, at_point(p - h * Vec3::Unit(k))).uv) / (2 * h);
      BOOST_TEST((fd - r.J.col(k)).norm() <= 1e-8);  // h² truncation and rounding/h
    }
  }
  BOOST_CHECK_THROW(parse_mapping("cubic"), InputError);
  BOOST_TEST(static_cast<int>(parse_mapping("spherical")) == static_cast<int>(Mapping::Spherical));
}

BOOST_AUTO_TEST_CASE(uv_mapping_uses_the_fitted_face_map) {
  // u = y, v = 2x on the unit square (a mirrored map): the point (0.25, 0.5) is at (0.5, 0.5).
  const Face f = face_with_uv({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{{0, 0}}, {{0, 2}}, {{1, 2}}, {{1, 0}}});
  const FaceUv m = fit_face_uv(f);
  BOOST_REQUIRE(m.valid);
  TextureQuery q = at_point({0.25, 0.5, 0});
  q.face = &f;
  q.uv = &m;
  const MappedUv r = map_uv(Mapping::Uv, TextureSpec(), q);
  BOOST_TEST((r.uv - Eigen::Vector2d(0.5, 0.5)).norm() <= 1e-12);
  BOOST_TEST((r.J.row(0) - Eigen::RowVector3d(0, 1, 0)).norm() <= 1e-12);
  BOOST_TEST((r.J.row(1) - Eigen::RowVector3d(2, 0, 0)).norm() <= 1e-12);
}

// --- procedural textures ----------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(checker_and_bricks_at_known_points) {
  BOOST_TEST(checker(0.5, 0.5) == 0.0);
  BOOST_TEST(checker(1.5, 0.5) == 1.0);
  BOOST_TEST(checker(-0.5, 0.5) == 1.0);
  BOOST_TEST(checker(-0.5, -0.5) == 0.0);
  BOOST_TEST(checker(2.25, 3.75) == 1.0);
  // Box-filtered over whole periods: the mean 1/2; over a quarter cell inside one square: point.
  BOOST_TEST(std::abs(checker(0.3, 0.7, 2, 2) - 0.5) <= 1e-12);  // rounding of the integrals' ends
  BOOST_TEST(std::abs(checker(0.3, 0.7, 10, 4) - 0.5) <= 1e-12);
  BOOST_TEST(checker(0.5, 0.5, 0.25, 0.25) == 0.0);
  // Half a cell across the edge u = 1, inside one v square: the mean of 0 and 1.
  BOOST_TEST(checker(1.0, 0.5, 0.5, 0.25) == 0.5);
  // Bricks (1 × 1/2 cells, odd rows shifted by 1/2, mortar 1/16 wide on the borders).
  BOOST_TEST(bricks(0.5, 0.25) == 0.0);             // centre of brick (0, 0)
  BOOST_TEST(bricks(0.0, 0.25) == 1.0);             // vertical joint of row 0
  BOOST_TEST(bricks(0.0, 0.75) == 0.0);             // row 1 is shifted: the centre of a brick
  BOOST_TEST(bricks(0.5, 0.75) == 1.0);             // its joint
  BOOST_TEST(bricks(0.3, 0.5) == 1.0);              // the bed joint between rows
  BOOST_TEST(bricks(0.3, 0.5 + kMortar / 2 + 1e-3) == 0.0);
  BOOST_TEST(bricks(0.3, 0.5 - kMortar / 2 + 1e-3) == 1.0);
  BOOST_TEST(bricks_height(0.5, 0.25) == 1.0);
  BOOST_TEST(bricks_height(0.0, 0.25) == 0.0);
  BOOST_TEST(std::abs(bricks_height(0.5, 0.75 * kMortar) - 0.5) <= 1e-12);  // half way up the bevel
  // Solid textures at lattice points (noise 0): wood's ring centre at radius 2, marble's sin 0.
  BOOST_TEST(std::abs(wood(Vec3(2, 0, 0))) <= 1e-15);
  BOOST_TEST(std::abs(wood(Vec3(0, 0, 5))) <= 1e-15);
  BOOST_TEST(marble(Vec3(0, 0, 0)) == 0.5);
  BOOST_TEST(std::abs(marble(Vec3(3, 1, 2)) - 0.5) <= 1e-15);
  BOOST_TEST(noise_pattern(Vec3(1, 2, 3)) == 0.5);
}

// --- Textures ---------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(textures_apply_procedural_colour) {
  TextureSpec t = spec("color", "checker", "planar");
  t.color_a = {1, 0, 0};
  t.color_b = {0, 0, 1};
  const Scene scene = textured_ground({t});
  const Textures tex(scene);
  BOOST_TEST(tex.images() == 0);
  const Material& mat = scene.meshes[0].material;
  BOOST_TEST(Textures::any(mat));
  SurfacePoint s = white();
  s.color = Rgb(0.5, 0.5, 0.5);
  tex.apply(mat, at_point({0.5, 0.5, 0}), s);
  BOOST_TEST((s.color == Rgb(0.5, 0, 0)).all());
  s = white();
  tex.apply(mat, at_point({1.5, 0.5, 0}), s);
  BOOST_TEST((s.color == Rgb(0, 0, 1)).all());
  BOOST_TEST(s.kr == 1.0);  // only the colour
  // A copy of the material (not the scene's address) resolves the same way.
  const Material copy = mat;
  s = white();
  tex.apply(copy, at_point({1.5, 0.5, 0}), s);
  BOOST_TEST((s.color == Rgb(0, 0, 1)).all());
  // A pixel footprint of 2 × 2 cells: the filtered checker gives the mean colour.
  TextureQuery q = at_point({0.5, 0.5, 0});
  q.dpdx = Vec3(2, 0, 0);
  q.dpdy = Vec3(0, 2, 0);
  s = white();
  tex.apply(mat, q, s);
  BOOST_TEST((s.color == Rgb(0.5, 0, 0.5)).all());
}

BOOST_AUTO_TEST_CASE(textures_image_colour_decoded_coefficients_as_is) {
  // test_pattern.png texel (10, 20) = (40, 80, 255)/255 at u = 10.5/64, v = 1 − 20.5/64.
  const std::string file = kTextures + "test_pattern.png";
  TextureSpec c = spec("color", file, "planar");
  TextureSpec kr = spec("kr", file, "planar");
  const Scene scene = textured_ground({c, kr});
  const Textures tex(scene);
  BOOST_TEST(tex.images() == 2);  // one file, read once, kept decoded and as is
  BOOST_TEST(tex.texels() == 2 * (64 * 64 + 32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1));
  SurfacePoint s = white();
  tex.apply(scene.meshes[0].material, at_point({10.5 / 64, 1 - 20.5 / 64, 0}), s);
  // Float texels: a few ulps of 1 (6e-8 each).
  BOOST_TEST(std::abs(s.color[0] - srgb_decode(40 / 255.0)) <= 1e-6);
  BOOST_TEST(std::abs(s.color[1] - srgb_decode(80 / 255.0)) <= 1e-6);
  BOOST_TEST(std::abs(s.color[2] - 1.0) <= 1e-6);
  BOOST_TEST(std::abs(s.kr - (0.2126 * 40 / 255 + 0.7152 * 80 / 255 + 0.0722)) <= 1e-6);
  BOOST_TEST(s.kz == 1.0);
  BOOST_TEST(s.kp == 1.0);
}

BOOST_AUTO_TEST_CASE(bump_tilts_the_normal_by_the_ramp) {
  // A 64 × 4 grey ramp, texel x = 4x/255: on the interior h(u) = (64u − 1/2)·4/255, so
  // dh/du = 256/255 and with strength 1/2, H_u = 128/255, H_v = 0. Planar mapping on z = 0
  // (u = x): Blinn's n' = (−H_u, 0, 1)/√(1 + H_u²).
  test::TempDir tmp("sciagraph_texture_");
  io::write_png(tmp.file("ramp.png"), grey_image(64, 4, [](int x, int) { return 4 * x; }));
  io::write_png(tmp.file("flat.png"), grey_image(8, 8, [](int, int) { return 200; }));
  TextureSpec b = spec("bump", tmp.file("ramp.png"), "planar");
  b.strength = 0.5;
  const Scene scene = textured_ground({b});
  const Textures tex(scene);
  const double g = 128.0 / 255;
  for (double x : {0.3, 0.5, 0.61}) {
    SurfacePoint s = white();
    tex.apply(scene.meshes[0].material, at_point({x, 0.4, 0}), s);
    // Texel floats (ulp 6e-8) differenced over 2 texels = 1/32 of u: ~4e-6 in H_u.
    BOOST_TEST(std::abs(s.n.x() + g / std::sqrt(1 + g * g)) <= 1e-5);
    BOOST_TEST(std::abs(s.n.y()) <= 1e-12);
    BOOST_TEST(std::abs(s.n.z() - 1 / std::sqrt(1 + g * g)) <= 1e-5);
    BOOST_TEST((s.color == Rgb(1, 1, 1)).all());  // a bump changes only the normal
  }
  // Through face UVs u = y, v = 2x the same ramp tilts along y instead.
  {
    Scene sc;
    Material m;
    TextureSpec bu = spec("bump", tmp.file("ramp.png"), "uv");
    bu.strength = 0.5;
    m.textures = {bu};
    RawMesh raw = test::ground(0, 0, 1, 1);
    raw.face_uv = {{{{0, 0}}, {{0, 2}}, {{1, 2}}, {{1, 0}}}};  // corners (0,0) (1,0) (1,1) (0,1)
    add_mesh(sc, raw, m);
    const Textures t2(sc);
    const FaceUv fu = fit_face_uv(sc.faces[0]);
    BOOST_REQUIRE(fu.valid);
    TextureQuery q = at_point({0.3, 0.45, 0});
    q.face = &sc.faces[0];
    q.uv = &fu;
    SurfacePoint s = white();
    t2.apply(sc.meshes[0].material, q, s);
    BOOST_TEST(std::abs(s.n.x()) <= 1e-9);
    BOOST_TEST(std::abs(s.n.y() + g / std::sqrt(1 + g * g)) <= 1e-5);
  }
  // A constant height map leaves the normal as it was, exactly.
  TextureSpec f = spec("bump", tmp.file("flat.png"), "planar");
  const Scene flat = textured_ground({f});
  const Textures tf(flat);
  SurfacePoint s = white();
  const Vec3 n(0.6, 0, 0.8);
  tf.apply(flat.meshes[0].material, at_point({0.37, 0.81, 0}, n), s);
  BOOST_TEST((s.n == n));
}

BOOST_AUTO_TEST_CASE(textures_errors_name_the_texture) {
  TextureSpec t = spec("color", "checker", "cubic");
  std::string e = error_of(textured_ground({t}));
  BOOST_TEST(e.find("materials.textured.textures[0]") != std::string::npos, e);
  BOOST_TEST(e.find("unknown texture mapping 'cubic'") != std::string::npos, e);
  t = spec("shininess", "checker", "uv");
  e = error_of(textured_ground({t}));
  BOOST_TEST(e.find("materials.textured.textures[0]: unknown texture target 'shininess'") != std::string::npos, e);
  // A missing image, in a per-face material (Scene::materials): the file and the texture named.
  Scene scene = textured_ground({});
  Material m;
  m.name = "glass";
  TextureSpec missing = spec("kp", "/nonexistent/dir/frost.png", "uv");
  missing.where = "materials.glass.textures[1]";
  m.textures = {missing};
  scene.materials.push_back(m);
  e = error_of(scene);
  BOOST_TEST(e.find("/nonexistent/dir/frost.png: materials.glass.textures[1]: cannot read PNG") == 0u, e);
  // Without `where`, the material's name and the texture's index.
  missing.where.clear();
  scene.materials[0].textures = {TextureSpec(), missing};
  scene.materials[0].textures[0].source = "bricks";
  e = error_of(scene);
  BOOST_TEST(e.find("material glass texture 1") != std::string::npos, e);
}

BOOST_AUTO_TEST_SUITE_END()
