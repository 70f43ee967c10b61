// core/dyadic.h (private to sciagraph_core) — exact sums of products of doubles in 128-bit
// integers.
//
// Contract: coordinates read from files are doubles, and their lazy numbers are leaves whose
// interval is that one double (known_double). Such values of one axis, scaled by a common power
// of two (common_exponent), are integers below 2^60, so a sum of a few dozen products of their
// sums or differences is exact in __int128 and becomes a rational once (to_rational). Newell's
// normal (scene.cpp) and a ring's twice area (kernel.cpp) use this before GMP rationals: the same
// exact values, without a GMP operation per term (measured in each caller's comment).
#pragma once

#include <gmpxx.h>

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sciagraph::detail {

/// The magnitude bound of the scaled integers: |c| < 2^kIntegerBits.
constexpr int kIntegerBits = 60;

/// True when interval i is one double (the exact value it encloses is that double), into d.
inline bool known_double(const CGAL::Interval_nt<false>& i, double& d) {
  if (!i.is_point() || !std::isfinite(i.inf())) return false;
  d = i.inf();
  return true;
}

/// The exponent `low` with every d[k] = c_k · 2^low, c_k an integer below 2^kIntegerBits in
/// magnitude; false when the doubles' bits spread wider (or one is not finite).
inline bool common_exponent(const std::vector<double>& d, long& low) {
  int lo = INT_MAX, hi = INT_MIN;  // the lowest set bit's exponent, and above the highest bit
  for (double x : d) {
    if (x == 0) continue;
    if (!std::isfinite(x)) return false;
    int ex = 0;
    const double m = std::frexp(x, &ex);  // |m| in [0.5, 1), x = m · 2^ex
    const auto mant = static_cast<unsigned long long>(std::ldexp(std::fabs(m), 53));
    lo = std::min(lo, ex - 53 + __builtin_ctzll(mant));
    hi = std::max(hi, ex);
  }
  if (lo == INT_MAX) lo = hi = 0;  // every value 0
  if (hi - lo > kIntegerBits) return false;
  low = lo;
  return true;
}

/// d / 2^low as an integer (exact for d and low from common_exponent).
inline long long scaled_integer(double d, long low) { return static_cast<long long>(std::ldexp(d, static_cast<int>(-low))); }

/// s · 2^e as a canonical rational.
inline mpq_class to_rational(__int128 s, long e) {
  const bool neg = s < 0;
  const unsigned __int128 u = neg ? -static_cast<unsigned __int128>(s) : static_cast<unsigned __int128>(s);
  mpz_class r(static_cast<unsigned long>(u >> 64));
  r <<= 64;
  r += static_cast<unsigned long>(static_cast<std::uint64_t>(u));
  if (neg) r = -r;
  mpq_class q(r);
  if (e > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  else if (e < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  return q;
}

}  // namespace sciagraph::detail
