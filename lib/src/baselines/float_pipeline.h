// float_pipeline.h (private) — counters of the floating-point polygon pipeline beyond the Method
// interface (baselines.h), for tests and the benchmark. No CGAL here. messages() lists the first
// 8 of each kind, in this order: "exception: face i: …", "garbage: face i: …", "warning: …".
#pragma once

#include "sciagraph/baselines/baselines.h"

namespace sciagraph::baselines {

struct FloatPipelineCounts {
  long long receivers = 0;   ///< faces that faced the light in the last run()
  long long booleans = 0;    ///< receivers that went through Polygon_set_2
  long long exceptions = 0;  ///< receivers whose computation threw (area NaN)
  long long garbage = 0;     ///< receivers with an answer that cannot be right: an invalid
                             ///< polygon with holes, or an area that is NaN, negative or larger
                             ///< than the face (the area is kept as computed)
  long long warnings = 0;    ///< CGAL warnings raised during run() (checks CGAL lets pass)
  long long candidate_pairs = 0;  ///< receiver × occluder pairs from the broad phase
};

/// The counters of a method made by make_float_pipeline. \pre `m` is one.
FloatPipelineCounts float_pipeline_counts(const Method& m);

}  // namespace sciagraph::baselines
