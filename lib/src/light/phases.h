// light/phases.h (private) — the phases of the light pass before the exact per-receiver work
// (light_pass.cpp drives them; occlusion.h has the contract):
//   1. facing (facing.cpp): the exact sign of n·l per face; turned-away and edge-on faces are
//      wholly hidden without a Boolean; the rest are the receivers;
//   2. occluder units (units.cpp): which faces can occlude at all (closed and capped solids hide
//      their back faces), and which closed convex solids cast as one hull or silhouette;
//   3. broad phase (broad_phase.cpp): per receiver, the units whose conservative boxes overlap
//      its own (the sun's path: boxes of the parallel projection; the point source's: gnomonic
//      boxes on either side of the source, 3D boxes for what straddles it), in index order or
//      nearest first for early cover.
// Every decision here is exact (signs, orientations) or conservative (interval boxes).
#pragma once

#include "sciagraph/light/occlusion.h"

#include <vector>

namespace sciagraph::detail {

/// Sign of n·l for face f: l = the sun's direction, or (light − a point of f). Exact.
CGAL::Sign facing(const Face& f, const Light& light);

/// Phase 1. Sets every face's area, the state and the whole-face pieces of faces that are not
/// receivers (skipped, turned away, edge-on; counts them in map.stats.attached); `sgn` gets
/// the facing sign of every face. Returns the receivers (faces that face the light, or
/// two-sided faces lit from behind), ascending.
std::vector<int> classify_faces(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                                OcclusionMap& map, std::vector<CGAL::Sign>& sgn);

/// An occluder unit of the broad phase: one face, or a whole closed convex solid (a connected
/// component of a mesh, core/scene.h; cast as a hull or silhouette).
struct Unit {
  int face = -1;   ///< >= 0: a face
  int solid = -1;  ///< >= 0: a convex solid (index in Scene::solids)
};

struct OccluderUnits {
  std::vector<Unit> units;
  std::vector<char> solid_unit;              ///< per solid: cast as one unit (hull / silhouette)
  std::vector<std::vector<int>> silhouette;  ///< per such solid: its silhouette loop, or empty
  /// The points whose boxes bound the unit: the face's vertices or the solid's.
  const std::vector<Point3>& points(const Scene& scene, const Unit& u) const {
    return u.face >= 0 ? scene.faces[u.face].vertices : scene.solids[u.solid].vertices;
  }
};

/// Phase 2. \pre sgn from classify_faces.
OccluderUnits occluder_units(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                             const std::vector<CGAL::Sign>& sgn);

/// Phase 3. Candidate units per face (filled for receivers only), sorted by unit index, or
/// nearest the light first when opt.early_cover. Adds the pairs to stats.candidate_pairs.
std::vector<std::vector<int>> broad_phase(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                                          const std::vector<int>& receivers, const OccluderUnits& units,
                                          OcclusionStats& stats);

}  // namespace sciagraph::detail
