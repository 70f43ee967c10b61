// shade/texture_uv.cpp — where a surface point is in texture space: the affine UV map of a face
// fitted to its vertex UVs, the projection mappings with their Jacobians, and Blinn's bumped
// normal (shade/texture.h, docs/textures.md "Mappings", "Bumps").
//
// fit_face_uv works in an orthonormal frame (e1, e2) of the face's plane, centred on the vertices'
// centroid c: local s_k = (e1·(p_k − c), e2·(p_k − c)); the least-squares affine fit
// uv_k ≈ M s_k + t has t = the mean UV (s is centred) and M = (Σ uv'_k s_kᵀ)(Σ s_k s_kᵀ)⁻¹. A triangle,
// or any polygon whose UVs are an affine image of its plane, is fitted exactly (up to rounding).
// Then A = M [e1 e2]ᵀ (so A·normal = 0), b = t − A c, and the tangents ∂p/∂u, ∂p/∂v are the
// columns of [e1 e2] M⁻¹. M singular (UVs on a line or a point) = no map.
#include "sciagraph/shade/texture.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace sciagraph::shade {

namespace {

Vec3 to_vec(const Point3& p) { return {to_double(p.x()), to_double(p.y()), to_double(p.z())}; }

}  // namespace

FaceUv fit_face_uv(const Face& f) {
  FaceUv r;
  const std::size_t n = f.vertices.size();
  if (n < 3 || f.uv.size() != n) return r;
  Vec3 normal(to_double(f.normal.x()), to_double(f.normal.y()), to_double(f.normal.z()));
  if (!(normal.norm() > 0)) return r;
  normal.normalize();
  // e1 along the longest direction perpendicular to the normal, e2 = n × e1 (counter-clockwise).
  const Vec3 any = std::abs(normal.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = normal.cross(any).normalized(), e2 = normal.cross(e1);
  std::vector<Vec3> p(n);
  Vec3 c = Vec3::Zero();
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = to_vec(f.vertices[k]);
    c += p[k];
    t += Eigen::Vector2d(f.uv[k][0], f.uv[k][1]);
  }
  c /= double(n);
  t /= double(n);
  if (!t.allFinite()) return r;
  Eigen::Matrix2d SS = Eigen::Matrix2d::Zero(), US = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d s(e1.dot(p[k] - c), e2.dot(p[k] - c));
    const Eigen::Vector2d w = Eigen::Vector2d(f.uv[k][0], f.uv[k][1]) - t;
    SS += s * s.transpose();
    US += w * s.transpose();
  }
  const Eigen::Matrix2d M = US * SS.inverse();
  // Degenerate: the UVs do not span the plane (singular M, relative to its size).
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(M);
  const auto sv = svd.singularValues();
  if (!M.allFinite() || !(sv(1) > 1e-9 * sv(0))) return r;
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = e1;
  E.col(1) = e2;
  r.A = M * E.transpose();
  r.b = t - r.A * c;
  const Eigen::Matrix<double, 3, 2> T = E * M.inverse();
  r.dpdu = T.col(0);
  r.dpdv = T.col(1);
  r.valid = true;
  return r;
}

Mapping parse_mapping(const std::string& name, const std::string& where) {
  static const char* const names[] = {"uv", "planar", "box", "cylindrical", "spherical", "solid"};
  for (int k = 0; k < 6; ++k)
    if (name == names[k]) return static_cast<Mapping>(k);
  throw InputError("", where, "unknown texture mapping '" + name +
                                  "' (expected uv, planar, box, cylindrical, spherical or solid)");
}

Vec3 solid_coordinates(const TextureSpec& spec, const Vec3& p) {
  const Vec3 o(spec.axis_origin[0], spec.axis_origin[1], spec.axis_origin[2]);
  return spec.scale[0] * (p - o) + Vec3(spec.offset[0], spec.offset[1], 0);
}

namespace {

// The dominant axis of the face's normal (its chart's dropped axis), else of the query's normal.
int dominant_axis(const TextureQuery& q) {
  if (q.face) return q.face->axis;
  int a = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(q.n[k]) > std::abs(q.n[a])) a = k;
  return a;
}

}  // namespace

MappedUv map_uv(Mapping mapping, const TextureSpec& spec, const TextureQuery& q) {
  MappedUv r;
  if (mapping == Mapping::Uv && !(q.uv && q.uv->valid)) mapping = Mapping::Box;
  const Vec3 d = q.p - Vec3(spec.axis_origin[0], spec.axis_origin[1], spec.axis_origin[2]);
  constexpr double two_pi = 2 * M_PI;
  switch (mapping) {
    case Mapping::Uv:
      r.uv = q.uv->at(q.p);
      r.J = q.uv->A;
      break;
    case Mapping::Planar:
      r.uv = {q.p.x(), q.p.y()};
      r.J(0, 0) = r.J(1, 1) = 1;
      break;
    case Mapping::Box: {
      const int axis = dominant_axis(q);
      const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
      r.uv = {q.p[a], q.p[b]};
      r.J(0, a) = r.J(1, b) = 1;
      break;
    }
    case Mapping::Cylindrical:
    case Mapping::Spherical: {
      double phi = std::atan2(d.y(), d.x());
      if (phi < 0) phi += two_pi;
      const double rho2 = d.x() * d.x() + d.y() * d.y();
      r.uv.x() = phi / two_pi;
      if (rho2 > 0) r.J.row(0) << -d.y() / (two_pi * rho2), d.x() / (two_pi * rho2), 0;
      if (mapping == Mapping::Cylindrical) {
        r.uv.y() = d.z();
        r.J(1, 2) = 1;
      } else {
        const double len2 = rho2 + d.z() * d.z(), len = std::sqrt(len2), rho = std::sqrt(rho2);
        r.uv.y() = len > 0 ? 0.5 + std::asin(std::clamp(d.z() / len, -1.0, 1.0)) / M_PI : 0.5;
        // ∂ asin(d_z/|d|)/∂p = (e_z |d|² − d_z d)/(|d|² ρ)
        if (rho > 0) r.J.row(1) = (Vec3(0, 0, len2) - d.z() * d).transpose() / (M_PI * len2 * rho);
      }
      break;
    }
    case Mapping::Solid: {
      const Vec3 s = solid_coordinates(spec, q.p);
      r.uv = {s.x(), s.y()};
      r.J(0, 0) = r.J(1, 1) = spec.scale[0];
      return r;
    }
  }
  r.uv = {spec.scale[0] * r.uv.x() + spec.offset[0], spec.scale[1] * r.uv.y() + spec.offset[1]};
  r.J.row(0) *= spec.scale[0];
  r.J.row(1) *= spec.scale[1];
  return r;
}

Vec3 bump_normal(const Vec3& n, const Eigen::Matrix<double, 2, 3>& J, double Hu, double Hv) {
  if (Hu == 0 && Hv == 0) return n;
  Vec3 g = J.transpose() * Eigen::Vector2d(Hu, Hv);
  g -= n.dot(g) * n;  // the gradient within the tangent plane
  const Vec3 b = n - g;
  const double len = b.norm();
  return len > 0 && std::isfinite(len) ? Vec3(b / len) : n;
}

}  // namespace sciagraph::shade
