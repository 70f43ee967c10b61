// Faces with holes (CityJSON inner rings): kept as holes by add_mesh, light through them, shadow
// on them, the oracle agreeing; rings that are no valid polygon with holes (holes outside the
// exterior, self-touching and self-crossing exteriors) turned into exact face parts, reported.
#include "support.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

FT q(long p, long r = 1) { return FT(p) / FT(r); }

// A horizontal square ring x0..x1 × y0..y1 at height z as vertex positions, counter-clockwise
// seen from above (or clockwise when cw).
std::vector<Vec3d> square(double x0, double y0, double x1, double y1, double z, bool cw = false) {
  std::vector<Vec3d> r{{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  if (cw) std::reverse(r.begin(), r.end());
  return r;
}

// One face (the outer ring) with holes, as a RawMesh: vertices outer then holes.
RawMesh holed(const std::vector<Vec3d>& outer, const std::vector<std::vector<Vec3d>>& holes,
              const std::string& name = "holed") {
  RawMesh m;
  m.name = m.source = name;
  std::vector<int> ring;
  for (const auto& v : outer) {
    ring.push_back(static_cast<int>(m.vertices.size()));
    m.vertices.push_back(v);
  }
  m.faces.push_back(ring);
  m.holes.emplace_back();
  for (const auto& h : holes) {
    std::vector<int> hr;
    for (const auto& v : h) {
      hr.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back(v);
    }
    m.holes.back().push_back(hr);
  }
  return m;
}

// Sum of the exact chart areas of the scene's faces of input face id `id`.
FT parts_area(const Scene& s, int id) {
  FT a = 0;
  for (const auto& f : s.faces)
    if (f.face_id == id) a += f.area().planar;
  return a;
}

bool has_diagnostic(const Scene& s, const std::string& what) {
  return std::any_of(s.diagnostics.begin(), s.diagnostics.end(),
                     [&](const Diagnostic& d) { return d.what.find(what) != std::string::npos; });
}

// A courtyard building as one closed mesh: 0..10 square, courtyard 4..6, height 3; roof and
// bottom have the courtyard as a hole, the courtyard walls face into it.
RawMesh courtyard_building() {
  RawMesh m;
  m.name = m.source = "courtyard";
  auto v = [&](double x, double y, double z) {
    m.vertices.push_back({x, y, z});
    return static_cast<int>(m.vertices.size()) - 1;
  };
  const int o0 = v(0, 0, 0), o1 = v(10, 0, 0), o2 = v(10, 10, 0), o3 = v(0, 10, 0);
  const int O0 = v(0, 0, 3), O1 = v(10, 0, 3), O2 = v(10, 10, 3), O3 = v(0, 10, 3);
  const int i0 = v(4, 4, 0), i1 = v(6, 4, 0), i2 = v(6, 6, 0), i3 = v(4, 6, 0);
  const int I0 = v(4, 4, 3), I1 = v(6, 4, 3), I2 = v(6, 6, 3), I3 = v(4, 6, 3);
  m.faces = {{O0, O1, O2, O3},                                                  // roof, up
             {o0, o3, o2, o1},                                                  // bottom, down
             {o0, o1, O1, O0}, {o1, o2, O2, O1}, {o2, o3, O3, O2}, {o3, o0, O0, O3},  // outer walls
             {i0, I0, I1, i1}, {i1, I1, I2, i2}, {i2, I2, I3, i3}, {i3, I3, I0, i0}};  // courtyard walls
  m.holes.resize(m.faces.size());
  m.holes[0] = {{I0, I3, I2, I1}};  // clockwise seen from above
  m.holes[1] = {{i0, i1, i2, i3}};  // clockwise seen from below
  return m;
}


// A box with every face reversed (rings clockwise seen from outside), as the PLATEAU solids are.
RawMesh inside_out_box(double x0, double y0, double z0, double x1, double y1, double z1) {
  RawMesh b = box(x0, y0, z0, x1, y1, z1, "inside-out");
  for (auto& f : b.faces) std::reverse(f.begin(), f.end());
  return b;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(real_orientation)

BOOST_AUTO_TEST_CASE(a_city_solid_mostly_inside_out_is_turned_outward) {
  // Four of six faces given the wrong way round: the consistent orientation kept by the majority
  // is inward, so the exact volume turns the whole box outward (the four reversed).
  RawMesh b = box(0, 0, 0, 2, 2, 2, "mixed");
  for (int k = 0; k < 4; ++k) std::reverse(b.faces[k].begin(), b.faces[k].end());
  b.lenient = true;
  Scene s;
  add_mesh(s, ground(-6, -6, 6, 6));
  add_mesh(s, b);
  BOOST_CHECK(has_diagnostic(s, "4 of 6 faces reversed (1 closed part inside out: negative volume)"));
  BOOST_CHECK(s.meshes[1].closed);
  for (int j = 1; j <= 6; ++j) {  // every normal points away from the box's centre (1,1,1)
    const Face& f = s.faces[static_cast<std::size_t>(j)];
    BOOST_CHECK(CGAL::is_positive(f.normal * (f.vertices[0] - Point3(1, 1, 1))));
  }
  s.lights.push_back(sun_from_direction({1, 2, 4}));
  s.lights.push_back(point_light({1, 1, 5}));
  const auto maps = check_scene(s, 8);
  // Sun (1,2,4): the 2×2 footprint swept by (−1/2, −1): 4 + 2·1 + 2·(1/2) = 7 on the ground.
  BOOST_CHECK(maps[0].faces[0].hidden_area.planar == 7);
}

BOOST_AUTO_TEST_CASE(a_consistent_inside_out_city_mesh_is_left_to_the_reader) {
  // Wholly inside out but consistent: add_mesh leaves it (the CityJSON reader orients shells,
  // knowing voids from exteriors).
  RawMesh b = inside_out_box(0, 0, 0, 2, 2, 2);
  b.lenient = true;
  Scene s;
  add_mesh(s, b);
  BOOST_CHECK(!has_diagnostic(s, "reversed"));
  BOOST_CHECK(CGAL::is_positive(s.faces[0].normal.z()));
}

BOOST_AUTO_TEST_CASE(one_face_the_wrong_way_is_turned_like_its_neighbours) {
  RawMesh b = box(0, 0, 0, 2, 2, 2, "one-off");
  std::reverse(b.faces[1].begin(), b.faces[1].end());  // the top, facing down
  b.lenient = true;
  Scene s;
  add_mesh(s, b);
  BOOST_CHECK(has_diagnostic(s, "1 of 6 faces reversed (oriented like their neighbours)"));
  BOOST_CHECK(CGAL::is_positive(s.faces[1].normal.z()));
  BOOST_CHECK(s.meshes[0].closed);
}

BOOST_AUTO_TEST_CASE(a_mesh_file_keeps_its_orientation) {
  // Not a city model: an inside-out box is a room; a lamp inside lights its floor.
  Scene s;
  add_mesh(s, inside_out_box(0, 0, 0, 4, 4, 4));
  BOOST_CHECK(!has_diagnostic(s, "reversed"));
  BOOST_CHECK(CGAL::is_positive(s.faces[0].normal.z()));  // the floor faces up, into the room
  s.lights.push_back(point_light({2, 2, 3}));
  const auto maps = check_scene(s, 8);
  BOOST_CHECK(maps[0].faces[0].state == FaceState::Facing);
  BOOST_CHECK(maps[0].faces[0].hidden_area.planar == 0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shadows_holes)

BOOST_AUTO_TEST_CASE(a_hole_is_kept_oriented_and_subtracted) {
  Scene s;
  add_mesh(s, holed(square(0, 0, 10, 10, 0), {square(4, 4, 6, 6, 0)}));  // hole given counter-clockwise
  BOOST_REQUIRE_EQUAL(s.faces.size(), 1u);
  const Face& f = s.faces[0];
  BOOST_REQUIRE(f.has_holes());
  BOOST_CHECK_EQUAL(f.hole_polygons.size(), 1u);
  BOOST_CHECK(f.hole_polygons[0].orientation() == CGAL::CLOCKWISE);
  BOOST_CHECK(!f.convex);
  BOOST_CHECK_EQUAL(f.triangles.size(), 8u);  // n + 2h − 2 = 8 + 2 − 2
  BOOST_CHECK(f.area().planar == 96);
  BOOST_CHECK(!f.contains(Point2(5, 5)));
  BOOST_CHECK(f.contains(Point2(4, 5)));  // the hole's boundary belongs to the face
  BOOST_CHECK(f.contains(Point2(1, 1)));
  BOOST_CHECK(has_diagnostic(s, "hole 0: oriented like the exterior, reversed"));
  // The triangles cover the face and not the hole: their areas sum to the face's.
  FT sum = 0;
  for (const auto& t : f.triangles) {
    const FT a = CGAL::area(f.chart_corner(t[0]), f.chart_corner(t[1]), f.chart_corner(t[2]));
    BOOST_CHECK(CGAL::is_positive(a));
    sum += a;
  }
  BOOST_CHECK(sum == 96);
}

BOOST_AUTO_TEST_CASE(light_passes_through_a_hole) {
  // A 4×4 roof at z = 2 with a 2×2 hole over a 10×10 ground, sun overhead: the ground's shadow
  // is the roof's ring, 16 − 4 = 12; the hole's light lands on the ground.
  Scene s;
  add_mesh(s, ground(-3, -3, 7, 7));
  add_mesh(s, holed(square(0, 0, 4, 4, 2), {square(1, 1, 3, 3, 2, true)}));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const auto maps = check_scene(s, 12);
  const FaceOcclusion& g = maps[0].faces[0];
  BOOST_CHECK(g.hidden_area.planar == 12);
  BOOST_CHECK(g.exposed_area.planar == 88);
  BOOST_CHECK_EQUAL(locate(g.exposed, Point2(2, 2)), 1);   // under the hole: lit
  BOOST_CHECK_EQUAL(locate(g.hidden, Point2(q(1, 2), q(1, 2))), 1);
  BOOST_CHECK(!oracle_in_shadow(s, 0, Point2(2, 2), s.lights[0]));
  BOOST_CHECK(oracle_in_shadow(s, 0, Point2(q(1, 2), q(1, 2)), s.lights[0]));
}

BOOST_AUTO_TEST_CASE(a_holed_receiver_gets_a_ring_shaped_map) {
  // Ground 10×10 with a 2×2 hole, a 4×4 box above the hole, sun overhead: the shadow is the box's
  // footprint minus the hole, 16 − 4 = 12; lit 96 − 12 = 84.
  Scene s;
  add_mesh(s, holed(square(0, 0, 10, 10, 0), {square(4, 4, 6, 6, 0, true)}));
  add_mesh(s, box(3, 3, 1, 7, 7, 2));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  s.lights.push_back(sun_from_direction({1, -2, 5}));
  s.lights.push_back(point_light({5, 5, 8}));
  const auto maps = check_scene(s, 12);
  const FaceOcclusion& g = maps[0].faces[0];
  BOOST_CHECK(g.hidden_area.planar == 12);
  BOOST_CHECK(g.exposed_area.planar == 84);
  BOOST_CHECK_EQUAL(locate(g.hidden, Point2(5, 5)), -1);  // the hole is no part of the map
  BOOST_CHECK_EQUAL(locate(g.exposed, Point2(5, 5)), -1);
  // Point light at (5,5,8) over the box top (z = 2): the shadow of the 4×4 top is scaled by
  // 8 / (8 − 2) = 4/3 about (5,5): 16/3 wide, area 256/9, minus the hole 4.
  BOOST_CHECK(maps[2].faces[0].hidden_area.planar == q(256, 9) - 4);
}

BOOST_AUTO_TEST_CASE(a_courtyard_building_is_closed_and_right) {
  Scene s;
  add_mesh(s, ground(-5, -5, 15, 15));
  add_mesh(s, courtyard_building());
  BOOST_CHECK(s.meshes[1].closed);
  BOOST_CHECK(s.faces[1].has_holes());
  BOOST_CHECK(s.faces[1].area().planar == 96);
  s.lights.push_back(sun_from_direction({1, 1, 3}));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  s.lights.push_back(point_light({5, 5, 10}));
  const auto maps = check_scene(s, 10);
  // Overhead sun: the courtyard floor (the ground under 4..6) is lit, the building's footprint
  // 100 − 4 is the ground's shadow.
  BOOST_CHECK(maps[1].faces[0].hidden_area.planar == 96);
  BOOST_CHECK_EQUAL(locate(maps[1].faces[0].exposed, Point2(5, 5)), 1);
  // Sun toward (1,1,3): a floor point (x, y, 0) sees the sun through the opening at z = 3 where
  // (x + 1, y + 1) lies in 4..6: the courtyard floor lit is the unit square 4..5 × 4..5.
  const FaceOcclusion& g = maps[0].faces[0];
  BOOST_CHECK_EQUAL(locate(g.exposed, Point2(q(9, 2), q(9, 2))), 1);
  BOOST_CHECK_EQUAL(locate(g.hidden, Point2(q(11, 2), q(11, 2))), 1);
}

BOOST_AUTO_TEST_CASE(a_non_planar_face_with_a_hole_keeps_it) {
  // Exterior non-planar by one raised corner; the triangles cover the exterior minus the hole.
  std::vector<Vec3d> outer = square(0, 0, 10, 10, 0);
  outer[2][2] = 1;  // (10, 10, 1)
  Scene s;
  add_mesh(s, holed(outer, {square(4, 4, 6, 6, 0, true)}));
  BOOST_CHECK_EQUAL(s.triangulated_faces, 1);
  BOOST_CHECK(has_diagnostic(s, "non-planar face with holes triangulated into"));
  BOOST_CHECK(s.faces.size() >= 8u);
  for (const auto& f : s.faces) BOOST_CHECK(!f.has_holes());
  // Every triangle of the planar part (z = 0 everywhere but near the raised corner) avoids the
  // hole: the triangles' xy-areas sum to the exterior's 100 minus the hole's 4.
  FT xy = 0;
  for (const auto& f : s.faces) {
    const Point3 &a = f.vertices[0], &b = f.vertices[1], &c = f.vertices[2];
    xy += CGAL::area(Point2(a.x(), a.y()), Point2(b.x(), b.y()), Point2(c.x(), c.y()));
  }
  BOOST_CHECK(xy == 96);
}

BOOST_AUTO_TEST_CASE(a_hole_across_the_exterior_becomes_exterior_minus_hole) {
  Scene s;
  add_mesh(s, holed(square(0, 0, 10, 10, 0), {square(8, 4, 12, 6, 0, true)}));
  BOOST_CHECK(has_diagnostic(s, "holes not inside the exterior or overlapping"));
  BOOST_CHECK(parts_area(s, 0) == 96);  // 100 − (8..10 × 4..6)
  for (const auto& f : s.faces) BOOST_CHECK(!f.contains(f.chart(Point3(9, 5, 0))));
  s.lights.push_back(sun_from_direction({1, 2, 4}));
  check_scene(s, 6);
}

BOOST_AUTO_TEST_CASE(a_self_touching_ring_is_split_not_rejected) {
  // Two unit squares touching at (1,1), as one ring visiting (1,1) twice: two parts, area 2,
  // not an error even for a strict (non-lenient) mesh.
  Scene s;
  add_mesh(s, polygons({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {1, 1, 0}, {0, 1, 0}}}));
  BOOST_CHECK(s.faces.size() >= 2u);
  BOOST_CHECK(parts_area(s, 0) == 2);
  BOOST_CHECK(has_diagnostic(s, "self-touching face split at its repeated vertices"));
  for (const auto& f : s.faces) BOOST_CHECK(f.polygon.is_simple());
  // A keyhole: the exterior 4×4 runs along a bridge to an inner clockwise loop (a hole 2×2).
  Scene k;
  add_mesh(k, polygons({{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}, {0, 2, 0}, {1, 2, 0}, {1, 3, 0}, {3, 3, 0},
                         {3, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}}));
  BOOST_CHECK(parts_area(k, 0) == 12);
  BOOST_REQUIRE_EQUAL(k.faces.size(), 1u);
  BOOST_CHECK(k.faces[0].has_holes());
  BOOST_CHECK(!k.faces[0].contains(Point2(2, 2)));
  k.lights.push_back(sun_from_direction({1, 2, 4}));
  add_mesh(k, box(1, 1, 1, 2, 2, 2));
  check_scene(k, 8);
}

BOOST_AUTO_TEST_CASE(many_holes_in_one_face) {
  // A 100×100 ground with 2,500 unit holes (a grid): one face, area 10,000 − 2,500, and the
  // sun through a roof of the same pattern right above it lights exactly the holes' images.
  std::vector<std::vector<Vec3d>> holes;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) holes.push_back(square(2 * i + 0.5, 2 * j + 0.5, 2 * i + 1.5, 2 * j + 1.5, 0, true));
  Scene s;
  add_mesh(s, holed(square(0, 0, 100, 100, 0), holes));
  BOOST_REQUIRE_EQUAL(s.faces.size(), 1u);
  BOOST_CHECK_EQUAL(s.faces[0].hole_polygons.size(), 2500u);
  BOOST_CHECK(s.faces[0].area().planar == 7500);
  add_mesh(s, box(10, 10, 1, 30, 30, 2));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const OcclusionMap m = compute_shadows(s, 0);
  // The box covers 20×20 = 400 with 100 holes of 1 inside: shadow 300.
  BOOST_CHECK(m.faces[0].hidden_area.planar == 300);
  BOOST_CHECK(m.faces[0].exposed_area.planar == 7200);
}

BOOST_AUTO_TEST_SUITE_END()
