// The floating-point polygon pipeline (baselines.h, make_float_pipeline) against the exact light
// pass: areas on simple scenes agree to rounding, classifications agree away from the exact
// boundaries, and failures are counted and never passed on.
#include "support.h"

#include "baselines/float_pipeline.h"
#include "sciagraph/baselines/baselines.h"
#include "sciagraph/io/scene_json.h"

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace sciagraph;
using namespace sciagraph::test;
using namespace sciagraph::baselines;

namespace {

const FloatKernel kKernels[] = {FloatKernel::Epick, FloatKernel::Cartesian};

double scene_size(const FloatScene& fs) {
  const double dx = fs.bbox[3] - fs.bbox[0], dy = fs.bbox[4] - fs.bbox[1], dz = fs.bbox[5] - fs.bbox[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Distance in face i's chart from p to the boundary of the exact shadow (edges of its pieces).
double distance_to_boundary(const FaceOcclusion& fs, const Point2& p) {
  const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y());
  double best = INFINITY;
  auto ring = [&](const Polygon2& poly) {
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double ax = CGAL::to_double(poly[k].x()), ay = CGAL::to_double(poly[k].y());
      const double bx = CGAL::to_double(poly[(k + 1) % n].x()), by = CGAL::to_double(poly[(k + 1) % n].y());
      const double ux = bx - ax, uy = by - ay, len2 = ux * ux + uy * uy;
      double t = len2 > 0 ? ((px - ax) * ux + (py - ay) * uy) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      best = std::min(best, std::hypot(px - ax - t * ux, py - ay - t * uy));
    }
  };
  for (const auto& pwh : fs.hidden) {
    ring(pwh.outer_boundary());
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) ring(*h);
  }
  return best;
}

struct Comparison {
  double max_face_error = 0;  // max over answered faces of |float − exact| / face area
  double total_float = 0, total_exact = 0;  // over answered faces
  long long unanswered = 0;   // faces with a NaN area (their receiver threw)
  long long points = 0, disagreements = 0, far_disagreements = 0;
};

// Run `m` on light `l` of `scene` and compare with the exact map: areas, and the classification
// at `per_face` exact sample points of every face (lifted to doubles). A disagreement is "far"
// when the point is farther than `near` from the exact shadow's boundary.
Comparison compare(const Scene& scene, int l, Method& m, int per_face, double near_rel) {
  const FloatScene fs = to_float(scene);
  const OcclusionMap exact = compute_shadows(scene, l);
  BOOST_REQUIRE_NO_THROW(m.run(scene, fs, scene.lights[l]));
  BOOST_REQUIRE_EQUAL(m.shadow_areas().size(), scene.faces.size());
  const double near = near_rel * scene_size(fs);
  Comparison c;
  std::mt19937 rng(7);
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    const double a = m.shadow_areas()[i], e = exact.faces[i].hidden_area.value();
    if (std::isnan(a)) {  // no answer: nothing to compare, but it must have been counted
      ++c.unanswered;
      continue;
    }
    c.max_face_error = std::max(c.max_face_error, std::abs(a - e) / f.area().value());
    if (!std::isfinite(a)) c.max_face_error = INFINITY;
    c.total_float += a;
    c.total_exact += e;
    for (const Point2& p : sample_face(f, per_face, rng)) {
      const int s = locate(exact.faces[i].hidden, p);
      if (s == 0) continue;  // on an exact boundary: either answer is right
      const bool exact_shadow = s > 0;
      const Vec3d q = to_doubles({f.lift(p)})[0];
      ++c.points;
      if (m.in_shadow(static_cast<int>(i), q) == exact_shadow) continue;
      ++c.disagreements;
      if (distance_to_boundary(exact.faces[i], p) >= near) {
        ++c.far_disagreements;
        BOOST_TEST_MESSAGE(m.name() << ": face " << i << " disagrees far from the boundary");
      }
    }
  }
  BOOST_CHECK_EQUAL(c.unanswered, m.exceptions());
  return c;
}

// Areas of the answered faces within `face_tol` × face area and `total_tol` in total; no
// disagreement far from an exact boundary.
void check_close(const Comparison& c, double face_tol, double total_tol) {
  BOOST_CHECK_LE(c.max_face_error, face_tol);
  BOOST_CHECK_LE(std::abs(c.total_float - c.total_exact), total_tol * c.total_exact);
  BOOST_CHECK_EQUAL(c.far_disagreements, 0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(baselines_float_pipeline)

BOOST_AUTO_TEST_CASE(names_and_engines) {
  auto e = make_float_pipeline(FloatKernel::Epick);
  auto c = make_float_pipeline(FloatKernel::Cartesian);
  BOOST_CHECK_EQUAL(e->name(), "float-epick");
  BOOST_CHECK_EQUAL(e->engine(), "epick");
  BOOST_CHECK_EQUAL(c->name(), "float-cartesian");
  BOOST_CHECK_EQUAL(c->engine(), "cartesian");
  BOOST_CHECK_EQUAL(e->parameter(), "");
  BOOST_CHECK_EQUAL(e->parameter_value(), 0);
}

// (a) The cube's shadow on the ground is exactly 7/4 under sun (1,2,4); rounding of the sun
// direction to a unit double vector and of the constructions costs a few ulps, not 1e-12.
BOOST_AUTO_TEST_CASE(unit_cube_under_rational_sun) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, box(0, 0, 0, 1, 1, 1, "cube"));
  s.lights.push_back(sun_from_direction({1, 2, 4}));
  const OcclusionMap exact = compute_shadows(s, 0);
  BOOST_REQUIRE_EQUAL(exact.faces[0].hidden_area.exact_string(), "7/4");
  for (FloatKernel k : kKernels) {
    auto m = make_float_pipeline(k);
    BOOST_TEST_CONTEXT(m->name()) {
      const Comparison c = compare(s, 0, *m, 16, 1e-6);
      BOOST_CHECK_CLOSE_FRACTION(m->shadow_areas()[0], 1.75, 1e-12);
      check_close(c, 1e-12, 1e-12);
      BOOST_CHECK_EQUAL(m->exceptions(), 0);
      BOOST_CHECK(m->messages().empty());
      const FloatPipelineCounts n = float_pipeline_counts(*m);
      BOOST_CHECK_EQUAL(n.receivers, 4);  // ground, top, +x, +y
      BOOST_CHECK_EQUAL(n.booleans, 1);   // only the ground receives a cast
      BOOST_CHECK_EQUAL(n.garbage, 0);
      // Attached faces are wholly in shadow; a lit point of the ground, one in the shadow.
      BOOST_CHECK(m->in_shadow(1, {0.5, 0.5, 0}));  // the cube's bottom faces away
      BOOST_CHECK(!m->in_shadow(0, {5, 5, 0}));
      BOOST_CHECK(m->in_shadow(0, {0.5, -0.25, 0}));
    }
  }
}

// (b) A city of 200 boxes under an oblique sun. Many receivers throw (Arr_segment_traits_2's
// intersection assertions: the casts of one box share edges, and inexact intersection points
// break the sweep's invariants): those are counted and NaN. Every answered face: its area to
// rounding, the classification at sampled points wherever the point is not within 1e-6 × the
// scene's size of an exact boundary; answered faces are the majority.
BOOST_AUTO_TEST_CASE(random_city_oblique_sun) {
  Scene s = random_city(200, 3);
  s.lights.push_back(sun_from_angles(135, 35));
  for (FloatKernel k : kKernels) {
    auto m = make_float_pipeline(k);
    BOOST_TEST_CONTEXT(m->name()) {
      const Comparison c = compare(s, 0, *m, 6, 1e-6);
      check_close(c, 1e-9, 1e-9);
      const FloatPipelineCounts n = float_pipeline_counts(*m);
      BOOST_CHECK_LE(n.exceptions, n.booleans);  // only the Boolean step throws here
      BOOST_CHECK_LT(2 * c.unanswered, static_cast<long long>(s.faces.size()));
      BOOST_CHECK_GT(c.points, 2000);
      BOOST_TEST_MESSAGE(m->name() << ": " << n.exceptions << " exceptions, " << n.garbage << " garbage of "
                                   << n.booleans << " Booleans; max face error " << c.max_face_error << ", "
                                   << c.disagreements << " disagreements near boundaries of " << c.points
                                   << " points");
    }
  }
}

// (c) Point light: a box on the ground and a square (facing down) over it, the light above.
BOOST_AUTO_TEST_CASE(point_light_box_and_square) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, box(0, 0, 0, 1, 1, 1, "cube"));
  add_mesh(s, ground(-1, 2, 1, 3, 1.5, true));
  s.lights.push_back(point_light({2, 1, 3}));
  s.lights.push_back(point_light({0.5, 0.5, 0.75}));  // inside the cube: its faces occlude as open
  for (FloatKernel k : kKernels) {
    for (int l = 0; l < 2; ++l) {
      auto m = make_float_pipeline(k);
      BOOST_TEST_CONTEXT(m->name() << ", light " << l) {
        const Comparison c = compare(s, l, *m, 16, 1e-6);
        check_close(c, 1e-12, 1e-12);
        if (l == 0) BOOST_CHECK_EQUAL(m->exceptions(), 0);  // inside the cube: may throw, counted
      }
    }
  }
}

// A violated CGAL precondition inside run() is caught and counted (checks are on in the float
// pipeline): a cast that is a pentagram (every turn to the left, so it is cast whole, yet
// self-intersecting) cannot enter Polygon_set_2.
BOOST_AUTO_TEST_CASE(precondition_failure_is_counted_not_thrown) {
  Scene s;
  add_mesh(s, ground(-10, -10, 10, 10));
  add_mesh(s, ground(0, 0, 1, 1, 1));
  s.lights.push_back(sun_from_direction({0, 0, 1}));
  FloatScene fs = to_float(s);
  fs.faces[1].v.clear();
  for (int k = 0; k < 5; ++k) {
    const double t = (90 + 144 * k) * M_PI / 180;
    fs.faces[1].v.push_back({0.5 + std::cos(t), 0.5 + std::sin(t), 1});
  }
  for (FloatKernel k : kKernels) {
    auto m = make_float_pipeline(k);
    BOOST_TEST_CONTEXT(m->name()) {
      BOOST_REQUIRE_NO_THROW(m->run(s, fs, s.lights[0]));
      BOOST_CHECK_EQUAL(m->exceptions(), 1);
      BOOST_CHECK(std::isnan(m->shadow_areas()[0]));
      BOOST_CHECK_EQUAL(m->shadow_areas()[1], 0);
      // The exception's message, then CGAL's warning that led to it ("The polygon is not simple").
      const FloatPipelineCounts n = float_pipeline_counts(*m);
      BOOST_REQUIRE_EQUAL(m->messages().size(), 1u + n.warnings);
      BOOST_CHECK_EQUAL(m->messages()[0].rfind("exception: face 0: ", 0), 0u);
      BOOST_CHECK(!m->in_shadow(0, {0.5, 0.5, 0}));  // no answer: read as lit
    }
  }
}

// (d) Degenerate cases: run() never throws, and the accounting adds up — NaN areas are exactly
// the receivers that threw, the messages are the first of each kind, wrong areas are listed.
BOOST_AUTO_TEST_CASE(degenerate_cases_are_accounted) {
  const std::string dir = std::string(SCIAGRAPH_DATA_DIR) + "/degenerate/";
  for (const char* name : {"shadow_on_shared_edge", "identical_faces", "coplanar_overlapping", "collinear_edges",
                           "ulp_apart", "touching_boxes", "many_through_one_point"}) {
    const Scene s = io::read_scene(dir + name + ".json").scene;
    const FloatScene fs = to_float(s);
    for (int l = 0; l < static_cast<int>(s.lights.size()); ++l) {
      const OcclusionMap exact = compute_shadows(s, l);
      for (FloatKernel k : kKernels) {
        auto m = make_float_pipeline(k);
        BOOST_TEST_CONTEXT(name << ", light " << l << ", " << m->name()) {
          BOOST_REQUIRE_NO_THROW(m->run(s, fs, s.lights[l]));
          const auto& a = m->shadow_areas();
          BOOST_REQUIRE_EQUAL(a.size(), s.faces.size());
          const FloatPipelineCounts n = float_pipeline_counts(*m);
          long long nan = 0, wrong = 0;
          for (std::size_t i = 0; i < a.size(); ++i) {
            const double e = exact.faces[i].hidden_area.value();
            if (std::isnan(a[i])) {
              ++nan;
              BOOST_CHECK(exact.faces[i].state == FaceState::Facing);  // only receivers can fail
            } else if (std::abs(a[i] - e) > 1e-9 * s.faces[i].area().value()) {
              ++wrong;
            }
            BOOST_CHECK_NO_THROW(m->in_shadow(static_cast<int>(i), to_doubles({s.faces[i].vertices[0]})[0]));
          }
          BOOST_CHECK_EQUAL(nan, m->exceptions());
          BOOST_CHECK_EQUAL(n.exceptions, m->exceptions());
          BOOST_CHECK_LE(n.exceptions + n.garbage, n.receivers);
          BOOST_CHECK_LE(n.garbage, n.booleans);
          const std::size_t expect_messages = std::min<long long>(n.exceptions, 8) + std::min<long long>(n.garbage, 8) +
                                              std::min<long long>(n.warnings, 8);
          BOOST_CHECK_EQUAL(m->messages().size(), expect_messages);
          BOOST_TEST_MESSAGE(name << " light " << l << " " << m->name() << ": " << n.exceptions << " exceptions, "
                                  << n.garbage << " garbage, " << n.warnings << " warnings, " << wrong << " wrong areas of " << a.size());
        }
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
