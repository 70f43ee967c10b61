// shadows.h — the light pass: exact lit and shadowed parts of every face, per light.
//
// Inputs: a Scene (exact faces) and one light: a sun (parallel rays, direction toward the sun) or
// a point light shining in all directions. Output: a ShadowMap with, for every face of the scene,
// its state, its lit and shadow parts as exact polygons with holes in the face's 2D chart
// (Face::chart / Face::lift), their exact areas, and the faces that shadow it.
// Semantics (the exact oracle of tests/): a point p in the relative interior of face i, off the
// boundaries of the map, is in shadow iff n_i·l <= 0 (attached shadow; l toward the light; for a
// two-sided face the side toward the light receives it) or the open segment from p toward the
// light (toward the sun: a ray) meets another face. Shadow and lit are regularized (closed, no
// zero-area pieces); lit ∪ shadow = face and lit ∩ shadow has zero area, exactly.
// Method (docs/pipeline.md): attached shadow without Booleans; a conservative broad phase
// (box_intersection_d on interval-arithmetic boxes); exact predicates before constructions; the
// occluding part of each candidate (the part strictly on the light's side of the receiver's
// plane; for a point light strictly between that plane and its parallel through the light),
// projected exactly onto the receiver's plane; a closed convex mesh casts the hull of its projected
// vertices; one aggregated join per receiver, one intersection, one difference. Everything here
// is exact; only the timings are not.
#pragma once

#include "sciagraph/kernel.h"
#include "sciagraph/scene.h"

#include <array>
#include <functional>
#include <vector>

namespace sciagraph {

enum class FaceState {
  Lit,       ///< faces the light; `shadow` holds the cast shadow (possibly empty)
  Attached,  ///< n·l < 0: turned away from the light, wholly in (attached) shadow
  EdgeOn,    ///< n·l = 0: the light grazes the face (its plane contains the light or its direction)
  Skipped,   ///< not computed (outside ShadowOptions::receivers); no pieces, zero areas
};
const char* to_string(FaceState s);

struct FaceShadow {
  FaceState state = FaceState::Lit;
  std::vector<PolygonWithHoles2> lit;     ///< in the face's chart, counter-clockwise outer
  std::vector<PolygonWithHoles2> shadow;  ///< idem
  ExactArea area, lit_area, shadow_area;  ///< exact; lit_area + shadow_area == area
  std::vector<int> occluders;  ///< indices into Scene::faces whose occluding part overlaps this
                               ///< face with non-zero area, ascending
};

struct ShadowStats {
  long long receivers = 0;        ///< faces that face the light
  long long attached = 0;         ///< faces in attached shadow or edge-on (no Boolean)
  long long candidate_pairs = 0;  ///< pairs from the broad phase
  long long exact_pairs = 0;      ///< pairs with an occluding part that overlaps the receiver
  long long no_candidates = 0;    ///< receivers fully lit without any exact work
  long long booleans = 0;         ///< receivers that needed the Boolean step
  long long hull_casts = 0;       ///< convex meshes cast as one hull
  double seconds_broad = 0, seconds_exact = 0, seconds_total = 0;
};

struct ShadowMap {
  int light = 0;                   ///< index into Scene::lights
  std::vector<FaceShadow> faces;   ///< parallel to Scene::faces
  ShadowStats stats;
};

struct ShadowOptions {
  bool parallel = true;        ///< receivers in parallel (TBB)
  bool convex_hulls = true;    ///< closed convex meshes cast one hull instead of one shadow per face
  bool occluder_lists = true;  ///< fill FaceShadow::occluders
  bool fast_booleans = true;   ///< convex-receiver shortcuts; false: generic Polygon_set_2 only
  /// One-sided faces turned away from the source still occlude (true: physical light). The view
  /// pass sets false: a one-sided face seen from behind is culled, and hides nothing.
  bool back_faces_occlude = true;
  /// If not empty (size = number of faces): compute only the faces marked 1; others are Skipped.
  std::vector<char> receivers;
  /// Stop a receiver's casts as soon as one covers it (nearest occluders first). The map is the
  /// same; the occluder list of a wholly covered face then holds only the faces examined.
  bool early_cover = false;
  /// If not empty: only faces marked 1 may occlude (faces that cannot lie between any receiver
  /// and the light, e.g. outside a camera's frustum).
  std::vector<char> occluders;
  /// Point lights: the broad phase maps geometry wholly on one side of the plane through the
  /// light with normal axis[0] centrally onto planes at distance 1, with axes axis[1], axis[2]
  /// (mutually orthogonal, exact). Default z, x, y; the view pass uses the camera's frame.
  std::array<Vector3, 3> point_frame{Vector3(0, 0, 1), Vector3(1, 0, 0), Vector3(0, 1, 0)};
  /// Progress: called with (receivers done, receivers total), from one thread at a time.
  std::function<void(long long, long long)> progress;
};

/// The light pass for light `light_index` of `scene`. \pre the index is valid.
ShadowMap compute_shadows(const Scene& scene, int light_index, const ShadowOptions& opt = {});

/// The same for a light that is not in the scene (the view pass's eye); map.light = -1.
ShadowMap compute_shadows(const Scene& scene, const Light& light, const ShadowOptions& opt = {});

/// One map per light of the scene, in order.
std::vector<ShadowMap> compute_all_shadows(const Scene& scene, const ShadowOptions& opt = {});

/// The exact oracle: is chart point p of face `face` in shadow from the light? (see the contract;
/// independent of compute_shadows: one exact segment/ray–polygon test per other face).
bool oracle_in_shadow(const Scene& scene, int face, const Point2& p, const Light& light);

/// Where a chart point lies in a set of polygons with holes: 1 inside, 0 on a boundary, -1 outside.
int locate(const std::vector<PolygonWithHoles2>& region, const Point2& p);

}  // namespace sciagraph
