// trace/accel_detail.h (private) — what the four structures of trace/accel.h share: the per-ray
// precomputation (the watertight test's shear, the slab test's reciprocal direction), the
// triangle test on it, the slab test of a box, the surface test and the order of hits.
//
// Ties. Two primitives hit at the same computed t are ordered by their primitive key (triangle
// index in TraceGeometry::triangles, then the surfaces after them): the closest hit is then one
// answer, whatever the order a structure visits them in, so None, Spheres and Bvh agree exactly.
#pragma once

#include "sciagraph/trace/accel.h"

#include <Eigen/Geometry>  // cross

#include <cmath>
#include <limits>
#include <vector>

namespace sciagraph::trace::detail {

/// A query with its shear (Woop–Benthin–Wald: kz the dominant axis of d, kx, ky the others in
/// an order that keeps the winding; Sx, Sy, Sz) and 1/d for the slab tests (+inf for d_k = 0, see
/// slab()).
struct PreparedRay {
  Vec3 o, d, inv;
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 1;
  double tmin = 0, tmax = 0;
  int skip_face = -1, origin_surface = -1;
};
PreparedRay prepare(const RayQuery& q);

/// The watertight test of triangle (a, b, c) on a prepared ray (trace/accel.h intersect_triangle).
bool hit_triangle(const PreparedRay& r, const Vec3& a, const Vec3& b, const Vec3& c, double tmin, double tmax,
                  double& t, double& u, double& v);

/// Does the ray meet box lo..hi within [tmin, tmax]? The box's entry and exit parameters are
/// widened by 2^-40 of the dominant axis' slab parameters (far above their rounding, a few ulps),
/// so that no hit that the triangle test finds inside the box is culled by the box's rounding; a
/// ray in a slab's plane (d_k = 0, o_k on it) is inside that slab (the NaN of 0·inf is ignored).
inline bool slab(const PreparedRay& r, const double* lo, const double* hi, double tmin, double tmax, double& near) {
  double tn = -std::numeric_limits<double>::infinity(), tf = std::numeric_limits<double>::infinity();
  double scale = 0;
  for (int k = 0; k < 3; ++k) {
    double t0 = (lo[k] - r.o[k]) * r.inv[k], t1 = (hi[k] - r.o[k]) * r.inv[k];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tn) tn = t0;  // NaN (o_k on the plane, d_k = 0): no constraint
    if (t1 < tf) tf = t1;
    if (k == r.kz) scale = std::max(std::abs(t0), std::abs(t1));
  }
  const double m = 0x1p-40 * scale;
  tn -= m;
  tf += m;
  near = tn;
  return tn <= tf && tn <= tmax && tf >= tmin;
}

/// The closest hit so far, with its primitive key (see Ties).
struct Best {
  Hit hit;
  long long key = std::numeric_limits<long long>::max();
  bool improves(double t, long long k) const { return t < hit.t || (t == hit.t && k < key); }
};

/// Triangle i of g against the ray, into best (closest search: t < best's t or a tie with a
/// smaller key). \returns whether it hit (within the interval, not the skipped face).
inline bool test_triangle(const PreparedRay& r, const TraceTriangle& tri, long long key, Best& best,
                          AccelCounters* c) {
  if (tri.face == r.skip_face) return false;
  if (c) ++c->triangle_tests;
  double t, u, v;
  // The upper bound is inclusive of a tie (t == best t) through improves(); the triangle test's
  // interval is open, so test against the next double above.
  const double hi = std::nextafter(best.hit.t, std::numeric_limits<double>::infinity());
  if (!hit_triangle(r, tri.a, tri.b, tri.c, r.tmin, std::min(r.tmax, hi), t, u, v)) return false;
  if (!best.improves(t, key)) return false;
  best.hit.t = t;
  best.hit.face = tri.face;
  best.hit.surface = -1;
  best.hit.u = u;
  best.hit.v = v;
  best.key = key;
  return true;
}

/// Surface k against the ray (closest search), as test_triangle; key = triangles + k.
bool test_surface(const PreparedRay& r, const SurfaceSet& s, int k, long long key, Best& best, AccelCounters* c);
/// Any hit of surface k in (tmin, tmax)?
bool surface_occludes(const PreparedRay& r, const SurfaceSet& s, int k, AccelCounters* c);

/// Random rays in and around `box` (tests and the benchmark): origins in the box grown by 30 %
/// on each side, even-numbered rays aimed at a random point of the box (most hit), odd ones in a
/// uniformly random direction. Deterministic for a seed.
std::vector<RayQuery> random_rays(const std::array<double, 6>& box, int n, unsigned seed);

std::unique_ptr<Accel> make_bvh(const TraceGeometry& g);
#ifdef SCIAGRAPH_HAS_EMBREE
std::unique_ptr<Accel> make_embree(const TraceGeometry& g);
#endif
/// How an Embree structure's closest_n calls Embree (the benchmark's comparison): −1 the default
/// (native packets for groups with one origin or one direction, else ray by ray), 1 rtcIntersect1
/// per ray, 4 / 8 / 16 packets (rtcIntersect4/8/16), 0 streams of 64 (rtcIntersect1M). No effect
/// on another kind.
void set_embree_batch(Accel& a, int batch);

}  // namespace sciagraph::trace::detail
