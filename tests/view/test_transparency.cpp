// Transparency on the exact side (docs/transparency.md): glass hides nothing from the eye, its
// visible parts are overlays in back-to-front order, and (an option) it lets the fraction kp of
// the light through. Checked against hand-computed polygons and areas and the exact oracles
// (oracle_faces_on_ray, oracle_transmission).
#include "support.h"
#include "view/view_support.h"

#include "sciagraph/light/transmission.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <map>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

Material glass(double kp) {
  Material m;
  m.name = "glass";
  m.kp = kp;
  m.two_sided = true;
  return m;
}

// Vertical quad in the plane y = const, normal -y (toward a camera at smaller y).
RawMesh quad_y(double x0, double x1, double z0, double z1, double y, std::string name = "quad") {
  return polygons({{{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}}}, std::move(name));
}

// The exact image polygon of a 3D loop (counter-clockwise).
Region image_of(const Camera& cam, const std::vector<Point3>& loop) {
  std::vector<Point2> pts;
  for (const auto& p : loop) pts.push_back(cam.image(p));
  Polygon2 poly(pts.begin(), pts.end());
  if (poly.orientation() == CGAL::CLOCKWISE) poly.reverse_orientation();
  return {PolygonWithHoles2(poly)};
}

std::vector<Point3> loop_y(double x0, double x1, double z0, double z1, double y) {
  return {Point3(x0, y, z0), Point3(x1, y, z0), Point3(x1, y, z1), Point3(x0, y, z1)};
}

Region window_rect(const Camera& cam) {
  const FT cx = cam.window_centre.x(), cy = cam.window_centre.y();
  const std::vector<Point2> w{{cx - cam.x_max, cy - cam.y_max}, {cx + cam.x_max, cy - cam.y_max},
                              {cx + cam.x_max, cy + cam.y_max}, {cx - cam.x_max, cy + cam.y_max}};
  return {PolygonWithHoles2(Polygon2(w.begin(), w.end()))};
}

// The union of the images of the regions of face `face` (any face: -1).
Region images(const std::vector<VisibleRegion>& rs, int face = -1) {
  Region all;
  for (const auto& r : rs)
    if (face < 0 || r.face == face) all.push_back(r.image);
  return union_region(all);
}

// The chart point of face `face` seen at image point p.
Point2 chart_point(const Face& f, const Camera& cam, const Point2& p) {
  const auto [X0, d] = cam.line_of_sight(p);
  const FT t = -(f.plane.a() * X0.x() + f.plane.b() * X0.y() + f.plane.c() * X0.z() + f.plane.d()) /
               (f.plane.a() * d.x() + f.plane.b() * d.y() + f.plane.c() * d.z());
  return f.chart(X0 + t * d);
}

// Summed exact (chart) areas of the regions of face `face` by transmission factor, light l.
// Areas per factor. A missing factor reads as 0: Epeck's default-constructed FT is not a usable
// zero (its interval is left uninitialized, seen under ASan), so std::map's operator[] must not
// create one.
struct AreaByFactor : std::map<double, FT> {
  FT& operator[](double k) { return try_emplace(k, FT(0)).first->second; }
};

AreaByFactor area_by_factor(const std::vector<VisibleRegion>& rs, int face, std::size_t l = 0) {
  AreaByFactor out;
  for (const auto& r : rs) {
    if (r.face != face) continue;
    BOOST_REQUIRE_EQUAL(r.transmit.size(), r.lit.size());
    BOOST_CHECK_EQUAL(static_cast<bool>(r.lit[l]), r.transmit[l] > 0);
    out[r.transmit[l]] += r.area.planar;
  }
  for (const auto& [f, a] : out) BOOST_TEST_MESSAGE("face " << face << " factor " << f << " area " << CGAL::to_double(a));
  return out;
}

struct OracleCounts {
  long long points = 0, boundary = 0, stacked = 0, through = 0;
};

// At sampled image points: the region's face is the first opaque face on the line of sight, the
// overlays containing the point are the transparent faces before it, far to near, in map order;
// each one's lit flags (and with light_through its factors) agree with the light oracles.
OracleCounts check_oracle(const Scene& s, const Camera& cam, const ViewOptions& opt, const VisibleMap& vm,
                          int samples, unsigned seed) {
  OracleCounts c;
  // Regions stay pairwise disjoint.
  std::vector<Region> regs;
  FT sum = 0;
  for (const auto& r : vm.regions) {
    regs.push_back({r.image});
    sum += area(r.image);
  }
  BOOST_CHECK(union_area(regs) == sum);
  const std::vector<char> transparent = transparent_faces(s);
  std::mt19937 rng(seed);
  for (const Point2& p : sample_window(cam, samples, rng)) {
    ++c.points;
    bool boundary = false;
    int reg = -1;
    std::vector<int> ov;
    for (std::size_t k = 0; k < vm.regions.size() && !boundary; ++k) {
      const int loc = locate({vm.regions[k].image}, p);
      boundary = loc == 0;
      if (loc == 1) reg = static_cast<int>(k);
    }
    for (std::size_t k = 0; k < vm.overlays.size() && !boundary; ++k) {
      const int loc = locate({vm.overlays[k].image}, p);
      boundary = loc == 0;
      if (loc == 1) ov.push_back(static_cast<int>(k));
    }
    if (boundary) {
      ++c.boundary;
      continue;
    }
    int opaque = -1;
    std::vector<int> stack;
    for (int h : oracle_faces_on_ray(s, cam, p)) {
      if (!transparent[h]) {
        opaque = h;
        break;
      }
      stack.push_back(h);
    }
    std::reverse(stack.begin(), stack.end());
    std::vector<int> ov_faces;
    for (int k : ov) ov_faces.push_back(vm.overlays[k].face);
    BOOST_TEST_CONTEXT("image point " << p) {
      BOOST_CHECK_EQUAL(reg >= 0 ? vm.regions[reg].face : -1, opaque);
      BOOST_CHECK_EQUAL_COLLECTIONS(ov_faces.begin(), ov_faces.end(), stack.begin(), stack.end());
      c.stacked += stack.size() > 1;
      std::vector<const VisibleRegion*> at;
      if (reg >= 0 && vm.regions[reg].face == opaque) at.push_back(&vm.regions[reg]);
      if (ov_faces == stack)
        for (int k : ov) at.push_back(&vm.overlays[k]);
      for (const VisibleRegion* r : at) {
        const Point2 q = chart_point(s.faces[r->face], cam, p);
        for (std::size_t l = 0; l < s.lights.size(); ++l) {
          if (opt.light_through) {
            const double t = oracle_transmission(s, r->face, q, s.lights[l], transparent);
            BOOST_CHECK_EQUAL(r->transmit[l], t);
            c.through += t > 0 && t < 1;
          } else {
            BOOST_CHECK_EQUAL(static_cast<bool>(r->lit[l]), !oracle_in_shadow(s, r->face, q, s.lights[l]));
            BOOST_CHECK_EQUAL(r->transmit[l], r->lit[l] ? 1.0 : 0.0);
          }
        }
      }
    }
  }
  return c;
}

void check_same_regions(const std::vector<VisibleRegion>& a, const std::vector<VisibleRegion>& b) {
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    BOOST_CHECK_EQUAL(a[k].face, b[k].face);
    BOOST_CHECK(a[k].lit == b[k].lit);
    BOOST_CHECK(a[k].transmit == b[k].transmit);
    BOOST_CHECK(a[k].area.planar == b[k].area.planar);
    BOOST_CHECK(a[k].image.outer_boundary() == b[k].image.outer_boundary());
    BOOST_CHECK(a[k].chart.outer_boundary() == b[k].chart.outer_boundary());
    BOOST_CHECK_EQUAL(a[k].image.number_of_holes(), b[k].image.number_of_holes());
  }
}

// A closed convex box above a ground, its top glass (and its bottom, glass_bottom): the ground's
// factors against the ordinary light pass, and the oracle on every face.
void check_glass_box(bool glass_bottom, bool hulls) {
  Scene s;
  add_mesh(s, make_quad(-3, -3, 4, 4, 0, false, "ground"));
  add_mesh(s, make_box(0, 0, 1, 1, 1, 2, true, "box"));
  s.lights.push_back(sun_from_direction({0.25, 0.5, 1}));
  s.materials.push_back(glass(0.5));
  s.materials.back().two_sided = false;
  s.materials.push_back(glass(0.25));
  s.materials.back().two_sided = false;
  int top = -1, bottom = -1;
  for (std::size_t i = 1; i < s.faces.size(); ++i) {
    if (CGAL::is_positive(s.faces[i].normal.z())) top = static_cast<int>(i);
    if (CGAL::is_negative(s.faces[i].normal.z())) bottom = static_cast<int>(i);
  }
  BOOST_REQUIRE(top > 0 && bottom > 0);
  s.faces[top].material = 0;
  if (glass_bottom) s.faces[bottom].material = 1;
  const std::vector<char> transparent = transparent_faces(s);
  BOOST_CHECK_EQUAL(std::count(transparent.begin(), transparent.end(), 1), glass_bottom ? 2 : 1);
  OcclusionOptions o;
  o.convex_hulls = hulls;
  const TransmissionMap tm = compute_transmission(s, 0, transparent, o);
  const std::vector<TransmittedPart> parts = transmitted_parts(s, tm, 0, {s.faces[0].region()});
  AreaByFactor by;
  for (const auto& p : parts) by[p.factor] += area(p.region);
  for (const auto& [f, a] : by) BOOST_TEST_MESSAGE("ground factor " << f << " area " << CGAL::to_double(a));
  // Whole ground = 49; the box's full shadow (an ordinary light pass) is what is not lit.
  const OcclusionMap plain = compute_shadows(s, 0);
  BOOST_TEST_MESSAGE("plain " << CGAL::to_double(plain.faces[0].hidden_area.planar) << " opaque "
                              << CGAL::to_double(tm.opaque.faces[0].hidden_area.planar) << " panes "
                              << tm.faces[0].faces.size());
  FT not_lit = 0;
  for (const auto& [f, a] : by)
    if (f < 1) not_lit += a;
  BOOST_CHECK(not_lit == plain.faces[0].hidden_area.planar);
  if (glass_bottom) {
    BOOST_CHECK(CGAL::is_positive(by[0.5 * 0.25]));
    BOOST_CHECK(by.count(0.5) == 0 || by[0.5] == 0);
  } else {
    BOOST_CHECK_EQUAL(by.size(), 2u);  // 0 and 1 only
    BOOST_CHECK(by[0.0] == plain.faces[0].hidden_area.planar);
  }
  // The oracle on every face.
  std::mt19937 rng(11 + glass_bottom + 2 * hulls);
  long long points = 0, through = 0;
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    const std::vector<TransmittedPart> fp = transmitted_parts(s, tm, static_cast<int>(i), {s.faces[i].region()});
    std::vector<Point2> qs = sample_face(s.faces[i], 60, rng);
    for (const auto& p : fp)  // and in every part, so that small parts get samples too
      for (const auto& pwh : p.region)
        for (const Point2& q : sample_piece(pwh, 10, rng)) qs.push_back(q);
    for (const Point2& q : qs) {
      double factor = -1;
      bool boundary = false;
      for (const auto& p : fp) {
        const int loc = locate(p.region, q);
        if (loc == 0) boundary = true;
        if (loc == 1) factor = p.factor;
      }
      if (boundary) continue;
      ++points;
      const double t = oracle_transmission(s, static_cast<int>(i), q, s.lights[0], transparent);
      BOOST_CHECK_EQUAL(factor, t);
      through += t > 0 && t < 1;
    }
  }
  BOOST_CHECK_GT(points, 200);
  if (glass_bottom) BOOST_CHECK_GT(through, 0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(view_transparency)

BOOST_AUTO_TEST_CASE(glass_pane_hides_nothing_and_is_an_overlay_clipped_to_the_window) {
  // A wall at y = 5 seen from y = -10; a glass pane at y = 0 reaching out of the window. The sun
  // throws the pane's shadow far beside the wall (x + 25): the wall is wholly lit either way.
  auto scene = [](bool pane) {
    Scene s;
    add_mesh(s, quad_y(-20, 20, -10, 14, 5, "wall"));
    if (pane) add_mesh(s, quad_y(3, 9, 1, 3, 0, "pane"), glass(0.5));
    s.lights.push_back(sun_from_direction({-5, -1, 0}));
    return s;
  };
  const Scene with = scene(true), without = scene(false);
  const Camera cam = make_camera(perspective({0, -10, 2}, {0, 0, 2}, 50));
  const VisibleMap vm = compute_visibility(with, cam);
  const VisibleMap v0 = compute_visibility(without, cam);
  // The wall behind the pane: the same regions, exactly, as without the pane.
  BOOST_CHECK(vm.faces[0].visible_area.planar == v0.faces[0].visible_area.planar);
  check_same_regions(vm.regions, v0.regions);
  BOOST_CHECK(symmetric_difference_area(images(vm.regions), images(v0.regions)) == 0);
  BOOST_CHECK(vm.transparent == std::vector<char>({0, 1}));
  // The pane's overlay is its projection clipped to the window.
  BOOST_REQUIRE_EQUAL(vm.overlays.size(), 1u);
  BOOST_CHECK_EQUAL(vm.overlays[0].face, 1);
  BOOST_CHECK(vm.overlays[0].lit == std::vector<char>{1});
  const Region proj = image_of(cam, loop_y(3, 9, 1, 3, 0));
  const Region expected = intersection(proj, window_rect(cam));
  BOOST_CHECK(CGAL::is_positive(area(expected)));
  BOOST_CHECK(area(expected) < area(proj));  // the window clips it
  BOOST_CHECK(symmetric_difference_area({vm.overlays[0].image}, expected) == 0);
  BOOST_CHECK_EQUAL(vm.stats.overlays, 1);
  // Without transparency the pane hides part of the wall and is a region like any face.
  ViewOptions opaque;
  opaque.transparency = false;
  const VisibleMap vo = compute_visibility(with, cam, opaque);
  BOOST_CHECK(vo.faces[0].visible_area.planar < vm.faces[0].visible_area.planar);
  BOOST_CHECK(vo.overlays.empty());
  BOOST_CHECK(vo.transparent.empty());
  BOOST_CHECK(symmetric_difference_area(images(vo.regions, 1), expected) == 0);
  BOOST_CHECK(symmetric_difference_area(images(vo.regions), images(v0.regions)) == 0);
  check_oracle(with, cam, {}, vm, 300, 1);
}

BOOST_AUTO_TEST_CASE(overlapping_panes_come_out_back_to_front) {
  // Pane A (first, kp 0.5) recedes from y = 0 to y = 20; pane B (kp 0.25) at y = 6 lies behind
  // A wherever they overlap in the image, although A's centroid is farther than B's: an order by
  // centroid depth would composite them the wrong way round.
  Scene s;
  add_mesh(s, polygons({{{-3, 0, 1}, {3, 20, 1}, {3, 20, 3}, {-3, 0, 3}}}, "A"), glass(0.5));
  add_mesh(s, quad_y(-4, -1.6, 1.5, 2.5, 6, "B"), glass(0.25));
  add_mesh(s, quad_y(-40, 40, -20, 24, 30, "wall"));
  s.lights.push_back(sun_from_direction({0.3, -1, 0.5}));
  const Camera cam = make_camera(perspective({0, -10, 2}, {0, 0, 2}, 60));
  BOOST_REQUIRE(cam.depth(Point3(0, 10, 2)) > cam.depth(Point3(-2.8, 6, 2)));  // centroids A, B
  const VisibleMap vm = compute_visibility(s, cam);
  BOOST_CHECK(vm.overlay_order.resolved);
  BOOST_CHECK(vm.overlay_order.cycles.empty());
  BOOST_CHECK(vm.overlay_order.edges == (std::vector<std::pair<int, int>>{{0, 1}}));  // A hides part of B
  int last_b = -1, first_a = static_cast<int>(vm.overlays.size());
  for (std::size_t k = 0; k < vm.overlays.size(); ++k) {
    if (vm.overlays[k].face == 1) last_b = static_cast<int>(k);
    if (vm.overlays[k].face == 0) first_a = std::min(first_a, static_cast<int>(k));
  }
  BOOST_CHECK_GE(last_b, 0);
  BOOST_CHECK_LT(last_b, first_a);
  BOOST_CHECK(CGAL::is_positive(intersection_area(images(vm.overlays, 0), images(vm.overlays, 1))));
  for (const auto& r : vm.regions) BOOST_CHECK_EQUAL(r.face, 2);
  const OracleCounts c = check_oracle(s, cam, {}, vm, 600, 2);
  BOOST_CHECK_GT(c.stacked, 0);  // some samples see both panes
}

BOOST_AUTO_TEST_CASE(interpenetrating_panes_are_split) {
  // Two glass faces crossing along x = 1 (z = x and z = 2 - x) above an opaque ground, seen from
  // above: each hides the other on one side, a cycle the DAG splits.
  Scene s;
  add_mesh(s, polygons({{{0, 0, 0}, {2, 0, 2}, {2, 1, 2}, {0, 1, 0}}}, "up"), glass(0.5));
  add_mesh(s, polygons({{{0, 0, 2}, {2, 0, 0}, {2, 1, 0}, {0, 1, 2}}}, "down"), glass(0.75));
  add_mesh(s, make_quad(-1, -1, 3, 2, -1, false, "ground"));
  s.lights.push_back(sun_from_direction({0.2, 0.3, 1}));
  const Camera plan = make_camera(camera_preset("plan", s), &s);
  const VisibleMap vm = compute_visibility(s, plan);
  BOOST_CHECK_EQUAL(vm.overlay_order.cycles.size(), 1u);
  BOOST_CHECK(vm.overlay_order.resolved);
  BOOST_CHECK_EQUAL(vm.overlay_order.pieces.size(), 4u);
  // The ground is seen whole through the glass: 4 x 3.
  BOOST_CHECK(vm.faces[2].visible_area.planar == 12);
  const OracleCounts c = check_oracle(s, plan, {}, vm, 600, 3);
  BOOST_CHECK_GT(c.stacked, 0);
  ViewOptions through;
  through.light_through = true;
  const VisibleMap vt = compute_visibility(s, plan, through);
  check_oracle(s, plan, through, vt, 400, 4);
}

BOOST_AUTO_TEST_CASE(light_through_one_and_two_panes) {
  // A wall at y = 5 (facing -y); the sun toward (1/4, -1, 1/4). At y = 0 a glass pane (kp 1/2)
  // x in [-1, 1], z in [1, 3] and an opaque quad x in [2, 3]: on the wall (shifted by 5·l) the
  // pane's shadow is x in [-2.25, -0.25], z in [0, 1.75] (cut by the wall's bottom) — area 3.5,
  // factor 1/2 — and the opaque one x in [0.75, 1.75], area 1.75, factor 0.
  auto scene = [](bool second) {
    Scene s;
    add_mesh(s, quad_y(-8, 8, 0, 6, 5, "wall"));
    add_mesh(s, quad_y(-1, 1, 1, 3, 0, "pane"), glass(0.5));
    add_mesh(s, quad_y(2, 3, 1, 3, 0, "opaque"));
    if (second) add_mesh(s, quad_y(-1, 1, 1, 3, 1, "pane2"), glass(0.25));
    s.lights.push_back(sun_from_direction({0.25, -1, 0.25}));
    return s;
  };
  const Camera cam = make_camera(perspective({0, -10, 2}, {0, 0, 2}, 90));
  ViewOptions through;
  through.light_through = true;
  {
    const Scene s = scene(false);
    const VisibleMap vm = compute_visibility(s, cam, through);
    AreaByFactor by = area_by_factor(vm.regions, 0);
    BOOST_CHECK_EQUAL(by.size(), 3u);
    BOOST_CHECK(by[0.5] == FT(7) / 2);
    BOOST_CHECK(by[0.0] == FT(7) / 4);
    // The same in the image, against the hand-made shadow polygons.
    const Region wall = images(vm.regions, 0);
    Region half_img, zero_img;
    for (const auto& r : vm.regions) {
      if (r.transmit[0] == 0.5) half_img.push_back(r.image);
      if (r.transmit[0] == 0.0) zero_img.push_back(r.image);
    }
    BOOST_CHECK(symmetric_difference_area(half_img, intersection(wall, image_of(cam, loop_y(-2.25, -0.25, 0, 1.75, 5)))) == 0);
    BOOST_CHECK(symmetric_difference_area(zero_img, intersection(wall, image_of(cam, loop_y(0.75, 1.75, 0, 1.75, 5)))) == 0);
    // Off, the pane's shadow is a full shadow and the lit flags are those of the plain view.
    const VisibleMap v0 = compute_visibility(s, cam);
    by = area_by_factor(v0.regions, 0);
    BOOST_CHECK_EQUAL(by.size(), 2u);
    BOOST_CHECK(by[0.0] == FT(7) / 2 + FT(7) / 4);
    ViewOptions plain;
    plain.transparency = true;
    check_oracle(s, cam, plain, v0, 300, 5);
    const OracleCounts c = check_oracle(s, cam, through, vm, 400, 6);
    BOOST_CHECK_GT(c.through, 0);
  }
  {
    // A second pane (kp 1/4) at y = 1: its shadow x in [-2, 0], z in [0, 2] (area 4); both
    // panes' shadows overlap on x in [-2, -0.25], z in [0, 1.75] (49/16) with factor 1/8.
    const Scene s = scene(true);
    const VisibleMap vm = compute_visibility(s, cam, through);
    AreaByFactor by = area_by_factor(vm.regions, 0);
    BOOST_CHECK_EQUAL(by.size(), 5u);
    BOOST_CHECK(by[0.5 * 0.25] == FT(49) / 16);
    BOOST_CHECK(by[0.5] == FT(7) / 2 - FT(49) / 16);
    BOOST_CHECK(by[0.25] == FT(4) - FT(49) / 16);
    BOOST_CHECK(by[0.0] == FT(7) / 4);
    // Pane 2 receives pane 1's shadow (shift 1·l): x in [-0.75, 1], z in [1, 2.75], factor 1/2.
    by = area_by_factor(vm.overlays, 3);
    BOOST_CHECK(by[0.5] == FT(49) / 16);
    BOOST_CHECK(by[1.0] == FT(4) - FT(49) / 16);
    // Back to front: pane 2 (y = 1) before pane 1 (y = 0).
    BOOST_REQUIRE(!vm.overlays.empty());
    BOOST_CHECK_EQUAL(vm.overlays.front().face, 3);
    BOOST_CHECK_EQUAL(vm.overlays.back().face, 1);
    const OracleCounts c = check_oracle(s, cam, through, vm, 500, 7);
    BOOST_CHECK_GT(c.stacked, 0);
    BOOST_CHECK_GT(c.through, 0);
  }
}

BOOST_AUTO_TEST_CASE(glass_in_a_closed_solid_lets_light_through_only_where_no_opaque_face_is) {
  // A closed convex box above a ground; its top is glass. Every ray through the box crosses an
  // opaque face as well (bottom or wall), so its shadow stays 0 — which the closed-solid and hull
  // shortcuts would get wrong (they skip the back faces, or cast the glass with the hull). With
  // a glass bottom too, rays through top and bottom get kp_top·kp_bottom.
  // convex_hulls off: the closed-solid rule alone (back faces skipped) would be the bug.
  for (const bool glass_bottom : {false, true})
    for (const bool hulls : {true, false}) {
      BOOST_TEST_CONTEXT("glass bottom " << glass_bottom << ", hulls " << hulls) {
        check_glass_box(glass_bottom, hulls);
      }
    }
}

BOOST_AUTO_TEST_CASE(no_transparent_faces_the_same_map) {
  const Scene s = lecture_like();
  for (const auto& f : s.faces) BOOST_REQUIRE(s.material_of(f).kp == 0);
  const Camera cam = make_camera(perspective({-8, -10, 6}, {3, 2, 1}, 60));
  ViewOptions off, through;
  off.transparency = false;
  through.light_through = true;
  const VisibleMap a = compute_visibility(s, cam), b = compute_visibility(s, cam, off),
                   c = compute_visibility(s, cam, through);
  check_same_regions(a.regions, b.regions);
  check_same_regions(a.regions, c.regions);
  BOOST_CHECK(a.overlays.empty() && c.overlays.empty() && a.transparent.empty() && c.transmission.empty());
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    BOOST_CHECK(a.faces[i].visible_area.planar == b.faces[i].visible_area.planar);
    BOOST_CHECK(a.from_eye.faces[i].occluders == b.from_eye.faces[i].occluders);
    for (std::size_t l = 0; l < s.lights.size(); ++l)
      BOOST_CHECK(a.shadows[l].faces[i].hidden_area.planar == c.shadows[l].faces[i].hidden_area.planar);
  }
  check_oracle(s, cam, {}, a, 300, 8);
}

BOOST_AUTO_TEST_SUITE_END()
