// check/invariants.h — the exact invariants of an occlusion map, checked: one checker for the
// selftest, the test suites and the fuzzers.
//
// Input: a scene, one OcclusionMap of it, the source it was computed for, a generator for the
// sample points. Checked, exactly (no tolerance): per face, the map's area equals the face's;
// exposed_area + hidden_area == area; each area equals its polygons'; every piece has positive
// area and a counter-clockwise outer boundary; a face that does not face the source has no
// exposed piece; exposed ∪ hidden == face and exposed ∩ hidden has zero area (exact Booleans);
// and at random rational points of the face (sample_face) and of the map's convex pieces
// (sample_piece), off the map's boundaries, exactly one of exposed and hidden holds and agrees
// with the exact oracle (oracle_in_shadow). Faces the map Skipped (outside OcclusionOptions::
// receivers) are not checked. A violated invariant is a bug: reported through
// `on_failure`; an oracle disagreement through `on_disagreement`. Nothing here is approximate.
#pragma once

#include "sciagraph/light/occlusion.h"

#include <functional>
#include <random>
#include <string>

namespace sciagraph {

struct MapCheckOptions {
  int points_per_face = 4;   ///< oracle samples per face (sample_face)
  int points_per_piece = 0;  ///< and per convex piece of the map that is not the whole face
  /// Fail when a tenth (+1) or more of the samples fall on map boundaries (the comparison with
  /// the oracle would then say little).
  bool limit_boundary_samples = true;
};

struct MapCheck {
  long long points = 0, on_boundary = 0;  ///< samples drawn, and those on a map boundary
  long long failures = 0, disagreements = 0;
  std::function<void(const std::string&)> on_failure, on_disagreement;  ///< optional
};

/// Check `map` (see the contract above); messages start with `where` and name the face.
void check_map(const Scene& scene, const OcclusionMap& map, const Light& source,
               const MapCheckOptions& opt, std::mt19937& rng, const std::string& where, MapCheck& out);

/// The same cyclic sequence of vertices (same start not required).
bool same_cycle(const Polygon2& a, const Polygon2& b);

/// One piece, no holes, the face's cycle: the region is the whole face (no Boolean needed).
bool is_whole_face(const std::vector<PolygonWithHoles2>& region, const Polygon2& face);

/// "(x, y)" with the nearest doubles, 17 digits: for messages.
std::string point_string(const Point2& p);

}  // namespace sciagraph
