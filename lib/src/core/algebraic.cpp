// core/algebraic.cpp — presets expanded into polynomial terms, the surfaces' boxes, and their
// tessellations (see core/algebraic.h). Doubles throughout: a tessellation is a drawing of the
// surface (the exact passes see its faces as any mesh's, converted exactly by add_mesh).
#include "sciagraph/core/algebraic.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

namespace sciagraph {

namespace {

// A polynomial in x, y, z: monomial (i, j, k) -> coefficient. Equal monomials merge by
// construction (the map's key); zeros are dropped when it is turned into terms.
using Poly = std::map<std::array<int, 3>, double>;

Poly constant(double c) { return Poly{{{0, 0, 0}, c}}; }

// a·x + b·y + c·z + d.
Poly linear(double a, double b, double c, double d) {
  return Poly{{{1, 0, 0}, a}, {{0, 1, 0}, b}, {{0, 0, 1}, c}, {{0, 0, 0}, d}};
}

Poly add(Poly p, const Poly& q, double s = 1.0) {
  for (const auto& [m, c] : q) p[m] += s * c;
  return p;
}

Poly mul(const Poly& p, const Poly& q) {
  Poly r;
  for (const auto& [a, ca] : p)
    for (const auto& [b, cb] : q) r[{a[0] + b[0], a[1] + b[1], a[2] + b[2]}] += ca * cb;
  return r;
}

std::vector<AlgebraicSurface::Term> terms_of(const Poly& p) {
  std::vector<AlgebraicSurface::Term> t;
  for (const auto& [m, c] : p)
    if (c != 0) t.push_back({m[0], m[1], m[2], c});
  return t;
}

[[noreturn]] void bad(const std::string& what) { throw InputError("", "", what); }

void check_finite(const Vec3d& v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) bad(std::string(what) + ": not a finite number");
}

Vec3d unit(const Vec3d& a, const char* what) {
  check_finite(a, what);
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (!(n > 0) || !std::isfinite(n)) bad(std::string(what) + ": zero axis");
  return {a[0] / n, a[1] / n, a[2] / n};
}

// The coordinates relative to c: (x − cx, y − cy, z − cz).
std::array<Poly, 3> relative(const Vec3d& c) {
  return {linear(1, 0, 0, -c[0]), linear(0, 1, 0, -c[1]), linear(0, 0, 1, -c[2])};
}

// |p − c|² and (p − c)·a.
Poly dist2(const std::array<Poly, 3>& u) { return add(add(mul(u[0], u[0]), mul(u[1], u[1])), mul(u[2], u[2])); }
Poly along(const std::array<Poly, 3>& u, const Vec3d& a) {
  Poly r;
  for (int k = 0; k < 3; ++k) r = add(r, u[k], a[k]);
  return r;
}

using V = Vec3d;
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(const V& a, const V& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Two unit vectors completing unit `a` to a right-handed orthonormal frame (e1, e2, a).
std::pair<V, V> frame_of(const V& a) {
  const V helper = std::fabs(a[0]) < 0.9 ? V{1, 0, 0} : V{0, 1, 0};
  V e1 = cross(helper, a);
  const double n = std::sqrt(dot(e1, e1));
  e1 = {e1[0] / n, e1[1] / n, e1[2] / n};
  return {e1, cross(a, e1)};
}

// The preset's parameters, recovered from its terms: presets carry no parameters of their own
// (AlgebraicSurface keeps only the polynomial), so the natural box and the parametric
// tessellation read them back from the expansion. Each is exact up to rounding for terms made by
// the functions above, and `ok` is false when the terms are not of the preset's form.
struct Quadric {
  bool ok = false;
  V c{0, 0, 0};
  double r = 0;
};

double coef(const std::vector<AlgebraicSurface::Term>& t, int i, int j, int k) {
  double s = 0;
  for (const auto& m : t)
    if (m.i == i && m.j == j && m.k == k) s += m.c;
  return s;
}

// Sphere: x² + y² + z² − 2c·p + |c|² − r².
Quadric sphere_params(const AlgebraicSurface& s) {
  Quadric q;
  const double a = coef(s.terms, 2, 0, 0);
  if (s.degree() != 2 || !(a > 0)) return q;
  q.c = {-coef(s.terms, 1, 0, 0) / (2 * a), -coef(s.terms, 0, 1, 0) / (2 * a), -coef(s.terms, 0, 0, 1) / (2 * a)};
  const double r2 = dot(q.c, q.c) - coef(s.terms, 0, 0, 0) / a;
  if (!(r2 > 0)) return q;
  q.r = std::sqrt(r2);
  q.ok = true;
  return q;
}

// Torus: the quartic part is (|p|²)² whatever the axis; the cubic part is 4|p|²(−c·p), so c is
// read from the x³ etc. coefficients; then Q at c = (R² − r²)² and the quadratic part along and
// across the axis give R and r; the axis is the eigenvector of the quadratic part.
struct TorusParams {
  bool ok = false;
  V c{0, 0, 0}, a{0, 0, 1};
  double R = 0, r = 0;
};

TorusParams torus_params(const AlgebraicSurface& s) {
  TorusParams t;
  if (s.degree() != 4 || coef(s.terms, 4, 0, 0) != 1) return t;
  t.c = {-coef(s.terms, 3, 0, 0) / 4, -coef(s.terms, 0, 3, 0) / 4, -coef(s.terms, 0, 0, 3) / 4};
  // Q(c + τ·e) for unit e: τ⁴ + (2(R² − r²) − 4R²(1 − (e·a)²))τ² + (R² − r²)², so the τ² coefficient
  // along the axis is 2(R² − r²) and across it 2(R² − r²) − 4R². Sample Q along e by finite
  // combinations: g(τ) = Q(c + τe); g2 = (g(τ) + g(−τ) − 2g(0)) / (2τ²) − τ², exact for a quartic.
  auto q_at = [&](const V& p) { return evaluate_surface(s, p); };
  const double g0 = q_at(t.c);
  if (!(g0 > 0)) return t;
  const double d = std::sqrt(g0);  // R² − r²
  auto g2 = [&](const V& e) {
    const double tau = 1.0;
    const V p{t.c[0] + tau * e[0], t.c[1] + tau * e[1], t.c[2] + tau * e[2]};
    const V m{t.c[0] - tau * e[0], t.c[1] - tau * e[1], t.c[2] - tau * e[2]};
    return (q_at(p) + q_at(m) - 2 * g0) / (2 * tau * tau) - tau * tau;
  };
  // The quadratic form of the τ² coefficient: M(e) = 2d − 4R² + 4R²(e·a)², a 3x3 matrix whose
  // diagonal and off-diagonal entries come from axes and diagonals.
  const V ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  const double mxx = g2(ex), myy = g2(ey), mzz = g2(ez);
  const double s2 = std::sqrt(0.5);
  const double mxy = g2({s2, s2, 0}) - (mxx + myy) / 2, mxz = g2({s2, 0, s2}) - (mxx + mzz) / 2,
               myz = g2({0, s2, s2}) - (myy + mzz) / 2;
  // M = (2d − 4R²)·I + 4R²·a aᵀ: its trace is 3(2d − 4R²) + 4R², so 4R² = (3·2d − trace) / 2.
  const double trace = mxx + myy + mzz;
  const double fourR2 = (6 * d - trace) / 2;
  if (!(fourR2 > 0)) return t;
  t.R = std::sqrt(fourR2 / 4);
  const double r2 = t.R * t.R - d;
  if (!(r2 > 0)) return t;
  t.r = std::sqrt(r2);
  // a aᵀ = (M − (2d − 4R²)I) / 4R²: take the largest diagonal's column.
  const double base = 2 * d - fourR2;
  const double A[3][3] = {{(mxx - base) / fourR2, mxy / fourR2, mxz / fourR2},
                          {mxy / fourR2, (myy - base) / fourR2, myz / fourR2},
                          {mxz / fourR2, myz / fourR2, (mzz - base) / fourR2}};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (A[i][i] > A[k][k]) k = i;
  if (!(A[k][k] > 0)) return t;
  const double n = std::sqrt(A[k][k]);
  t.a = {A[0][k] / n, A[1][k] / n, A[2][k] / n};
  const double an = std::sqrt(dot(t.a, t.a));
  t.a = {t.a[0] / an, t.a[1] / an, t.a[2] / an};
  t.ok = true;
  return t;
}

struct SteinerParams {
  bool ok = false;
  V c{0, 0, 0};
  double s = 0;
};

SteinerParams steiner_params(const AlgebraicSurface& sf) {
  // Q = u²v² + v²w² + w²u² − s·uvw with u = x − cx …: the x²y coefficient is −2cy (u²v² gives
  // x²(y² − 2cy·y + …)), x²z gives −2cz, y²x gives −2cx; xyz is −s.
  SteinerParams p;
  if (sf.degree() != 4 || coef(sf.terms, 2, 2, 0) != 1) return p;
  p.c = {-coef(sf.terms, 1, 2, 0) / 2, -coef(sf.terms, 2, 1, 0) / 2, -coef(sf.terms, 2, 0, 1) / 2};
  // xyz: −s from the cubic plus 0 from the quartics (u²v² has no xyz term).
  p.s = -coef(sf.terms, 1, 1, 1);
  p.ok = p.s != 0;
  return p;
}

std::array<double, 6> intersect(const std::array<double, 6>& a, const std::array<double, 6>& b) {
  return {std::max(a[0], b[0]), std::max(a[1], b[1]), std::max(a[2], b[2]),
          std::min(a[3], b[3]), std::min(a[4], b[4]), std::min(a[5], b[5])};
}

// Is p within the surface's Bound (where it is traced)?
bool in_bound(const AlgebraicSurface& s, const V& p) {
  if (s.bound == AlgebraicSurface::Bound::Box) {
    for (int k = 0; k < 3; ++k)
      if (p[k] < s.box_lo[k] || p[k] > s.box_hi[k]) return false;
    return true;
  }
  if (s.bound == AlgebraicSurface::Bound::Sphere) {
    const V d = sub(p, s.centre);
    return dot(d, d) <= s.radius * s.radius;
  }
  return true;
}

// Triangles collected with shared vertices; `keep` drops those whose centroid leaves the bound
// (a bound that cuts a parametric surface, or a bounding sphere around a grid's box).
struct Builder {
  const AlgebraicSurface& s;
  RawMesh mesh;
  explicit Builder(const AlgebraicSurface& sf) : s(sf) {
    mesh.name = sf.name;
    mesh.source = sf.where.empty() ? sf.name : sf.where;
  }
  int vertex(const V& p) {
    mesh.vertices.push_back(p);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  // Triangle a, b, c, turned so that its normal has a positive component along `out`.
  void triangle(int a, int b, int c, const V& out) {
    const V& A = mesh.vertices[static_cast<std::size_t>(a)];
    const V& B = mesh.vertices[static_cast<std::size_t>(b)];
    const V& C = mesh.vertices[static_cast<std::size_t>(c)];
    const V n = cross(sub(B, A), sub(C, A));
    if (a == b || b == c || c == a || !(dot(n, n) > 0)) return;  // zero-area (a crossing at a grid point): nothing to draw
    const V g{(A[0] + B[0] + C[0]) / 3, (A[1] + B[1] + C[1]) / 3, (A[2] + B[2] + C[2]) / 3};
    if (!in_bound(s, g)) return;
    if (dot(n, out) < 0) std::swap(b, c);
    mesh.faces.push_back({a, b, c});
  }
};

RawMesh finish(Builder& b) {
  if (b.mesh.faces.empty()) {
    // No file or element: the caller knows where the surface was declared (io/scene_json.cpp
    // anchors it at "surfaces[k]").
    throw InputError("", "", "the tessellation of surface '" + b.s.name + "' is empty (no zero of Q in its box)");
  }
  // Drop vertices no triangle uses (a bound that cut the surface), renumbering the rest.
  std::vector<int> id(b.mesh.vertices.size(), -1);
  std::vector<Vec3d> kept;
  for (auto& f : b.mesh.faces)
    for (int& v : f) {
      if (id[static_cast<std::size_t>(v)] < 0) {
        id[static_cast<std::size_t>(v)] = static_cast<int>(kept.size());
        kept.push_back(b.mesh.vertices[static_cast<std::size_t>(v)]);
      }
      v = id[static_cast<std::size_t>(v)];
    }
  b.mesh.vertices = std::move(kept);
  return std::move(b.mesh);
}

// A surface of revolution-like grid p(u, v), u around (periodic, nu steps), v along a meridian:
// periodic too (torus), or from pole to pole (sphere: the poles single vertices). `normal(u, v)`
// is the outward normal (orientation only).
template <class P, class N>
RawMesh parametric(const AlgebraicSurface& s, int nu, int nv, bool poles, P point, N normal) {
  Builder b(s);
  const double pi = M_PI;
  std::vector<int> grid;  // (j, i) -> vertex id
  const int rows = poles ? nv - 1 : nv;  // sphere: interior rings only
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * pi * i / nu;
      const double v = poles ? pi * (j + 1) / nv : 2 * pi * j / nv;
      grid.push_back(b.vertex(point(u, v)));
    }
  auto at = [&](int j, int i) { return grid[static_cast<std::size_t>(j * nu + (i % nu))]; };
  auto out = [&](int j0, int i0, int j1, int i1) {
    const double u = 2 * pi * (i0 + i1) / (2.0 * nu);
    const double v = poles ? pi * (j0 + j1 + 2) / (2.0 * nv) : 2 * pi * (j0 + j1) / (2.0 * nv);
    return normal(u, v);
  };
  const int bands = poles ? rows - 1 : rows;
  for (int j = 0; j < bands; ++j) {
    const int jn = (j + 1) % rows;
    for (int i = 0; i < nu; ++i) {
      const V n = out(j, i, j + 1, i + 1);
      b.triangle(at(j, i), at(j, i + 1), at(jn, i + 1), n);
      b.triangle(at(j, i), at(jn, i + 1), at(jn, i), n);
    }
  }
  if (poles) {
    const int top = b.vertex(point(0, 0)), bottom = b.vertex(point(0, pi));
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * pi * (i + 0.5) / nu;
      b.triangle(top, at(0, i), at(0, i + 1), normal(u, 0.5 * pi / nv));
      b.triangle(bottom, at(rows - 1, i), at(rows - 1, i + 1), normal(u, pi - 0.5 * pi / nv));
    }
  }
  return finish(b);
}

// Marching tetrahedra on the grid over `box`: each cube cut into six tetrahedra around its main
// diagonal (the same cut in every cube, so neighbouring cubes' faces match and the surface is
// connected); a vertex per grid edge that Q changes sign on, shared by every tetrahedron around
// that edge, placed by bisection; triangles oriented from the Q < 0 corners toward the Q >= 0 ones
// (the direction of ∇Q, outward).
RawMesh marching_tetrahedra(const AlgebraicSurface& s, const std::array<double, 6>& box, int resolution) {
  Builder b(s);
  double L = 0;
  for (int k = 0; k < 3; ++k) L = std::max(L, box[3 + k] - box[k]);
  if (!(L > 0) || !std::isfinite(L)) return finish(b);
  const double h = L / resolution;
  int n[3];
  double step[3];
  for (int k = 0; k < 3; ++k) {
    const double side = box[3 + k] - box[k];
    n[k] = std::max(1, static_cast<int>(std::ceil(side / h - 1e-9)));
    step[k] = side > 0 ? side / n[k] : 0;
  }
  const long long nx = n[0] + 1, ny = n[1] + 1, nz = n[2] + 1;
  auto index = [&](int i, int j, int k) { return (static_cast<long long>(k) * ny + j) * nx + i; };
  auto point = [&](long long id) {
    const int i = static_cast<int>(id % nx), j = static_cast<int>((id / nx) % ny), k = static_cast<int>(id / (nx * ny));
    return V{box[0] + i * step[0], box[1] + j * step[1], box[2] + k * step[2]};
  };
  std::vector<double> q(static_cast<std::size_t>(nx * ny * nz));
  for (long long id = 0; id < nx * ny * nz; ++id) q[static_cast<std::size_t>(id)] = evaluate_surface(s, point(id));
  auto inside = [&](long long id) { return q[static_cast<std::size_t>(id)] < 0; };

  std::unordered_map<long long, int> edge_vertex;  // key: lo * (grid size) + hi
  std::map<V, int> at_point;
  const long long total = nx * ny * nz;
  auto crossing = [&](long long a, long long c) {
    if (a > c) std::swap(a, c);
    const long long key = a * total + c;
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    // Bisection on the segment: in = the end with Q < 0. 60 halvings reach the doubles' spacing
    // of any box (2⁻⁶⁰ of an edge); stop earlier when the midpoint no longer moves.
    V pin = point(a), pout = point(c);
    if (!inside(a)) std::swap(pin, pout);
    for (int it2 = 0; it2 < 60; ++it2) {
      const V m{(pin[0] + pout[0]) / 2, (pin[1] + pout[1]) / 2, (pin[2] + pout[2]) / 2};
      if (m == pin || m == pout) break;
      const double qm = evaluate_surface(s, m);
      if (qm == 0) {
        pin = pout = m;
        break;
      }
      (qm < 0 ? pin : pout) = m;
    }
    const V v{(pin[0] + pout[0]) / 2, (pin[1] + pout[1]) / 2, (pin[2] + pout[2]) / 2};
    // Where Q is 0 at a grid point, the crossings of its edges all converge to it: one vertex
    // (by position), so that the triangles around it stay connected once the degenerate ones
    // between them are dropped.
    auto [pos, fresh] = at_point.emplace(v, 0);
    if (fresh) pos->second = b.vertex(v);
    edge_vertex.emplace(key, pos->second);
    return pos->second;
  };

  // The six tetrahedra of the cube (corners numbered by bits x, y, z) around the diagonal 0–7.
  static const int tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                 {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        long long corner[8];
        int in_count = 0;
        for (int c = 0; c < 8; ++c) {
          corner[c] = index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          in_count += inside(corner[c]);
        }
        if (in_count == 0 || in_count == 8) continue;
        for (const auto& t : tets) {
          std::vector<long long> in, out;
          for (int c : t) (inside(corner[c]) ? in : out).push_back(corner[c]);
          if (in.empty() || out.empty()) continue;
          // Outward: from the mean of the inside corners to the mean of the outside ones.
          V ci{0, 0, 0}, co{0, 0, 0};
          for (long long c : in) {
            const V p = point(c);
            for (int d = 0; d < 3; ++d) ci[d] += p[d] / in.size();
          }
          for (long long c : out) {
            const V p = point(c);
            for (int d = 0; d < 3; ++d) co[d] += p[d] / out.size();
          }
          const V dir = sub(co, ci);
          if (in.size() == 1 || out.size() == 1) {
            const long long apex = in.size() == 1 ? in[0] : out[0];
            const auto& rest = in.size() == 1 ? out : in;
            b.triangle(crossing(apex, rest[0]), crossing(apex, rest[1]), crossing(apex, rest[2]), dir);
          } else {
            // Two in, two out: the quad in0-out0, in0-out1, in1-out1, in1-out0 (a cycle).
            const int e00 = crossing(in[0], out[0]), e01 = crossing(in[0], out[1]);
            const int e11 = crossing(in[1], out[1]), e10 = crossing(in[1], out[0]);
            b.triangle(e00, e01, e11, dir);
            b.triangle(e00, e11, e10, dir);
          }
        }
      }
  return finish(b);
}

}  // namespace

std::vector<AlgebraicSurface::Term> sphere_terms(const Vec3d& c, double r) {
  check_finite(c, "sphere centre");
  if (!(r > 0) || !std::isfinite(r)) bad("sphere radius must be > 0");
  return terms_of(add(dist2(relative(c)), constant(-r * r)));
}

std::vector<AlgebraicSurface::Term> cylinder_terms(const Vec3d& c, const Vec3d& axis, double r) {
  check_finite(c, "cylinder centre");
  const Vec3d a = unit(axis, "cylinder axis");
  if (!(r > 0) || !std::isfinite(r)) bad("cylinder radius must be > 0");
  const auto u = relative(c);
  const Poly t = along(u, a);
  return terms_of(add(add(dist2(u), mul(t, t), -1), constant(-r * r)));
}

std::vector<AlgebraicSurface::Term> cone_terms(const Vec3d& apex, const Vec3d& axis, double half_angle_deg) {
  check_finite(apex, "cone apex");
  const Vec3d a = unit(axis, "cone axis");
  if (!(half_angle_deg > 0 && half_angle_deg < 90)) bad("cone half-angle must be in (0, 90) degrees");
  const double cs = std::cos(half_angle_deg * M_PI / 180);
  const auto u = relative(apex);
  const Poly t = along(u, a);
  Poly q;
  q = add(q, dist2(u), cs * cs);
  return terms_of(add(q, mul(t, t), -1));
}

std::vector<AlgebraicSurface::Term> torus_terms(const Vec3d& c, const Vec3d& axis, double R, double r) {
  check_finite(c, "torus centre");
  const Vec3d a = unit(axis, "torus axis");
  if (!(r > 0) || !std::isfinite(r)) bad("torus minor radius must be > 0");
  if (!(R > r) || !std::isfinite(R)) bad("torus major radius must be greater than the minor radius (a ring torus)");
  const auto u = relative(c);
  const Poly d2 = dist2(u), t = along(u, a);
  const Poly perp2 = add(d2, mul(t, t), -1);                 // |(p − c)⊥|²
  const Poly s = add(d2, constant(R * R - r * r));           // |p − c|² + R² − r²
  return terms_of(add(mul(s, s), perp2, -4 * R * R));
}

std::vector<AlgebraicSurface::Term> steiner_terms(const Vec3d& c, double s) {
  check_finite(c, "steiner centre");
  if (!(s > 0) || !std::isfinite(s)) bad("steiner scale must be > 0");
  const auto u = relative(c);
  const Poly xx = mul(u[0], u[0]), yy = mul(u[1], u[1]), zz = mul(u[2], u[2]);
  Poly q = add(add(mul(xx, yy), mul(yy, zz)), mul(zz, xx));
  return terms_of(add(q, mul(mul(u[0], u[1]), u[2]), -s));
}

double evaluate_surface(const AlgebraicSurface& s, const Vec3d& p) {
  // Powers once (degree <= 8), then the sum of the terms.
  double px[9], py[9], pz[9];
  px[0] = py[0] = pz[0] = 1;
  for (int k = 1; k < 9; ++k) {
    px[k] = px[k - 1] * p[0];
    py[k] = py[k - 1] * p[1];
    pz[k] = pz[k - 1] * p[2];
  }
  double q = 0;
  for (const auto& t : s.terms) {
    if (t.i > 8 || t.j > 8 || t.k > 8) {
      q += t.c * std::pow(p[0], t.i) * std::pow(p[1], t.j) * std::pow(p[2], t.k);
      continue;
    }
    q += t.c * px[t.i] * py[t.j] * pz[t.k];
  }
  return q;
}

std::array<double, 6> surface_box(const AlgebraicSurface& s, const std::array<double, 6>& fallback) {
  std::optional<std::array<double, 6>> natural;
  if (s.kind == "sphere") {
    const Quadric q = sphere_params(s);
    if (q.ok) natural = std::array<double, 6>{q.c[0] - q.r, q.c[1] - q.r, q.c[2] - q.r,
                                              q.c[0] + q.r, q.c[1] + q.r, q.c[2] + q.r};
  } else if (s.kind == "torus") {
    const TorusParams t = torus_params(s);
    if (t.ok) {
      // The tube of radius r around the circle of radius R in the plane ⊥ a: along axis k the
      // circle reaches R·sqrt(1 − a_k²) from c (the norm of e_k's part in that plane), the tube r
      // more.
      std::array<double, 6> b{};
      for (int k = 0; k < 3; ++k) {
        const double e = t.R * std::sqrt(std::max(0.0, 1 - t.a[k] * t.a[k])) + t.r;
        b[k] = t.c[k] - e;
        b[3 + k] = t.c[k] + e;
      }
      natural = b;
    }
  } else if (s.kind == "steiner") {
    const SteinerParams p = steiner_params(s);
    if (p.ok) {
      // The Roman surface for s is the image of the unit sphere (X, Y, Z) ↦ s·(YZ, ZX, XY)
      // (then x²y² + y²z² + z²x² = s⁴X²Y²Z²(X² + Y² + Z²) = s·xyz), and |YZ| ≤ (Y² + Z²)/2 ≤ 1/2
      // with equality at Y = Z = 1/√2: the box is c ± s/2 on each axis. (Q also vanishes on the
      // three axes through c, lines along which it does not change sign: no surface there.)
      const double e = p.s / 2;
      natural = std::array<double, 6>{p.c[0] - e, p.c[1] - e, p.c[2] - e, p.c[0] + e, p.c[1] + e, p.c[2] + e};
    }
  }
  std::optional<std::array<double, 6>> bound;
  if (s.bound == AlgebraicSurface::Bound::Box) {
    bound = std::array<double, 6>{s.box_lo[0], s.box_lo[1], s.box_lo[2], s.box_hi[0], s.box_hi[1], s.box_hi[2]};
  } else if (s.bound == AlgebraicSurface::Bound::Sphere) {
    const double r = s.radius;
    bound = std::array<double, 6>{s.centre[0] - r, s.centre[1] - r, s.centre[2] - r,
                                  s.centre[0] + r, s.centre[1] + r, s.centre[2] + r};
  }
  if (natural && bound) return intersect(*natural, *bound);
  if (natural) return *natural;
  if (bound) return *bound;
  return fallback;
}

RawMesh tessellate(const AlgebraicSurface& s, const std::array<double, 6>& box, int resolution) {
  resolution = std::max(resolution, 4);
  if (s.kind == "sphere") {
    const Quadric q = sphere_params(s);
    if (q.ok) {
      const V c = q.c;
      const double r = q.r;
      auto dir = [](double u, double v) { return V{std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v)}; };
      return parametric(s, resolution, std::max(2, resolution / 2), /*poles=*/true,
                        [&](double u, double v) {
                          const V d = dir(u, v);
                          return V{c[0] + r * d[0], c[1] + r * d[1], c[2] + r * d[2]};
                        },
                        dir);
    }
  } else if (s.kind == "torus") {
    const TorusParams t = torus_params(s);
    if (t.ok) {
      const std::pair<V, V> fr = frame_of(t.a);
      const V e1 = fr.first, e2 = fr.second;
      auto normal = [&](double u, double v) {
        V n{};
        for (int k = 0; k < 3; ++k)
          n[k] = std::cos(v) * (std::cos(u) * e1[k] + std::sin(u) * e2[k]) + std::sin(v) * t.a[k];
        return n;
      };
      // Segments around the tube in proportion to its radius (at least 8): cells of about the
      // same size in both directions.
      const int nv = std::max(8, static_cast<int>(std::lround(resolution * t.r / t.R)));
      return parametric(s, resolution, nv, /*poles=*/false,
                        [&](double u, double v) {
                          V p{};
                          for (int k = 0; k < 3; ++k)
                            p[k] = t.c[k] + (t.R + t.r * std::cos(v)) * (std::cos(u) * e1[k] + std::sin(u) * e2[k]) +
                                   t.r * std::sin(v) * t.a[k];
                          return p;
                        },
                        normal);
    }
  }
  if (s.kind == "steiner") {
    // Its box touches the surface (the points where |YZ| = 1/2 etc. reach the box's faces): a grid
    // one cell larger keeps those tips instead of cutting them. The surface lies inside its box,
    // so no triangle's centroid leaves it; a smaller Bound still clips (Builder::triangle).
    double L = 0;
    for (int k = 0; k < 3; ++k) L = std::max(L, box[3 + k] - box[k]);
    const double h = L / resolution;
    std::array<double, 6> grown = box;
    for (int k = 0; k < 3; ++k) {
      grown[k] -= h;
      grown[3 + k] += h;
    }
    return marching_tetrahedra(s, grown, resolution + 2);
  }
  return marching_tetrahedra(s, box, resolution);
}

}  // namespace sciagraph
