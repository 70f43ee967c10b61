// The ray tracer's acceleration structures (trace/accel.h): the geometry (fans, holes, skipped
// tessellations, dense objects), the watertight triangle test at edges and vertices, the four
// structures against each other on random rays (cities, the bundled scenes), watertightness of
// closed triangulated meshes for every kind, skip_face, occluded against closest, and the open
// interval (tmin, tmax).
//
// None, Spheres and Bvh run the same triangle test on the same prepared ray and break ties by the
// same key, so they must agree exactly (==). Embree stores floats: its answers are compared with
// tolerances derived from float rounding (see embree_agrees).
#include "support.h"

#include "trace/accel_detail.h"

#include "sciagraph/io/scene_json.h"
#include "sciagraph/trace/accel.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::trace;

namespace {

std::vector<AccelKind> kinds() {
  std::vector<AccelKind> k = {AccelKind::None, AccelKind::Spheres, AccelKind::Bvh};
  if (embree_available()) k.push_back(AccelKind::Embree);
  return k;
}

Scene scene_of(const std::vector<RawMesh>& meshes) {
  Scene s;
  for (const RawMesh& m : meshes) add_mesh(s, m);
  return s;
}

RayQuery ray(const Vec3& o, const Vec3& d, double tmin = 0, double tmax = std::numeric_limits<double>::infinity()) {
  RayQuery q;
  q.o = o, q.d = d, q.tmin = tmin, q.tmax = tmax;
  return q;
}

double max_abs(const std::array<double, 6>& b) {
  double m = 0;
  for (double x : b) m = std::max(m, std::abs(x));
  return m;
}

// Distance of p from segment ab.
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * e)).norm();
}

// Is p within delta of an edge of one of face f's triangles, and what is the smallest |cos| of the
// ray against those triangles' normals (the amplification of a shift along the ray)?
bool near_face_edge(const TraceGeometry& g, int f, const Vec3& p, const Vec3& d, double delta_unit) {
  for (const TraceTriangle& t : g.triangles) {
    if (t.face != f) continue;
    const Vec3 n = (t.b - t.a).cross(t.c - t.a);
    const double cos = std::abs(n.normalized().dot(d.normalized()));
    const double delta = delta_unit / std::max(cos, 1e-6);
    if (segment_distance(p, t.a, t.b) <= delta || segment_distance(p, t.b, t.c) <= delta ||
        segment_distance(p, t.c, t.a) <= delta)
      return true;
  }
  return false;
}

// Embree's answer e against the exact-structure reference r for query q. Embree rounds vertices,
// origin and direction to floats (relative error 2^-24 each): a hit point moves by at most
// δ = 4·2^-24·(L + |o| + t|d|) in space (L: the largest coordinate of the scene; the direction's
// rounding moves the point by its relative error times the distance), i.e. by δ/|cos θ| in the
// face's plane. So the two may disagree on the face only where a hit point is within that of an
// edge of its face, or where two faces are hit at the same t (coplanar, touching). When they agree
// on the face, Embree's t is refined in doubles on the triangle's plane: it differs from the
// watertight test's only by the rounding of a few operations, 64ε·(L + |o|)/(|d|·|cos θ|).
bool embree_agrees(const TraceGeometry& g, const RayQuery& q, const Hit& r, const Hit& e) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double L = max_abs(g.box), on = q.o.norm(), dn = q.d.norm();
  auto cos_of = [&](int face) {
    double c = 1;
    for (const TraceTriangle& t : g.triangles)
      if (t.face == face) c = std::min(c, std::abs((t.b - t.a).cross(t.c - t.a).normalized().dot(q.d / dn)));
    return std::max(c, 1e-6);
  };
  if (r.face == e.face) {
    if (r.face < 0) return true;
    return std::abs(r.t - e.t) <= 64 * eps * (L + on) / (dn * cos_of(r.face));
  }
  const double unit = 0x1p-24;
  if (r.hit() && e.hit() && std::abs(r.t - e.t) <= 8 * unit * (L + on) / (dn * std::min(cos_of(r.face), cos_of(e.face))))
    return true;  // two faces at the same depth, within float rounding
  if (r.hit() && near_face_edge(g, r.face, q.o + r.t * q.d, q.d, 4 * unit * (L + on + r.t * dn))) return true;
  if (e.hit() && near_face_edge(g, e.face, q.o + e.t * q.d, q.d, 4 * unit * (L + on + e.t * dn))) return true;
  return false;
}

// Every kind against None on `rays`: the exact kinds ==, Embree within embree_agrees (and its
// disagreements on the face rare: at most 1 %). \returns the number of reference hits.
int compare_kinds(const TraceGeometry& g, const std::vector<RayQuery>& rays, const std::string& what) {
  const auto ref = make_accel(AccelKind::None, g);
  std::vector<Hit> expected;
  int hits = 0;
  for (const RayQuery& q : rays) {
    expected.push_back(ref->closest(q));
    hits += expected.back().hit();
  }
  for (AccelKind k : kinds()) {
    if (k == AccelKind::None) continue;
    const auto a = make_accel(k, g);
    int face_differs = 0, bad = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Hit h = a->closest(rays[i]);
      const Hit& r = expected[i];
      if (k != AccelKind::Embree) {
        if (h.face != r.face || h.t != r.t || h.u != r.u || h.v != r.v) {
          if (++bad <= 5)
            BOOST_ERROR(what << " " << to_string(k) << " ray " << i << ": face " << h.face << " t " << h.t
                              << ", none: face " << r.face << " t " << r.t);
        }
        continue;
      }
      face_differs += h.face != r.face;
      if (!embree_agrees(g, rays[i], r, h) && ++bad <= 5)
        BOOST_ERROR(what << " embree ray " << i << ": face " << h.face << " t " << h.t << ", none: face " << r.face
                         << " t " << r.t);
    }
    BOOST_TEST_CONTEXT(what << " " << to_string(k)) {
      BOOST_TEST(bad == 0);
      BOOST_TEST(face_differs * 100 <= static_cast<int>(rays.size()));
    }
    // closest_n: the own kinds loop over closest (==); Embree's packets traverse with their own
    // float arithmetic, so they are held to the same tolerance against None as single rays.
    std::vector<Hit> hn(rays.size());
    a->closest_n(rays.data(), hn.data(), static_cast<int>(rays.size()));
    int differ = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (k == AccelKind::Embree) {
        differ += !embree_agrees(g, rays[i], expected[i], hn[i]);
        continue;
      }
      const Hit h = a->closest(rays[i]);
      differ += hn[i].face != h.face || hn[i].t != h.t;
    }
    BOOST_TEST(differ == 0, what << " " << to_string(k) << " closest_n: " << differ);
  }
  return hits;
}

// An icosphere of radius r about c (subdivided `levels` times), triangles counter-clockwise seen
// from outside, vertices shared.
RawMesh icosphere(int levels, double r, const Vec3& c) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& [a, b, cc] : f) {
      const int ab = m(a, b), bc = m(b, cc), ca = m(cc, a);
      g.push_back({a, ab, ca}), g.push_back({b, bc, ab}), g.push_back({cc, ca, bc}), g.push_back({ab, bc, ca});
    }
    f = g;
  }
  RawMesh mesh;
  mesh.name = "icosphere";
  for (const Vec3& p : v) mesh.vertices.push_back({c[0] + r * p[0], c[1] + r * p[1], c[2] + r * p[2]});
  for (const auto& [a, b, cc] : f) mesh.faces.push_back({a, b, cc});
  return mesh;
}

// A cube [lo, hi]³ with each square split into 4 triangles about its centre (vertices of degree
// 4 and 8 or more), triangles counter-clockwise seen from outside.
RawMesh split_cube(double lo, double hi) {
  const RawMesh box = make_box(lo, lo, lo, hi, hi, hi, true);
  RawMesh m;
  m.name = "split cube";
  m.vertices = box.vertices;
  for (const auto& quad : box.faces) {
    Vec3d c{0, 0, 0};
    for (int i : quad)
      for (int k = 0; k < 3; ++k) c[k] += box.vertices[static_cast<std::size_t>(i)][k] / quad.size();
    m.vertices.push_back(c);
    const int ci = static_cast<int>(m.vertices.size()) - 1;
    for (std::size_t e = 0; e < quad.size(); ++e) m.faces.push_back({quad[e], quad[(e + 1) % quad.size()], ci});
  }
  return m;
}

// From each origin (inside the closed mesh) a ray to every vertex and every edge midpoint of its
// triangles: each kind must hit (closest and occluded), at t = 1 up to rounding (the target lies
// on the surface; the hit triangle's plane contains it, so whichever triangle around the vertex or
// edge is hit gives t = 1 within a few ulps: 1e-9 is far above that, far below any wrong hit).
void check_watertight(const Scene& s, const std::vector<Vec3>& origins, const std::string& what) {
  const TraceGeometry g = make_geometry(s, nullptr);
  std::vector<Vec3> targets;
  for (const TraceTriangle& t : g.triangles)
    for (const auto& [a, b] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}})
      targets.push_back(a), targets.push_back(0.5 * (a + b));
  for (AccelKind k : kinds()) {
    const auto a = make_accel(k, g);
    int misses = 0, wrong_t = 0, not_occluded = 0;
    for (const Vec3& o : origins)
      for (const Vec3& p : targets) {
        const RayQuery q = ray(o, p - o);
        const Hit h = a->closest(q);
        misses += !h.hit();
        wrong_t += h.hit() && std::abs(h.t - 1) > 1e-9;
        not_occluded += !a->occluded(q);
      }
    BOOST_TEST_CONTEXT(what << " " << to_string(k) << ", " << origins.size() * targets.size() << " rays") {
      BOOST_TEST(misses == 0);
      BOOST_TEST(wrong_t == 0);
      BOOST_TEST(not_occluded == 0);
    }
  }
}

std::vector<Vec3> inside_points(const Vec3& c, double r, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> pts = {c};
  while (static_cast<int>(pts.size()) < n) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (p.norm() < 1) pts.push_back(c + r * p);
  }
  return pts;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(trace_accel)

BOOST_AUTO_TEST_CASE(parse_and_names) {
  for (AccelKind k : kinds()) BOOST_TEST((parse_accel(to_string(k)) == k), to_string(k));
  BOOST_CHECK_THROW(parse_accel("kdtree"), InputError);
  if (!embree_available()) BOOST_CHECK_THROW(parse_accel("embree"), InputError);
  BOOST_TEST((default_accel() == (embree_available() ? AccelKind::Embree : AccelKind::Bvh)));
}

BOOST_AUTO_TEST_CASE(triangle_edges_and_vertices_count) {
  const Vec3 a(0, 0, 1), b(2, 0, 1), c(0, 2, 1), up(0, 0, 1);
  double t, u, v;
  BOOST_TEST(intersect_triangle({1, 0, 0}, up, a, b, c, 0, 10, t, u, v));  // on edge ab
  BOOST_TEST(t == 1);
  BOOST_TEST(u == 0.5);
  BOOST_TEST(v == 0);
  BOOST_TEST(intersect_triangle({0, 0, 0}, up, a, b, c, 0, 10, t, u, v));  // on vertex a
  BOOST_TEST((u == 0 && v == 0));
  BOOST_TEST(intersect_triangle({1, 1, 0}, up, a, b, c, 0, 10, t, u, v));  // on edge bc
  BOOST_TEST(u + v == 1);
  BOOST_TEST(!intersect_triangle({1, -1e-300, 0}, up, a, b, c, 0, 10, t, u, v));  // just outside ab
  BOOST_TEST(!intersect_triangle({-1, 0.5, 1}, Vec3(1, 0, 0), a, b, c, 0, 10, t, u, v));  // edge-on
  BOOST_TEST(!intersect_triangle({0.5, 0.5, 0}, -up, a, b, c, 0, 10, t, u, v));  // behind: t = −1
  BOOST_TEST(intersect_triangle({0.5, 0.5, 0}, -up, a, b, c, -10, 0, t, u, v));
  BOOST_TEST(t == -1);
  // Both windings: the test is two-sided.
  BOOST_TEST(intersect_triangle({0.5, 0.5, 0}, up, a, c, b, 0, 10, t, u, v));
}

// A quad split along its diagonal: a ray through any point of the diagonal (computed in doubles,
// so on either side of it by rounding, or exactly on it) hits at least one of the two triangles,
// from random origins (random shears).
BOOST_AUTO_TEST_CASE(shared_edge_never_slips_through) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1), w(-5, 5);
  // A planar quad (z = x/4 + y/8, exact): a non-planar one has rays for which the diagonal is a
  // silhouette (both triangles on one side of it), and those may rightly miss both.
  const Vec3 p0(0, 0, 0), p1(4, 0.5, 1.0625), p2(3.5, 3, 1.25), p3(0.5, 3.5, 0.5625);
  int none = 0;
  for (int i = 0; i < 20000; ++i) {
    const double s = u(rng);
    const Vec3 target = p0 + s * (p2 - p0);
    const Vec3 o(w(rng), w(rng), w(rng) + 8 * (i % 2 ? 1 : -1));
    double t, uu, vv;
    const bool h1 = intersect_triangle(o, target - o, p0, p1, p2, 0, 10, t, uu, vv);
    const bool h2 = intersect_triangle(o, target - o, p0, p2, p3, 0, 10, t, uu, vv);
    none += !h1 && !h2;
  }
  BOOST_TEST(none == 0);
}

BOOST_AUTO_TEST_CASE(geometry_fans_holes_and_objects) {
  // A box: 6 convex quads → 12 triangles, one object, the box's box.
  const Scene one = scene_of({make_box(1, 2, 3, 4, 6, 8)});
  const TraceGeometry g = make_geometry(one, nullptr);
  BOOST_TEST(g.triangles.size() == 12u);
  BOOST_TEST(g.objects == 1);
  BOOST_TEST((g.box == std::array<double, 6>{1, 2, 3, 4, 6, 8}));
  for (const TraceTriangle& t : g.triangles) BOOST_TEST((t.face >= 0 && t.face < 6 && t.object == 0));

  // A square with a square hole: Face::triangles over the corners, the hole kept out.
  RawMesh holed = make_polygons({{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}}, "holed");
  holed.vertices.insert(holed.vertices.end(), {{1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {1, 3, 0}});
  holed.holes = {{{4, 5, 6, 7}}};
  const Scene hs = scene_of({holed});
  const TraceGeometry hg = make_geometry(hs, nullptr);
  double area = 0;
  for (const TraceTriangle& t : hg.triangles) area += 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
  BOOST_TEST(area == 12.0);
  for (AccelKind k : kinds()) {
    const auto a = make_accel(k, hg);
    BOOST_TEST(!a->closest(ray({2, 2, 1}, {0, 0, -1})).hit(), to_string(k) << ": through the hole");
    BOOST_TEST(a->closest(ray({0.5, 2, 1}, {0, 0, -1})).face == 0, to_string(k) << ": on the ring");
  }

  // A tessellation (Mesh::surface ≥ 0) is not traced; objects are renumbered densely.
  Scene ts = scene_of({make_box(0, 0, 0, 1, 1, 1, true, "a"), make_box(2, 0, 0, 3, 1, 1, true, "tess"),
                       make_box(4, 0, 0, 5, 1, 1, true, "b")});
  ts.meshes[1].surface = 0;
  const TraceGeometry tg = make_geometry(ts, nullptr);
  BOOST_TEST(tg.triangles.size() == 24u);
  BOOST_TEST(tg.objects == 2);
  for (const TraceTriangle& t : tg.triangles) {
    BOOST_TEST(ts.faces[static_cast<std::size_t>(t.face)].mesh_id != 1);
    BOOST_TEST(t.object == (ts.faces[static_cast<std::size_t>(t.face)].mesh_id == 0 ? 0 : 1));
  }
  BOOST_TEST(tg.box[3] == 5.0);

  // A city: one object per solid.
  const Scene city = generate_city(20, 3);
  BOOST_TEST(make_geometry(city, nullptr).objects == static_cast<int>(city.solids.size()));
}

BOOST_AUTO_TEST_CASE(kinds_agree_on_a_city) {
  const Scene city = generate_city(150, 11);
  const TraceGeometry g = make_geometry(city, nullptr);
  const std::vector<RayQuery> rays = detail::random_rays(g.box, 4000, 5);
  const int hits = compare_kinds(g, rays, "city");
  BOOST_TEST(hits > 1000);  // the comparison is about hits, not misses
  // Rays from one eye (Embree's closest_n takes them in packets).
  std::vector<RayQuery> eye;
  const Vec3 o(g.box[0] - 10, g.box[1] - 10, g.box[5] + 20);
  for (const RayQuery& q : rays) eye.push_back(ray(o, q.o + 0.5 * q.d - o));
  BOOST_TEST(compare_kinds(g, eye, "city eye") > 1000);
}

BOOST_AUTO_TEST_CASE(kinds_agree_on_the_bundled_scenes) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(SCIAGRAPH_DATA_DIR "/scenes")) {
    const std::string p = e.path().string();
    if (e.path().extension() != ".json" || p.find(".expected.") != std::string::npos) continue;
    const io::SceneFile f = io::read_scene(p);
    const TraceGeometry g = make_geometry(f.scene, nullptr);
    if (g.triangles.empty()) continue;
    const int hits = compare_kinds(g, detail::random_rays(g.box, 2000, 9), e.path().filename().string());
    BOOST_TEST(hits > 200, e.path().filename().string());
    ++scenes;
  }
  BOOST_TEST(scenes >= 5);
}

BOOST_AUTO_TEST_CASE(closed_meshes_are_watertight) {
  // The icosphere's vertices are normalized doubles (no exact shear anywhere); the split cube's
  // are on the coordinate planes of the BVH's boxes (slab tests at their boundary).
  const Vec3 c(0.3, -0.2, 0.1);
  check_watertight(scene_of({icosphere(2, 1.7, c)}), inside_points(c, 0.8, 6, 3), "icosphere");
  check_watertight(scene_of({split_cube(-1, 1)}), inside_points({0, 0, 0}, 0.9, 6, 4), "split cube");
  // An axis-aligned origin on the cube's centre: rays to the vertices have |d_x| = |d_y| = |d_z|
  // (ties in the dominant axis) and rays to the face centres have two zero components.
  check_watertight(scene_of({split_cube(-1, 1)}), {Vec3(0, 0, 0)}, "split cube from its centre");
}

BOOST_AUTO_TEST_CASE(skip_face_is_honoured) {
  // Face 0 at z = 1 and face 1 at z = 2, both over [0, 1]².
  const Scene s = scene_of({make_quad(0, 0, 1, 1, 1, false, "low"), make_quad(0, 0, 1, 1, 2, false, "high")});
  const TraceGeometry g = make_geometry(s, nullptr);
  // A tilted quad: points computed on it in doubles lie on either side of its plane.
  const Scene tilted = scene_of({make_polygons({{{0, 0, 0}, {3, 0, 1}, {3, 2, 1.7}, {0, 2, 0.7}}}, "tilted")});
  const TraceGeometry tg = make_geometry(tilted, nullptr);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (AccelKind k : kinds()) {
    BOOST_TEST_CONTEXT(to_string(k)) {
      const auto a = make_accel(k, g);
      RayQuery q = ray({0.3, 0.6, 0}, {0, 0, 1});
      BOOST_TEST(a->closest(q).face == 0);
      q.skip_face = 0;
      BOOST_TEST(a->closest(q).face == 1);
      BOOST_TEST(a->closest(q).t == 2.0);
      BOOST_TEST(a->occluded(q));
      q.tmax = 1.5;
      BOOST_TEST(!a->occluded(q));
      BOOST_TEST(!a->closest(q).hit());
      q.skip_face = 1;
      BOOST_TEST(a->occluded(q));
      // closest_n with one origin (Embree: a packet through the context filter).
      std::vector<RayQuery> qs;
      for (int i = 0; i < 11; ++i) {
        qs.push_back(ray({0.3, 0.6, 0}, {0.01 * i, 0.02 * i, 1}));
        qs.back().skip_face = i % 2;
      }
      std::vector<Hit> hs(qs.size());
      a->closest_n(qs.data(), hs.data(), static_cast<int>(qs.size()));
      for (std::size_t i = 0; i < qs.size(); ++i) BOOST_TEST(hs[i].face == 1 - qs[i].skip_face);
      // Secondary rays leaving the tilted face from points on it (in doubles): never itself.
      const auto b = make_accel(k, tg);
      const Vec3 p0(0, 0, 0), e1(3, 0, 1), e2(0, 2, 0.7);
      const Vec3 n = e1.cross(e2).normalized();
      int self = 0, self_unskipped = 0;
      for (int i = 0; i < 500; ++i) {
        RayQuery r = ray(p0 + u(rng) * e1 + u(rng) * e2, n + Vec3(u(rng) - 0.5, u(rng) - 0.5, 0) * 0.5);
        self_unskipped += b->closest(r).face == 0;
        r.skip_face = 0;
        self += b->closest(r).hit() || b->occluded(r);
      }
      BOOST_TEST(self == 0);
      if (k == AccelKind::None) BOOST_TEST(self_unskipped > 0);  // the test can fail: acne exists
    }
  }
}

// occluded(q) == closest(q).hit() with the interval cut at half and 1.5 times the first hit (and
// kept whole), on the city's random rays.
BOOST_AUTO_TEST_CASE(occluded_agrees_with_closest) {
  const Scene city = generate_city(60, 4);
  const TraceGeometry g = make_geometry(city, nullptr);
  const std::vector<RayQuery> rays = detail::random_rays(g.box, 2000, 8);
  for (AccelKind k : kinds()) {
    const auto a = make_accel(k, g);
    int differ = 0, occluded = 0;
    for (RayQuery q : rays) {
      const Hit h = a->closest(q);
      for (double f : {0.5, 1.5, 0.0}) {
        if (f > 0 && !h.hit()) continue;
        q.tmax = f > 0 ? f * h.t : std::numeric_limits<double>::infinity();
        const bool o = a->occluded(q);
        occluded += o;
        differ += o != a->closest(q).hit();
      }
    }
    BOOST_TEST(differ == 0, to_string(k));
    BOOST_TEST(occluded > 500, to_string(k));
  }
}

// The interval is open: a hit at exactly t = 2 is outside (tmin, 2) and (2, ∞), inside with either
// end moved by one ulp.
BOOST_AUTO_TEST_CASE(interval_ends_are_open) {
  const Scene s = scene_of({make_quad(-1, -1, 1, 1, 2, false, "quad")});
  const TraceGeometry g = make_geometry(s, nullptr);
  const double inf = std::numeric_limits<double>::infinity();
  for (AccelKind k : kinds()) {
    BOOST_TEST_CONTEXT(to_string(k)) {
      const auto a = make_accel(k, g);
      const Vec3 o(0.25, 0.5, 0), d(0, 0, 1);
      BOOST_TEST(!a->closest(ray(o, d, 0, 2)).hit());
      BOOST_TEST(!a->occluded(ray(o, d, 0, 2)));
      BOOST_TEST(a->closest(ray(o, d, 0, std::nextafter(2.0, inf))).t == 2.0);
      BOOST_TEST(a->occluded(ray(o, d, 0, std::nextafter(2.0, inf))));
      BOOST_TEST(!a->closest(ray(o, d, 2, inf)).hit());
      BOOST_TEST(a->closest(ray(o, d, std::nextafter(2.0, 0.0), inf)).t == 2.0);
      BOOST_TEST(a->closest(ray(o, 0.5 * d)).t == 4.0);  // t is in units of d
      BOOST_TEST(!a->closest(ray(o, -d)).hit());          // behind the origin
      AccelCounters c;
      a->closest(ray(o, d), &c);
      BOOST_TEST(c.rays == 1);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
