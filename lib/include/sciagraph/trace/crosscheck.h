// trace/crosscheck.h — the ray tracer against the exact visible-face map, pixel centre by pixel
// centre (issue 13, item 5).
//
// Input: the scene, the camera, the exact map of the view pass (view/visibility.h, computed with
// the same lights) and a trace result with its primary-hit records (TraceResult::face / lit).
// Per pixel: the exact region at the pixel centre and whether a region boundary crosses the pixel
// (render/raster.h region_pixels); the tracer's face and lit flags there. The two must agree —
// same face (or both none), same lit flag for every light — on every pixel no boundary crosses:
// there the exact answer at the centre is unambiguous and a correct tracer (watertight, no acne,
// exact shadow-ray semantics) gives it. On boundary pixels a float ray may land on either side; they
// are counted, not compared. Pixels where the tracer sees a transparent face first (kp > 0: the
// exact map puts those in overlays, straight through) are skipped and counted, and so are pixels
// of algebraic surfaces (the tracer hits the surface, the exact map its tessellation); in a scene
// with algebraic surfaces the lit flags are not compared at all (the surfaces' shadows are curved
// in the tracer, their tessellations' polygonal in the exact map): `shadows_compared` says so.
// Output: the counts and fractions; `boundary_fraction` ≤ `boundary_bound` (from the boundary's
// length, render/raster.h) always.
#pragma once

#include "sciagraph/trace/tracer.h"

namespace sciagraph {
struct VisibleMap;
}

namespace sciagraph::trace {

struct CrossCheck {
  long long pixels = 0;
  long long boundary = 0;        ///< pixels a boundary crosses (not compared)
  long long transparent = 0;     ///< pixels whose primary hit is transparent (not compared)
  long long curved = 0;          ///< pixels of an algebraic surface or its tessellation (idem)
  long long compared = 0;        ///< the others
  long long face_mismatches = 0; ///< compared pixels whose face differs
  long long lit_mismatches = 0;  ///< compared pixels with the same face and a lit flag differing
  long long boundary_disagreements = 0;  ///< boundary pixels where the two differ (allowed)
  double boundary_fraction = 0;  ///< boundary / pixels
  double boundary_bound = 0;     ///< Σ edges (|dx| + 2|dy| + 6) / pixels ≥ boundary_fraction
  bool shadows_compared = true;  ///< false in scenes with algebraic surfaces (see the contract)
  bool agrees() const { return face_mismatches == 0 && lit_mismatches == 0; }
};

/// Compare (see the contract). \pre `res` was traced with record = true and samples ≥ 1 over the
/// same scene, camera and lights as `map`. \throws std::invalid_argument otherwise.
CrossCheck cross_check(const Scene& scene, const Camera& camera, const VisibleMap& map, const TraceResult& res);

}  // namespace sciagraph::trace
