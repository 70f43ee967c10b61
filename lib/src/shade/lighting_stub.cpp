// TEMPORARY stub (not committed): replaced by the lighting branch.
#include "sciagraph/shade/lighting.h"
#include <cmath>
namespace sciagraph::shade {
LightSample sample_light(const Light& light, const Vec3& p) {
  LightSample s;
  s.radiance = Rgb(light.color[0], light.color[1], light.color[2]) * light.intensity;
  if (light.is_sun()) {
    s.sun = true;
    s.l = Vec3(CGAL::to_double(light.direction.x()), CGAL::to_double(light.direction.y()), CGAL::to_double(light.direction.z())).normalized();
  } else {
    s.sun = false;
    Vec3 d = Vec3(CGAL::to_double(light.position.x()), CGAL::to_double(light.position.y()), CGAL::to_double(light.position.z())) - p;
    s.distance = d.norm();
    s.l = d / s.distance;
  }
  return s;
}
SurfacePoint surface_from(const Material& m) {
  SurfacePoint s;
  s.color = Rgb(m.color[0], m.color[1], m.color[2]);
  s.kt = m.kt; s.kr = m.kr; s.kz = m.kz; s.m = m.m; s.kp = m.kp;
  s.refractive_index = m.refractive_index; s.roughness = m.roughness;
  s.specular_color = Rgb(m.specular_color[0], m.specular_color[1], m.specular_color[2]);
  s.specular = m.specular; s.k_psi = m.k_psi;
  return s;
}
static double att(const LightSample& l, const LightingSettings& set) {
  if (l.sun) return 1;
  return set.attenuation == Attenuation::Linear ? l.distance + set.d0 : l.distance * l.distance;
}
Rgb ambient_term(const SurfacePoint& s, const LightingSettings& set) { return s.kt * set.ambient * s.color; }
Rgb diffuse_term(const SurfacePoint& s, const LightSample& l, const LightingSettings& set) {
  const double c = s.n.dot(l.l);
  if (!(c > 0)) return Rgb::Zero();
  return s.kr * c / att(l, set) * l.radiance * s.color;
}
Rgb specular_term(const SurfacePoint& s, const LightSample& l, const LightingSettings& set) {
  if (s.kz == 0) return Rgb::Zero();
  const double c = s.n.dot(l.l);
  if (!(c > 0)) return Rgb::Zero();
  const Vec3 r = 2 * c * s.n - l.l;
  const double ca = std::max(0.0, r.dot(s.e));
  return s.kz * std::pow(ca, s.m) / att(l, set) * l.radiance * s.specular_color;
}
Rgb light_term(const SurfacePoint& s, const LightSample& l, const LightingSettings& set) {
  return diffuse_term(s, l, set) + specular_term(s, l, set);
}
}  // namespace sciagraph::shade
