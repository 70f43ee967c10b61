// Test support for the study suites: a step built by hand with an exact direction.
#pragma once

#include "sciagraph/study/series.h"

namespace sciagraph::test {

/// A lit step toward `dir` (exact, not unit) lasting `seconds`.
inline study::Step lit_step(int index, const Vector3& dir, long long seconds) {
  study::Step s;
  s.index = index;
  s.seconds = seconds;
  s.exact = dir;
  s.direction = {to_double(dir.x()), to_double(dir.y()), to_double(dir.z())};
  return s;
}

}  // namespace sciagraph::test
