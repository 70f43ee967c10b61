// trace/roots.h — real roots of a polynomial in t (the lecture: "the task reduces to finding the
// zeros of a polynomial"), for ray–algebraic-surface intersections (trace/surfaces.h).
//
// Input: a polynomial p(t) = c[0] + c[1]·t + … + c[n]·t^n in doubles, n ≤ 8 (after the ray is
// substituted into Q), and an interval (t0, t1]. Output: its distinct real roots there, ascending,
// or only the smallest. Method: the Sturm sequence of p (p, p', then negated remainders; the
// leading zero coefficients trimmed relative to the polynomial's scale) counts the roots in any
// interval by the sign changes at its ends; bisection isolates each root in an interval holding
// exactly one, then Newton's method polishes it (falling back to bisection whenever a Newton step
// leaves the bracket), to full double precision. Multiple roots (tangent rays) count once. The
// root at t = 0 of a secondary ray that starts on the surface is removed before (`deflate_zero`:
// the constant term set to 0 and p divided by t), never by an epsilon on t. Units: t is rescaled
// by a power of two (exact) so that the interval lies in [−1, 1]; "relative to the scale" means
// the size of each term over the interval. An infinite end is replaced by the Cauchy bound. At an
// end, p counts as 0 within Horner's rounding bound: a root there belongs to (t0, t1] at t1 only.
#pragma once

#include <array>
#include <vector>

namespace sciagraph::trace {

constexpr int kMaxDegree = 8;

/// p(t) = c[0] + c[1] t + … + c[degree] t^degree.
struct Poly {
  std::array<double, kMaxDegree + 1> c{};
  int degree = 0;
  double operator()(double t) const;   ///< Horner
  double derivative(double t) const;
};

/// Drop the root t = 0 of p (p(0) taken as exactly 0): p ← p / t, degree − 1.
Poly deflate_zero(const Poly& p);

/// Counters of one root search (for tests and the tracer's summary).
struct RootStats {
  int sturm_evaluations = 0, bisections = 0, newton_steps = 0;
};

/// Distinct real roots of p in (t0, t1], ascending (empty for a zero or constant polynomial).
std::vector<double> real_roots(const Poly& p, double t0, double t1, RootStats* stats = nullptr);
/// The smallest real root of p in (t0, t1]; false when there is none.
bool smallest_root(const Poly& p, double t0, double t1, double& t, RootStats* stats = nullptr);

}  // namespace sciagraph::trace
