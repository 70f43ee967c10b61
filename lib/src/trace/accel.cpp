// trace/accel.h: the geometry, the watertight triangle test, and the two simple structures (None:
// every primitive; Spheres: the lecture's bounding-sphere test per object). The own BVH is in
// bvh.cpp, Embree in embree.cpp.
//
// The watertight test (Woop, Benthin, Wald 2013, JCGT 2(1)). The ray is moved to the origin and
// sheared so that it runs along +z (kz: the dominant axis of d; kx, ky swapped when d_kz < 0, so
// the winding is kept); each vertex is transformed once per triangle by the same operations, so a
// vertex shared by two triangles gets the same sheared coordinates in both. The edge functions
// U = C×B, V = A×C, W = B×A (2D cross products of the sheared x, y) of an edge shared with opposite
// directions are then exact negatives of each other in floating point (x·y' − y·x' against
// x'·y − y'·x: the same two products, subtracted the other way), so a ray through the edge sees it
// on one side for one triangle and on the other for the other: one of them is hit (both when the
// value is 0, since edges count). No ray slips through; none hits both sides of a closed mesh's
// edge inconsistently. This holds in double precision as in the paper's float; -ffp-contract=off
// (lib/CMakeLists.txt) keeps the compiler from fusing one product into an FMA, which would break
// the symmetry. When an edge function is exactly 0 it is re-evaluated exactly: its two products
// rounded to the same double p, the sign of the exact difference is that of
// fma(x, y', −p) − fma(y, x', −p) (both remainders exact; rounding is monotonic, so different
// rounded products already give the exact sign). The paper does this step in double for float
// rays; for doubles the remainders give it exactly, still antisymmetric (underflowing remainders
// aside: coordinates below 2^-500). A vertex shared by a fan of triangles is covered the same way:
// each of the fan's edges is decided consistently by its two triangles, so the sheared fan has no
// gap at the vertex; a ray from inside a closed mesh always leaves it through some triangle.
#include "accel_detail.h"

#include "sciagraph/core/error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace sciagraph::trace {

AccelKind parse_accel(const std::string& s, const std::string& what) {
  if (s == "bvh") return AccelKind::Bvh;
  if (s == "spheres") return AccelKind::Spheres;
  if (s == "none") return AccelKind::None;
  if (s == "embree") {
    if (!embree_available())
      throw InputError("", what, "'embree': this build has no Embree (use bvh, spheres or none)");
    return AccelKind::Embree;
  }
  throw InputError("", what, "unknown acceleration '" + s + "' (embree, bvh, spheres, none)");
}

const char* to_string(AccelKind k) {
  switch (k) {
    case AccelKind::Embree: return "embree";
    case AccelKind::Bvh: return "bvh";
    case AccelKind::Spheres: return "spheres";
    case AccelKind::None: return "none";
  }
  return "?";
}

bool embree_available() {
#ifdef SCIAGRAPH_HAS_EMBREE
  return true;
#else
  return false;
#endif
}

AccelKind default_accel() { return embree_available() ? AccelKind::Embree : AccelKind::Bvh; }

AccelCounters& AccelCounters::operator+=(const AccelCounters& o) {
  rays += o.rays;
  sphere_tests += o.sphere_tests;
  sphere_culled += o.sphere_culled;
  node_visits += o.node_visits;
  triangle_tests += o.triangle_tests;
  surface_tests += o.surface_tests;
  return *this;
}

void Accel::closest_n(const RayQuery* q, Hit* h, int n, AccelCounters* counters) const {
  for (int i = 0; i < n; ++i) h[i] = closest(q[i], counters);
}

namespace {

Vec3 to_vec(const Point3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

void grow(std::array<double, 6>& box, const Vec3& p) {
  for (int k = 0; k < 3; ++k) {
    box[k] = std::min(box[k], p[k]);
    box[k + 3] = std::max(box[k + 3], p[k]);
  }
}

}  // namespace

TraceGeometry make_geometry(const Scene& scene, const SurfaceSet* surfaces) {
  TraceGeometry g;
  g.surfaces = surfaces;
  const double inf = std::numeric_limits<double>::infinity();
  g.box = {inf, inf, inf, -inf, -inf, -inf};
  std::vector<int> object_of(scene.solids.size(), -1);
  std::vector<Vec3> corners;
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    if (scene.meshes[static_cast<std::size_t>(f.mesh_id)].surface >= 0) continue;  // traced as a surface
    int& object = object_of[static_cast<std::size_t>(f.solid)];
    if (object < 0) object = g.objects++;
    corners.clear();
    for (const Point3& p : f.vertices) corners.push_back(to_vec(p));
    for (const auto& hole : f.holes)
      for (const Point3& p : hole) corners.push_back(to_vec(p));
    for (const Vec3& p : corners) grow(g.box, p);
    auto add = [&](int a, int b, int c) {
      g.triangles.push_back({corners[static_cast<std::size_t>(a)], corners[static_cast<std::size_t>(b)],
                             corners[static_cast<std::size_t>(c)], static_cast<int>(i), object});
    };
    if (f.triangles.empty()) {  // convex, no holes: a fan
      for (std::size_t k = 1; k + 1 < f.vertices.size(); ++k) add(0, static_cast<int>(k), static_cast<int>(k + 1));
    } else {
      for (const auto& t : f.triangles) add(t[0], t[1], t[2]);
    }
  }
  if (surfaces)
    for (int k = 0; k < surfaces->size(); ++k) {
      const auto& b = surfaces->box(k);
      grow(g.box, {b[0], b[1], b[2]});
      grow(g.box, {b[3], b[4], b[5]});
    }
  if (g.box[0] > g.box[3]) g.box = {};  // nothing traced
  return g;
}

namespace detail {

PreparedRay prepare(const RayQuery& q) {
  PreparedRay r;
  r.o = q.o;
  r.d = q.d;
  r.tmin = q.tmin;
  r.tmax = q.tmax;
  r.skip_face = q.skip_face;
  r.origin_surface = q.origin_surface;
  const Vec3 ad = q.d.cwiseAbs();
  r.kz = ad[0] > ad[1] ? (ad[0] > ad[2] ? 0 : 2) : (ad[1] > ad[2] ? 1 : 2);
  r.kx = (r.kz + 1) % 3;
  r.ky = (r.kx + 1) % 3;
  if (q.d[r.kz] < 0) std::swap(r.kx, r.ky);
  r.sx = q.d[r.kx] / q.d[r.kz];
  r.sy = q.d[r.ky] / q.d[r.kz];
  r.sz = 1.0 / q.d[r.kz];
  for (int k = 0; k < 3; ++k) r.inv[k] = q.d[k] == 0 ? std::numeric_limits<double>::infinity() : 1.0 / q.d[k];
  return r;
}

namespace {

// x·y' − y·x' with its exact sign when the rounded difference is 0 (see the file comment).
inline double edge(double x, double y, double x2, double y2) {
  const double p = x * y2, q = y * x2;
  const double e = p - q;
  if (e != 0) return e;
  return std::fma(x, y2, -p) - std::fma(y, x2, -q);
}

}  // namespace

bool hit_triangle(const PreparedRay& r, const Vec3& a, const Vec3& b, const Vec3& c, double tmin, double tmax,
                  double& t, double& u, double& v) {
  const Vec3 A = a - r.o, B = b - r.o, C = c - r.o;
  const double ax = A[r.kx] - r.sx * A[r.kz], ay = A[r.ky] - r.sy * A[r.kz];
  const double bx = B[r.kx] - r.sx * B[r.kz], by = B[r.ky] - r.sy * B[r.kz];
  const double cx = C[r.kx] - r.sx * C[r.kz], cy = C[r.ky] - r.sy * C[r.kz];
  const double U = edge(cx, cy, bx, by);  // C×B: edge B→C
  const double V = edge(ax, ay, cx, cy);  // A×C: edge C→A
  const double W = edge(bx, by, ax, ay);  // B×A: edge A→B
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0)) return false;
  const double det = U + V + W;
  if (det == 0) return false;  // edge-on (or degenerate) triangle: no area toward the ray
  const double az = r.sz * A[r.kz], bz = r.sz * B[r.kz], cz = r.sz * C[r.kz];
  const double tt = (U * az + V * bz + W * cz) / det;
  if (!(tt > tmin && tt < tmax)) return false;
  t = tt;
  u = V / det;
  v = W / det;
  return true;
}

bool test_surface(const PreparedRay& r, const SurfaceSet& s, int k, long long key, Best& best, AccelCounters* c) {
  if (c) ++c->surface_tests;
  double t;
  const double hi = std::min(r.tmax, best.hit.t);
  if (!(r.tmin < hi)) return false;
  if (!s.intersect(k, r.o, r.d, r.tmin, hi, r.origin_surface == k, t)) return false;
  // SurfaceSet::intersect's interval is (tmin, tmax]; the query's is open at tmax.
  if (!(t < r.tmax) || !best.improves(t, key)) return false;
  best.hit = Hit{};
  best.hit.t = t;
  best.hit.surface = k;
  best.key = key;
  return true;
}

std::vector<RayQuery> random_rays(const std::array<double, 6>& box, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 lo(box[0], box[1], box[2]), hi(box[3], box[4], box[5]);
  const Vec3 ext = (hi - lo).cwiseMax(Vec3(1, 1, 1) * 1e-3 * std::max(1e-300, (hi - lo).norm()));
  auto point = [&](double grow) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = lo[k] - grow * ext[k] + (1 + 2 * grow) * ext[k] * u(rng);
    return p;
  };
  std::vector<RayQuery> rays(static_cast<std::size_t>(std::max(0, n)));
  for (std::size_t i = 0; i < rays.size(); ++i) {
    RayQuery& q = rays[i];
    q.o = point(0.3);
    if (i % 2 == 0) {
      q.d = point(0) - q.o;
    } else {
      const double z = 2 * u(rng) - 1, phi = 2 * M_PI * u(rng), s = std::sqrt(1 - z * z);
      q.d = Vec3(s * std::cos(phi), s * std::sin(phi), z);
    }
    if (q.d.squaredNorm() == 0) q.d = Vec3(0, 0, 1);
  }
  return rays;
}

bool surface_occludes(const PreparedRay& r, const SurfaceSet& s, int k, AccelCounters* c) {
  if (c) ++c->surface_tests;
  double t;
  return s.intersect(k, r.o, r.d, r.tmin, r.tmax, r.origin_surface == k, t) && t < r.tmax;
}

}  // namespace detail

bool intersect_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double tmin,
                        double tmax, double& t, double& u, double& v) {
  RayQuery q;
  q.o = o;
  q.d = d;
  return detail::hit_triangle(detail::prepare(q), a, b, c, tmin, tmax, t, u, v);
}

namespace {

using namespace detail;

int surface_count(const TraceGeometry& g) { return g.surfaces ? g.surfaces->size() : 0; }

// Every primitive, in order.
class NoAccel final : public Accel {
 public:
  explicit NoAccel(const TraceGeometry& g) : g_(g) {}
  AccelKind kind() const override { return AccelKind::None; }

  Hit closest(const RayQuery& q, AccelCounters* c) const override {
    const PreparedRay r = prepare(q);
    if (c) ++c->rays;
    Best best;
    for (std::size_t i = 0; i < g_.triangles.size(); ++i)
      test_triangle(r, g_.triangles[i], static_cast<long long>(i), best, c);
    const long long n = static_cast<long long>(g_.triangles.size());
    for (int k = 0; k < surface_count(g_); ++k) test_surface(r, *g_.surfaces, k, n + k, best, c);
    return best.hit;
  }

  bool occluded(const RayQuery& q, AccelCounters* c) const override {
    const PreparedRay r = prepare(q);
    if (c) ++c->rays;
    double t, u, v;
    for (const TraceTriangle& tri : g_.triangles) {
      if (tri.face == r.skip_face) continue;
      if (c) ++c->triangle_tests;
      if (hit_triangle(r, tri.a, tri.b, tri.c, r.tmin, r.tmax, t, u, v)) return true;
    }
    for (int k = 0; k < surface_count(g_); ++k)
      if (surface_occludes(r, *g_.surfaces, k, c)) return true;
    return false;
  }

 private:
  const TraceGeometry& g_;
};

// The lecture's bounding-sphere test: a sphere per object (solids, then surfaces), its primitives
// tested only when the ray's line passes within the radius of the centre and the sphere's extent
// along the ray [s − r/|d|, s + r/|d|] meets the interval. Spheres: the centre of the object's box,
// the radius the farthest vertex from it (within the box's circumsphere, not Ritter's: one pass,
// and no worse than Ritter's for boxes, the common object); surfaces: SurfaceSet's spheres.
// Closest hit: the passing spheres in the order of their entry, stopping at the first entry beyond
// the best hit so far.
class SphereAccel final : public Accel {
 public:
  explicit SphereAccel(const TraceGeometry& g) : g_(g) {
    const int ns = surface_count(g);
    const int n = g.objects + ns;
    first_.assign(static_cast<std::size_t>(g.objects) + 1, 0);
    for (const TraceTriangle& t : g.triangles) ++first_[static_cast<std::size_t>(t.object) + 1];
    for (int k = 0; k < g.objects; ++k) first_[k + 1] += first_[k];
    order_.resize(g.triangles.size());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (std::size_t i = 0; i < g.triangles.size(); ++i)
      order_[static_cast<std::size_t>(fill[static_cast<std::size_t>(g.triangles[i].object)]++)] = static_cast<int>(i);
    centre_.resize(static_cast<std::size_t>(n));
    radius_.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < g.objects; ++k) {
      const double inf = std::numeric_limits<double>::infinity();
      Vec3 lo(inf, inf, inf), hi(-inf, -inf, -inf);
      for (int j = first_[k]; j < first_[k + 1]; ++j) {
        const TraceTriangle& t = g.triangles[static_cast<std::size_t>(order_[j])];
        for (const Vec3* p : {&t.a, &t.b, &t.c}) lo = lo.cwiseMin(*p), hi = hi.cwiseMax(*p);
      }
      const Vec3 c = 0.5 * (lo + hi);
      double r = 0;
      for (int j = first_[k]; j < first_[k + 1]; ++j) {
        const TraceTriangle& t = g.triangles[static_cast<std::size_t>(order_[j])];
        for (const Vec3* p : {&t.a, &t.b, &t.c}) r = std::max(r, (*p - c).norm());
      }
      centre_[k] = c;
      radius_[k] = r;
    }
    for (int k = 0; k < ns; ++k) {
      centre_[g.objects + k] = g.surfaces->sphere_centre(k);
      radius_[g.objects + k] = g.surfaces->sphere_radius(k);
    }
    nodes = static_cast<std::size_t>(n);
  }
  AccelKind kind() const override { return AccelKind::Spheres; }

  Hit closest(const RayQuery& q, AccelCounters* c) const override {
    const PreparedRay r = prepare(q);
    if (c) ++c->rays;
    Best best;
    thread_local std::vector<std::pair<double, int>> passing;
    passing.clear();
    const double dn = r.d.norm();
    for (int k = 0; k < static_cast<int>(centre_.size()); ++k) {
      double entry;
      if (sphere(r, dn, k, r.tmax, entry, c)) passing.emplace_back(entry, k);
    }
    std::sort(passing.begin(), passing.end());
    const long long n = static_cast<long long>(g_.triangles.size());
    for (const auto& [entry, k] : passing) {
      if (entry > best.hit.t) break;
      if (k >= g_.objects) {
        test_surface(r, *g_.surfaces, k - g_.objects, n + (k - g_.objects), best, c);
        continue;
      }
      for (int j = first_[k]; j < first_[k + 1]; ++j)
        test_triangle(r, g_.triangles[static_cast<std::size_t>(order_[j])], order_[j], best, c);
    }
    return best.hit;
  }

  bool occluded(const RayQuery& q, AccelCounters* c) const override {
    const PreparedRay r = prepare(q);
    if (c) ++c->rays;
    const double dn = r.d.norm();
    double t, u, v, entry;
    for (int k = 0; k < static_cast<int>(centre_.size()); ++k) {
      if (!sphere(r, dn, k, r.tmax, entry, c)) continue;
      if (k >= g_.objects) {
        if (surface_occludes(r, *g_.surfaces, k - g_.objects, c)) return true;
        continue;
      }
      for (int j = first_[k]; j < first_[k + 1]; ++j) {
        const TraceTriangle& tri = g_.triangles[static_cast<std::size_t>(order_[j])];
        if (tri.face == r.skip_face) continue;
        if (c) ++c->triangle_tests;
        if (hit_triangle(r, tri.a, tri.b, tri.c, r.tmin, r.tmax, t, u, v)) return true;
      }
    }
    return false;
  }

 private:
  // The lecture's test for sphere k: the closest approach of the line to the centre at
  // s = (c − o)·d / |d|², its distance |c − (o + s·d)| against the radius; then the sphere's span
  // along the ray against (tmin, tmax). The radius is widened by 2^-40 of |c − o| + r, far above
  // the rounding of these few operations, so no sphere that holds a hit is culled.
  bool sphere(const PreparedRay& r, double dn, int k, double tmax, double& entry, AccelCounters* c) const {
    if (c) ++c->sphere_tests;
    const Vec3 w = centre_[static_cast<std::size_t>(k)] - r.o;
    const double s = w.dot(r.d) / (dn * dn);
    const double rad = radius_[static_cast<std::size_t>(k)];
    const double rr = rad + 0x1p-40 * (w.norm() + rad);
    const double dist2 = (w - s * r.d).squaredNorm();
    const double half = rr / dn;
    entry = s - half;
    if (dist2 > rr * rr || s + half < r.tmin || entry > tmax) {
      if (c) ++c->sphere_culled;
      return false;
    }
    return true;
  }

  const TraceGeometry& g_;
  std::vector<int> first_;  ///< object k's triangles: order_[first_[k] .. first_[k+1])
  std::vector<int> order_;  ///< triangle indices grouped by object
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
};

}  // namespace

std::unique_ptr<Accel> make_accel(AccelKind kind, const TraceGeometry& g) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Accel> a;
  switch (kind) {
    case AccelKind::None: a = std::make_unique<NoAccel>(g); break;
    case AccelKind::Spheres: a = std::make_unique<SphereAccel>(g); break;
    case AccelKind::Bvh: a = make_bvh(g); break;
    case AccelKind::Embree:
#ifdef SCIAGRAPH_HAS_EMBREE
      a = make_embree(g);
      break;
#else
      throw InputError("", "accel", "'embree': this build has no Embree (use bvh, spheres or none)");
#endif
  }
  a->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace sciagraph::trace
