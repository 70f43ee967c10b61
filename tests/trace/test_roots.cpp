// Real roots by Sturm sequences (trace/roots.h) against polynomials built from known roots.
//
// Tolerances. A computed root x̂ of p (coefficients c_i) is where Newton stops at the last bit or
// where |p(x̂)| is within Horner's rounding bound γ Σ |c_i| |x̂|^i, γ = (2n + 1) ε (Higham 5.1), so
// to first order |x̂ − r| ≤ γ Σ |c_i| |r|^i / |p'(r)| + 2ε|r| (the forward error of a simple root);
// `simple_bound` is twice that (the factor 2 covers the second-order term). A double root's error
// is the square root of that: |x̂ − r| ≤ sqrt(2γ Σ |c_i||r|^i / |p''(r)/2|) (`double_bound`).
// Where the polynomial is built from dyadic roots with few bits its coefficients are exact (the
// products' denominators are powers of two and the numerators stay below 2^53), so the bound is
// only the root finder's.
#include "sciagraph/trace/roots.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace sciagraph::trace;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// lead · Π (t − r).
Poly from_roots(const std::vector<double>& roots, double lead = 1) {
  Poly p;
  p.c[0] = lead;
  p.degree = 0;
  for (double r : roots) {
    for (int i = p.degree + 1; i >= 1; --i) p.c[i] = p.c[i - 1] - r * p.c[i];
    p.c[0] = -r * p.c[0];
    ++p.degree;
  }
  return p;
}

double abs_sum(const Poly& p, double t) {
  double v = 0;
  for (int i = p.degree; i >= 0; --i) v = v * std::fabs(t) + std::fabs(p.c[i]);
  return v;
}

double simple_bound(const Poly& p, double r) {
  const double gamma = (2 * p.degree + 1) * kEps;
  return 2 * (gamma * abs_sum(p, r) / std::fabs(p.derivative(r)) + 2 * kEps * std::fabs(r));
}

double second_derivative(const Poly& p, double t) {
  double v = 0;
  for (int i = p.degree; i >= 2; --i) v = v * t + i * (i - 1) * p.c[i];
  return v;
}

double double_bound(const Poly& p, double r) {
  const double gamma = (2 * p.degree + 1) * kEps;
  return std::sqrt(2 * gamma * abs_sum(p, r) / std::fabs(second_derivative(p, r) / 2)) + 2 * kEps * std::fabs(r);
}

void check_roots(const Poly& p, std::vector<double> expected, double t0, double t1) {
  std::sort(expected.begin(), expected.end());
  const std::vector<double> got = real_roots(p, t0, t1);
  BOOST_TEST_REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    BOOST_TEST(std::fabs(got[i] - expected[i]) <= simple_bound(p, expected[i]),
               "root " << expected[i] << " found as " << got[i] << ", bound " << simple_bound(p, expected[i]));
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(trace_roots)

// Well separated dyadic roots, degrees 1..8: the derived bound is below 1e-12 relative for each of
// them (asserted: that is why 1e-12 is the right tolerance), and the roots are found within it.
BOOST_AUTO_TEST_CASE(linear_factors_degree_1_to_8) {
  const std::vector<double> all{2.75, -3.5, 0.5, 9, -1.25, 4, 6.5, 1};
  for (int n = 1; n <= 8; ++n) {
    std::vector<double> roots(all.begin(), all.begin() + n);
    const Poly p = from_roots(roots, n % 2 ? 3 : -0.5);
    std::sort(roots.begin(), roots.end());
    const std::vector<double> got = real_roots(p, -10, 10);
    BOOST_TEST_REQUIRE(got.size() == roots.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      BOOST_TEST(simple_bound(p, roots[i]) <= 1e-12 * std::fabs(roots[i]));
      BOOST_TEST(std::fabs(got[i] - roots[i]) <= 1e-12 * std::fabs(roots[i]), "degree " << n << ": " << got[i]);
    }
    double t = 0;
    BOOST_TEST_REQUIRE(smallest_root(p, -10, 10, t));
    BOOST_TEST(std::fabs(t - roots.front()) <= 1e-12 * std::fabs(roots.front()));
    // Only the roots above 0.
    const auto first_positive = std::upper_bound(roots.begin(), roots.end(), 0.0);
    BOOST_TEST(real_roots(p, 0, 10).size() == static_cast<std::size_t>(roots.end() - first_positive));
  }
}

// Random products of degree 1..8 (fixed seed), roots in [−10, 10] at least 0.05 apart.
BOOST_AUTO_TEST_CASE(random_products) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int k = 0; k < 400; ++k) {
    const int n = 1 + k % 8;
    std::vector<double> roots;
    while (static_cast<int>(roots.size()) < n) {
      const double r = u(rng);
      if (std::all_of(roots.begin(), roots.end(), [&](double s) { return std::fabs(s - r) >= 0.05; }))
        roots.push_back(r);
    }
    check_roots(from_roots(roots), roots, -10.5, 10.5);
  }
}

// Clusters: Wilkinson's 1..8 (coefficients up to 40320·…, exact), eight roots 1/4 apart, four roots
// 1/64 apart, each root within its own condition bound (large for the clusters: ~1e-9).
BOOST_AUTO_TEST_CASE(wilkinson_clusters) {
  check_roots(from_roots({1, 2, 3, 4, 5, 6, 7, 8}), {1, 2, 3, 4, 5, 6, 7, 8}, 0, 10);
  std::vector<double> quarter;
  for (int k = 4; k <= 11; ++k) quarter.push_back(k / 4.0);
  check_roots(from_roots(quarter), quarter, 0, 3);
  const std::vector<double> tight{1, 1 + 1 / 64.0, 1 + 2 / 64.0, 1 + 3 / 64.0};
  check_roots(from_roots(tight), tight, 0, 2);
  check_roots(from_roots(tight), tight, -100, 100);
}

// Double and triple roots count once; exact coefficients find them exactly, rounded ones within the
// double root's bound (tangent rays).
BOOST_AUTO_TEST_CASE(multiple_roots) {
  check_roots(from_roots({1, 1, 3}), {1, 3}, 0, 5);
  check_roots(from_roots({2, 2, -1, -1}), {-1, 2}, -5, 5);
  check_roots(from_roots({0.5, 0.5, 0.5, 2}), {0.5, 2}, -5, 5);
  check_roots(from_roots({1.5, 1.5, 1.5, 1.5, -2, -2, 3}), {-2, 1.5, 3}, -5, 5);
  double t = 0;
  BOOST_TEST_REQUIRE(smallest_root(from_roots({1, 1, 3}), 0, 5, t));
  BOOST_TEST(t == 1);
  // 0.1 and 0.7 are not dyadic: the coefficients are rounded, the double root is noise-level.
  for (double r : {0.1, 0.7, 1.3, 3.1}) {
    const Poly p = from_roots({r, r, 0.5 + r});
    const std::vector<double> got = real_roots(p, 0, 5);
    BOOST_TEST_REQUIRE(got.size() == 2u, "double root " << r << ": " << got.size() << " roots");
    BOOST_TEST(std::fabs(got[0] - r) <= double_bound(p, r));
    BOOST_TEST(std::fabs(got[1] - (0.5 + r)) <= simple_bound(p, 0.5 + r));
    BOOST_TEST_REQUIRE(smallest_root(p, 0, 5, t));
    BOOST_TEST(std::fabs(t - r) <= double_bound(p, r));
  }
}

// Two simple roots δ apart: separated by the count down to δ = 1e-4 (of an interval of 4); closer,
// the count merges them (kZeroRel) but the smallest is still the first of the pair, within its
// bound (whose |p'| = δ·2.2 makes it ~1e-10 at δ = 1e-5).
BOOST_AUTO_TEST_CASE(close_pairs) {
  for (double delta : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const Poly p = from_roots({1.1, 1.1 + delta, 3.3});
    if (delta >= 1e-4) BOOST_TEST(real_roots(p, 0, 4).size() == 3u);
    double t = 0;
    BOOST_TEST_REQUIRE(smallest_root(p, 0, 4, t));
    BOOST_TEST(std::fabs(t - 1.1) <= simple_bound(p, 1.1), "δ " << delta << ": " << t);
  }
}

BOOST_AUTO_TEST_CASE(no_real_roots) {
  Poly p;
  p.degree = 2;
  p.c = {1, 0, 1};  // t² + 1
  double t = 0;
  BOOST_TEST(real_roots(p, -100, 100).empty());
  BOOST_TEST(!smallest_root(p, -100, 100, t));
  Poly q;  // (t² + 1)(t² + 2t + 5) = t⁴ + 2t³ + 6t² + 2t + 5
  q.degree = 4;
  q.c = {5, 2, 6, 2, 1};
  BOOST_TEST(real_roots(q, -1e6, 1e6).empty());
  Poly zero;
  zero.degree = 5;
  BOOST_TEST(real_roots(zero, -1, 1).empty());
  Poly constant;
  constant.c[0] = 3;
  BOOST_TEST(real_roots(constant, -1, 1).empty());
  BOOST_TEST(real_roots(from_roots({1, 2}), 3, 2).empty());  // empty interval
}

// (t0, t1]: a root at t0 is excluded, one at t1 included, exactly; with rounded coefficients the
// root at an end is decided by p(end) within its rounding bound (the count just right of the end),
// so (0, r̂] and (r̂, 1] split the roots between them, whichever side of r̂ the exact root of the
// rounded polynomial lies.
BOOST_AUTO_TEST_CASE(roots_at_interval_ends) {
  const Poly p = from_roots({1, 2, 4});
  BOOST_TEST(real_roots(p, 1, 4) == (std::vector<double>{2, 4}));
  BOOST_TEST(real_roots(p, 0, 1) == std::vector<double>{1});
  BOOST_TEST(real_roots(p, 1, 1.5).empty());
  BOOST_TEST(real_roots(p, 4, 10).empty());
  double t = 0;
  BOOST_TEST_REQUIRE(smallest_root(p, 1, 4, t));
  BOOST_TEST(t == 2);
  BOOST_TEST_REQUIRE(smallest_root(p, 2, 4, t));
  BOOST_TEST(t == 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.01, 3.5);
  for (int k = 0; k < 300; ++k) {
    const double r = u(rng);
    const Poly q = from_roots({r, 3.7});
    const std::vector<double> left = real_roots(q, 0, r), right = real_roots(q, r, 4);
    BOOST_TEST_REQUIRE(left.size() == 1u, "(0, " << r << "]");
    BOOST_TEST(left[0] == r);
    BOOST_TEST_REQUIRE(right.size() == 1u, "(" << r << ", 4]");
    BOOST_TEST(std::fabs(right[0] - 3.7) <= simple_bound(q, 3.7));
  }
}

// deflate_zero drops c0 and divides by t exactly; a secondary ray's polynomial whose constant term
// is rounding noise (the origin a rounding away from the surface) has a spurious root near 0 that
// deflation removes.
BOOST_AUTO_TEST_CASE(deflation) {
  Poly p = from_roots({0, 1, 2});
  p.c[0] = -1e-17;
  const Poly q = deflate_zero(p);
  BOOST_TEST(q.degree == 2);
  for (int i = 0; i <= 2; ++i) BOOST_TEST(q.c[i] == p.c[i + 1]);
  BOOST_TEST(real_roots(q, 0, 5) == (std::vector<double>{1, 2}));
  const std::vector<double> spurious = real_roots(p, 0, 5);
  BOOST_TEST_REQUIRE(spurious.size() == 3u);  // without deflation: a root at 1e-17 / p'(0) = 5e-18
  BOOST_TEST(spurious[0] < 1e-15);
  Poly c;  // a constant taken as 0: the zero polynomial
  c.c[0] = 1e-17;
  BOOST_TEST(deflate_zero(c).degree == 0);
  BOOST_TEST(deflate_zero(c).c[0] == 0);
}

// Units of t: roots at 1e6 and 1e-7 (the interval is rescaled by a power of two), infinite ends,
// and a leading coefficient at noise level trimmed (t⁴ of a ray parallel to a cylinder's axis).
BOOST_AUTO_TEST_CASE(scaling_and_trimming) {
  check_roots(from_roots({1e6, 3e6, 3.5e6}), {1e6, 3e6, 3.5e6}, 0, 1e7);
  check_roots(from_roots({1e-7, 3e-7}), {1e-7, 3e-7}, 0, 1e-6);
  check_roots(from_roots({1, 2, 5}), {1, 2, 5}, 0, std::numeric_limits<double>::infinity());
  check_roots(from_roots({-7, 2, 5}), {-7, 2, 5}, -std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity());
  Poly p = from_roots({1, 2});
  p.c[4] = 1e-30;  // its root pair at |t| ~ 1e15 is the noise's, not the ray's
  p.degree = 4;
  BOOST_TEST(real_roots(p, 0, 10) == (std::vector<double>{1, 2}));
  // On (0, ∞) the noise term's own roots (±1e15 for −1e-30 t⁴ + t²) are not reported either: the
  // trimming there is relative to the coefficients themselves.
  p.c[4] = -1e-30;
  BOOST_TEST(real_roots(p, 0, std::numeric_limits<double>::infinity()) == (std::vector<double>{1, 2}));
  p.c[4] = 1e-3;  // a real quartic term: t⁴/1000 + t² − 3t + 2 has its roots moved
  const std::vector<double> moved = real_roots(p, 0, 10);
  BOOST_TEST_REQUIRE(moved.size() == 2u);
  BOOST_TEST(moved[0] != 1);
}

BOOST_AUTO_TEST_CASE(stats) {
  RootStats all, first;
  const Poly p = from_roots({0.3, 1.1, 2.7, 3.3});
  BOOST_TEST(real_roots(p, 0, 4, &all).size() == 4u);
  double t = 0;
  BOOST_TEST(smallest_root(p, 0, 4, t, &first));
  BOOST_TEST(all.sturm_evaluations > 0);
  BOOST_TEST(all.bisections > 0);
  BOOST_TEST(all.newton_steps > 0);
  BOOST_TEST(first.sturm_evaluations < all.sturm_evaluations);  // the others are never isolated
}

BOOST_AUTO_TEST_SUITE_END()
