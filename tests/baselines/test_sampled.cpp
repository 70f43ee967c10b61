// The sampled floating-point baselines (baselines.h): shadow mapping and ray-sampled shadows,
// against closed forms and against the exact light pass. Every tolerance is derived from the
// method's texel or grid size (the comments give the derivation), none is tuned.
#include "support.h"

#include "baselines/sampling.h"
#include "sciagraph/baselines/baselines.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>

using namespace sciagraph;
using namespace sciagraph::test;
using namespace sciagraph::baselines;
using detail::dot;
using detail::norm;
using detail::sub;

namespace {

// ---- distances in doubles -------------------------------------------------------------------

double point_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = sub(b, a), ap = sub(p, a);
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(sub(ap, detail::scale(ab, t)));
}

double point_loop(const Vec3d& p, const std::vector<Vec3d>& loop) {
  double d = INFINITY;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) d = std::min(d, point_segment(p, loop[j], loop[i]));
  return d;
}

// Distance from p to face g (the polygon, not its plane).
double point_face(const Vec3d& p, const FloatFace& g) {
  const double h = dot(g.n, p) + g.d;
  const Vec3d q = sub(p, detail::scale(g.n, h));  // p projected onto g's plane
  bool odd = false;
  for (std::size_t i = 0, j = g.v.size() - 1; i < g.v.size(); j = i++) {
    const double ui = g.v[i][g.ua], vi = g.v[i][g.ub], uj = g.v[j][g.ua], vj = g.v[j][g.ub];
    if ((vi > q[g.ub]) != (vj > q[g.ub]) && q[g.ua] < uj + (q[g.ub] - vj) * (ui - uj) / (vi - vj)) odd = !odd;
  }
  return odd ? std::abs(h) : point_loop(p, g.v);
}

// The boundary loops of an exact region of face i, lifted to 3D doubles.
std::vector<std::vector<Vec3d>> region_loops(const FloatFace& g, const std::vector<PolygonWithHoles2>& region) {
  std::vector<std::vector<Vec3d>> out;
  auto add = [&](const Polygon2& poly) {
    std::vector<Vec3d> loop;
    for (const Point2& q : poly.vertices()) loop.push_back(detail::lift(g, to_double(q.x()), to_double(q.y())));
    out.push_back(std::move(loop));
  };
  for (const auto& pwh : region) {
    add(pwh.outer_boundary());
    for (const auto& hole : pwh.holes()) add(hole);
  }
  return out;
}

Vec3d to_vec(const Point3& p) { return {to_double(p.x()), to_double(p.y()), to_double(p.z())}; }

// The exact classification of chart point p of face i: 1 shadow, 0 on a boundary, -1 lit.
int exact_class(const OcclusionMap& map, int i, const Point2& p) {
  const int s = locate(map.faces[i].hidden, p);
  if (s == 0 || locate(map.faces[i].exposed, p) == 0) return 0;
  return s == 1 ? 1 : -1;
}

// ---- the grid-sampling bound ----------------------------------------------------------------
// With exact point classification, a G×G grid of chart cells (hu × hv, area c) gives for face F
// with shadow S: |c·s − |S|| ≤ c·N(∂S) and |c·n − |F|| ≤ c·N(∂F) (a cell that meets no boundary
// is classified as a whole by its centre), N(·) the cells a boundary meets; a segment meets at
// most |Δu|/hu + |Δv|/hv + 3 cells. Then |F|·s/n − |S| ≤ c·(N(∂F) + N(∂S)) (s/n ≤ 1), and in 3D
// everything scales by area / chart area.
double cells_met(const std::vector<std::vector<Vec3d>>& loops, const FloatFace& g, double hu, double hv) {
  double n = 0;
  for (const auto& loop : loops)
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
      n += std::abs(loop[i][g.ua] - loop[j][g.ua]) / hu + std::abs(loop[i][g.ub] - loop[j][g.ub]) / hv + 3;
  return n;
}

double grid_area_bound(const FloatFace& g, const std::vector<PolygonWithHoles2>& shadow, int G) {
  double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
  for (const Vec3d& p : g.v)
    u0 = std::min(u0, p[g.ua]), u1 = std::max(u1, p[g.ua]), v0 = std::min(v0, p[g.ub]), v1 = std::max(v1, p[g.ub]);
  const double hu = (u1 - u0) / G, hv = (v1 - v0) / G;
  const double cell3d = hu * hv / std::abs(g.n[g.axis]);
  return cell3d * (cells_met({g.v}, g, hu, hv) + cells_met(region_loops(g, shadow), g, hu, hv));
}

double perimeter(const std::vector<std::vector<Vec3d>>& loops) {
  double p = 0;
  for (const auto& loop : loops)
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) p += norm(sub(loop[i], loop[j]));
  return p;
}

std::vector<std::unique_ptr<Method>> ray_methods(int G) {
  std::vector<std::unique_ptr<Method>> m;
  m.push_back(make_ray_sampled(G, false));
  if (have_embree()) m.push_back(make_ray_sampled(G, true));
  return m;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(baselines_sampled)

BOOST_AUTO_TEST_CASE(to_float_rounds_faces_and_lights) {
  Scene s;
  add_mesh(s, box(0, 0, 0, 2, 1, 3));
  Material two;
  two.two_sided = true;
  add_mesh(s, polygons({{{0, 0, 5}, {4, 0, 5}, {4, 4, 6}, {2, 1, 5.25}, {0, 4, 6}}}), two);  // not convex
  const FloatScene fs = to_float(s);
  BOOST_REQUIRE_EQUAL(fs.faces.size(), s.faces.size());
  for (std::size_t i = 0; i < fs.faces.size(); ++i) {
    const FloatFace& g = fs.faces[i];
    const Face& f = s.faces[i];
    BOOST_TEST_CONTEXT("face " << i) {
      BOOST_CHECK_CLOSE(norm(g.n), 1.0, 1e-12);
      for (const Vec3d& p : g.v) BOOST_CHECK_SMALL(dot(g.n, p) + g.d, 1e-12);
      BOOST_CHECK_EQUAL(g.area, f.area().value());
      double tri_area = 0;
      for (const auto& t : g.tris) tri_area += 0.5 * norm(detail::cross(sub(g.v[t[1]], g.v[t[0]]), sub(g.v[t[2]], g.v[t[0]])));
      BOOST_CHECK_CLOSE(tri_area, g.area, 1e-12);
      BOOST_CHECK_EQUAL(g.two_sided, s.meshes[f.mesh_id].material.two_sided);
      for (int k = 0; k < 3; ++k) {
        BOOST_CHECK_LE(fs.bbox[k], g.bbox[k]);
        BOOST_CHECK_GE(fs.bbox[k + 3], g.bbox[k + 3]);
      }
    }
  }
  BOOST_CHECK_EQUAL(fs.faces.back().tris.size(), 3u);  // the exact triangulation of the pentagon
  BOOST_CHECK(fs.bbox == (std::array<double, 6>{0, 0, 0, 4, 4, 6}));
  const FloatLight sun = to_float(sun_from_direction({0, 3, 4}));
  BOOST_CHECK(sun.sun);
  BOOST_CHECK_CLOSE(sun.dir[1], 0.6, 1e-13);
  BOOST_CHECK_CLOSE(sun.dir[2], 0.8, 1e-13);
  const FloatLight pt = to_float(point_light({1, 2, 3}));
  BOOST_CHECK(!pt.sun);
  BOOST_CHECK(pt.pos == (Vec3d{1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(grid_points_are_cell_centres_inside_the_face) {
  // An L-shaped face [0,4]² minus [2,4]×[2,4]: with G = 4 the centres are (k+½, l+½), 12 inside.
  Scene s;
  add_mesh(s, polygons({{{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {2, 2, 0}, {2, 4, 0}, {0, 4, 0}}}));
  const FloatScene fs = to_float(s);
  const auto pts = grid_points(fs.faces[0], 4);
  BOOST_CHECK_EQUAL(pts.size(), 12u);
  for (const Vec3d& p : pts) {
    BOOST_CHECK(!(p[0] > 2 && p[1] > 2));
    BOOST_CHECK_EQUAL(p[0] - std::floor(p[0]), 0.5);
    BOOST_CHECK_EQUAL(p[2], 0.0);
  }
  // G = 2: the centres (1,1), (3,1), (1,3) and (3,3) (outside); none on an edge.
  BOOST_CHECK_EQUAL(grid_points(fs.faces[0], 2).size(), 3u);
  // A tilted face: the points lie on its plane.
  Scene t;
  add_mesh(t, polygons({{{0, 0, 0}, {3, 0, 1}, {3, 2, 2}, {0, 2, 1}}}));
  const FloatScene ft = to_float(t);
  const auto q = grid_points(ft.faces[0], 8);
  BOOST_CHECK_EQUAL(q.size(), 64u);
  for (const Vec3d& p : q) BOOST_CHECK_SMALL(dot(ft.faces[0].n, p) + ft.faces[0].d, 1e-12);
}

// (a) A unit square at height 1 over the ground quad [-4,4]², sun straight down: the exact shadow
// is [0,1]², area 1. A G×G grid over the ground has cells of side 8/G whose centres
// −4 + (2i+1)·4/G are never 0 (G even) or 1 (G not ≡ 4 mod 8): for the G below the ray-sampled
// count is the closed form k², k = #{i : 0 < (2i+1)·4/G − 4 < 1}, the area exactly 64·k²/G².
BOOST_AUTO_TEST_CASE(square_occluder_under_vertical_sun) {
  Scene s;
  add_mesh(s, ground(-4, -4, 4, 4));
  add_mesh(s, polygons({{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}));
  const Light sun = sun_from_direction({0, 0, 1});
  const FloatScene fs = to_float(s);
  for (int G : {6, 10, 16, 24, 64}) {
    int k = 0;
    for (int i = 0; i < G; ++i) k += (4 * G < 4 * (2 * i + 1) && 4 * (2 * i + 1) < 5 * G) ? 1 : 0;
    for (auto& m : ray_methods(G)) {
      BOOST_TEST_CONTEXT(m->engine() << " " << m->parameter()) {
        m->run(s, fs, sun);
        BOOST_CHECK_EQUAL(m->shadow_areas()[0], 64.0 * (k * k) / (G * G));
        BOOST_CHECK_EQUAL(m->shadow_areas()[1], 0.0);
        BOOST_CHECK(m->in_shadow(0, {0.5, 0.5, 0}));
        BOOST_CHECK(!m->in_shadow(0, {1.5, 0.5, 0}));
        BOOST_CHECK(!m->in_shadow(1, {0.5, 0.5, 1}));
      }
    }
  }
  // The shadow map: the classified shadow is the union of texels (side t) whose centres lie in
  // [0,1]² (the bias, ≤ 11 t, is far below the occluder's height 1), so it differs from the
  // square only within t of its boundary; the area samples (one per texel centre the ground
  // covers, at least (8/t − 1)², so cells of side h ≤ t / (1 − t/8)) add one cell width:
  // |error| ≤ P·(t + h) + 4·(t + h)², P = 4.
  for (int R : {256, 1024, 4096}) {
    const double t = detail::sun_frame(fs, {0, 0, 1}, R).texel;
    auto m = make_shadow_map({R});
    m->run(s, fs, sun);
    BOOST_TEST_CONTEXT(m->parameter() << " texel " << t) {
      const double h = t / (1 - t / 8);
      BOOST_CHECK_LE(std::abs(m->shadow_areas()[0] - 1.0), 4 * (t + h) + 4 * (t + h) * (t + h));
      BOOST_CHECK_EQUAL(m->shadow_areas()[1], 0.0);  // no shadow acne on the occluder
      BOOST_CHECK(m->in_shadow(0, {0.5, 0.5, 0}));
      BOOST_CHECK(!m->in_shadow(0, {1.5, 0.5, 0}));
      BOOST_CHECK(!m->in_shadow(1, {0.5, 0.5, 1}));
      // The image axes are the world's y and x here, so a ground point is read at its texel's
      // centre, within t/2 of it on each axis: a point 0.6·t or more from the square's edges
      // (on both axes) is classified exactly.
      const double e = 0.6 * t;
      for (double a : {e, 0.25, 0.5, 0.75, 1 - e})
        for (double off : {-e, e}) {
          const bool in = off > 0;
          BOOST_TEST_CONTEXT("a " << a << " offset " << off) {
            BOOST_CHECK_EQUAL(m->in_shadow(0, {a, off, 0}), in);      // edge y = 0
            BOOST_CHECK_EQUAL(m->in_shadow(0, {a, 1 - off, 0}), in);  // edge y = 1
            BOOST_CHECK_EQUAL(m->in_shadow(0, {off, a, 0}), in);      // edge x = 0
            BOOST_CHECK_EQUAL(m->in_shadow(0, {1 - off, a, 0}), in);  // edge x = 1
          }
        }
    }
  }
}

// (b) An oblique sun on a random city: every method against the exact map at sampled points.
// Shadow map: p is read at the texel centre q' within t·√2/2 of p's image; the ray through q'
// meets p's plane at p' with |p − p'| ≤ (t·√2/2)/cos θ, and p' lies within (t·√2/2)·tan θ of
// p's depth, which the bias covers (bias ≥ t·(1 + tan θ) with the default options, θ ≤ atan 10).
// So a misclassified p has either a shadow or face boundary between p and p', or an occluder
// that the bias ignored, within bias + (t·√2/2)·tan θ of p' along the ray. Hence
// D = (t·√2/2)·(1/cos θ + tan θ) + bias bounds p's distance to the exact shadow boundary, the
// face's boundary or another face.
BOOST_AUTO_TEST_CASE(oblique_sun_on_a_random_city) {
  Scene s = random_city(30, 1);
  s.lights.push_back(sun_from_angles(135, 35));
  const OcclusionMap exact = compute_shadows(s, 0);
  const FloatScene fs = to_float(s);
  const FloatLight fl = to_float(s.lights[0]);
  std::mt19937 rng(7);
  struct Sample { int face; Point2 chart; Vec3d p; bool shadow; };
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < s.faces.size(); ++i)
    for (const Point2& q : sample_face(s.faces[i], 60, rng)) {
      const int c = exact_class(exact, static_cast<int>(i), q);
      if (c != 0) samples.push_back({static_cast<int>(i), q, to_vec(s.faces[i].lift(q)), c == 1});
    }
  BOOST_REQUIRE_GT(samples.size(), 1000u);
  auto distance_to_boundaries = [&](const Sample& x) {
    const FloatFace& g = fs.faces[x.face];
    double d = point_loop(x.p, g.v);
    for (const auto& loop : region_loops(g, exact.faces[x.face].hidden)) d = std::min(d, point_loop(x.p, loop));
    for (std::size_t j = 0; j < fs.faces.size(); ++j)
      if (static_cast<int>(j) != x.face) d = std::min(d, point_face(x.p, fs.faces[j]));
    return d;
  };

  double frac[2] = {0, 0}, area_err[2] = {0, 0};
  const int Rs[2] = {256, 2048};
  for (int r = 0; r < 2; ++r) {
    const int R = Rs[r];
    const double t = detail::sun_frame(fs, fl.dir, R).texel;
    auto m = make_shadow_map({R});
    m->run(s, fs, s.lights[0]);
    long long wrong = 0;
    for (const Sample& x : samples) {
      if (m->in_shadow(x.face, x.p) == x.shadow) continue;
      ++wrong;
      const double c = std::abs(dot(fs.faces[x.face].n, fl.dir)), tn = detail::clamped_tan(c);
      const double D = t * std::sqrt(0.5) * (1 / c + tn) + t * (1 + tn);
      BOOST_TEST_CONTEXT(m->parameter() << " face " << x.face << " point " << x.chart) {
        BOOST_CHECK_LE(distance_to_boundaries(x), D);
      }
    }
    frac[r] = static_cast<double>(wrong) / samples.size();
    for (std::size_t i = 0; i < s.faces.size(); ++i)
      area_err[r] += std::abs(m->shadow_areas()[i] - exact.faces[i].hidden_area.value());
    BOOST_TEST_MESSAGE(m->parameter() << ": " << wrong << " of " << samples.size()
                                      << " points misclassified, total area error " << area_err[r]);
  }
  BOOST_CHECK_GT(frac[0], frac[1]);
  BOOST_CHECK_GT(area_err[0], area_err[1]);

  // Ray-sampled: the point test is one ray, the same for every G; a misclassified point is one
  // the float engines cannot separate from a boundary or an occluder: within the ray's start
  // offset ε (origin_epsilon), doubled for float rounding (Embree), over cos θ.
  const double eps = detail::origin_epsilon(fs);
  double grid_err[2] = {0, 0};
  const int Gs[2] = {4, 16};
  for (int gi = 0; gi < 2; ++gi)
    for (auto& m : ray_methods(Gs[gi])) {
      m->run(s, fs, s.lights[0]);
      long long wrong = 0;
      for (const Sample& x : samples) {
        if (m->in_shadow(x.face, x.p) == x.shadow) continue;
        ++wrong;
        const double c = std::abs(dot(fs.faces[x.face].n, fl.dir));
        BOOST_TEST_CONTEXT(m->engine() << " face " << x.face << " point " << x.chart) {
          BOOST_CHECK_LE(distance_to_boundaries(x), 2 * eps / c);
        }
      }
      double err = 0;
      for (std::size_t i = 0; i < s.faces.size(); ++i) {
        const double e = std::abs(m->shadow_areas()[i] - exact.faces[i].hidden_area.value());
        err += e;
        if (exact.faces[i].state != FaceState::Facing) {
          BOOST_CHECK_EQUAL(m->shadow_areas()[i], fs.faces[i].area);
          continue;
        }
        BOOST_TEST_CONTEXT(m->engine() << " " << m->parameter() << " face " << i) {
          BOOST_CHECK_LE(e, grid_area_bound(fs.faces[i], exact.faces[i].hidden, Gs[gi]));
        }
      }
      grid_err[gi] = err;
      BOOST_TEST_MESSAGE(m->engine() << " " << m->parameter() << ": " << wrong << " points misclassified, total area error "
                                     << err);
    }
  BOOST_CHECK_GT(grid_err[0], grid_err[1]);
}

// (c) Embree and the own BVH answer the same at every sampled point and give the same areas.
BOOST_AUTO_TEST_CASE(embree_and_own_bvh_agree) {
  if (!have_embree()) {
    BOOST_TEST_MESSAGE("built without Embree: nothing to compare");
    return;
  }
  Scene s = random_city(20, 2);
  s.lights.push_back(sun_from_angles(200, 25));
  s.lights.push_back(point_light({40, 60, 55}));
  const FloatScene fs = to_float(s);
  for (const Light& light : s.lights) {
    auto bvh = make_ray_sampled(8, false), emb = make_ray_sampled(8, true);
    BOOST_CHECK_EQUAL(bvh->engine(), "bvh");
    BOOST_CHECK_EQUAL(emb->engine(), "embree 3.13.5");
    bvh->run(s, fs, light);
    emb->run(s, fs, light);
    std::mt19937 rng(3);
    long long shadowed = 0, points = 0;
    for (std::size_t i = 0; i < s.faces.size(); ++i)
      for (const Point2& q : sample_face(s.faces[i], 40, rng)) {
        const Vec3d p = to_vec(s.faces[i].lift(q));
        const bool a = bvh->in_shadow(static_cast<int>(i), p);
        ++points, shadowed += a;
        BOOST_TEST_CONTEXT(light.name << " face " << i << " point " << q) {
          BOOST_CHECK_EQUAL(a, emb->in_shadow(static_cast<int>(i), p));
        }
      }
    BOOST_CHECK_GT(shadowed, 0);
    BOOST_CHECK_LT(shadowed, points);
    for (std::size_t i = 0; i < s.faces.size(); ++i)
      BOOST_CHECK_EQUAL(bvh->shadow_areas()[i], emb->shadow_areas()[i]);
  }
}

// (d) A point light over a box floating above the ground, cube map and rays vs the exact areas.
// The shadow on the ground lies within 2 of the light's foot (|x|, |y| < 5, the light's height),
// so the −z cube face maps it; there the ground is parallel to the image and a texel covers
// t = 2·5/R on it. As in (a): |error| ≤ P·(t + h) + 4·(t + h)², P the exact shadow's perimeter,
// h the sample cells' side: the ground (area 256) covers at least the R² texel centres of the −z
// face, so h ≤ √(256 / R²) = 1.6·t.
BOOST_AUTO_TEST_CASE(point_light_box_over_ground) {
  Scene s;
  add_mesh(s, ground(-8, -8, 8, 8));
  add_mesh(s, box(-1, -1, 1, 1, 1, 2));
  add_mesh(s, ground(-8, -8, 8, 8, 7, true));  // a ceiling beyond the light: occludes nothing
  s.lights.push_back(point_light({0.25, 0.125, 5}));
  const OcclusionMap exact = compute_shadows(s, 0);
  const FloatScene fs = to_float(s);
  const double truth = exact.faces[0].hidden_area.value();
  const double P = perimeter(region_loops(fs.faces[0], exact.faces[0].hidden));
  BOOST_REQUIRE_GT(truth, 4.0);
  for (int R : {256, 1024}) {
    auto m = make_shadow_map({R});
    m->run(s, fs, s.lights[0]);
    const double t = 10.0 / R;
    BOOST_TEST_CONTEXT(m->parameter()) {
      const double h = 1.6 * t;
      BOOST_CHECK_LE(std::abs(m->shadow_areas()[0] - truth), P * (t + h) + 4 * (t + h) * (t + h));
      for (std::size_t i = 1; i < s.faces.size(); ++i)
        BOOST_CHECK_EQUAL(m->shadow_areas()[i], exact.faces[i].state == FaceState::Facing ? 0.0 : fs.faces[i].area);
      BOOST_CHECK(m->in_shadow(0, {0.25, 0.125, 0}));
      BOOST_CHECK(!m->in_shadow(0, {3, 3, 0}));
      BOOST_CHECK(!m->in_shadow(0, {-6, 7, 0}));  // read from a side face of the cube
    }
  }
  for (int G : {16, 64})
    for (auto& m : ray_methods(G)) {
      m->run(s, fs, s.lights[0]);
      BOOST_TEST_CONTEXT(m->engine() << " " << m->parameter()) {
        BOOST_CHECK_LE(std::abs(m->shadow_areas()[0] - truth), grid_area_bound(fs.faces[0], exact.faces[0].hidden, G));
        for (std::size_t i = 1; i < s.faces.size(); ++i)
          BOOST_CHECK_EQUAL(m->shadow_areas()[i], exact.faces[i].state == FaceState::Facing ? 0.0 : fs.faces[i].area);
        BOOST_CHECK(m->in_shadow(0, {0.25, 0.125, 0}));
        BOOST_CHECK(!m->in_shadow(0, {3, 3, 0}));
      }
    }
}

// (e) Attached shadow: a one-sided face turned away from the light, or edge-on, is wholly in
// shadow without sampling (its area exactly); a two-sided face receives on the lit side.
BOOST_AUTO_TEST_CASE(attached_faces_are_wholly_in_shadow) {
  Scene s;
  add_mesh(s, box(-1, -1, 0, 1, 1, 1));
  add_mesh(s, polygons({{{5, -5, 0}, {6, -5, 0}, {6, -5, 1}, {5, -5, 1}}}, "one-sided"));  // normal −y
  Material two;
  two.two_sided = true;
  add_mesh(s, polygons({{{8, -5, 0}, {9, -5, 0}, {9, -5, 1}, {8, -5, 1}}}, "two-sided"), two);
  s.lights.push_back(sun_from_direction({0, 1, 1}));  // edge-on to the ±x walls
  s.lights.push_back(point_light({0, 3, 0.5}));       // behind every box face but +y
  const FloatScene fs = to_float(s);
  for (std::size_t l = 0; l < s.lights.size(); ++l) {
    const OcclusionMap exact = compute_shadows(s, static_cast<int>(l));
    std::vector<std::unique_ptr<Method>> methods = ray_methods(8);
    methods.push_back(make_shadow_map({256}));
    int attached = 0;
    for (auto& m : methods) {
      m->run(s, fs, s.lights[l]);
      for (std::size_t i = 0; i < s.faces.size(); ++i) {
        const FloatFace& g = fs.faces[i];
        const bool whole = exact.faces[i].state != FaceState::Facing;
        attached += whole;
        BOOST_TEST_CONTEXT(s.lights[l].name << " " << m->name() << " face " << i << " " << to_string(exact.faces[i].state)) {
          if (whole) {
            BOOST_CHECK_EQUAL(m->shadow_areas()[i], g.area);
            for (const Vec3d& p : grid_points(g, 3)) BOOST_CHECK(m->in_shadow(static_cast<int>(i), p));
          }
        }
      }
      const int two_sided = static_cast<int>(s.faces.size()) - 1;
      BOOST_CHECK_EQUAL(m->shadow_areas()[two_sided], 0.0);  // lit from behind: receives
      BOOST_CHECK_EQUAL(m->shadow_areas()[two_sided - 1], fs.faces[two_sided - 1].area);
    }
    BOOST_CHECK_GE(attached, 3 * static_cast<int>(methods.size()));
  }
}

// Nothing to occlude: an empty scene runs, and a lone ground quad is lit everywhere.
BOOST_AUTO_TEST_CASE(empty_scene_and_lone_face) {
  Scene empty, lone;
  add_mesh(lone, ground(-2, -2, 2, 2));
  for (const Light& light : {sun_from_angles(30, 40), point_light({0.5, 0.5, 3})}) {
    std::vector<std::unique_ptr<Method>> methods = ray_methods(8);
    methods.push_back(make_shadow_map({64}));
    for (auto& m : methods) {
      BOOST_TEST_CONTEXT(m->name() << " " << m->engine() << " " << light.name) {
        m->run(empty, to_float(empty), light);
        BOOST_CHECK(m->shadow_areas().empty());
        m->run(lone, to_float(lone), light);
        BOOST_REQUIRE_EQUAL(m->shadow_areas().size(), 1u);
        BOOST_CHECK_EQUAL(m->shadow_areas()[0], 0.0);
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
