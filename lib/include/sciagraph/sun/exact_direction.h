// exact_direction.h — the scene's direction toward the sun made exact once: each double of
// sun_direction() (solar.h) is a dyadic rational and becomes the kernel's FT without error. The
// vector is the doubles' unit vector, not exactly of length 1; a light needs only its direction.
#pragma once

#include "sciagraph/core/kernel.h"
#include "sciagraph/sun/solar.h"

#include <array>

namespace sciagraph::sun {

/// The exact vector with the doubles' coordinates (no rounding: double → rational is exact).
inline Vector3 exact_direction(const std::array<double, 3>& d) { return Vector3(FT(d[0]), FT(d[1]), FT(d[2])); }

}  // namespace sciagraph::sun
