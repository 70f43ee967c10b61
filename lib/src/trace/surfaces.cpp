// Rays against algebraic surfaces (trace/surfaces.h).
//
// Normalization before the substitution: the direction is made unit (t = u / |d|) and the origin
// is moved to where the ray enters the surface's bound (o' = o + s·d̂, s the clipped interval's
// start). Both matter for the expansion: Σ c_ijk (x_o + t x_d)^i … cancels terms of size ~|o|^n
// into the polynomial's coefficients, so an origin far from the surface loses digits that an
// origin at the bound's entry keeps, and a unit direction keeps the powers of t comparable (the
// root finder's relative trimming of the leading coefficients then means the same on every ray).
// A secondary ray from the surface is not moved: its root at u = 0 is what deflation removes.
#include "sciagraph/trace/surfaces.h"

#include "sciagraph/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace sciagraph::trace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The bound is widened by this fraction of its size, so that a surface touching its own bound
/// (a sphere in its box, a torus's top circle on the box's face) is not clipped by the rounding of
/// the slab or sphere test.
constexpr double kBoundSlack = 1e-12;

/// Rounding bound of Q(p) = Σ c x^i y^j z^k in doubles, relative to Σ |c| |x|^i |y|^j |z|^k: a
/// product of ≤ kMaxDegree + 1 factors per term and a sum of the terms (≤ 45 of degree ≤ 8), with room.
constexpr double kExpansionGamma = 64 * std::numeric_limits<double>::epsilon();

using Powers = std::array<double, kMaxDegree + 1>;

Powers powers(double x) {
  Powers p{};
  p[0] = 1;
  for (int i = 1; i <= kMaxDegree; ++i) p[static_cast<std::size_t>(i)] = p[static_cast<std::size_t>(i - 1)] * x;
  return p;
}

/// Binomial coefficients C(n, m), n ≤ kMaxDegree.
constexpr std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1> binomials() {
  std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1> b{};
  for (int n = 0; n <= kMaxDegree; ++n) {
    b[static_cast<std::size_t>(n)][0] = 1;
    for (int m = 1; m <= n; ++m)
      b[static_cast<std::size_t>(n)][static_cast<std::size_t>(m)] =
          b[static_cast<std::size_t>(n - 1)][static_cast<std::size_t>(m - 1)] +
          (m < n ? b[static_cast<std::size_t>(n - 1)][static_cast<std::size_t>(m)] : 0);
  }
  return b;
}
constexpr auto kBinom = binomials();

/// (o + t d)^i for i = 0..n, each by the binomial theorem: coefficient of t^m is C(i, m) o^(i−m) d^m.
std::array<Powers, kMaxDegree + 1> binomial_powers(double o, double d, int n) {
  const Powers op = powers(o), dp = powers(d);
  std::array<Powers, kMaxDegree + 1> r;
  for (int i = 0; i <= n; ++i)
    for (int m = 0; m <= i; ++m)
      r[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)] =
          kBinom[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)] * op[static_cast<std::size_t>(i - m)] *
          dp[static_cast<std::size_t>(m)];
  return r;
}

std::size_t at(int i) { return static_cast<std::size_t>(i); }

void check_term(const AlgebraicSurface& s, const AlgebraicSurface::Term& t) {
  const std::string where = s.where.empty() ? s.name : s.where;
  if (t.i < 0 || t.j < 0 || t.k < 0 || t.i + t.j + t.k > kMaxDegree)
    throw InputError("", where,
                     "term x^" + std::to_string(t.i) + " y^" + std::to_string(t.j) + " z^" + std::to_string(t.k) +
                         ": exponents must be ≥ 0 with total degree ≤ " + std::to_string(kMaxDegree));
  if (!std::isfinite(t.c)) throw InputError("", where, "non-finite coefficient");
}

/// [ta, tb] of the ray o + u·dn (unit dn) inside the box; false if it misses.
bool clip_box(const std::array<double, 6>& b, const Vec3& o, const Vec3& dn, double& ta, double& tb) {
  ta = -kInf;
  tb = kInf;
  for (int a = 0; a < 3; ++a) {
    const double lo = b[at(a)], hi = b[at(a + 3)];
    if (dn[a] == 0) {
      if (o[a] < lo || o[a] > hi) return false;
      continue;
    }
    double t1 = (lo - o[a]) / dn[a], t2 = (hi - o[a]) / dn[a];
    if (t1 > t2) std::swap(t1, t2);
    ta = std::max(ta, t1);
    tb = std::min(tb, t2);
  }
  return ta <= tb;
}

/// [ta, tb] of the ray o + u·dn (unit dn) inside the sphere; false if it misses.
bool clip_sphere(const Vec3& c, double r, const Vec3& o, const Vec3& dn, double& ta, double& tb) {
  const Vec3 oc = o - c;
  const double b = oc.dot(dn);
  const Vec3 perp = oc - b * dn;  // the distance of c from the line, without cancellation in b² − |oc|²
  const double h = r * r - perp.squaredNorm();
  if (h < 0) return false;
  const double s = std::sqrt(h);
  ta = -b - s;
  tb = -b + s;
  return true;
}

}  // namespace

Poly ray_polynomial(const AlgebraicSurface& s, const Vec3& o, const Vec3& d) {
  int ni = 0, nj = 0, nk = 0;  // the highest power of each coordinate: only those are expanded
  for (const auto& term : s.terms) {
    check_term(s, term);
    ni = std::max(ni, term.i);
    nj = std::max(nj, term.j);
    nk = std::max(nk, term.k);
  }
  const auto px = binomial_powers(o.x(), d.x(), ni), py = binomial_powers(o.y(), d.y(), nj),
             pz = binomial_powers(o.z(), d.z(), nk);
  Poly p;
  for (const auto& term : s.terms) {
    // (x_o + t x_d)^i (y_o + t y_d)^j: degree i + j; then times (z_o + t z_d)^k.
    std::array<double, kMaxDegree + 1> xy{};
    for (int a = 0; a <= term.i; ++a)
      for (int b = 0; b <= term.j; ++b) xy[at(a + b)] += px[at(term.i)][at(a)] * py[at(term.j)][at(b)];
    for (int a = 0; a <= term.i + term.j; ++a)
      for (int b = 0; b <= term.k; ++b) p.c[at(a + b)] += term.c * xy[at(a)] * pz[at(term.k)][at(b)];
    p.degree = std::max(p.degree, term.i + term.j + term.k);
  }
  return p;
}

double evaluate(const AlgebraicSurface& s, const Vec3& p) {
  const Powers x = powers(p.x()), y = powers(p.y()), z = powers(p.z());
  double v = 0;
  for (const auto& t : s.terms) {
    check_term(s, t);
    v += t.c * x[at(t.i)] * y[at(t.j)] * z[at(t.k)];
  }
  return v;
}

Vec3 gradient(const AlgebraicSurface& s, const Vec3& p) {
  const Powers x = powers(p.x()), y = powers(p.y()), z = powers(p.z());
  Vec3 g(0, 0, 0);
  for (const auto& t : s.terms) {
    check_term(s, t);
    if (t.i > 0) g.x() += t.c * t.i * x[at(t.i - 1)] * y[at(t.j)] * z[at(t.k)];
    if (t.j > 0) g.y() += t.c * t.j * x[at(t.i)] * y[at(t.j - 1)] * z[at(t.k)];
    if (t.k > 0) g.z() += t.c * t.k * x[at(t.i)] * y[at(t.j)] * z[at(t.k - 1)];
  }
  return g;
}

SurfaceSet::SurfaceSet(const std::vector<AlgebraicSurface>& surfaces, const std::array<double, 6>& scene_box)
    : surfaces_(surfaces) {
  for (const auto& s : surfaces_) {
    const std::string where = s.where.empty() ? s.name : s.where;
    for (const auto& t : s.terms) check_term(s, t);
    if (s.degree() < 1) throw InputError("", where, "the polynomial has no term of degree ≥ 1");
    std::array<double, 6> b{};
    Vec3 c;
    double r = 0;
    switch (s.bound) {
      case AlgebraicSurface::Bound::Box:
        for (int a = 0; a < 3; ++a) {
          b[at(a)] = s.box_lo[at(a)];
          b[at(a + 3)] = s.box_hi[at(a)];
        }
        break;
      case AlgebraicSurface::Bound::Sphere:
        if (!(s.radius > 0) || !std::isfinite(s.radius))
          throw InputError("", where, "bounding sphere radius must be finite and > 0");
        for (int a = 0; a < 3; ++a) {
          b[at(a)] = s.centre[at(a)] - s.radius;
          b[at(a + 3)] = s.centre[at(a)] + s.radius;
        }
        break;
      case AlgebraicSurface::Bound::None:
        b = scene_box;
        break;
    }
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(b[at(a)]) || !std::isfinite(b[at(a + 3)]) || b[at(a)] > b[at(a + 3)])
        throw InputError("", where,
                         s.bound == AlgebraicSurface::Bound::None ? "the scene box is empty or not finite"
                                                                  : "the bounding box is empty or not finite");
    const Vec3 lo(b[0], b[1], b[2]), hi(b[3], b[4], b[5]);
    if (s.bound == AlgebraicSurface::Bound::Sphere) {
      c = Vec3(s.centre[0], s.centre[1], s.centre[2]);
      r = s.radius;
    } else {
      c = 0.5 * (lo + hi);
      r = 0.5 * (hi - lo).norm();
    }
    boxes_.push_back(b);
    centres_.push_back(c);
    radii_.push_back(r);
  }
}

namespace {

double evaluate_abs(const AlgebraicSurface& s, const Vec3& p) {
  const Powers x = powers(std::fabs(p.x())), y = powers(std::fabs(p.y())), z = powers(std::fabs(p.z()));
  double v = 0;
  for (const auto& t : s.terms) v += std::fabs(t.c) * x[at(t.i)] * y[at(t.j)] * z[at(t.k)];
  return v;
}

}  // namespace

bool SurfaceSet::intersect(int k, const Vec3& o, const Vec3& d, double tmin, double tmax, bool origin_on_surface,
                           double& t, RootStats* stats) const {
  const double len = d.norm();
  if (!(len > 0) || !std::isfinite(len) || !(tmin < tmax)) return false;
  const Vec3 dn = d / len;
  const AlgebraicSurface& s = surface(k);
  // Clip in u = t·|d| (the unit-direction parameter), the bound widened by kBoundSlack.
  double ua = 0, ub = 0;
  if (s.bound == AlgebraicSurface::Bound::Sphere) {
    const double r = sphere_radius(k);
    if (!clip_sphere(sphere_centre(k), r * (1 + kBoundSlack), o, dn, ua, ub)) return false;
  } else {
    std::array<double, 6> b = box(k);
    for (int a = 0; a < 3; ++a) {
      const double slack = kBoundSlack * (b[at(a + 3)] - b[at(a)] + std::fabs(b[at(a)]) + std::fabs(b[at(a + 3)]));
      b[at(a)] -= slack;
      b[at(a + 3)] += slack;
    }
    if (!clip_box(b, o, dn, ua, ub)) return false;
  }
  const double umin = tmin * len, umax = tmax * len;
  // [ua, ub] ∩ (umin, umax] as a half-open (lo, hi]: a root exactly at the entry ua belongs.
  const double lo = ua > umin ? std::nextafter(ua, -kInf) : umin;
  const double hi = std::min(ub, umax);
  if (!(lo < hi)) return false;
  const double shift = origin_on_surface ? 0.0 : lo;
  const Vec3 start = o + shift * dn;
  Poly p = ray_polynomial(s, start, dn);
  if (origin_on_surface) {
    p = deflate_zero(p);  // p(0) taken as exactly 0: the origin's root dropped
  } else if (lo == umin && std::fabs(p.c[0]) <= kExpansionGamma * evaluate_abs(s, start)) {
    // The caller's tmin is on the surface within the rounding of Q there (the previous hit, a
    // point on the surface): that root is at u = 0 exactly, outside (0, hi − lo].
    p.c[0] = 0;
  }
  double u = 0;
  if (!smallest_root(p, lo - shift, hi - shift, u, stats)) return false;
  t = (shift + u) / len;
  if (t > tmax) t = tmax;  // rounding of the shift and the division
  if (t <= tmin) t = std::nextafter(tmin, kInf);
  return true;
}

Vec3 SurfaceSet::normal(int k, const Vec3& p) const {
  const Vec3 g = gradient(surface(k), p);
  const double n = g.norm();
  if (!(n > 0) || !std::isfinite(n)) return Vec3(0, 0, 1);
  return g / n;
}

}  // namespace sciagraph::trace
