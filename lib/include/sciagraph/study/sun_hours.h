// study/sun_hours.h — the exact sun-hours map: per receiver face, the regions of constant sun
// hours over a study's steps, as exact polygons in the face's chart (no grid).
//
// Input: per face, the exact lit part of each step (FaceOcclusion::exposed from the light pass)
// and the step's duration in whole seconds; or partial maps (a shard's regions with their
// seconds) to be summed. Output: per face, regions with pairwise disjoint interiors whose union
// is the face, exactly; each carries the seconds of sun it gets (an exact integer; hours =
// seconds / 3600, a rational), its exact area; per face the minimum, maximum and area-weighted
// mean (an exact rational). Method (docs/sunstudy.md): a step that lights the whole face, or
// none of it, adds a constant; the others' lit polygons are overlaid in one CGAL arrangement of
// their boundary segments, each edge carrying how many seconds are gained when crossing it
// leftward (summed where boundaries of several steps overlap); one walk over the arrangement's
// faces from the unbounded face gives each face its seconds; edges with equal seconds on both
// sides are removed, so the remaining faces are the maximal regions of constant sun hours.
// Everything is exact (the walk checks itself: every face reached twice gets the same value).
// The arrangement lives in sun_hours.cpp only (CGAL headers stay out of this header).
#pragma once

#include "sciagraph/core/kernel.h"
#include "sciagraph/core/scene.h"

#include <string>
#include <vector>

namespace sciagraph::study {

/// A region of a face's chart that gets `seconds` of sun.
struct HoursRegion {
  PolygonWithHoles2 polygon;  ///< counter-clockwise outer boundary, clockwise holes
  long long seconds = 0;
  ExactArea area;             ///< exact 3D area
};

/// The sun-hours map of one face.
struct FaceSunHours {
  bool computed = false;          ///< false: not a receiver of the study
  bool has_regions = false;       ///< the overlay was made (false: totals only, see FaceHoursBuilder)
  std::vector<HoursRegion> regions;  ///< ascending seconds; disjoint interiors, union = the face
  ExactArea area;                 ///< the face's
  /// With regions: the least and most sun of any region. Totals only: bounds, the seconds of
  /// the steps lighting the whole face and those plus the steps lighting part of it.
  long long min_seconds = 0, max_seconds = 0;
  FT mean_seconds = 0;            ///< Σ area(lit)·seconds / area(face) over the steps, exact
  int partial_steps = 0;          ///< steps that lit part of the face (the overlay's inputs)
  long long constant_seconds = 0; ///< seconds of the steps that lit the whole face
};

/// Collects one face's steps, then overlays them.
class FaceHoursBuilder {
 public:
  FaceHoursBuilder() = default;
  /// A step (or a shard's region) lighting `lit` (chart polygons inside the face, of planar
  /// area `lit_planar`) for `seconds`. An empty `lit` adds nothing; `whole` says it is the whole
  /// face (then `lit` is not used). `keep`: keep the polygons for the overlay (false: totals only).
  void add(const std::vector<PolygonWithHoles2>& lit, const FT& lit_planar, long long seconds, bool whole,
           bool keep = true);
  /// Adds a partial map's totals (a shard's face without regions).
  void add_totals(const FaceSunHours& part);
  /// The map of `face` from what was added (see the contract); the overlay only if `regions`
  /// (and then every add() must have kept its polygons).
  FaceSunHours finish(const Face& face, bool regions = true) const;
  int partial_count() const { return partial_count_; }

 private:
  long long constant_ = 0, partial_seconds_ = 0;
  int partial_count_ = 0;
  std::vector<FT> lit_area_seconds_;  ///< planar lit area × seconds of each partial step
  std::vector<std::pair<std::vector<PolygonWithHoles2>, long long>> partial_;
};

/// Fills map.area, each region's area, min_seconds, max_seconds and mean_seconds from the
/// regions of `face` (sorting them by seconds). \pre map.regions is not empty.
void summarize_regions(FaceSunHours& map, const Face& face);

/// The seconds of sun at chart point `p` of a face's map: the region containing it; on a boundary
/// between regions `lo` < `hi` (the regions meeting there), else lo == hi. \returns false when
/// p is outside the face.
bool seconds_at(const FaceSunHours& map, const Point2& p, long long& lo, long long& hi);

/// "7/2" style exact hours of whole seconds ("3" when whole), and the double.
std::string hours_string(long long seconds);
std::string hours_string(const FT& seconds);

}  // namespace sciagraph::study
