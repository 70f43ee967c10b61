// io/exact_frame.cpp — see exact_frame.h.
#include "io/exact_frame.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sciagraph::io::frame {

namespace {

constexpr double kTwo53 = 9007199254740992.0;  // 2^53: integers below it are exact doubles

mpq_class q(double x) { return mpq_class(x); }  // exact (mpq_set_d is exact for finite doubles)

// A double nearest to r (on a tie either; the callers check exactness anyway).
double nearest(const mpq_class& r) {
  const double d = r.get_d();  // truncates toward zero
  double best = d;
  mpq_class err = abs(r - q(d));
  for (double n : {std::nextafter(d, std::numeric_limits<double>::infinity()),
                   std::nextafter(d, -std::numeric_limits<double>::infinity())}) {
    if (!std::isfinite(n)) continue;
    const mpq_class e = abs(r - q(n));
    if (e < err) { err = e; best = n; }
  }
  return best;
}

bool small_integers(const std::vector<V3>& ring) {
  if (ring.size() > (1u << 18)) return false;  // keeps the 128-bit sums below 2^127
  for (const auto& p : ring)
    for (double c : p)
      if (!(std::fabs(c) < kTwo53) || c != std::floor(c)) return false;
  return true;
}

// Whether the three sums of the Newell normal of `ring` vanish, computed in T (each coordinate
// converted by `to`): exact when T holds every partial sum.
template <class T, class To>
bool newell_is_zero(const std::vector<V3>& ring, To to) {
  const std::size_t n = ring.size();
  T s[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const V3& a = ring[i];
    const V3& b = ring[(i + 1) % n];
    for (int k = 0; k < 3; ++k) {
      const int u = (k + 1) % 3, w = (k + 2) % 3;
      s[k] += (T(to(a[u])) - T(to(b[u]))) * (T(to(a[w])) + T(to(b[w])));
    }
  }
  return s[0] == 0 && s[1] == 0 && s[2] == 0;
}

}  // namespace

AxisOrigin choose_origin(const std::vector<double>& values) {
  if (values.empty()) return {};
  const double o = std::floor(*std::min_element(values.begin(), values.end()));
  if (o == 0) return {0, false};
  const mpq_class qo = q(o);
  for (double x : values)
    if (q(x - o) != q(x) - qo) return {0, true};
  return {o, false};
}

bool zero_vector_area(const std::vector<V3>& ring) {
  if (small_integers(ring))
    return newell_is_zero<__int128>(ring, [](double c) { return static_cast<__int128>(static_cast<long long>(c)); });
  return newell_is_zero<mpq_class>(ring, q);
}

int area_sign(const std::vector<V2>& ring) {
  mpq_class s = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const V2& a = ring[i];
    const V2& b = ring[(i + 1) % n];
    s += q(a[0]) * q(b[1]) - q(b[0]) * q(a[1]);
  }
  return sgn(s);
}

bool exact_translation(const V3& scale, const V3& origin, const V3& translate, const V3& offset,
                       V3& t_out) {
  bool exact = true;
  for (int k = 0; k < 3; ++k) {
    const mpq_class t = q(origin[k]) * q(scale[k]) + q(translate[k]) - q(offset[k]);
    t_out[k] = nearest(t);
    exact = exact && q(t_out[k]) == t;
  }
  return exact;
}

V3 nearest_real(const V3& scale, const V3& origin, const V3& translate) {
  V3 r{};
  for (int k = 0; k < 3; ++k) r[k] = nearest(q(origin[k]) * q(scale[k]) + q(translate[k]));
  return r;
}

bool compose_affine(const std::array<double, 9>& A, const V3& u, const V3& scale, const V3& t,
                    std::array<double, 9>& A_out, V3& t_out) {
  bool exact = true;
  for (int r = 0; r < 3; ++r) {
    mpq_class tr = q(u[r]);
    for (int c = 0; c < 3; ++c) {
      const mpq_class a = q(A[3 * r + c]) * q(scale[c]);
      A_out[3 * r + c] = nearest(a);
      exact = exact && q(A_out[3 * r + c]) == a;
      tr += q(A[3 * r + c]) * q(t[c]);
    }
    t_out[r] = nearest(tr);
    exact = exact && q(t_out[r]) == tr;
  }
  return exact;
}

int signed_volume_sign(const std::vector<std::vector<V3>>& rings) {
  if (rings.empty() || rings[0].empty()) return 0;
  const V3& o = rings[0][0];
  mpq_class vol = 0;
  for (const auto& r : rings) {
    std::vector<std::array<mpq_class, 3>> p(r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = q(r[i][k]) - q(o[k]);
    for (std::size_t t = 1; t + 1 < p.size(); ++t) {
      const auto &a = p[0], &b = p[t], &c = p[t + 1];
      vol += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  return sgn(vol);
}

int determinant_sign(const std::array<double, 9>& a) {
  const auto m = [&](int i) { return q(a[i]); };
  const mpq_class d = m(0) * (m(4) * m(8) - m(5) * m(7)) - m(1) * (m(3) * m(8) - m(5) * m(6)) +
                      m(2) * (m(3) * m(7) - m(4) * m(6));
  return sgn(d);
}

std::string exact_decimal(double x) {
  // x = n / 2^k (k >= 0) = n · 5^k / 10^k: the digits of n · 5^k with the point k places left.
  const mpq_class v = q(x);
  const mpz_class den = v.get_den();
  const std::size_t k = mpz_sizeinbase(den.get_mpz_t(), 2) - 1;  // den is a power of two
  mpz_class five;
  mpz_ui_pow_ui(five.get_mpz_t(), 5, static_cast<unsigned long>(k));
  const mpz_class n = abs(v.get_num()) * five;
  std::string digits = n.get_str();
  if (digits.size() <= k) digits.insert(0, k + 1 - digits.size(), '0');
  if (k > 0) digits.insert(digits.size() - k, ".");
  return (v < 0 ? "-" : "") + digits;
}

}  // namespace sciagraph::io::frame
