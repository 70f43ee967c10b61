// light/transmission.h — light through glass: the light pass with transparent faces that let a
// fraction of the light through (docs/transparency.md).
//
// Inputs: a scene, a light, a per-face mask of transparent faces (a face is transparent when its
// material's kp > 0, `transparent_faces`), the pass's options (receivers, jobs, …).
// Output: a TransmissionMap — the light pass of the opaque faces only (`opaque`: its hidden part is
// where the light is blocked, factor 0; attached and edge-on faces are wholly 0), and for every
// receiver the shadow of each transparent face on it (computed by one light pass per transparent
// face, with that face as the only occluder, on the receivers that the opaque pass leaves lit).
// Semantics (the oracle `oracle_transmission`): at a point p of face i off the maps' boundaries,
// the transmission factor is 0 if n_i·l <= 0 or the open segment from p toward the light meets an
// opaque face; else the product of kp over the transparent faces it meets, in ascending face index
// (so a double product computed in that order is the same double everywhere). `transmitted_parts`
// splits a region of a face exactly at every boundary where the factor can change (the opaque
// shadow's and each transparent face's shadow's edges); neighbouring parts may carry equal factors.
// Exact: every polygon and every boundary; double: the factors (products of the input kp doubles)
// and timings.
#pragma once

#include "sciagraph/light/occlusion.h"

#include <utility>
#include <vector>

namespace sciagraph {

struct FaceTransmission {
  std::vector<int> faces;                          ///< transparent faces shadowing it, ascending
  std::vector<std::vector<PolygonWithHoles2>> shadows;  ///< their shadows on it (chart), parallel
};

struct TransmissionStats {
  long long passes = 0;        ///< light passes of one transparent face each
  long long pane_shadows = 0;  ///< (receiver, transparent face) pairs with a shadow of area > 0
  double seconds_opaque = 0, seconds_panes = 0;
};

struct TransmissionMap {
  OcclusionMap opaque;                  ///< the light pass with only opaque faces occluding
  std::vector<FaceTransmission> faces;  ///< parallel to Scene::faces
  TransmissionStats stats;
};

/// Faces whose material (Scene::material_of) has kp > 0, as a mask (1 = transparent).
std::vector<char> transparent_faces(const Scene& scene);

/// The light pass of light `light_index` with `transparent` faces letting light through.
/// opt.receivers (if not empty) restricts the receivers as in compute_shadows; opt.see_through
/// and opt.occluders are combined with the masks made here. Cost: one light pass plus one pass
/// per transparent face (each with one occluder: its broad phase and casts are cheap, but each
/// visits every face once, O(T·F) — docs/transparency.md, "Cost").
TransmissionMap compute_transmission(const Scene& scene, int light_index, const std::vector<char>& transparent,
                                     const OcclusionOptions& opt = {});

/// A part of a face with its transmission factor.
struct TransmittedPart {
  std::vector<PolygonWithHoles2> region;  ///< in the face's chart
  double factor = 1;                      ///< 0 blocked (shadow), 1 lit, kp… through glass
};

/// Region `part` of face `face` split exactly by `map` (see the contract): parts of zero area are
/// dropped. A face the map skipped gets factor 0 (as a Skipped face is unlit).
std::vector<TransmittedPart> transmitted_parts(const Scene& scene, const TransmissionMap& map, int face,
                                               const std::vector<PolygonWithHoles2>& part);

/// The exact oracle of the factor at chart point p of face `face` (see the contract): one exact
/// segment/ray–polygon test per other face, independent of compute_transmission.
double oracle_transmission(const Scene& scene, int face, const Point2& p, const Light& light,
                           const std::vector<char>& transparent);

}  // namespace sciagraph
