// The ray tracer (trace/tracer.h): the lecture's glass-slab figure (a ray leaves parallel to
// itself with the analytic lateral offset), total internal reflection at the critical angle,
// shadow rays through transparent faces (kp), the thin-sheet formula I = kp·Ib + (1 − kp)·I0,
// no acne under grazing light, the pruning bound, and agreement with the exact visible-face map on
// every pixel centre no boundary crosses (trace/crosscheck.h), for each acceleration structure.
//
// Plan scenes as in test_render.cpp: a parallel camera looking down −z over [0, 10]², 100 × 100
// pixels, pixel (i, j) centred at x = (i + ½)/10, y = 10 − (j + ½)/10.
#include "support.h"

#include "sciagraph/core/algebraic.h"
#include "sciagraph/io/scene_json.h"
#include "sciagraph/shade/lighting.h"
#include "sciagraph/trace/crosscheck.h"
#include "sciagraph/trace/tracer.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace sciagraph;
using trace::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

Material flat_material(double kt, double kr, Vec3d color = {1, 1, 1}) {
  Material m;
  m.kt = kt;
  m.kr = kr;
  m.kz = 0;
  m.color = color;
  return m;
}

Material glass(double kp, double r) {
  Material m = flat_material(0.1, 0.1);
  m.kp = kp;
  m.refractive_index = r;
  return m;
}

Camera plan_camera(const Scene& s, int w = 100, int h = 100) {
  CameraSpec c;
  c.type = CameraSpec::Type::Parallel;
  c.direction = {0, 0, -1};
  c.up = {0, 1, 0};
  c.ortho_height = 10;
  c.eye = {5, 5, 50};
  c.target = {5, 5, 0};
  c.width = w;
  c.height = h;
  return make_camera(c, &s);
}

std::vector<trace::AccelKind> kinds() {
  std::vector<trace::AccelKind> k{trace::AccelKind::Bvh, trace::AccelKind::Spheres, trace::AccelKind::None};
  if (trace::embree_available()) k.insert(k.begin(), trace::AccelKind::Embree);
  return k;
}

double pixel(const trace::TraceResult& r, int x, int y, int c = 0) {
  return r.image.rgb[(static_cast<std::size_t>(y) * r.image.width + x) * 3 + static_cast<std::size_t>(c)];
}

}  // namespace

BOOST_AUTO_TEST_SUITE(trace_tracer)

// The lecture's figure 8: a ray crosses a glass slab of thickness h and leaves parallel to itself,
// shifted sideways by h·sin(φ − η)/cos η, sin φ = r·sin η. Both refractions in doubles: the
// directions agree to a few ulps, the offset to 1e-12 relative (a handful of roundings).
BOOST_AUTO_TEST_CASE(glass_slab_lateral_offset) {
  const double h = 2, r = 1.5;
  Scene s;
  add_mesh(s, test::box(-50, -50, 0, 50, 50, h, "slab"), glass(1.0, r));
  for (double phi_deg : {0.0, 10.0, 30.0, 40.0, 60.0, 80.0}) {
    const double phi = phi_deg * kPi / 180;
    const Vec3 d(std::sin(phi), 0, -std::cos(phi));
    const Vec3 o(0, 0, 10);
    for (trace::AccelKind k : kinds()) {
      const auto path = trace::transmitted_path(s, o, d, 4, k);
      BOOST_TEST_CONTEXT("phi " << phi_deg << " accel " << trace::to_string(k)) {
        BOOST_REQUIRE_EQUAL(path.size(), 2u);  // top face in, bottom face out, then nothing
        BOOST_TEST(!path[0].tir);
        BOOST_TEST(!path[1].tir);
        BOOST_TEST(std::abs(path[0].p.z() - h) < 1e-12);
        BOOST_TEST(std::abs(path[1].p.z()) < 1e-12);
        // Leaves parallel to itself.
        BOOST_TEST((path[1].d_out - d).norm() < 1e-14);
        // Inside: Snell's law sin φ = r·sin η.
        const double eta = std::asin(std::sin(phi) / r);
        BOOST_TEST(std::abs(std::asin(std::hypot(path[0].d_out.x(), path[0].d_out.y())) - eta) < 1e-12);
        // Lateral offset of the exit point from the unrefracted line, perpendicular to d.
        const Vec3 straight = o + ((path[1].p.z() - o.z()) / d.z()) * d;
        const Vec3 off = path[1].p - straight;
        const double lateral = (off - off.dot(d) * d).norm();
        const double expected = h * std::sin(phi - eta) / std::cos(eta);
        BOOST_TEST(std::abs(lateral - expected) <= 1e-12 * std::max(1.0, expected));
      }
    }
  }
}

// A ray inside glass (r = 1.5) meets the face at incidence i: total internal reflection exactly when
// sin i > 1/r (critical angle 41.81°); refract() agrees with the path, and the reflected ray is the
// mirror image.
BOOST_AUTO_TEST_CASE(total_internal_reflection) {
  const double r = 1.5, crit = std::asin(1 / r) * 180 / kPi;
  BOOST_TEST(std::abs(crit - 41.8103148958) < 1e-9);
  Scene s;
  add_mesh(s, test::box(-50, -50, 0, 50, 50, 2, "slab"), glass(1.0, r));
  for (double i_deg : {30.0, 41.0, 41.8, 41.82, 45.0, 60.0}) {
    const double i = i_deg * kPi / 180;
    const Vec3 d(std::sin(i), 0, std::cos(i));  // upward, from inside, toward the top face z = 2
    const auto path = trace::transmitted_path(s, Vec3(0, 0, 1), d, 1);
    BOOST_REQUIRE_EQUAL(path.size(), 1u);
    BOOST_TEST_CONTEXT("incidence " << i_deg) {
      BOOST_TEST(path[0].tir == (i_deg > crit));
      Vec3 out;
      BOOST_TEST(trace::refract(d, Vec3(0, 0, -1), r, 1.0, out) == !(i_deg > crit));
      if (path[0].tir) BOOST_TEST((path[0].d_out - Vec3(d.x(), 0, -d.z())).norm() < 1e-15);
      else BOOST_TEST(std::abs(path[0].d_out.x() - r * std::sin(i)) < 1e-12);  // sin η = r sin i
    }
  }
}

// Thin sheets (r = 1) and shadow rays: a pane of kp over the ground square lets kp of the sun
// through (the ground under it gets kt·It·C + kp·kr·IZ·(n·l)·C), and seen from above a pixel of the
// pane is kp·Ib + (1 − kp)·I0 with Ib the ground's value there and I0 the pane's own shading.
BOOST_AUTO_TEST_CASE(thin_sheet_and_shadow_transmission) {
  const double kp = 0.4;
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10, 0), flat_material(0.2, 0.6));
  Material pane = flat_material(0.3, 0.5, {0.5, 0.5, 0.5});
  pane.kp = kp;
  pane.refractive_index = 1.0;
  add_mesh(s, test::ground(2, 2, 5, 5, 1), pane);  // over pixels x, y ∈ [2, 5]
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  trace::TraceOptions o;
  o.background = {0, 0, 0};
  for (trace::AccelKind k : kinds()) {
    o.accel = k;
    const auto res = trace::trace(s, plan_camera(s), o);
    const double ground_lit = 0.2 + 0.6, ground_half = 0.2 + kp * 0.6;
    const double pane_i0 = 0.5 * (0.3 + 0.5);
    BOOST_TEST_CONTEXT(trace::to_string(k)) {
      // Pixel (80, 20): x = 8.05, open ground. Pixel (35, 65): x = 3.55, y = 3.45, under the pane.
      BOOST_TEST(std::abs(pixel(res, 80, 20) - ground_lit) < 1e-6);
      BOOST_TEST(std::abs(pixel(res, 35, 65) - (kp * ground_half + (1 - kp) * pane_i0)) < 1e-6);
      BOOST_TEST(res.stats.shadow_rays > 0);
    }
  }
}

// No acne: a plane lit at grazing angles (altitude 0.5° to 5°, and a tilted plane) is lit at every
// pixel, and all its pixels have the same value (flat material, a sun): the shadow ray from a point
// on the face skips that face, so it cannot hit it at a rounding-error distance.
BOOST_AUTO_TEST_CASE(no_acne_under_grazing_light) {
  for (double alt : {0.5, 1.0, 5.0}) {
    Scene s;
    add_mesh(s, test::polygons({{{0, 0, 0}, {10, 0, 0.37}, {10, 10, 1.91}, {0, 10, 1.54}}}, "tilted"),
             flat_material(0.2, 0.7));
    s.lights.push_back(sun_from_angles(200, alt));
    trace::TraceOptions o;
    o.accel = trace::default_accel();
    const auto res = trace::trace(s, plan_camera(s), o);
    long long on = 0, lit = 0;
    double lo = 1e9, hi = -1e9;
    for (std::size_t p = 0; p < res.face.size(); ++p) {
      if (res.face[p] < 0) continue;
      ++on;
      lit += res.lit[p] & 1u;
      lo = std::min(lo, static_cast<double>(res.image.rgb[p * 3]));
      hi = std::max(hi, static_cast<double>(res.image.rgb[p * 3]));
    }
    BOOST_TEST_CONTEXT("altitude " << alt) {
      BOOST_TEST(on > 9000);
      BOOST_TEST(lit == on);
      BOOST_TEST(hi - lo < 1e-6);
      BOOST_TEST(lo > 0.2 + 1e-3);  // more than ambient: the sun is on it
    }
  }
}

// The pruning bound: each branch not cast would have added its weight times a radiance of at most
// max_local_radiance, so two traces differ per pixel by at most the sum of their pruned weights
// times that bound. In a room of mirrors the trees are long; a weight threshold of 0.5 prunes them.
BOOST_AUTO_TEST_CASE(pruning_changes_pixels_within_its_bound) {
  // A closed room of mirrors (faces turned inward), a block and a lamp inside: every ray bounces
  // until the tree stops it.
  Scene s;
  Material mirror = flat_material(0.1, 0.3, {0.9, 0.8, 0.7});
  mirror.mirror = 0.85;
  RawMesh room = test::box(0, 0, 0, 10, 10, 3, "mirror room");
  for (auto& f : room.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, room, mirror);
  add_mesh(s, test::box(4, 4, 0, 6, 6, 1.5, "block"), flat_material(0.2, 0.6, {0.2, 0.6, 0.9}));
  s.lights.push_back(point_light({5, 2, 2.5}, 3.0));
  CameraSpec c;
  c.eye = {1, 5, 1.5};
  c.target = {5, 5, 1.2};
  c.up = {0, 0, 1};
  c.fov_deg = 60;
  c.width = 80;
  c.height = 60;
  const Camera cam = make_camera(c, &s);
  trace::TraceOptions deep, pruned;
  deep.max_depth = 24;
  deep.min_weight = 0;
  pruned.max_depth = 24;
  pruned.min_weight = 0.5;  // 0.85^5 < 0.5: the fifth bounce between the mirrors is not cast
  const auto a = trace::trace(s, cam, deep), b = trace::trace(s, cam, pruned);
  BOOST_TEST(b.stats.pruned_weight > 0);
  BOOST_TEST(b.stats.rays() < a.stats.rays());
  const double L = std::max(a.stats.max_local_radiance, b.stats.max_local_radiance);
  BOOST_TEST(std::isfinite(L));
  double worst = 0, max_diff = 0;
  for (std::size_t p = 0; p < a.pruned.size(); ++p)
    for (int ch = 0; ch < 3; ++ch) {
      const double diff = std::abs(a.image.rgb[p * 3 + ch] - b.image.rgb[p * 3 + ch]);
      const double bound = (a.pruned[p] + b.pruned[p]) * L + 1e-5;  // + float storage of the pixels
      worst = std::max(worst, diff - bound);
      max_diff = std::max(max_diff, diff);
    }
  BOOST_TEST_MESSAGE("pruning: max pixel change " << max_diff << ", bound L = " << L);
  BOOST_TEST(worst <= 0);
  BOOST_TEST(max_diff > 1e-4);  // the threshold did change the picture: the test measures something
}

// The same image for any number of threads (the pixels are independent; the sums per pixel are
// in a fixed order).
BOOST_AUTO_TEST_CASE(threads_do_not_change_the_image) {
  Scene s = test::random_city(40, 3);
  s.lights.push_back(sun_from_angles(135, 35));
  CameraSpec c = camera_preset("perspective", s, 96, 72);
  const Camera cam = make_camera(c, &s);
  trace::TraceOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  const auto a = trace::trace(s, cam, o1), b = trace::trace(s, cam, o2);
  BOOST_TEST(a.image.rgb == b.image.rgb);
  BOOST_TEST(a.face == b.face);
  BOOST_TEST(a.stats.rays() == b.stats.rays());
}

// Cross-validation with the exact pipeline: on scenes of polygons only, the primary ray's face and
// lit flags at every pixel centre equal the exact visible-face map's, except on pixels a map
// boundary crosses; their fraction stays under its bound. Every structure, the bundled scenes and a
// city (perspective and parallel cameras).
BOOST_AUTO_TEST_CASE(primary_hits_equal_the_exact_map) {
  struct Case {
    std::string name;
    Scene scene;
    CameraSpec cam;
  };
  std::vector<Case> cases;
  for (const char* f : {"lecture.json", "room.json", "colonnade.json", "stair.json", "courtyard.json"}) {
    io::SceneFile sf = io::read_scene(std::string(SCIAGRAPH_DATA_DIR) + "/scenes/" + f);
    CameraSpec c = sf.scene.camera ? *sf.scene.camera : camera_preset("perspective", sf.scene);
    c.width = 120;
    c.height = 90;
    if (sf.scene.lights.empty()) sf.scene.lights.push_back(sun_from_angles(150, 40));
    cases.push_back({f, std::move(sf.scene), c});
  }
  {
    Scene city = test::random_city(60, 7);
    city.lights.push_back(sun_from_angles(120, 30));
    city.lights.push_back(sun_from_angles(250, 55));
    cases.push_back({"city perspective", city, camera_preset("perspective", city, 120, 90)});
    cases.push_back({"city isometric", city, camera_preset("isometric", city, 120, 90)});
  }
  for (Case& cs : cases) {
    const Camera cam = make_camera(cs.cam, &cs.scene);
    ViewOptions vo;
    vo.light_through = true;  // shadow rays pass glass, attenuated by kp: the same rule
    const VisibleMap vm = compute_visibility(cs.scene, cam, vo);
    for (trace::AccelKind k : kinds()) {
      if (k == trace::AccelKind::None && cs.scene.faces.size() > 400) continue;  // quadratic: the small scenes only
      trace::TraceOptions o;
      o.accel = k;
      o.max_depth = 0;
      const auto res = trace::trace(cs.scene, cam, o);
      const trace::CrossCheck cc = trace::cross_check(cs.scene, cam, vm, res);
      BOOST_TEST_CONTEXT(cs.name << ", " << trace::to_string(k)) {
        BOOST_TEST(cc.face_mismatches == 0);
        BOOST_TEST(cc.lit_mismatches == 0);
        BOOST_TEST(cc.boundary_fraction <= cc.boundary_bound);
        BOOST_TEST(cc.compared > cc.pixels / 4);
        BOOST_TEST_MESSAGE(cs.name << " " << trace::to_string(k) << ": " << cc.compared << " compared, "
                                   << cc.boundary << " boundary (" << 100 * cc.boundary_fraction << " %, bound "
                                   << 100 * cc.boundary_bound << " %), " << cc.boundary_disagreements
                                   << " boundary disagreements");
      }
    }
  }
}

// A wrong tracer is caught: flags shifted by one light, or a face off by one, are disagreements.
BOOST_AUTO_TEST_CASE(cross_check_detects_disagreements) {
  Scene s = test::random_city(20, 5);
  s.lights.push_back(sun_from_angles(120, 30));
  const Camera cam = make_camera(camera_preset("perspective", s, 80, 60), &s);
  const VisibleMap vm = compute_visibility(s, cam, ViewOptions{});
  trace::TraceOptions o;
  o.max_depth = 0;
  auto res = trace::trace(s, cam, o);
  BOOST_TEST(trace::cross_check(s, cam, vm, res).agrees());
  for (auto& l : res.lit) l ^= 1u;
  const auto cc = trace::cross_check(s, cam, vm, res);
  BOOST_TEST(cc.lit_mismatches == cc.compared);
  for (auto& f : res.face)
    if (f >= 0) f = (f + 1) % static_cast<int>(s.faces.size());
  BOOST_TEST(trace::cross_check(s, cam, vm, res).face_mismatches > 0);
}

// Supersampling: n×n rays at the centres of an n×n subgrid, averaged. On a half-covered pixel
// column (an edge at x = 5.05 through the middle of pixel 50) 2×2 sampling gives exactly half of
// each value.
BOOST_AUTO_TEST_CASE(supersampling_averages_subpixel_centres) {
  Scene s;
  add_mesh(s, test::ground(0, 0, 5.05, 10, 0), flat_material(1.0, 0.0));
  add_mesh(s, test::ground(5.05, 0, 10, 10, 0), flat_material(0.0, 0.0));  // black; keeps the view on [0, 10]²
  trace::TraceOptions o;
  o.samples = 2;
  o.background = {0, 0, 0};
  const auto res = trace::trace(s, plan_camera(s), o);
  BOOST_TEST(std::abs(pixel(res, 50, 50) - 0.5) < 1e-6);
  BOOST_TEST(std::abs(pixel(res, 49, 50) - 1.0) < 1e-6);
  BOOST_TEST(std::abs(pixel(res, 51, 50)) < 1e-6);
  BOOST_TEST(res.stats.rays_per_level[0] == 4 * 100 * 100);
}

// Algebraic surfaces in the tree: a sphere over the ground under a sun toward (1, 0, 1)/√2, seen in
// plan. At each pixel centre (x, y): the primary ray hits the sphere iff (x − 5)² + (y − 5)² < r²,
// and a ground point is in shadow iff the line from it toward the sun passes the centre closer than
// r. Decided exactly at the centres (doubles round at 1e-15; centres within 1e-6 of either circle
// are skipped).
BOOST_AUTO_TEST_CASE(sphere_hits_and_shadow_are_analytic) {
  const double r = 1.5;
  const Vec3 c(5, 5, 3);
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10, 0), flat_material(0.2, 0.6));
  AlgebraicSurface a;
  a.name = "ball";
  a.kind = "sphere";
  a.terms = sphere_terms({c.x(), c.y(), c.z()}, r);
  a.bound = AlgebraicSurface::Bound::Box;
  a.box_lo = {c.x() - r, c.y() - r, c.z() - r};
  a.box_hi = {c.x() + r, c.y() + r, c.z() + r};
  a.material = flat_material(0.2, 0.6, {0.9, 0.2, 0.2});
  s.surfaces.push_back(a);
  s.lights.push_back(sun_from_direction({1, 0, 1}));
  const Vec3 l = Vec3(1, 0, 1).normalized();
  for (trace::AccelKind k : kinds()) {
    trace::TraceOptions o;
    o.accel = k;
    const auto res = trace::trace(s, plan_camera(s), o);
    long long sphere = 0, shadow = 0, bad = 0;
    for (int j = 0; j < 100; ++j)
      for (int i = 0; i < 100; ++i) {
        const double x = (i + 0.5) / 10, y = 10 - (j + 0.5) / 10;
        const std::size_t p = static_cast<std::size_t>(j) * 100 + i;
        const double rho = std::hypot(x - c.x(), y - c.y());
        if (std::abs(rho - r) < 1e-6) continue;
        if (rho < r) {
          ++sphere;
          if (res.face[p] != -2) ++bad;
          continue;
        }
        if (res.face[p] != 0) {
          ++bad;
          continue;
        }
        const Vec3 g(x, y, 0), v = c - g;
        const double dist = (v - v.dot(l) * l).norm();
        if (std::abs(dist - r) < 1e-6) continue;
        const bool lit = (res.lit[p] & 1u) != 0;
        if (lit != (dist > r)) ++bad;
        shadow += !lit;
      }
    BOOST_TEST_CONTEXT(trace::to_string(k)) {
      BOOST_TEST(bad == 0);
      BOOST_TEST(sphere > 600);  // π r² / 0.01 ≈ 707 pixels
      BOOST_TEST(shadow > 600);  // the shadow ellipse: π r² √2 / 0.01 ≈ 1000 pixels, partly under the ball
      BOOST_TEST(res.stats.surface_hits >= sphere);
    }
  }
}

// A torus seen along its axis: the ground shows through the hole (ρ < R − r), the tube covers
// R − r < ρ < R + r, the ground again outside; a glass sphere deviates a ray by 2(φ − η) (φ the
// angle of incidence, sin φ = r sin η), and a ray through its centre goes straight through: the
// second hit is the far side (the root at t = 0 of the ray leaving the surface is dropped).
BOOST_AUTO_TEST_CASE(torus_hole_and_glass_sphere) {
  const double R = 2, rr = 0.5;
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10, 0), flat_material(0.2, 0.6));
  AlgebraicSurface t;
  t.name = "ring";
  t.kind = "torus";
  t.terms = torus_terms({5, 5, 1}, {0, 0, 1}, R, rr);
  t.bound = AlgebraicSurface::Bound::Box;
  t.box_lo = {5 - R - rr, 5 - R - rr, 1 - rr};
  t.box_hi = {5 + R + rr, 5 + R + rr, 1 + rr};
  s.surfaces.push_back(t);
  const auto res = trace::trace(s, plan_camera(s), trace::TraceOptions{});
  long long bad = 0, tube = 0;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      const double x = (i + 0.5) / 10, y = 10 - (j + 0.5) / 10, rho = std::hypot(x - 5, y - 5);
      if (std::abs(rho - (R - rr)) < 1e-6 || std::abs(rho - (R + rr)) < 1e-6) continue;
      const bool on_tube = rho > R - rr && rho < R + rr;
      tube += on_tube;
      if (res.face[static_cast<std::size_t>(j) * 100 + i] != (on_tube ? -2 : 0)) ++bad;
    }
  BOOST_TEST(bad == 0);
  BOOST_TEST(tube > 500);  // 2π R · 2r / 0.01 ≈ 1257

  Scene g;
  AlgebraicSurface ball;
  ball.name = "glass";
  ball.kind = "sphere";
  ball.terms = sphere_terms({0, 0, 0}, 1.0);
  ball.bound = AlgebraicSurface::Bound::Sphere;
  ball.centre = {0, 0, 0};
  ball.radius = 1.0;
  ball.material = glass(1.0, 1.5);
  g.surfaces.push_back(ball);
  add_mesh(g, test::ground(-10, -10, 10, 10, -5), flat_material(0.2, 0.6));  // opaque floor
  const auto straight = trace::transmitted_path(g, Vec3(0, 0, 5), Vec3(0, 0, -1), 4);
  BOOST_REQUIRE_EQUAL(straight.size(), 3u);
  BOOST_TEST(std::abs(straight[0].p.z() - 1) < 1e-12);
  BOOST_TEST(std::abs(straight[1].p.z() + 1) < 1e-12);
  BOOST_TEST((straight[1].d_out - Vec3(0, 0, -1)).norm() < 1e-14);
  for (double b : {0.2, 0.5, 0.8}) {
    const auto path = trace::transmitted_path(g, Vec3(b, 0, 5), Vec3(0, 0, -1), 4);
    BOOST_REQUIRE_GE(path.size(), 2u);
    const double phi = std::asin(b), eta = std::asin(std::sin(phi) / 1.5);
    const double deviation = std::acos(std::clamp(-path[1].d_out.z(), -1.0, 1.0));
    BOOST_TEST(std::abs(deviation - 2 * (phi - eta)) < 1e-9, "b " << b << ": deviation " << deviation);
    BOOST_TEST(std::abs(path[1].p.norm() - 1) < 1e-12);  // the exit point is on the sphere
  }
}

BOOST_AUTO_TEST_CASE(bad_options_are_input_errors) {
  Scene s;
  add_mesh(s, test::ground(0, 0, 10, 10, 0));
  const Camera cam = plan_camera(s, 10, 10);
  trace::TraceOptions o;
  o.samples = 0;
  BOOST_CHECK_THROW(trace::trace(s, cam, o), InputError);
  o = {};
  o.max_depth = -1;
  BOOST_CHECK_THROW(trace::trace(s, cam, o), InputError);
  o = {};
  o.min_weight = 2;
  BOOST_CHECK_THROW(trace::trace(s, cam, o), InputError);
  BOOST_CHECK_THROW(trace::parse_accel("octree"), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
