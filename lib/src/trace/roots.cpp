// Real roots by Sturm sequences (trace/roots.h).
//
// Floating point and Sturm's theorem: the theorem needs exact remainders; in doubles a remainder
// that is zero in exact arithmetic (p has a multiple root: a tangent ray) comes out as rounding
// noise, and a noise remainder of the wrong sign turns a double root into "no root" (the tangent
// ray misses) or into two. So every remainder coefficient is compared with the size of the terms
// that cancelled in it (kZeroRel of them): below that it is taken as 0, and a remainder that is 0
// everywhere ends the sequence at the gcd of p and p', which then counts each multiple root once.
//
// Scaling: t is rescaled by a power of two T so that the interval lies in [−1, 1] (exact: only the
// exponents change), so that "relative to the polynomial's scale" means the size of each term over
// the interval, whatever the units of t. An infinite end is first replaced by the Cauchy bound of
// the roots. The caller (trace/surfaces.cpp) also normalizes the ray: unit direction, origin moved
// to where the ray enters the surface's bound.
#include "sciagraph/trace/roots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sciagraph::trace {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// A leading coefficient whose term is below this fraction of the largest term over the interval
/// is rounding noise of the expansion (e.g. t^4 of a ray parallel to a cylinder's axis): dropped.
constexpr double kTrimRel = 1e-13;
/// A Sturm remainder coefficient below this fraction of the terms that cancelled in it is zero.
/// Noise of a double root's remainder measured at 1e-14..1e-12 (torus tangent rays, Steiner's axes);
/// a genuine remainder this small means roots closer than ~1e-5 of the interval: one grazing hit.
constexpr double kZeroRel = 1e-10;

double horner(const double* c, int n, double t) {
  double v = c[n];
  for (int i = n - 1; i >= 0; --i) v = v * t + c[i];
  return v;
}

/// Bound on the rounding error of horner(c, n, t): γ_{2n} Σ |c_i| |t|^i (Higham, 5.1).
double horner_error(const double* c, int n, double t) {
  const double at = std::fabs(t);
  double v = std::fabs(c[n]);
  for (int i = n - 1; i >= 0; --i) v = v * at + std::fabs(c[i]);
  return (2 * n + 1) * kEps * v;
}

double max_abs(const double* c, int n) {
  double m = 0;
  for (int i = 0; i <= n; ++i) m = std::max(m, std::fabs(c[i]));
  return m;
}

int trimmed_degree(const double* c, int n, double rel) {
  const double m = max_abs(c, n);
  while (n > 0 && std::fabs(c[n]) <= rel * m) --n;
  return n;
}

/// The Sturm sequence of a polynomial (scaled variable u), each member scaled to max |coef| = 1.
struct Sturm {
  std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 2> q{};
  std::array<int, kMaxDegree + 2> deg{};
  int count = 0;  ///< members
  RootStats* stats = nullptr;

  void build(const double* c, int n) {
    count = 0;
    push(c, n);
    std::array<double, kMaxDegree + 1> d{};
    for (int i = 1; i <= n; ++i) d[static_cast<std::size_t>(i - 1)] = i * c[i];
    push(d.data(), n - 1);
    while (deg[static_cast<std::size_t>(count - 1)] > 0) {
      std::array<double, kMaxDegree + 1> r{};
      int rn = 0;
      if (!neg_remainder(q[static_cast<std::size_t>(count - 2)], deg[static_cast<std::size_t>(count - 2)],
                         q[static_cast<std::size_t>(count - 1)], deg[static_cast<std::size_t>(count - 1)], r, rn))
        break;  // remainder 0: the last member is gcd(p, p')
      push(r.data(), rn);
    }
  }

  void push(const double* c, int n) {
    const double m = max_abs(c, n);
    auto& dst = q[static_cast<std::size_t>(count)];
    dst.fill(0);
    for (int i = 0; i <= n; ++i) dst[static_cast<std::size_t>(i)] = m > 0 ? c[i] / m : 0;
    deg[static_cast<std::size_t>(count)] = n;
    ++count;
  }

  /// r = −(a mod b); false when r is zero (relative to the cancelled terms).
  static bool neg_remainder(const std::array<double, kMaxDegree + 1>& a, int an,
                            const std::array<double, kMaxDegree + 1>& b, int bn,
                            std::array<double, kMaxDegree + 1>& r, int& rn) {
    std::array<double, kMaxDegree + 1> w = a, scale{};
    for (int i = 0; i <= an; ++i) scale[static_cast<std::size_t>(i)] = std::fabs(a[static_cast<std::size_t>(i)]);
    for (int k = an - bn; k >= 0; --k) {
      const double f = w[static_cast<std::size_t>(k + bn)] / b[static_cast<std::size_t>(bn)];
      for (int i = 0; i <= bn; ++i) {
        w[static_cast<std::size_t>(k + i)] -= f * b[static_cast<std::size_t>(i)];
        scale[static_cast<std::size_t>(k + i)] += std::fabs(f * b[static_cast<std::size_t>(i)]);
      }
      w[static_cast<std::size_t>(k + bn)] = 0;
    }
    rn = -1;
    for (int i = 0; i < bn; ++i) {
      const std::size_t s = static_cast<std::size_t>(i);
      r[s] = std::fabs(w[s]) <= kZeroRel * scale[s] ? 0.0 : -w[s];
      if (r[s] != 0) rn = i;
    }
    if (rn < 0) return false;
    return true;
  }

  /// Sign changes at u; p itself counts as 0 within its rounding error (a root at an end: the
  /// count is that just right of u, so (u0, u1] includes a root at u1 and excludes one at u0).
  int changes(double u) const {
    if (stats) ++stats->sturm_evaluations;
    int v = 0, last = 0;
    for (int k = 0; k < count; ++k) {
      const double* c = q[static_cast<std::size_t>(k)].data();
      const int n = deg[static_cast<std::size_t>(k)];
      double f = horner(c, n, u);
      if (k == 0 && std::fabs(f) <= horner_error(c, n, u)) f = 0;
      const int s = (f > 0) - (f < 0);
      if (s == 0) continue;
      if (last != 0 && s != last) ++v;
      last = s;
    }
    return v;
  }
};

/// p in the scaled variable u = t / T on (u0, u1].
struct Prepared {
  std::array<double, kMaxDegree + 1> c{};
  int n = 0;
  double T = 1, u0 = 0, u1 = 0;
  bool empty = true;
};

Prepared prepare(const Poly& p, double t0, double t1) {
  Prepared r;
  if (!(t0 < t1) || std::isnan(t0) || std::isnan(t1)) return r;
  int n = std::clamp(p.degree, 0, kMaxDegree);
  for (int i = 0; i <= n; ++i)
    if (!std::isfinite(p.c[static_cast<std::size_t>(i)])) return r;
  if (std::isinf(t0) || std::isinf(t1)) {
    // Cauchy: every root has |t| < 1 + max |c_i / c_n| (the degree trimmed in t's own units).
    n = trimmed_degree(p.c.data(), n, kTrimRel);
    if (n == 0) return r;
    double b = 0;
    for (int i = 0; i < n; ++i) b = std::max(b, std::fabs(p.c[static_cast<std::size_t>(i)] / p.c[static_cast<std::size_t>(n)]));
    b = 2 * (1 + b);
    t0 = std::max(t0, -b);
    t1 = std::min(t1, b);
    if (!(t0 < t1)) return r;
  }
  int e = 0;
  std::frexp(std::max(std::fabs(t0), std::fabs(t1)), &e);  // T = 2^e ≥ max |t|
  const double T = std::ldexp(1.0, e);
  double Ti = 1;  // T^i: products by a power of two are exact (barring over- and underflow)
  for (int i = 0; i <= n; ++i, Ti *= T) r.c[static_cast<std::size_t>(i)] = p.c[static_cast<std::size_t>(i)] * Ti;
  bool finite = true;
  for (int i = 0; i <= n; ++i) finite = finite && std::isfinite(r.c[static_cast<std::size_t>(i)]) &&
                                       (p.c[static_cast<std::size_t>(i)] == 0 || r.c[static_cast<std::size_t>(i)] != 0);
  if (!finite) {  // T^n over- or underflows: stay in t
    e = 0;
    for (int i = 0; i <= n; ++i) r.c[static_cast<std::size_t>(i)] = p.c[static_cast<std::size_t>(i)];
  }
  r.T = e == 0 ? 1.0 : T;
  r.u0 = t0 / r.T;
  r.u1 = t1 / r.T;
  r.n = trimmed_degree(r.c.data(), n, kTrimRel);
  r.empty = r.n == 0;  // a constant (or zero) polynomial: no isolated roots
  return r;
}

/// Root finding on one prepared polynomial.
class Solver {
 public:
  Solver(const Prepared& p, RootStats* stats) : p_(p), stats_(stats) {
    sturm_.stats = stats;
    sturm_.build(p.c.data(), p.n);
  }

  /// Number of distinct roots in (a, b], given the sign changes at a and b.
  int count(double a, double b) const { return sturm_.changes(a) - sturm_.changes(b); }
  int changes(double u) const { return sturm_.changes(u); }

  /// All roots in (a, b] (va, vb: sign changes there), ascending, appended to out.
  void all(double a, int va, double b, int vb, std::vector<double>& out) const {
    const int n = va - vb;
    if (n <= 0) return;
    if (n == 1 || !split_possible(a, b)) {
      out.push_back(single(a, b));
      return;
    }
    const double m = 0.5 * (a + b);
    if (stats_) ++stats_->bisections;
    const int vm = changes(m);
    all(a, va, m, vm, out);
    all(m, vm, b, vb, out);
  }

  /// The smallest root in (a, b]; false if none.
  bool smallest(double a, int va, double b, int vb, double& u) const {
    if (va - vb <= 0) return false;
    while (va - vb > 1 && split_possible(a, b)) {
      const double m = 0.5 * (a + b);
      if (stats_) ++stats_->bisections;
      const int vm = changes(m);
      if (va - vm >= 1) {
        b = m;
        vb = vm;
      } else {
        a = m;
        va = vm;
      }
    }
    u = single(a, b);
    return true;
  }

 private:
  static bool split_possible(double a, double b) {
    const double m = 0.5 * (a + b);
    return m > a && m < b;
  }
  double f(double u) const { return horner(p_.c.data(), p_.n, u); }
  bool is_zero(double u, double fu) const { return std::fabs(fu) <= horner_error(p_.c.data(), p_.n, u); }
  static int sign(double v) { return (v > 0) - (v < 0); }

  /// The one root in (a, b]: Newton with bisection where p changes sign on the bracket; where it
  /// does not (even multiplicity: a tangent), bisection by the Sturm count until p is zero within
  /// its rounding there (√ε-accurate for a double root), then Newton on p' if p' changes sign on
  /// the bracket left (a double root is a simple root of p': full precision again).
  double single(double a, double b) const {
    for (;;) {
      const double fb = f(b);
      const double fa = f(a);
      if (sign(fa) * sign(fb) < 0 && !is_zero(a, fa) && !is_zero(b, fb)) return newton(p_.c.data(), p_.n, a, fa, b);
      if (is_zero(b, fb) || !split_possible(a, b)) return tangent(a, b);
      const double m = 0.5 * (a + b);
      if (stats_) ++stats_->bisections;
      // p changing sign on (a, m]: a root there even if the count merged it with a neighbour
      // closer than it resolves (kZeroRel) — the first of the pair.
      const double fm = f(m);
      if (sign(fa) * sign(fm) < 0 && !is_zero(a, fa) && !is_zero(m, fm)) return newton(p_.c.data(), p_.n, a, fa, m);
      if (count(a, m) >= 1)
        b = m;
      else
        a = m;
    }
  }

  /// b, or the zero of p' near b when p' changes sign there and p is smaller at it. "Near": the
  /// bracket [a, b] widened by the width of the band where a double root's p is rounding noise,
  /// √(2 err / |p''|), since the Sturm count may have stopped on either side of the root in it.
  double tangent(double a, double b) const {
    if (p_.n < 2) return b;
    std::array<double, kMaxDegree + 1> d{}, d2{};
    for (int i = 1; i <= p_.n; ++i) d[static_cast<std::size_t>(i - 1)] = i * p_.c[static_cast<std::size_t>(i)];
    for (int i = 1; i <= p_.n - 1; ++i) d2[static_cast<std::size_t>(i - 1)] = i * d[static_cast<std::size_t>(i)];
    const double curvature = std::fabs(horner(d2.data(), p_.n - 2, b));
    const double band = curvature > 0 ? std::sqrt(2 * horner_error(p_.c.data(), p_.n, b) / curvature) : 0;
    const double lo = std::max(p_.u0, a - band), hi = std::min(p_.u1, b + band);
    const double dlo = horner(d.data(), p_.n - 1, lo), dhi = horner(d.data(), p_.n - 1, hi);
    if (!(sign(dlo) * sign(dhi) < 0)) return b;
    const double c = newton(d.data(), p_.n - 1, lo, dlo, hi);
    if (!(c > p_.u0)) return b;
    // Two simple roots closer than the count resolves (kZeroRel): p changes sign at the
    // extremum between them; the first of the pair is the root in (a, c).
    const double fa = f(a), fc = f(c);
    if (c > a && sign(fa) * sign(fc) < 0 && !is_zero(a, fa) && !is_zero(c, fc)) return newton(p_.c.data(), p_.n, a, fa, c);
    return std::fabs(fc) <= std::fabs(f(b)) ? c : b;
  }

  /// Safeguarded Newton for the polynomial c (degree n) on a bracket [a, b] with sign(c(a)) ≠
  /// sign(c(b)): a step that leaves the bracket or does not halve the previous one is a bisection.
  double newton(const double* c, int n, double a, double fa, double b) const {
    const int sa = sign(fa);
    double x = 0.5 * (a + b), prev_step = b - a;
    for (int it = 0; it < 200; ++it) {
      double fx = c[n], d = 0;  // Horner for the value and the derivative together
      for (int i = n - 1; i >= 0; --i) {
        d = d * x + fx;
        fx = fx * x + c[i];
      }
      if (fx == 0) return x;
      (sign(fx) == sa ? a : b) = x;
      if (!split_possible(a, b)) return x;
      double nx = d != 0 ? x - fx / d : a - 1;
      if (!(nx > a && nx < b) || std::fabs(nx - x) > 0.5 * prev_step) {
        nx = 0.5 * (a + b);
        if (stats_) ++stats_->bisections;
      } else if (stats_) {
        ++stats_->newton_steps;
      }
      const double step = std::fabs(nx - x);
      if (step == 0) return x;
      if (step <= 2 * kEps * std::fabs(nx)) return nx;  // Newton at the last bit
      prev_step = step;
      x = nx;
    }
    return x;
  }

  const Prepared& p_;
  RootStats* stats_;
  Sturm sturm_;
};

}  // namespace

double Poly::operator()(double t) const { return horner(c.data(), std::clamp(degree, 0, kMaxDegree), t); }

double Poly::derivative(double t) const {
  const int n = std::clamp(degree, 0, kMaxDegree);
  if (n == 0) return 0;
  double v = n * c[static_cast<std::size_t>(n)];
  for (int i = n - 1; i >= 1; --i) v = v * t + i * c[static_cast<std::size_t>(i)];
  return v;
}

Poly deflate_zero(const Poly& p) {
  Poly r;
  const int n = std::clamp(p.degree, 0, kMaxDegree);
  r.degree = std::max(0, n - 1);
  for (int i = 1; i <= n; ++i) r.c[static_cast<std::size_t>(i - 1)] = p.c[static_cast<std::size_t>(i)];
  return r;  // degree 0: p = c0 taken as 0 is the zero polynomial
}

std::vector<double> real_roots(const Poly& p, double t0, double t1, RootStats* stats) {
  std::vector<double> out;
  const Prepared q = prepare(p, t0, t1);
  if (q.empty) return out;
  const Solver s(q, stats);
  s.all(q.u0, s.changes(q.u0), q.u1, s.changes(q.u1), out);
  for (double& u : out) u = std::min(t1, std::max(t0, u * q.T));
  return out;
}

bool smallest_root(const Poly& p, double t0, double t1, double& t, RootStats* stats) {
  const Prepared q = prepare(p, t0, t1);
  if (q.empty) return false;
  const Solver s(q, stats);
  double u = 0;
  if (!s.smallest(q.u0, s.changes(q.u0), q.u1, s.changes(q.u1), u)) return false;
  t = std::min(t1, std::max(t0, u * q.T));
  return true;
}

}  // namespace sciagraph::trace
