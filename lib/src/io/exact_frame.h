// io/exact_frame.h — private exact helpers of the CityJSON and GeoJSON readers (GMP rationals,
// no CGAL): local origins for raw double coordinates, exact zero-area tests, and the exact
// local-to-real affine map.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sciagraph::io::frame {

using V3 = std::array<double, 3>;
using V2 = std::array<double, 2>;

/// For one axis of raw double coordinates: floor(min) when every x − floor(min) is exact in
/// doubles (checked with rationals), else 0 and `rounded` set (the shift would round: the raw
/// values are kept). An empty range gives 0.
struct AxisOrigin {
  double origin = 0;
  bool rounded = false;
};
AxisOrigin choose_origin(const std::vector<double>& values);

/// True when the ring's Newell normal is exactly zero (the vector area of the closed loop
/// vanishes: all three axis projections have zero signed area). Integer-valued coordinates below
/// 2^53 go through 128-bit integers, others through rationals.
bool zero_vector_area(const std::vector<V3>& ring);

/// Exact sign (-1, 0, +1) of the signed area of a 2D ring (counter-clockwise positive).
int area_sign(const std::vector<V2>& ring);

/// t = origin · scale + translate − offset per axis, exactly; `t_out` the nearest doubles and
/// the result true when they are t exactly.
bool exact_translation(const V3& scale, const V3& origin, const V3& translate, const V3& offset,
                       V3& t_out);

/// The doubles nearest origin · scale + translate (exact rationals rounded once, per axis).
V3 nearest_real(const V3& scale, const V3& origin, const V3& translate);

/// x -> A (diag(scale) x + t) + u written as x -> A' x + t' (row-major 3x3), every entry computed
/// exactly and rounded once to the nearest double; true when nothing rounds.
bool compose_affine(const std::array<double, 9>& A, const V3& u, const V3& scale, const V3& t,
                    std::array<double, 9>& A_out, V3& t_out);

/// Exact sign (-1, 0, +1) of the signed volume enclosed by the rings (a shell's surfaces: each
/// ring fanned from its first vertex, the triple products summed relative to the first vertex of
/// the first ring; for a closed shell the enclosed volume, outward-oriented positive).
int signed_volume_sign(const std::vector<std::vector<V3>>& rings);

/// Exact sign (-1, 0, +1) of the determinant of a row-major 3x3 matrix of doubles.
int determinant_sign(const std::array<double, 9>& A);

/// The exact decimal expansion of a finite double (a dyadic rational has a finite one), e.g.
/// 0.1 -> "0.1000000000000000055511151231257827021181583404541015625", 85000 -> "85000".
std::string exact_decimal(double x);

}  // namespace sciagraph::io::frame
