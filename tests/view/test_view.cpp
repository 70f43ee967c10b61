// The observer's pass: exact visible-face map, the view oracle, the depth-sort DAG.
#include "support.h"
#include "view/view_support.h"

#include "sciagraph/view/camera.h"
#include "sciagraph/view/depth_order.h"
#include "sciagraph/core/generate.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>

#include "sciagraph/view/window.h"

#include <map>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

struct ViewCounts {
  long long points = 0, boundary = 0, covered = 0;
};

// Every check of the issue on one scene and camera: disjoint regions, the union equals the
// projected faces, the oracle at sampled image points (face and lit flags), a valid painter's
// order.
ViewCounts check_view(const Scene& s, const Camera& cam, int samples, unsigned seed) {
  const VisibleMap vm = compute_visibility(s, cam);
  ViewCounts c;
  // Disjoint: the union's area equals the sum of the areas.
  std::vector<Region> regions;
  FT sum = 0;
  for (const auto& r : vm.regions) {
    BOOST_CHECK(r.image.outer_boundary().orientation() == CGAL::COUNTERCLOCKWISE);
    regions.push_back({r.image});
    sum += area(r.image);
  }
  BOOST_CHECK(union_area(regions) == sum);
  // Union: every region lies inside the image of its face's visible part, and the visible parts
  // of each face sum to the regions' chart areas.
  std::map<int, FT> per_face;
  for (const auto& r : vm.regions) per_face[r.face] += area(r.chart);
  for (const auto& [f, a] : per_face)
    BOOST_CHECK_MESSAGE(a == vm.faces[f].visible_area.planar,
                        "face " << f << ": regions " << rational_string(a) << ", visible "
                                << rational_string(vm.faces[f].visible_area.planar) << ", "
                                << vm.faces[f].visible.size() << " visible pieces");
  // The oracle.
  std::mt19937 rng(seed);
  for (const Point2& p : sample_window(cam, samples, rng)) {
    ++c.points;
    int hit = -1, where = -1;
    for (std::size_t k = 0; k < vm.regions.size(); ++k) {
      const int loc = locate({vm.regions[k].image}, p);
      if (loc == 0) { where = 0; break; }
      if (loc == 1) { hit = static_cast<int>(k); where = 1; break; }
    }
    if (where == 0) { ++c.boundary; continue; }
    const int face = oracle_first_face(s, cam, p);
    BOOST_TEST_CONTEXT("image point " << p) {
      BOOST_CHECK_EQUAL(hit >= 0 ? vm.regions[hit].face : -1, face);
      if (hit >= 0 && face >= 0 && vm.regions[hit].face == face) {
        ++c.covered;
        const Face& f = s.faces[face];
        const auto [X0, d] = cam.line_of_sight(p);
        const FT t = -(f.plane.a() * X0.x() + f.plane.b() * X0.y() + f.plane.c() * X0.z() + f.plane.d()) /
                     (f.plane.a() * d.x() + f.plane.b() * d.y() + f.plane.c() * d.z());
        const Point2 q = f.chart(X0 + t * d);
        for (std::size_t l = 0; l < s.lights.size(); ++l)
          BOOST_CHECK_EQUAL(static_cast<bool>(vm.regions[hit].lit[l]), !oracle_in_shadow(s, face, q, s.lights[l]));
      }
    }
  }
  // Depth order: no piece drawn after a piece it hides.
  const DepthOrder d = depth_order(s, cam, vm.from_eye);
  BOOST_CHECK(d.resolved);
  std::vector<int> pos(d.pieces.size(), -1);
  for (std::size_t k = 0; k < d.order.size(); ++k) pos[d.order[k]] = static_cast<int>(k);
  BOOST_CHECK_EQUAL(d.order.size(), d.pieces.size());
  for (const auto& [j, i] : d.edges) BOOST_CHECK_LT(pos[i], pos[j]);
  // The painter's picture equals the map, exactly: at sampled image points the last piece drawn
  // (whole, clipped to the window) that covers the point belongs to the map's face there.
  std::vector<Region> drawn(d.pieces.size());
  const auto frustum = cam.frustum();
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    const Face& f = s.faces[d.pieces[k].face];
    bool whole = false;
    const auto win = detail::window_in_chart(f, frustum, whole);
    Region chart{PolygonWithHoles2(d.pieces[k].chart)};
    if (!whole) chart = win.size() >= 3 ? intersection(chart, Region{PolygonWithHoles2(Polygon2(win.begin(), win.end()))}) : Region{};
    for (const auto& pwh : chart) {
      std::vector<Point2> img;
      for (const auto& q : pwh.outer_boundary().container()) img.push_back(cam.image(f.lift(q)));
      Polygon2 poly(img.begin(), img.end());
      if (poly.orientation() == CGAL::CLOCKWISE) poly.reverse_orientation();
      drawn[k].emplace_back(poly);  // pieces of a simple polygon have no holes
    }
  }
  std::mt19937 rng2(seed + 1000);
  long long agree = 0;
  for (const Point2& p : sample_window(cam, samples, rng2)) {
    int map_face = -1;
    bool boundary = false;
    for (const auto& r : vm.regions) {
      const int loc = locate({r.image}, p);
      if (loc == 0) boundary = true;
      if (loc == 1) map_face = r.face;
    }
    int painter_face = -1;
    for (int k : d.order) {
      const int loc = locate(drawn[k], p);
      if (loc == 0) boundary = true;
      if (loc == 1) painter_face = d.pieces[k].face;
    }
    if (boundary) continue;
    BOOST_CHECK_EQUAL(painter_face, map_face);
    agree += painter_face == map_face;
  }
  BOOST_CHECK_GT(agree, 0);
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(view_pass)

BOOST_AUTO_TEST_CASE(camera_maps_are_exact) {
  Scene s = lecture_like();
  const Camera p = make_camera(perspective({3, -10, 2}, {3, 0, 2}, 60));
  // The target projects to the image centre; a point up and right lands up and right.
  BOOST_CHECK(p.image(Point3(3, 0, 2)) == Point2(0, 0));
  const Point2 q = p.image(Point3(4, 0, 3));
  BOOST_CHECK(CGAL::is_positive(q.x()) && CGAL::is_positive(q.y()));
  // f = (0,10,0), r = f × up = (10,0,0), u = r × f = (0,0,100): x = dx/dy, y = 10 dz/dy.
  BOOST_CHECK(q.y() == 10 * q.x());
  const auto [o, d] = p.line_of_sight(q);
  BOOST_CHECK(p.image(o + 3 * d) == q);
  const Camera plan = make_camera(camera_preset("plan", s), &s);
  BOOST_CHECK(plan.image(Point3(1, 2, 7)) == plan.image(Point3(1, 2, -3)));  // along the direction
  const Camera ob = make_camera(camera_preset("oblique", s), &s);
  const auto [o2, d2] = ob.line_of_sight(Point2(FT(1) / 3, FT(2) / 7));
  BOOST_CHECK(ob.image(o2 + FT(5) * d2) == Point2(FT(1) / 3, FT(2) / 7));
  BOOST_CHECK_THROW(make_camera(perspective({0, 0, 0}, {0, 0, 0})), InputError);
  BOOST_CHECK_THROW(make_camera(perspective({0, 0, 0}, {0, 0, -1})), InputError);  // up ∥ view
  BOOST_CHECK_THROW(camera_preset("sideways", s), InputError);
}

BOOST_AUTO_TEST_CASE(lecture_scene_all_cameras) {
  Scene s = lecture_like();
  for (const char* name : {"perspective", "plan", "front", "left", "isometric", "oblique"}) {
    BOOST_TEST_CONTEXT(name) {
      const Camera cam = make_camera(camera_preset(name, s), &s);
      const ViewCounts c = check_view(s, cam, 300, 3);
      BOOST_CHECK_GT(c.covered, 5);  // some samples see the scene, not only the background
    }
  }
}

BOOST_AUTO_TEST_CASE(front_and_back_quads_exact_visible_area) {
  // A 2x2 quad at y = 0 hides the middle of a 4x4 quad at y = 5; view along +y.
  Scene s;
  add_mesh(s, polygons({{{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}}, "front"));  // normal -y
  add_mesh(s, polygons({{{-2, 5, -2}, {2, 5, -2}, {2, 5, 2}, {-2, 5, 2}}}, "back"));
  const Camera par = make_camera(parallel({0, 1, 0}), &s);
  const VisibleMap vm = compute_visibility(s, par);
  BOOST_CHECK(vm.faces[0].visible_area.planar == 4);
  BOOST_CHECK(vm.faces[1].visible_area.planar == 12);
  BOOST_REQUIRE_EQUAL(vm.regions.size(), 2u);
  // Perspective from y = -5: the front quad's shadow on the back plane is scaled by 10/5 = 2.
  const Camera per = make_camera(perspective({0, -5, 0}, {0, 0, 0}, 90));
  const VisibleMap vp = compute_visibility(s, per);
  BOOST_CHECK(vp.faces[1].visible_area.planar == 0);  // 4x4 scaled front covers the 4x4 back
  check_view(s, par, 200, 5);
  check_view(s, per, 200, 6);
}

BOOST_AUTO_TEST_CASE(eye_inside_a_room_and_faces_crossing_the_eye_plane) {
  Scene s;
  RawMesh room = make_box(0, 0, 0, 10, 8, 4, true, "room");
  for (auto& f : room.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, room);
  add_mesh(s, make_box(4, 5, 0, 6, 6, 1, true, "table"));
  s.lights.push_back(point_light({5, 4, 3.5}));
  // The eye in the room: floor, walls and ceiling all cross the eye's plane.
  const Camera cam = make_camera(perspective({5, 1, 1.5}, {5, 7, 1}, 80));
  check_view(s, cam, 400, 7);
  const VisibleMap vm = compute_visibility(s, cam);
  BOOST_CHECK(CGAL::is_positive(vm.faces[0].visible_area.planar));     // the floor
  BOOST_CHECK(vm.faces[2].visible_area.planar == 0);                   // the wall behind the eye
}

BOOST_AUTO_TEST_CASE(faces_edge_on_to_the_viewer_are_invisible) {
  Scene s;
  add_mesh(s, make_quad(-5, -5, 5, 5, 0, false, "ground"));
  add_mesh(s, polygons({{{0, -1, 0}, {0, 1, 0}, {0, 1, 2}, {0, -1, 2}}}, "fin"));  // plane x = 0
  const Camera plan = make_camera(camera_preset("plan", s), &s);
  const VisibleMap vm = compute_visibility(s, plan);
  BOOST_CHECK(vm.faces[1].visible.empty());
  BOOST_CHECK(vm.faces[0].visible_area.planar == 100);  // an edge-on fin hides no area
  check_view(s, plan, 200, 8);
}

BOOST_AUTO_TEST_CASE(city_views) {
  Scene s = generate_city(12, 3, 60);
  s.lights.push_back(sun_from_direction({0.4, -0.6, 0.7}));
  check_view(s, make_camera(perspective({-20, -20, 2}, {40, 40, 8}, 60)), 300, 9);  // street level
  check_view(s, make_camera(perspective({30, -60, 90}, {30, 30, 0}, 50)), 300, 10);  // aerial
  check_view(s, make_camera(camera_preset("isometric", s), &s), 300, 11);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(depth_order_dag)

BOOST_AUTO_TEST_CASE(pinwheel_of_four_strips_in_cyclic_overlap) {
  // S1 over S2 over S3 over S4 over S1, seen from above; no two strips intersect.
  Scene s;
  auto strip = [&](std::vector<Vec3d> q) { add_mesh(s, polygons({q})); };
  strip({{0, 0, 0}, {4, 0, 2}, {4, 1, 2}, {0, 1, 0}});                       // z = x/2
  strip({{3, 0, 0.25}, {4, 0, 0.25}, {4, 4, 2.25}, {3, 4, 2.25}});           // z = 1/4 + y/2
  strip({{4, 3, 0.25}, {4, 4, 0.25}, {0, 4, 2.25}, {0, 3, 2.25}});           // z = 1/4 + (4-x)/2
  strip({{1, 4, 0.25}, {0, 4, 0.25}, {0, 0, 2.25}, {1, 0, 2.25}});           // z = 1/4 + (4-y)/2
  for (const auto& f : s.faces) BOOST_REQUIRE(CGAL::is_positive(f.normal.z()));
  const Camera plan = make_camera(camera_preset("plan", s), &s);
  const VisibleMap vm = compute_visibility(s, plan);
  const DepthOrder d = depth_order(s, plan, vm.from_eye);
  BOOST_REQUIRE_EQUAL(d.cycles.size(), 1u);
  BOOST_CHECK_EQUAL(d.cycles[0].size(), 4u);
  BOOST_CHECK_GT(d.splits, 0);
  BOOST_CHECK(d.resolved);
  BOOST_CHECK_GT(d.pieces.size(), 4u);
  check_view(s, plan, 300, 12);
  check_view(s, make_camera(perspective({2, 2, 12}, {2, 2, 0}, 60, {0, 1, 0})), 300, 13);
}

BOOST_AUTO_TEST_CASE(two_interpenetrating_faces) {
  Scene s;
  add_mesh(s, polygons({{{0, 0, 0}, {2, 0, 2}, {2, 1, 2}, {0, 1, 0}}}));  // z = x
  add_mesh(s, polygons({{{0, 0, 2}, {2, 0, 0}, {2, 1, 0}, {0, 1, 2}}}));  // z = 2 - x
  const Camera plan = make_camera(camera_preset("plan", s), &s);
  const VisibleMap vm = compute_visibility(s, plan);
  BOOST_CHECK(vm.faces[0].visible_area.planar == 1);  // each visible on its upper half
  BOOST_CHECK(vm.faces[1].visible_area.planar == 1);
  const DepthOrder d = depth_order(s, plan, vm.from_eye);
  BOOST_CHECK_EQUAL(d.cycles.size(), 1u);
  BOOST_CHECK(d.resolved);
  BOOST_CHECK_EQUAL(d.pieces.size(), 4u);  // each split once along x = 1
  check_view(s, plan, 300, 14);
  check_view(s, make_camera(perspective({1, -4, 6}, {1, 0.5, 1}, 60)), 300, 15);
}

BOOST_AUTO_TEST_SUITE_END()
