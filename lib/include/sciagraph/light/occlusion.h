// light/occlusion.h — the occlusion engine and the light pass: the exact part of every face
// exposed to a source and the part hidden from it.
//
// One engine, used twice (DESIGN.md): the source is a light (the light pass: exposed = lit,
// hidden = in shadow) or the observer's eye (the view pass, view/visibility.h: exposed = visible).
// Inputs: a Scene (exact faces) and one source: a sun / parallel view (parallel rays, the
// direction toward the source) or a point (a point light shining in all directions, a perspective
// eye). Output: an OcclusionMap with, for every face of the scene, its state, its exposed and
// hidden parts as exact polygons with holes in the face's 2D chart (Face::chart / Face::lift),
// their exact areas, and the faces that hide part of it.
// Semantics (the exact oracle of tests/): a point p in the relative interior of face i, off the
// boundaries of the map, is hidden iff n_i·l <= 0 (turned away, "attached shadow"; l toward the
// source; for a two-sided face the side toward the source receives it) or the open segment from p
// toward the source (toward a sun: a ray) meets another face (one that may occlude: not outside
// OcclusionOptions::occluders, not see-through; transparency, light/transmission.h, is built on
// see_through). Hidden and exposed are regularized
// (closed, no zero-area pieces); exposed ∪ hidden = face and exposed ∩ hidden has zero area,
// exactly.
// Method (docs/pipeline.md, one file per phase under lib/src/light/): facing without Booleans
// (facing.cpp); occluder units — closed solids hide their back faces, closed convex solids cast
// one hull or silhouette (units.cpp); a conservative broad phase on interval-arithmetic boxes, the
// sun's and the point source's paths (broad_phase.cpp); the occluding part of each candidate (the
// part strictly on the source's side of the receiver's plane; for a point source strictly between
// that plane and its parallel through the source) projected exactly onto the receiver's plane
// (casts.cpp); one aggregated join per receiver, one intersection, one difference (booleans.cpp);
// the driver (light_pass.cpp); the oracle (oracle.cpp). Everything here is exact; only the
// timings are not.
#pragma once

#include "sciagraph/core/kernel.h"
#include "sciagraph/core/scene.h"

#include <array>
#include <functional>
#include <vector>

namespace sciagraph {

enum class FaceState {
  Facing,      ///< n·l > 0: faces the source; `hidden` holds the part hidden (possibly empty)
  TurnedAway,  ///< n·l < 0: turned away from the source, wholly hidden (attached shadow)
  EdgeOn,      ///< n·l = 0: the source grazes the face (its plane contains the source or its direction)
  Skipped,   ///< not computed (outside OcclusionOptions::receivers); no pieces, zero areas
};
/// The light pass's words, as written in summary.json: "lit", "attached", "edge-on", "skipped".
const char* to_string(FaceState s);

struct FaceOcclusion {
  FaceState state = FaceState::Facing;
  std::vector<PolygonWithHoles2> exposed;  ///< lit / visible; in the face's chart, ccw outer
  std::vector<PolygonWithHoles2> hidden;   ///< in shadow / hidden; idem
  ExactArea area, exposed_area, hidden_area;  ///< exact; exposed_area + hidden_area == area
  std::vector<int> occluders;  ///< indices into Scene::faces whose occluding part overlaps this
                               ///< face with non-zero area, ascending
};

struct OcclusionStats {
  long long receivers = 0;        ///< faces that face the light
  long long attached = 0;         ///< faces in attached shadow or edge-on (no Boolean)
  long long candidate_pairs = 0;  ///< pairs from the broad phase
  long long exact_pairs = 0;      ///< pairs with an occluding part that overlaps the receiver
  long long no_candidates = 0;    ///< receivers fully lit without any exact work
  long long booleans = 0;         ///< receivers that needed the Boolean step
  long long hull_casts = 0;       ///< convex solids cast as one hull
  double seconds_broad = 0, seconds_exact = 0, seconds_total = 0;
  int jobs = 1;                   ///< processes that did the exact work (1: this one, no fork)
  double seconds_encode = 0;      ///< s, workers summed: exact results into bytes (jobs > 1)
  double seconds_decode = 0;      ///< CPU s, this process: the bytes back into exact results
};

struct OcclusionMap {
  int light = 0;                   ///< index into Scene::lights
  std::vector<FaceOcclusion> faces;   ///< parallel to Scene::faces
  OcclusionStats stats;
};

struct OcclusionOptions {
  /// Processes for the exact per-receiver work: 0 = one per available core, 1 = this process
  /// only. Workers are forked after the broad phase and send their exact results back
  /// losslessly: the map is the same for every value. The pass stays in this process when the
  /// work is small (below jobs_min_pairs), when other threads run (fork copies only the calling
  /// one), and in the -DSCIAGRAPH_THREADS=ON build (TBB threads instead, `parallel`).
  int jobs = 0;
  /// Candidate pairs (summed over the receivers) below which one process does the work: a fork
  /// and the wire cost more than they save there (docs/pipeline.md, "Workers").
  long long jobs_min_pairs = 4000;
  /// Tests: runs in each forked worker process (1 … jobs − 1) at its start (face −1) and before
  /// each of its receivers (a face index), to make a worker fail.
  std::function<void(int worker, int face)> worker_hook;
  bool parallel = true;        ///< -DSCIAGRAPH_THREADS=ON build only: receivers in parallel (TBB)
  bool convex_hulls = true;    ///< closed convex solids cast one hull instead of one shadow per face
  bool occluder_lists = true;  ///< fill FaceOcclusion::occluders
  bool fast_booleans = true;   ///< convex-receiver shortcuts; false: generic Polygon_set_2 only
  /// Decide whether a cast overlaps its receiver in interval arithmetic first (separating axes;
  /// shared scene vertices give exact zeros), the exact test only where that is undecided;
  /// false: the exact test always (the reference the tests compare with). The map is the same.
  bool interval_overlaps = true;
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
  /// If not empty (size = number of faces): faces marked 1 never occlude, exactly — unlike
  /// `occluders`, which may still let a convex solid cast its whole hull: a solid with such a
  /// face is cast face by face and is not closed for the back-face rule (a segment may cross a
  /// see-through front face, then an opaque back face). Transparency (docs/transparency.md): the
  /// eye's pass through glass, the light pass of opaque faces only, the shadow of one pane.
  std::vector<char> see_through;
  /// Point lights: the broad phase maps geometry wholly on one side of the plane through the
  /// light with normal axis[0] centrally onto planes at distance 1, with axes axis[1], axis[2]
  /// (mutually orthogonal, exact). Default z, x, y; the view pass uses the camera's frame.
  std::array<Vector3, 3> point_frame{Vector3(0, 0, 1), Vector3(1, 0, 0), Vector3(0, 1, 0)};
  /// Progress: called with (receivers done, receivers total), from one thread at a time.
  std::function<void(long long, long long)> progress;
};

/// The light pass for light `light_index` of `scene`. \pre the index is valid.
OcclusionMap compute_shadows(const Scene& scene, int light_index, const OcclusionOptions& opt = {});

/// The engine for any source given as a Light: a light that is not in the scene, or the view
/// pass's eye (Camera::source()); map.light = -1.
OcclusionMap compute_occlusion(const Scene& scene, const Light& source, const OcclusionOptions& opt = {});

/// One map per light of the scene, in order.
std::vector<OcclusionMap> compute_all_shadows(const Scene& scene, const OcclusionOptions& opt = {});

/// The exact oracle: is chart point p of face `face` in shadow from the light? (see the contract;
/// independent of compute_shadows: one exact segment/ray–polygon test per other face).
bool oracle_in_shadow(const Scene& scene, int face, const Point2& p, const Light& light);

/// Where a chart point lies in a set of polygons with holes: 1 inside, 0 on a boundary, -1 outside.
int locate(const std::vector<PolygonWithHoles2>& region, const Point2& p);

}  // namespace sciagraph
