// The light pass: analytic answers, invariants, the exact oracle, degenerate inputs.
#include "support.h"

#include "sciagraph/core/generate.h"
#include "light/receiver.h"

#include <CGAL/convex_hull_2.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

// Polygon equality up to the cyclic start (same orientation): check/invariants.h's same_cycle.
bool same_cycle(const Polygon2& a, const std::vector<Point2>& b) {
  return sciagraph::same_cycle(a, Polygon2(b.begin(), b.end()));
}

FT q(long p, long r = 1) { return FT(p) / FT(r); }

int ground_face(const Scene& s) { return 0; }

// area² of a face's piece as an exact, chart-independent number
FT area_sq(const ExactArea& a) { return a.planar * a.planar * a.scale_sq; }

}  // namespace

BOOST_AUTO_TEST_SUITE(shadows_analytic)

BOOST_AUTO_TEST_CASE(unit_cube_on_ground_under_rational_sun) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, box(0, 0, 0, 1, 1, 1, "cube"));
  s.lights.push_back(sun_from_direction({1, 2, 4}));
  for (bool hulls : {true, false}) {
    OcclusionOptions opt;
    opt.convex_hulls = hulls;
    const OcclusionMap m = compute_shadows(s, 0, opt);
    const FaceOcclusion& g = m.faces[ground_face(s)];
    BOOST_REQUIRE_EQUAL(g.hidden.size(), 1u);
    BOOST_CHECK(!g.hidden[0].has_holes());
    // The top square moves by -(1/4, 1/2) to the ground; the shadow is the hexagon hull.
    std::vector<Point2> hex{{q(-1, 4), q(-1, 2)}, {q(3, 4), q(-1, 2)}, {1, 0}, {1, 1}, {0, 1}, {q(-1, 4), q(1, 2)}};
    BOOST_CHECK(same_cycle(g.hidden[0].outer_boundary(), hex));
    BOOST_CHECK(g.hidden_area.planar == q(7, 4));
    BOOST_CHECK(g.exposed_area.planar == q(400) - q(7, 4));
    BOOST_CHECK_EQUAL(g.hidden_area.exact_string(), "7/4");
    BOOST_REQUIRE_EQUAL(g.exposed.size(), 1u);
    BOOST_CHECK_EQUAL(g.exposed[0].number_of_holes(), 1u);
    // Cube faces: bottom, -y and -x face away (attached); top, +x, +y are lit and unshadowed.
    const int c0 = s.meshes[1].first_face;
    const FaceState expect[6] = {FaceState::TurnedAway, FaceState::Facing, FaceState::TurnedAway,
                                 FaceState::Facing, FaceState::Facing, FaceState::TurnedAway};
    for (int k = 0; k < 6; ++k) {
      BOOST_CHECK(m.faces[c0 + k].state == expect[k]);
      if (expect[k] == FaceState::Facing) BOOST_CHECK(m.faces[c0 + k].hidden_area.planar == 0);
      else BOOST_CHECK(m.faces[c0 + k].hidden_area.planar == 1);
    }
    // Occluders of the ground: the cube's lit faces that overlap its shadow (top, +x, +y).
    BOOST_CHECK((g.occluders == std::vector<int>{c0 + 1, c0 + 3, c0 + 4}));
    check_map(s, m, 0, 1);
  }
}

BOOST_AUTO_TEST_CASE(square_under_point_light_scales_by_two) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, ground(0, 0, 1, 1, 1, true));  // a square at z = 1 (facing down, toward the ground)
  s.lights.push_back(point_light({0.5, 0.5, 2}));
  const OcclusionMap m = compute_shadows(s, 0);
  const FaceOcclusion& g = m.faces[0];
  BOOST_REQUIRE_EQUAL(g.hidden.size(), 1u);
  std::vector<Point2> sq{{q(-1, 2), q(-1, 2)}, {q(3, 2), q(-1, 2)}, {q(3, 2), q(3, 2)}, {q(-1, 2), q(3, 2)}};
  BOOST_CHECK(same_cycle(g.hidden[0].outer_boundary(), sq));
  BOOST_CHECK(g.hidden_area.planar == 4);
  // The square faces down: the light above sees its back: attached shadow.
  BOOST_CHECK(m.faces[1].state == FaceState::TurnedAway);
  BOOST_CHECK_EQUAL(check_map(s, m, 40, 3).disagreements, 0);
}

BOOST_AUTO_TEST_CASE(point_light_beyond_occluder_casts_nothing) {
  // The occluder lies above the light: it is outside the slab between ground and light.
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, ground(0, 0, 1, 1, 3, true));
  s.lights.push_back(point_light({0.5, 0.5, 2}));
  const OcclusionMap m = compute_shadows(s, 0);
  BOOST_CHECK(m.faces[0].hidden.empty());
  BOOST_CHECK(m.faces[0].exposed_area.planar == 400);
  BOOST_CHECK(m.faces[1].state == FaceState::Facing);  // its underside faces the light
}

BOOST_AUTO_TEST_CASE(tilted_face_area_is_exact_irrational) {
  Scene s;
  // A roof plane z = x/2 over [0,2]x[0,1]: area = 2*sqrt(5)/2 = sqrt(5).
  add_mesh(s, polygons({{{0, 0, 0}, {2, 0, 1}, {2, 1, 1}, {0, 1, 0}}}));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const OcclusionMap m = compute_shadows(s, 0);
  BOOST_CHECK(m.faces[0].area.planar == 2);
  BOOST_CHECK(m.faces[0].area.scale_sq == q(5, 4));
  BOOST_CHECK_EQUAL(m.faces[0].area.exact_string(), "2*sqrt(5/4)");
  BOOST_CHECK_CLOSE(m.faces[0].area.value(), std::sqrt(5.0), 1e-12);
}

BOOST_AUTO_TEST_CASE(two_sided_face_receives_from_behind) {
  Scene s;
  Material two;
  two.two_sided = true;
  add_mesh(s, ground(-5, -5, 5, 5, 0, true), two);  // faces down, lit from above anyway
  add_mesh(s, ground(0, 0, 1, 1, 1));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  const OcclusionMap m = compute_shadows(s, 0);
  BOOST_CHECK(m.faces[0].state == FaceState::Facing);
  BOOST_CHECK(m.faces[0].hidden_area.planar == 1);
  BOOST_CHECK_EQUAL(check_map(s, m, 40, 5).disagreements, 0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shadows_invariants)

BOOST_AUTO_TEST_CASE(random_cities_partition_and_oracle) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Scene s = seed == 3 ? generate_city(12, seed, 60, true) : random_city(12, seed, 60);
    s.lights.push_back(sun_from_direction({0.3125, -0.625, 1}));
    s.lights.push_back(sun_from_direction({-1, 0.25, 0.5}));
    s.lights.push_back(point_light({20.5, 30.25, 55}));
    s.lights.push_back(point_light({31.5, 29.75, 12.5}));  // among the buildings
    BOOST_TEST_CONTEXT("seed " << seed) { check_scene(s, 4, seed); }
  }
}

BOOST_AUTO_TEST_CASE(hulls_and_faces_give_the_same_map) {
  Scene s = random_city(15, 7, 60);
  s.lights.push_back(sun_from_direction({0.5, 0.75, 1}));
  s.lights.push_back(point_light({25, 25, 30}));
  for (int l = 0; l < 2; ++l) {
    OcclusionOptions a, b;
    b.convex_hulls = false;
    b.parallel = false;
    const OcclusionMap ma = compute_shadows(s, l, a), mb = compute_shadows(s, l, b);
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
      BOOST_CHECK(ma.faces[i].hidden_area == mb.faces[i].hidden_area);
      BOOST_CHECK(symmetric_difference_area(ma.faces[i].hidden, mb.faces[i].hidden) == 0);
      BOOST_CHECK(ma.faces[i].occluders == mb.faces[i].occluders);
    }
  }
}

BOOST_AUTO_TEST_CASE(rigid_motions_and_reordering_change_no_area) {
  // Base: a few boxes and a ground; lights moved with the scene.
  std::vector<RawMesh> meshes{ground(-20, -20, 40, 40), box(0, 0, 0, 4, 3, 5), box(6, 1, 0, 9, 8, 2.5),
                              box(2, 5, 0, 5, 7, 9), box(-4, -3, 0, -1, 1, 3.25)};
  const Vec3d sun{0.375, -0.5, 1};
  const Vec3d lamp{3.5, 2.25, 12};
  auto build = [&](const Transform& xf, bool reverse_faces) {
    Scene s;
    for (RawMesh m : meshes) {
      if (reverse_faces) std::reverse(m.faces.begin(), m.faces.end());
      add_mesh(s, m, {}, xf);
    }
    auto apply = [&](const Vec3d& v, bool point) {
      Vec3d r{};
      for (int i = 0; i < 3; ++i)
        r[i] = xf.A[3 * i] * v[0] + xf.A[3 * i + 1] * v[1] + xf.A[3 * i + 2] * v[2] + (point ? xf.t[i] : 0);
      return r;
    };
    s.lights.push_back(sun_from_direction(apply(sun, false)));
    s.lights.push_back(point_light(apply(lamp, true)));
    return s;
  };
  auto shadow_areas_sq = [](const Scene& s, int l, bool reversed) {
    const OcclusionMap m = compute_shadows(s, l);
    std::vector<FT> out;
    for (const auto& mesh : s.meshes) {
      std::vector<FT> part;
      for (int i = mesh.first_face; i < mesh.first_face + mesh.face_count; ++i)
        part.push_back(area_sq(m.faces[i].hidden_area));
      if (reversed) std::reverse(part.begin(), part.end());
      out.insert(out.end(), part.begin(), part.end());
    }
    return out;
  };
  const Scene base = build({}, false);
  Transform shift;  // rational (dyadic) translation
  shift.t = {1e6 + 0.375, -2.5e6 + 0.125, 7.75};
  Transform cyc;  // axis permutation x->y->z->x (a rotation)
  cyc.A = {0, 0, 1, 1, 0, 0, 0, 1, 0};
  Transform rot;  // Pythagorean rotation about z, times 5 (areas times 25)
  rot.A = {3, -4, 0, 4, 3, 0, 0, 0, 5};
  for (int l = 0; l < 2; ++l) {
    const auto a0 = shadow_areas_sq(base, l, false);
    BOOST_CHECK(a0 == shadow_areas_sq(build(shift, false), l, false));
    BOOST_CHECK(a0 == shadow_areas_sq(build(cyc, false), l, false));
    BOOST_CHECK(a0 == shadow_areas_sq(build({}, true), l, true));
    auto a5 = shadow_areas_sq(build(rot, false), l, false);
    BOOST_REQUIRE_EQUAL(a5.size(), a0.size());
    for (std::size_t i = 0; i < a0.size(); ++i) BOOST_CHECK(a5[i] == 625 * a0[i]);
    FT total = 0;
    for (const auto& v : a0) total += v;
    BOOST_CHECK(CGAL::is_positive(total));  // the test has shadows to compare
  }
}

// The pass casts along the primitive integer vector of a sun's direction (light_pass.cpp): the
// direction (2/5, -7/10, 3/5), that times 10 (4, -7, 6) and times 1/7 give one map, exactly, and
// the oracle (which walks toward the light along the direction as given) agrees with it; the
// double nearest 0.4 etc. (a dyadic direction: 53-bit integers inside the pass) too.
BOOST_AUTO_TEST_CASE(a_suns_direction_scaled_by_a_positive_factor_gives_the_same_map) {
  Scene s;
  add_mesh(s, ground(-20, -20, 40, 40));
  add_mesh(s, box(0, 0, 0, 4, 3, 5));
  add_mesh(s, box(6, 1, 0, 9, 8, 2.5));
  add_mesh(s, box(2, 5, 0, 5, 7, 9));
  const auto exact_sun = [](FT x, FT y, FT z) {
    Light l = sun_from_direction({1, 0, 0});
    l.direction = Vector3(x, y, z);
    return l;
  };
  s.lights.push_back(exact_sun(q(2, 5), q(-7, 10), q(3, 5)));
  s.lights.push_back(exact_sun(4, -7, 6));
  s.lights.push_back(exact_sun(q(4, 7), -1, q(6, 7)));
  s.lights.push_back(sun_from_direction({0.4, -0.7, 0.6}));
  const std::vector<OcclusionMap> m = compute_all_shadows(s);
  int shadowed = 0;
  for (int l : {1, 2})
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
      const FaceOcclusion &a = m[0].faces[i], &b = m[l].faces[i];
      BOOST_CHECK(a.state == b.state);
      BOOST_CHECK(a.occluders == b.occluders);
      BOOST_CHECK(a.hidden_area.planar == b.hidden_area.planar);
      BOOST_CHECK(a.exposed_area.planar == b.exposed_area.planar);
      BOOST_REQUIRE_EQUAL(a.hidden.size(), b.hidden.size());
      for (std::size_t k = 0; k < a.hidden.size(); ++k)
        BOOST_CHECK(same_cycle(a.hidden[k].outer_boundary(), std::vector<Point2>(b.hidden[k].outer_boundary().begin(),
                                                                                 b.hidden[k].outer_boundary().end())));
      shadowed += !a.hidden.empty();
    }
  BOOST_CHECK_GT(shadowed, 3);
  check_map(s, m[0], 6, 1);
  check_map(s, m[3], 6, 2);
  BOOST_CHECK(m[3].faces[0].hidden_area.planar != m[0].faces[0].hidden_area.planar);  // another direction
}

BOOST_AUTO_TEST_CASE(fast_booleans_equal_the_generic_polygon_set_path) {
  for (unsigned seed : {4u, 5u}) {
    Scene s = random_city(25, seed, 70);
    s.lights.push_back(sun_from_direction({0.5, 0.25, 1}));
    s.lights.push_back(point_light({35, 30, 25}));
    OcclusionOptions generic;
    generic.fast_booleans = false;
    for (int l = 0; l < 2; ++l) {
      const OcclusionMap a = compute_shadows(s, l), b = compute_shadows(s, l, generic);
      for (std::size_t i = 0; i < s.faces.size(); ++i) {
        BOOST_CHECK(a.faces[i].exposed_area == b.faces[i].exposed_area);
        BOOST_CHECK(symmetric_difference_area(a.faces[i].exposed, b.faces[i].exposed) == 0);
        BOOST_CHECK(symmetric_difference_area(a.faces[i].hidden, b.faces[i].hidden) == 0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(convex_minus_convex_cases) {
  // A receiver square and single casts that touch its boundary in every way.
  Scene base;
  add_mesh(base, ground(0, 0, 4, 4));
  const std::vector<std::vector<Vec3d>> casters{
      {{1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1}},          // strictly inside: a hole
      {{-1, -1, 1}, {2, -1, 1}, {-1, 2, 1}},                 // over a corner
      {{-1, 1, 1}, {5, 1, 1}, {5, 2, 1}, {-1, 2, 1}},        // a band across: two pieces
      {{0, 2, 1}, {2, 1, 1}, {4, 2, 1}, {2, 3, 1}},          // a diamond touching two sides
      {{1, 0, 1}, {3, 0, 1}, {2, 1, 1}},                     // an edge on the boundary
      {{2, 0, 1}, {3, 1, 1}, {1, 1, 1}},                     // touching at one vertex only
      {{-1, -1, 1}, {5, -1, 1}, {5, 2, 1}, {-1, 2, 1}},      // covers the bottom half
  };
  for (std::size_t c = 0; c < casters.size(); ++c) {
    Scene s = base;
    add_mesh(s, polygons({casters[c]}));
    s.lights.push_back(sun_from_direction({0, 0, 1}));
    OcclusionOptions generic;
    generic.fast_booleans = false;
    const OcclusionMap a = compute_shadows(s, 0), b = compute_shadows(s, 0, generic);
    BOOST_TEST_CONTEXT("caster " << c) {
      BOOST_CHECK(a.faces[0].exposed_area == b.faces[0].exposed_area);
      // (piece counts may differ: where pieces touch at a point CGAL returns one polygon)
      BOOST_CHECK_GE(a.faces[0].exposed.size(), b.faces[0].exposed.size());
      BOOST_CHECK(symmetric_difference_area(a.faces[0].exposed, b.faces[0].exposed) == 0);
      BOOST_CHECK_EQUAL(check_map(s, a, 30, 7).disagreements, 0);
    }
  }
}

// With -DSCIAGRAPH_THREADS=ON this compares TBB with one thread; in the default build (no
// thread-safe Epeck, `parallel` ignored) it checks that repeated runs and the early-stop option
// (the view pass's) give the same exact map.
BOOST_AUTO_TEST_CASE(serial_parallel_and_early_stop_agree) {
  Scene s = random_city(40, 11);
  s.lights.push_back(sun_from_direction({0.25, 0.5, 1}));
  s.lights.push_back(point_light({300, 250, 45}));
  for (int l = 0; l < 2; ++l) {
    OcclusionOptions ser, early;
    ser.parallel = false;
    early.early_cover = true;
    const OcclusionMap a = compute_shadows(s, l), b = compute_shadows(s, l, ser), c = compute_shadows(s, l, early);
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
      BOOST_CHECK(a.faces[i].hidden_area == b.faces[i].hidden_area);
      BOOST_CHECK(a.faces[i].hidden_area == c.faces[i].hidden_area);
      BOOST_CHECK(symmetric_difference_area(a.faces[i].exposed, c.faces[i].exposed) == 0);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shadows_oracle)

BOOST_AUTO_TEST_CASE(point_light_inside_a_room) {
  // A closed room with inward faces, a table inside, a lamp under the ceiling.
  Scene s;
  RawMesh room = box(0, 0, 0, 10, 8, 4, "room");
  for (auto& f : room.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, room);
  add_mesh(s, box(3, 2, 0, 6, 5, 1, "table"));
  add_mesh(s, box(7, 6, 0, 8, 7, 3.5, "cabinet"));
  s.lights.push_back(point_light({5, 4, 3.5}));
  const auto maps = check_scene(s, 30, 9);
  // The floor is shadowed by the table (its shadow under and around it) and the cabinet.
  BOOST_CHECK(CGAL::is_positive(maps[0].faces[0].hidden_area.planar));
  BOOST_CHECK_GT(maps[0].faces[0].occluders.size(), 1u);
}

// Closed solids that bound no volume (Solid::encloses) under the sun, which is outside both:
//  * a room (a box with inward faces) floating above the ground: by their normals its ceiling and
//    two walls face away from the sun, so skipping back faces would light its floor, which the
//    ceiling and walls shadow entirely;
//  * a cube of triangles whose top corner is pushed down through its bottom: closed and
//    consistently oriented, but intersecting itself.
// Both are taken as open (every face occludes), reported, and the map agrees with the oracle.
BOOST_AUTO_TEST_CASE(inside_out_and_self_intersecting_closed_solids_under_the_sun) {
  Scene s;
  add_mesh(s, ground(-10, -10, 20, 10));
  RawMesh room = box(0, 0, 1, 4, 4, 3, "room");
  for (auto& f : room.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, room);
  const RawMesh cube = triangulated_cube(6, 0, 3, 2, {7.5, 1.5, 1}, "pierced");
  add_mesh(s, cube);
  BOOST_CHECK(s.solids[1].closed && !s.solids[1].encloses);
  BOOST_CHECK(s.solids[2].closed && !s.solids[2].encloses);
  BOOST_CHECK_EQUAL(s.diagnostics.size(), 2u);
  s.lights.push_back(sun_from_direction({0.3, 0.2, 1}));
  const auto maps = check_scene(s, 40, 43);
  // The room's floor (z = 1, its normal up, toward the sun) is hidden entirely: 16 units².
  int floor = -1;
  for (int j = s.meshes[1].first_face; j < s.meshes[1].first_face + s.meshes[1].face_count; ++j)
    if (CGAL::is_positive(s.faces[j].normal.z()) && s.faces[j].vertices[0].z() == 1) floor = j;
  BOOST_REQUIRE_GE(floor, 0);
  BOOST_CHECK(maps[0].faces[floor].hidden_area.planar == 16);
}

BOOST_AUTO_TEST_CASE(point_light_among_open_faces_all_around) {
  // Six open quads around the light (a cage) and one blocker: faces all around the light.
  Scene s;
  add_mesh(s, polygons({{{-5, -5, -5}, {5, -5, -5}, {5, 5, -5}, {-5, 5, -5}},
                        {{-5, -5, 5}, {-5, 5, 5}, {5, 5, 5}, {5, -5, 5}},
                        {{-5, -5, -5}, {-5, -5, 5}, {5, -5, 5}, {5, -5, -5}},
                        {{-5, 5, -5}, {5, 5, -5}, {5, 5, 5}, {-5, 5, 5}},
                        {{-5, -5, -5}, {-5, 5, -5}, {-5, 5, 5}, {-5, -5, 5}},
                        {{5, -5, -5}, {5, -5, 5}, {5, 5, 5}, {5, 5, -5}}}, "cage"));
  add_mesh(s, box(1, -1, -1, 2, 1, 1, "blocker"));
  add_mesh(s, polygons({{{-3, -3, 2}, {-1, -3, 2.5}, {-1, -1, 3}, {-3, -1, 2.5}}}, "tilted"));
  s.lights.push_back(point_light({0.125, 0.25, 0.0625}));
  const auto maps = check_scene(s, 25, 13);
  BOOST_CHECK(CGAL::is_positive(maps[0].faces[5].hidden_area.planar));  // +x wall behind the blocker
}

BOOST_AUTO_TEST_CASE(non_convex_faces_and_meshes) {
  Scene s;
  add_mesh(s, ground(-20, -20, 20, 20));
  // An L-shaped prism (non-convex, closed) built from an L outline.
  RawMesh L;
  L.name = L.source = "L";
  const std::vector<std::array<double, 2>> outline{{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}};
  const int n = static_cast<int>(outline.size());
  for (const auto& p : outline) L.vertices.push_back({p[0], p[1], 0});
  for (const auto& p : outline) L.vertices.push_back({p[0], p[1], 4});
  std::vector<int> bottom, top;
  for (int i = n - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < n; ++i) top.push_back(n + i);
  L.faces = {bottom, top};
  for (int i = 0; i < n; ++i) L.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  L.closed = true;
  add_mesh(s, L);
  add_mesh(s, polygons({{{-4, 3, 3}, {-1, 3, 3}, {-1, 4, 6}, {-2.5, 3.5, 7}, {-4, 4, 6}}}, "pentagon"));
  s.lights.push_back(sun_from_direction({1, 0.75, 1.25}));
  s.lights.push_back(sun_from_direction({-0.5, -1, 0.5}));
  s.lights.push_back(point_light({4, 4, 6}));
  BOOST_CHECK(!s.meshes[1].convex);
  check_scene(s, 25, 17);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shadows_degenerate)

BOOST_AUTO_TEST_CASE(boxes_sharing_a_face_and_touching_at_edge_and_vertex) {
  Scene s;
  add_mesh(s, ground(-10, -10, 20, 20));
  add_mesh(s, box(0, 0, 0, 2, 2, 2));
  add_mesh(s, box(2, 0, 0, 4, 2, 3));    // shares the x = 2 face region
  add_mesh(s, box(4, 2, 0, 6, 4, 1));    // touches the previous box along an edge
  add_mesh(s, box(6, 4, 0, 7, 5, 4));    // touches at a vertex
  add_mesh(s, box(1, 2, 0, 3, 3, 1.5));  // T-junction: vertex on an edge
  s.lights.push_back(sun_from_direction({1, 1, 1}));
  s.lights.push_back(sun_from_direction({-1, 0, 2}));
  s.lights.push_back(point_light({3, -4, 6}));
  check_scene(s, 20, 21);
}

BOOST_AUTO_TEST_CASE(coplanar_overlapping_faces) {
  Scene s;
  add_mesh(s, ground(0, 0, 4, 4));
  add_mesh(s, ground(1, 1, 3, 3));           // coplanar, overlapping, same orientation
  add_mesh(s, ground(2, 2, 6, 6, 0, true));  // coplanar, opposite orientation
  add_mesh(s, ground(0, 0, 2, 2, 1));        // casts onto all of them
  s.lights.push_back(sun_from_direction({0.25, 0.5, 1}));
  const auto maps = check_scene(s, 30, 23);
  // The z = 1 square moves by -(1/4, 1/2): [-1/4, 7/4] x [-1/2, 3/2], clipped to [0,4]^2.
  BOOST_CHECK(maps[0].faces[0].hidden_area.planar == FT(21) / 8);
  BOOST_CHECK(maps[0].faces[1].hidden_area.planar == FT(3) / 4 * FT(1) / 2);
  BOOST_CHECK(maps[0].faces[2].state == FaceState::TurnedAway);
}

BOOST_AUTO_TEST_CASE(sun_in_a_face_plane_and_edge_on_faces) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, polygons({{{0, 0, 0}, {4, 0, 0}, {4, 0, 3}, {0, 0, 3}}}, "wall"));  // plane y = 0
  add_mesh(s, box(-5, 2, 0, -3, 4, 2));
  s.lights.push_back(sun_from_direction({1, 0, 1}));   // in the wall's plane: wall edge-on
  s.lights.push_back(sun_from_direction({0, 1, 0}));   // horizontal: ground edge-on
  const auto maps = check_scene(s, 30, 29);
  BOOST_CHECK(maps[0].faces[1].state == FaceState::EdgeOn);
  BOOST_CHECK(maps[1].faces[0].state == FaceState::EdgeOn);
  // The edge-on wall casts no area on the ground.
  BOOST_CHECK(std::find(maps[0].faces[0].occluders.begin(), maps[0].faces[0].occluders.end(), 1) ==
              maps[0].faces[0].occluders.end());
}

BOOST_AUTO_TEST_CASE(point_light_in_a_face_plane) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, polygons({{{0, 0, 0}, {4, 0, 0}, {4, 0, 3}, {0, 0, 3}}}, "wall"));
  add_mesh(s, box(-2, 1, 0, -1, 2, 1));
  s.lights.push_back(point_light({2, 0, 5}));  // in the wall's plane, above it
  s.lights.push_back(point_light({7, 3, 0}));  // in the ground's plane
  const auto maps = check_scene(s, 30, 31);
  BOOST_CHECK(maps[0].faces[1].state == FaceState::EdgeOn);
  BOOST_CHECK(maps[1].faces[0].state == FaceState::EdgeOn);
}

BOOST_AUTO_TEST_CASE(sliver_faces_and_near_parallel_edges) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  // A sliver: 5 units long, 2^-40 wide, tilted; it still casts an exact sliver shadow.
  const double e = std::ldexp(1.0, -40);
  add_mesh(s, polygons({{{0, 0, 1}, {5, 0, 1}, {5, e, 1}, {0, e, 1}}}, "sliver"));
  add_mesh(s, polygons({{{0, 1, 2}, {5, 1, 2}, {5, 1 + e, 2.0000001}}}, "needle"));
  s.lights.push_back(sun_from_direction({0.125, 0.0625, 1}));
  const auto maps = check_scene(s, 10, 37);
  // Parallel projection onto a parallel plane keeps the sliver's area 5e; the needle's shadow is a
  // triangle with base 5 and height |e - (z3 - 2)/16|; the two shadows are disjoint.
  const FT h = CGAL::abs(FT(e) - (FT(2.0000001) - 2) / 16);
  BOOST_CHECK(maps[0].faces[0].hidden_area.planar == 5 * FT(e) + 5 * h / 2);
  BOOST_CHECK_EQUAL(maps[0].faces[0].occluders.size(), 2u);
}

BOOST_AUTO_TEST_CASE(scene_offset_by_1e7) {
  Transform far;
  far.t = {1e7, -1e7, 0};
  Scene a, b;
  for (Scene* s : {&a, &b}) {
    add_mesh(*s, ground(-10, -10, 20, 20), {}, s == &b ? far : Transform{});
    add_mesh(*s, box(0, 0, 0, 3, 2, 5), {}, s == &b ? far : Transform{});
    add_mesh(*s, box(4, 1, 0, 7, 3, 2), {}, s == &b ? far : Transform{});
    s->lights.push_back(sun_from_direction({0.3, -0.2, 1}));
    s->lights.push_back(point_light(s == &b ? Vec3d{1e7 + 2, -1e7 - 3, 9} : Vec3d{2, -3, 9}));
  }
  const auto ma = check_scene(a, 10, 41);
  const auto mb = check_scene(b, 10, 41);
  for (int l = 0; l < 2; ++l)
    for (std::size_t i = 0; i < a.faces.size(); ++i)
      BOOST_CHECK(ma[l].faces[i].hidden_area == mb[l].faces[i].hidden_area);
}

BOOST_AUTO_TEST_CASE(zero_area_and_repeated_vertices_are_handled_and_reported) {
  Scene s;
  RawMesh m = polygons({{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                        {{0, 0, 2}, {1, 1, 2}, {2, 2, 2}},                       // collinear: zero area
                        {{0, 0, 3}, {1, 0, 3}, {1, 0, 3}, {1, 1, 3}, {0, 0, 3}}});  // repeated
  add_mesh(s, m);
  BOOST_CHECK_EQUAL(s.dropped_faces, 1);
  BOOST_CHECK_EQUAL(s.faces.size(), 2u);
  BOOST_CHECK_EQUAL(s.faces[1].face_id, 2);  // ids keep the input order
  BOOST_CHECK_EQUAL(s.faces[1].vertices.size(), 3u);
  BOOST_CHECK_GE(s.diagnostics.size(), 2u);
}

BOOST_AUTO_TEST_CASE(non_planar_face_is_triangulated_and_reported) {
  Scene s;
  add_mesh(s, polygons({{{0, 0, 0}, {2, 0, 0}, {2, 2, 1}, {0, 2, 0}}}));
  BOOST_CHECK_EQUAL(s.triangulated_faces, 1);
  BOOST_REQUIRE_EQUAL(s.faces.size(), 2u);
  BOOST_CHECK_EQUAL(s.faces[0].face_id, 0);
  BOOST_CHECK_EQUAL(s.faces[1].face_id, 0);
  BOOST_CHECK_EQUAL(s.faces[1].part, 1);
}

BOOST_AUTO_TEST_CASE(nan_and_self_intersecting_input_are_errors) {
  Scene s;
  RawMesh bad = polygons({{{0, 0, 0}, {1, 0, 0}, {1, std::nan(""), 0}}}, "nan.obj");
  BOOST_CHECK_THROW(add_mesh(s, bad), InputError);
  RawMesh bow = polygons({{{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 1, 0}}}, "bowtie.obj");
  try {
    add_mesh(s, bow);
    BOOST_ERROR("no error for a self-intersecting face");
  } catch (const InputError& e) {
    BOOST_CHECK(std::string(e.what()).find("bowtie.obj: face 0") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// Solids are the connected components of meshes (core/scene.h, Solid): a city written as one mesh
// (as converted city models are) has the occluder units of a city of one mesh per building, and
// the light pass gives it the identical map — exact areas, states, occluders and pieces as sets.
BOOST_AUTO_TEST_SUITE(shadows_solids)

namespace {

// The scene's faces, in order, as one mesh: `shared` writes each distinct point once, else every
// face gets its own vertices (as a triangle soup does).
RawMesh as_one_mesh(const Scene& s, bool shared) {
  RawMesh m;
  m.name = m.source = shared ? "one mesh, shared vertices" : "one mesh, vertices per face";
  std::map<Vec3d, int> index;
  for (const Face& f : s.faces) {
    std::vector<int> idx;
    for (const Vec3d& p : to_doubles(f.vertices)) {
      const int fresh = static_cast<int>(m.vertices.size());
      const int v = shared ? index.emplace(p, fresh).first->second : fresh;
      if (v == fresh) m.vertices.push_back(p);
      idx.push_back(v);
    }
    m.faces.push_back(idx);
  }
  return m;
}

bool same_rings(std::vector<Polygon2> a, std::vector<Polygon2> b) {
  if (a.size() != b.size()) return false;
  for (const Polygon2& p : a) {
    auto it = std::find_if(b.begin(), b.end(), [&](const Polygon2& q) { return sciagraph::same_cycle(p, q); });
    if (it == b.end()) return false;
    b.erase(it);
  }
  return true;
}

// The same pieces, as sets: each piece's outer boundary the same cycle, its holes the same set.
bool same_pieces(const std::vector<PolygonWithHoles2>& a, std::vector<PolygonWithHoles2> b) {
  if (a.size() != b.size()) return false;
  for (const PolygonWithHoles2& p : a) {
    const std::vector<Polygon2> ph(p.holes_begin(), p.holes_end());
    auto it = std::find_if(b.begin(), b.end(), [&](const PolygonWithHoles2& q) {
      return sciagraph::same_cycle(p.outer_boundary(), q.outer_boundary()) &&
             same_rings(ph, std::vector<Polygon2>(q.holes_begin(), q.holes_end()));
    });
    if (it == b.end()) return false;
    b.erase(it);
  }
  return true;
}

// Every light of `a` and `b` (the same faces in the same order, meshes split differently) gives
// the identical map and the same units (hull casts, candidate pairs). Returns the hull casts.
long long expect_same_maps(const Scene& a, const Scene& b) {
  BOOST_REQUIRE_EQUAL(a.faces.size(), b.faces.size());
  BOOST_REQUIRE_EQUAL(a.lights.size(), b.lights.size());
  long long hulls = 0;
  for (int l = 0; l < static_cast<int>(a.lights.size()); ++l) {
    const OcclusionMap ma = compute_shadows(a, l), mb = compute_shadows(b, l);
    BOOST_TEST_CONTEXT("light " << l) {
      BOOST_CHECK_EQUAL(ma.stats.hull_casts, mb.stats.hull_casts);
      BOOST_CHECK_EQUAL(ma.stats.candidate_pairs, mb.stats.candidate_pairs);
      for (std::size_t i = 0; i < a.faces.size(); ++i) {
        BOOST_TEST_CONTEXT("face " << i) {
          const FaceOcclusion &fa = ma.faces[i], &fb = mb.faces[i];
          BOOST_CHECK(fa.state == fb.state);
          BOOST_CHECK(fa.exposed_area == fb.exposed_area);
          BOOST_CHECK(fa.hidden_area == fb.hidden_area);
          BOOST_CHECK(fa.occluders == fb.occluders);
          BOOST_CHECK(same_pieces(fa.exposed, fb.exposed));
          BOOST_CHECK(same_pieces(fa.hidden, fb.hidden));
        }
      }
    }
    hulls += ma.stats.hull_casts;
  }
  return hulls;
}

void add_test_lights(Scene& s, const Vec3d& among) {
  s.lights.push_back(sun_from_direction({4, -7, 6}));
  s.lights.push_back(sun_from_direction({-1, 0.5, 0.75}));
  s.lights.push_back(point_light({60.5, 55.25, 90}));
  s.lights.push_back(point_light(among));  // among the buildings: some solids hold it in their box
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_city_as_one_mesh_gives_the_map_of_one_mesh_per_building) {
  Scene many = generate_city(40, 3, 120);
  add_test_lights(many, {61.5, 58.25, 10});
  for (bool shared : {true, false}) {
    BOOST_TEST_CONTEXT((shared ? "shared vertices" : "vertices per face")) {
      Scene one;
      add_mesh(one, as_one_mesh(many, shared));
      one.lights = many.lights;
      BOOST_REQUIRE_EQUAL(one.meshes.size(), 1u);
      BOOST_CHECK_EQUAL(one.solids.size(), many.solids.size());  // the ground and 40 boxes
      BOOST_CHECK_GT(expect_same_maps(many, one), 0);            // and hulls were cast
    }
  }
}

BOOST_AUTO_TEST_CASE(solids_touching_at_a_vertex_or_along_an_edge_stay_apart) {
  // Cube A; cube B touching A at the vertex (2, 2, 2); cube C sharing A's edge x = 2, y = 0; in
  // one mesh with shared indices they are three convex solids, as when they are three meshes.
  const std::vector<RawMesh> parts{ground(-10, -10, 10, 10), box(0, 0, 0, 2, 2, 2, "A"), box(2, 2, 2, 4, 4, 4, "B"),
                                   box(2, -2, 0, 4, 0, 2, "C")};
  Scene many, one_scene;
  for (const RawMesh& m : parts) add_mesh(many, m);
  add_mesh(one_scene, as_one_mesh(many, true));
  BOOST_REQUIRE_EQUAL(one_scene.solids.size(), 4u);
  for (int s = 1; s < 4; ++s) BOOST_CHECK(one_scene.solids[s].closed && one_scene.solids[s].convex);
  BOOST_CHECK(one_scene.meshes[0].vertices.size() < many.meshes[1].vertices.size() * 3 + 4);  // indices shared
  add_test_lights(many, {2.5, 1.25, 1.5});
  one_scene.lights = many.lights;
  BOOST_CHECK_GT(expect_same_maps(many, one_scene), 0);
  check_scene(one_scene, 12, 5);
  // Cubes sharing a whole face in one mesh: the coincident faces stand alone (core test
  // edges_of_more_than_two_faces_do_not_join_solids); the map still agrees with the oracle.
  Scene twin;
  for (const RawMesh& m : {ground(-10, -10, 10, 10), box(0, 0, 0, 2, 2, 2), box(2, 0, 0, 4, 2, 2)}) add_mesh(twin, m);
  Scene twin_one;
  add_mesh(twin_one, as_one_mesh(twin, true));
  BOOST_CHECK_EQUAL(twin_one.solids.size(), 5u);  // the ground, two capped boxes, two lone faces
  twin_one.lights = many.lights;
  check_scene(twin_one, 12, 6);
}

BOOST_AUTO_TEST_CASE(a_realistic_city_as_one_mesh_gives_the_same_regions) {
  // Parts that share walls are joined into one solid in one mesh (their shared bottom edges are
  // manifold edges): other units, the same regions.
  RealisticCityOptions o;
  o.buildings = 10;
  o.seed = 5;
  Scene parts = generate_realistic_city(o);
  o.one_mesh = true;
  Scene one = generate_realistic_city(o);
  add_test_lights(parts, {61.5, 58.25, 3});
  one.lights = parts.lights;
  BOOST_REQUIRE_EQUAL(parts.faces.size(), one.faces.size());
  for (int l = 0; l < static_cast<int>(parts.lights.size()); ++l) {
    const OcclusionMap a = compute_shadows(parts, l), b = compute_shadows(one, l);
    for (std::size_t i = 0; i < parts.faces.size(); ++i) {
      BOOST_CHECK(a.faces[i].hidden_area == b.faces[i].hidden_area);
      BOOST_CHECK(symmetric_difference_area(a.faces[i].hidden, b.faces[i].hidden) == 0);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// What real LoD2 data has and boxes lack (issue: real city models, exactly right): row houses
// sharing walls, overlapping building parts, courtyards touching along wall segments, gabled and
// hipped roofs, lean-tos; as polygons and triangulated, one mesh per part or one for the city.
// The map must agree with the exact oracle everywhere, for a sun and a point light above the roofs.
BOOST_AUTO_TEST_SUITE(shadows_realistic)

void check_realistic(bool triangulate, bool one_mesh, int buildings, int per_face) {
  RealisticCityOptions o;
  o.buildings = buildings;
  o.seed = 7;
  o.triangulate = triangulate;
  o.one_mesh = one_mesh;
  Scene s = generate_realistic_city(o);
  s.lights.push_back(sun_from_direction({4, -7, 6}));
  s.lights.push_back(sun_from_direction({-3, 2, 2}));
  s.lights.push_back(point_light({37.5, 41.25, 45}));
  BOOST_TEST_CONTEXT("triangulated " << triangulate << ", one mesh " << one_mesh) {
    const auto maps = check_scene(s, per_face, 11);
    long long shadowed = 0;
    for (const auto& m : maps)
      for (const auto& f : m.faces) shadowed += f.state == FaceState::Facing && !f.hidden.empty();
    BOOST_CHECK_GT(shadowed, 0);  // the scene casts shadows on lit faces
  }
}

BOOST_AUTO_TEST_CASE(polygons_one_mesh_per_part) { check_realistic(false, false, 16, 5); }
BOOST_AUTO_TEST_CASE(triangulated_one_mesh_per_part) { check_realistic(true, false, 12, 3); }
BOOST_AUTO_TEST_CASE(triangulated_one_mesh) { check_realistic(true, true, 12, 3); }

BOOST_AUTO_TEST_CASE(the_generator_makes_what_it_says) {
  RealisticCityOptions o;
  o.buildings = 40;
  const Scene s = generate_realistic_city(o);
  int parts = 0, capped = 0, pentagons = 0, triangles = 0;
  for (const Mesh& m : s.meshes) {
    if (m.name == "ground") continue;
    ++parts;
    capped += m.capped;
  }
  for (const Face& f : s.faces) {
    pentagons += f.vertices.size() == 5;
    triangles += f.vertices.size() == 3;
  }
  BOOST_CHECK_GT(parts, 40);          // several parts per site for rows, L's and courtyards
  BOOST_CHECK_EQUAL(capped, parts);   // every part is closed by its footprint
  BOOST_CHECK_GT(pentagons, 0);       // gable walls
  BOOST_CHECK_GT(triangles, 0);       // hip ends
  BOOST_CHECK(s.diagnostics.empty());
}

BOOST_AUTO_TEST_SUITE_END()

// Big faces (issue: real city models): a face of 200,000 vertices is read and shadowed like any
// other. A running sum of its Newell normal or area on lazy numbers built a 200,000-deep DAG
// whose exact evaluation overflowed the stack (SIGSEGV); ear clipping took a minute.
BOOST_AUTO_TEST_SUITE(shadows_big_faces)

BOOST_AUTO_TEST_CASE(a_200000_vertex_face_under_a_square) {
  const int n = 200000;
  std::vector<Vec3d> circle;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;  // on the grid of 1/1024: not convex, many collinear runs
    circle.push_back({std::round(10 * std::cos(a) * 1024) / 1024, std::round(10 * std::sin(a) * 1024) / 1024, 0});
  }
  Scene s;
  add_mesh(s, polygons({circle}, "disc"));
  add_mesh(s, polygons({{{-3, -3, 5}, {3, -3, 5}, {3, 3, 5}, {-3, 3, 5}}}, "roof"));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  BOOST_REQUIRE_EQUAL(s.faces.size(), 2u);
  const OcclusionMap m = compute_shadows(s, 0);
  const FaceOcclusion& disc = m.faces[0];
  BOOST_CHECK(disc.hidden_area.planar == 36);  // the roof straight above, inside the disc
  BOOST_CHECK(disc.exposed_area.planar == area(s.faces[0].polygon) - 36);
  BOOST_CHECK(disc.area.planar == area(s.faces[0].polygon));
  BOOST_CHECK(disc.state == FaceState::Facing && !s.faces[0].convex && s.faces[0].triangles.size() > 1000);
}

BOOST_AUTO_TEST_SUITE_END()

// The interval pre-test of the casts' overlap test (light/receiver.h): where it decides, it must
// give the exact test's answer; shared scene vertices (equal ids) decide touching neighbours; and
// the pass gives the same map, occluder lists included, with and without it.
BOOST_AUTO_TEST_SUITE(interval_overlap_pretest)

namespace {

using detail::IntervalPoint;

std::vector<IntervalPoint> interval_loop(const Polygon2& p, const std::vector<std::ptrdiff_t>& ids = {}) {
  std::vector<IntervalPoint> out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& a = CGAL::approx(p[k]);
    out.push_back({a.x(), a.y(), ids.empty() ? 0 : ids[k]});
  }
  return out;
}

int meet_interval(const std::vector<IntervalPoint>& a, const std::vector<IntervalPoint>& b) {
  CGAL::Protect_FPU_rounding<true> upward;
  return detail::convex_interiors_meet_interval(a, b);
}

Polygon2 hull(const std::vector<Point2>& pts) {
  std::vector<Point2> h;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(h));
  return Polygon2(h.begin(), h.end());
}

}  // namespace

BOOST_AUTO_TEST_CASE(decided_answers_are_the_exact_ones) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> small(-6, 6);
  // Three coordinate kinds: small integers (point intervals, many exact ties), doubles near 1e7
  // a few ulps apart (point intervals whose products round), thirds (wide intervals).
  const double big = 1e7, ulp = std::nextafter(big, 2 * big) - big;
  auto coord = [&](int kind, int v) {
    if (kind == 0) return FT(v);
    if (kind == 1) return FT(big + v * ulp);
    return FT(v) / FT(3);
  };
  int decided = 0, undecided = 0, touching = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int kind = trial % 3;
    auto poly = [&]() {
      std::vector<Point2> pts;
      for (int k = 0; k < 4; ++k) pts.emplace_back(coord(kind, small(rng)), coord(kind, small(rng)));
      return hull(pts);
    };
    const Polygon2 a = poly(), b = poly();
    if (a.size() < 3 || b.size() < 3) continue;
    const bool exact = detail::convex_interiors_meet(a, b);
    const int iv = meet_interval(interval_loop(a), interval_loop(b));
    BOOST_TEST_CONTEXT("trial " << trial) {
      if (iv == 1) BOOST_CHECK(exact);
      if (iv == -1) BOOST_CHECK(!exact);
    }
    (iv == 0 ? undecided : decided) += 1;
    // b rebuilt on an edge of a, on its outer side: shares two vertices (ids), never overlaps.
    const Point2 &s = a[0], &t = a[1];
    const Point2 out(s.x() + t.x() - a[2].x() + (t.y() - s.y()), s.y() + t.y() - a[2].y() - (t.x() - s.x()));
    if (CGAL::orientation(s, t, out) != CGAL::RIGHT_TURN) continue;
    const Polygon2 nb = hull({t, s, out});
    if (nb.size() != 3) continue;
    std::vector<std::ptrdiff_t> ida(a.size(), 0), idb(3, 0);
    ida[0] = 1;
    ida[1] = 2;
    for (std::size_t k = 0; k < 3; ++k) idb[k] = nb[k] == s ? 1 : nb[k] == t ? 2 : 0;
    BOOST_CHECK(!detail::convex_interiors_meet(a, nb));
    const int shared = meet_interval(interval_loop(a, ida), interval_loop(nb, idb));
    BOOST_CHECK(shared != 1);
    if (kind != 1) BOOST_CHECK_EQUAL(shared, -1);  // the shared edge separates, by ids alone
    touching += shared == -1;
  }
  BOOST_TEST_MESSAGE("decided " << decided << ", undecided " << undecided << ", touching decided " << touching);
  BOOST_CHECK_GT(decided, 1000);
  BOOST_CHECK_GT(undecided, 10);  // the exact test is still needed at exact ties with wide intervals
  BOOST_CHECK_GT(touching, 500);
}

BOOST_AUTO_TEST_CASE(the_map_is_the_exact_tests_map) {
  RealisticCityOptions o;
  o.buildings = 12;
  o.seed = 3;
  o.triangulate = true;  // neighbouring triangles share vertices: the ids decide their contacts
  o.one_mesh = true;
  Scene s = generate_realistic_city(o);
  s.lights.push_back(sun_from_direction({0.4, -0.7, 0.6}));
  s.lights.push_back(sun_from_direction({-3, 2, 2}));
  s.lights.push_back(point_light({37.5, 41.25, 45}));
  OcclusionOptions exact_only;
  exact_only.interval_overlaps = false;
  long long pairs = 0;
  for (int l = 0; l < 3; ++l) {
    const OcclusionMap a = compute_shadows(s, l), b = compute_shadows(s, l, exact_only);
    BOOST_CHECK_EQUAL(a.stats.exact_pairs, b.stats.exact_pairs);
    pairs += a.stats.exact_pairs;
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
      BOOST_TEST_CONTEXT("light " << l << ", face " << i) {
        BOOST_CHECK(a.faces[i].state == b.faces[i].state);
        BOOST_CHECK(a.faces[i].hidden_area == b.faces[i].hidden_area);
        BOOST_CHECK(a.faces[i].exposed_area == b.faces[i].exposed_area);
        BOOST_CHECK(symmetric_difference_area(a.faces[i].hidden, b.faces[i].hidden) == 0);
        BOOST_CHECK(a.faces[i].occluders == b.faces[i].occluders);
      }
    }
  }
  BOOST_CHECK_GT(pairs, 100);
}

BOOST_AUTO_TEST_SUITE_END()

// The clustered Booleans of many casts on one convex receiver (booleans.cpp, a ground under a
// city): the same regions as the generic join and difference, and the oracle's answer, for every
// kind of cluster: lone casts, chains, casts sharing an edge, a union with a hole and a cast in
// it, a pair touching at one vertex inside another hole (general: forces its ring general too),
// casts touching the receiver's boundary.
BOOST_AUTO_TEST_SUITE(clustered_ground_booleans)

BOOST_AUTO_TEST_CASE(every_kind_of_cluster_equals_the_generic_path) {
  Scene s;
  add_mesh(s, ground(0, 0, 100, 60));
  std::vector<std::vector<Vec3d>> faces;
  auto square = [&](double x0, double y0, double x1, double y1, double z = 1) {
    faces.push_back({{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}});
  };
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 9; ++j) square(2 + 6 * i, 2 + 6 * j, 5 + 6 * i, 4.5 + 6 * j);  // 72 lone casts
  for (int k = 0; k < 5; ++k) square(52 + 2 * k, 2 + k, 55 + 2 * k, 5 + k);           // a chain
  square(52, 12, 55, 15);
  square(55, 12, 58, 15);  // sharing an edge
  // a ring (one union with a hole) and a lone cast inside its hole
  square(60, 20, 80, 22);
  square(60, 38, 80, 40);
  square(60, 22, 62, 38);
  square(78, 22, 80, 38);
  square(68, 28, 72, 32, 2);
  // a second ring with a pair touching at one vertex inside
  square(60, 44, 80, 46);
  square(60, 56, 80, 58);
  square(60, 46, 62, 56);
  square(78, 46, 80, 56);
  square(66, 48, 70, 51);
  square(70, 51, 74, 54);
  // touching the receiver's boundary, and crossing it
  square(90, 0, 94, 3);
  square(96, 20, 100, 24);
  square(95, 50, 105, 55);
  add_mesh(s, polygons(faces));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  s.lights.push_back(sun_from_direction({1, 2, 8}));
  OcclusionOptions generic;
  generic.fast_booleans = false;
  for (int l = 0; l < 2; ++l) {
    const OcclusionMap a = compute_shadows(s, l), b = compute_shadows(s, l, generic);
    BOOST_TEST_CONTEXT("light " << l) {
      BOOST_REQUIRE_GT(a.faces[0].occluders.size(), 64u);  // the clustered path runs
      BOOST_CHECK(a.faces[0].exposed_area == b.faces[0].exposed_area);
      BOOST_CHECK(a.faces[0].hidden_area == b.faces[0].hidden_area);
      BOOST_CHECK(symmetric_difference_area(a.faces[0].exposed, b.faces[0].exposed) == 0);
      BOOST_CHECK(symmetric_difference_area(a.faces[0].hidden, b.faces[0].hidden) == 0);
      std::size_t holes = 0;
      for (const auto& p : a.faces[0].exposed) holes += p.number_of_holes();
      BOOST_CHECK_GE(holes, 70u);
      BOOST_CHECK_GE(a.faces[0].exposed.size(), 2u);  // an island in the first ring's hole
      BOOST_CHECK_EQUAL(check_map(s, a, 400, 9).disagreements, 0);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
