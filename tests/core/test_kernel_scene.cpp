// kernel.h and scene.h: exact conversion, rational strings, exact areas, charts, topology.
#include "support.h"

#include "sciagraph/core/generate.h"

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace sciagraph;
using namespace sciagraph::test;

BOOST_AUTO_TEST_SUITE(kernel)

BOOST_AUTO_TEST_CASE(doubles_convert_exactly) {
  BOOST_CHECK_EQUAL(rational_string(exact(0.1)), "3602879701896397/36028797018963968");
  BOOST_CHECK_EQUAL(rational_string(exact(-2.5)), "-5/2");
  BOOST_CHECK_EQUAL(rational_string(FT(1) / 3), "1/3");
  BOOST_CHECK_EQUAL(rational_string(exact(1e7)), "10000000");
  BOOST_CHECK_THROW(exact(std::nan("")), std::invalid_argument);
  BOOST_CHECK_THROW(exact(INFINITY), std::invalid_argument);
  BOOST_CHECK(exact(0.1) + exact(0.2) != exact(0.3));  // exact, so the classic double identity fails
}

BOOST_AUTO_TEST_CASE(exact_area_strings) {
  BOOST_CHECK_EQUAL((ExactArea{FT(2), FT(25) / 16}).exact_string(), "5/2");
  BOOST_CHECK_EQUAL((ExactArea{FT(2), FT(5) / 4}).exact_string(), "2*sqrt(5/4)");
  BOOST_CHECK_EQUAL((ExactArea{FT(0), FT(2)}).exact_string(), "0");
  BOOST_CHECK_EQUAL((ExactArea{FT(7) / 4, FT(1)}).exact_string(), "7/4");
  BOOST_CHECK_CLOSE((ExactArea{FT(2), FT(5) / 4}).value(), std::sqrt(5.0), 1e-13);
}

BOOST_AUTO_TEST_CASE(area_of_polygon_with_hole) {
  Point2 outer[] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  Point2 hole[] = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};  // clockwise
  PolygonWithHoles2 p(Polygon2(outer, outer + 4));
  p.add_hole(Polygon2(hole, hole + 4));
  BOOST_CHECK(area(p) == 15);
  BOOST_CHECK(area(std::vector<PolygonWithHoles2>{p, p}) == 30);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(scene)

BOOST_AUTO_TEST_CASE(a_lenient_mesh_takes_a_self_intersecting_face_as_its_even_odd_region) {
  // Real city data (RawMesh::lenient): a ring whose edges cross is taken as its even-odd region
  // (exact crossing point) and reported, the rest kept; without it the same face is an
  // InputError naming it. Ring (0,0) (4,0) (0,4) (1,4): edges 2 and 4 cross at (4/5, 16/5); the
  // region is the triangles (0,0) (4,0) X, area 32/5, and X (0,4) (1,4), area 2/5.
  RawMesh m = polygons({{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 4, 0}},
                        {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}, "city");
  Scene strict;
  BOOST_CHECK_THROW(add_mesh(strict, m), InputError);
  m.lenient = true;
  Scene s;
  add_mesh(s, m);
  FT a = 0;
  int parts = 0;
  for (const auto& f : s.faces)
    if (f.face_id == 0) {
      a += f.area().planar;
      ++parts;
      BOOST_CHECK(f.polygon.is_simple());
    }
  BOOST_CHECK(parts >= 2);
  BOOST_CHECK(a == FT(34) / FT(5));
  BOOST_CHECK_EQUAL(s.faces.back().face_id, 1);
  BOOST_CHECK_EQUAL(s.dropped_faces, 0);
  BOOST_REQUIRE_EQUAL(s.diagnostics.size(), 1u);
  BOOST_CHECK(s.diagnostics[0].what.find("self-intersecting face: taken as its even-odd region") == 0);
}

BOOST_AUTO_TEST_CASE(charts_are_counter_clockwise_and_lift_exactly) {
  Scene s;
  add_mesh(s, make_box(0, 0, 0, 1, 2, 3));
  add_mesh(s, polygons({{{0, 0, 0}, {3, 0, 1}, {3, 2, 2}, {0, 2, 1}}}));  // tilted plane
  for (const Face& f : s.faces) {
    BOOST_CHECK(f.polygon.orientation() == CGAL::COUNTERCLOCKWISE);
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      BOOST_CHECK(f.lift(f.polygon[k]) == f.vertices[k]);
      BOOST_CHECK(f.chart(f.vertices[k]) == f.polygon[k]);
    }
  }
  // Bottom face: normal -z, chart drops z with swapped axes.
  BOOST_CHECK_EQUAL(s.faces[0].axis, 2);
  BOOST_CHECK(s.faces[0].normal.z() < 0);
  BOOST_CHECK(s.faces[0].area().planar == 2);
  // Tilted: normal ∝ (-1/3·..): area = |n| / 2 exactly as planar·sqrt(scale).
  const Face& t = s.faces.back();
  BOOST_CHECK_EQUAL(t.axis, 2);
  const FT a3_sq = t.normal.squared_length() / 4;
  BOOST_CHECK(t.area().planar * t.area().planar * t.area().scale_sq == a3_sq);
}

BOOST_AUTO_TEST_CASE(topology_closed_capped_convex) {
  Scene s;
  add_mesh(s, make_box(0, 0, 0, 1, 1, 1, true));
  add_mesh(s, make_box(0, 0, 0, 1, 1, 1, false));
  add_mesh(s, make_quad(0, 0, 1, 1));
  BOOST_CHECK(s.meshes[0].closed && !s.meshes[0].capped && s.meshes[0].convex);
  BOOST_CHECK(!s.meshes[1].closed && s.meshes[1].capped && s.meshes[1].convex);
  BOOST_REQUIRE_EQUAL(s.meshes[1].caps.size(), 1u);
  BOOST_CHECK(s.meshes[1].caps[0].z() < 0 && s.meshes[1].caps[0].x() == 0 && s.meshes[1].caps[0].y() == 0);
  BOOST_CHECK_EQUAL(s.meshes[1].face_count, 5);
  // A quad is "capped" by its own back side: closed as a zero-volume solid.
  BOOST_CHECK(s.meshes[2].capped);
  // Inward-facing box: closed, not convex.
  RawMesh in = make_box(0, 0, 0, 1, 1, 1, true);
  for (auto& f : in.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, in);
  BOOST_CHECK(s.meshes[3].closed && !s.meshes[3].convex);
}

BOOST_AUTO_TEST_CASE(transforms_are_exact) {
  Scene s;
  Transform rot;
  rot.A = {3, -4, 0, 4, 3, 0, 0, 0, 5};
  rot.t = {0.5, 0.25, 1e6};
  add_mesh(s, make_quad(0, 0, 1, 1), {}, rot);
  BOOST_CHECK(s.meshes[0].vertices[2] == Point3(FT(-1) / 2, FT(29) / 4, 1000000));
  BOOST_CHECK(s.faces[0].area().planar * s.faces[0].area().planar * s.faces[0].area().scale_sq == 625);
  BOOST_CHECK_EQUAL(s.faces[0].face_id, 0);
}

BOOST_AUTO_TEST_CASE(face_ids_count_across_meshes) {
  Scene s;
  add_mesh(s, make_box(0, 0, 0, 1, 1, 1));
  add_mesh(s, polygons({{{0, 0, 5}, {1, 0, 5}, {2, 0, 5}}, {{0, 0, 6}, {1, 0, 6}, {1, 1, 6}}}));
  BOOST_CHECK_EQUAL(s.input_faces, 8);
  BOOST_CHECK_EQUAL(s.dropped_faces, 1);
  BOOST_REQUIRE_EQUAL(s.faces.size(), 7u);
  BOOST_CHECK_EQUAL(s.faces[6].face_id, 7);
  BOOST_CHECK_EQUAL(s.faces[6].mesh_id, 1);
}

BOOST_AUTO_TEST_CASE(lights) {
  const Light east = sun_from_angles(90, 0);
  BOOST_CHECK(east.direction.x() == 1);
  BOOST_CHECK(CGAL::abs(east.direction.y()) < FT(1e-15));
  const Light north_high = sun_from_angles(0, 90);
  BOOST_CHECK(north_high.direction.z() == 1);
  BOOST_CHECK_THROW(sun_from_direction({0, 0, 0}), InputError);
  BOOST_CHECK_THROW(sun_from_direction({0, std::nan(""), 1}), InputError);
  BOOST_CHECK_THROW(point_light({0, 0, INFINITY}), InputError);
  BOOST_CHECK_THROW(point_light({0, 0, 1}, -1), InputError);
  BOOST_CHECK(point_light({0.5, 0, 1}).position == Point3(FT(1) / 2, 0, 1));
}

BOOST_AUTO_TEST_SUITE_END()
