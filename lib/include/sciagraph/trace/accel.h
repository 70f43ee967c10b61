// trace/accel.h — what a ray hits first: triangles of the scene's faces and algebraic surfaces,
// through one of four structures (AccelKind), all giving the same answer.
//
// Input: TraceGeometry — every face of the scene (except the tessellations of algebraic surfaces,
// Mesh::surface ≥ 0, which are traced as surfaces) as triangles in doubles (convex faces fanned,
// the others Face::triangles, holes kept out), each tagged with its face and its object (the
// face's solid, core/scene.h Solid); and the surfaces (trace/surfaces.h) as user primitives with
// their bounding boxes. Queries: the closest hit in (tmin, tmax) of a ray o + t·d, or whether
// there is any; a query can skip one face (the secondary ray's origin face: a ray that leaves a
// planar face cannot meet that face's plane again, so skipping it is exact, no epsilon) or start on
// a surface (its root at t = 0 dropped, trace/surfaces.h).
// Structures: None — every triangle tested; Spheres — the lecture's test first: a bounding sphere
// per object, its triangles tested only when the distance of the sphere's centre from the ray is
// at most its radius (and the sphere is not wholly behind / beyond the interval); Bvh — the
// project's own bounding volume hierarchy (binned SAH, slab tests, nearest child first);
// Embree — Intel Embree 3 (robust mode: watertight; user geometry for the surfaces), when the
// build found it. Triangle test of None / Spheres / Bvh: Woop, Benthin and Wald's watertight
// ray–triangle intersection (2013): no ray slips through an edge or a vertex shared by triangles.
// Output: Hit (t, the face or the surface, barycentrics). Thread-safe: const after construction.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/trace/surfaces.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sciagraph::trace {

enum class AccelKind { Embree, Bvh, Spheres, None };
/// "embree" | "bvh" | "spheres" | "none". \throws InputError (element `what`) otherwise, and for
/// "embree" when the build has no Embree.
AccelKind parse_accel(const std::string& s, const std::string& what = "accel");
const char* to_string(AccelKind k);
/// Was the build linked against Embree?
bool embree_available();
/// Embree when available, else Bvh.
AccelKind default_accel();

struct TraceTriangle {
  Vec3 a, b, c;
  int face = -1;    ///< index in Scene::faces
  int object = -1;  ///< index in TraceGeometry's objects (the face's solid)
};

struct TraceGeometry {
  std::vector<TraceTriangle> triangles;
  int objects = 0;                          ///< solids with traced faces
  const SurfaceSet* surfaces = nullptr;     ///< may be null (no surfaces)
  std::array<double, 6> box{};              ///< of the triangles and surfaces' boxes
};

/// The scene's traced faces as triangles (see the contract); `surfaces` may be null.
TraceGeometry make_geometry(const Scene& scene, const SurfaceSet* surfaces);

struct RayQuery {
  Vec3 o{0, 0, 0}, d{0, 0, 1};
  double tmin = 0, tmax = std::numeric_limits<double>::infinity();
  int skip_face = -1;     ///< a face the ray must not hit (its origin face)
  int origin_surface = -1;  ///< the surface the ray starts on (its root at t = 0 dropped)
};

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int face = -1;     ///< hit face (Scene::faces index), or -1
  int surface = -1;  ///< hit surface (SurfaceSet index), or -1
  double u = 0, v = 0;  ///< barycentrics in the hit triangle (faces)
  bool hit() const { return face >= 0 || surface >= 0; }
};

/// Counts of the work done (the own structures count; Embree reports only rays).
struct AccelCounters {
  long long rays = 0, sphere_tests = 0, sphere_culled = 0, node_visits = 0, triangle_tests = 0,
            surface_tests = 0;
  AccelCounters& operator+=(const AccelCounters& o);
};

class Accel {
 public:
  virtual ~Accel() = default;
  /// The closest hit with tmin < t < tmax (see RayQuery). `counters` may be null.
  virtual Hit closest(const RayQuery& q, AccelCounters* counters = nullptr) const = 0;
  /// Is there any hit with tmin < t < tmax?
  virtual bool occluded(const RayQuery& q, AccelCounters* counters = nullptr) const = 0;
  /// Closest hits of n rays at once (Embree: packets / streams where they pay; default: a loop).
  virtual void closest_n(const RayQuery* q, Hit* h, int n, AccelCounters* counters = nullptr) const;
  virtual AccelKind kind() const = 0;
  double build_seconds = 0;
  std::size_t nodes = 0;  ///< own BVH: nodes; Spheres: objects; else 0
};

/// Build the structure `kind` over `g` (g and its SurfaceSet must outlive it).
std::unique_ptr<Accel> make_accel(AccelKind kind, const TraceGeometry& g);

/// Woop–Benthin–Wald watertight ray–triangle test: t in (tmin, tmax) and barycentrics (u, v) of
/// the hit with triangle (a, b, c); edges and vertices count as hits, on exactly the triangles'
/// shared boundary (a ray through an edge hits one or both of its triangles, never neither).
bool intersect_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double tmin,
                        double tmax, double& t, double& u, double& v);

}  // namespace sciagraph::trace
