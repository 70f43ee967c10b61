// The ray tracer (trace/tracer.h).
#include "sciagraph/trace/tracer.h"

#include "sciagraph/core/error.h"

#include <cmath>
#include <stdexcept>

namespace sciagraph::trace {

Vec3 reflect(const Vec3& d, const Vec3& n) { return d - 2 * d.dot(n) * n; }

bool refract(const Vec3& d, const Vec3& n, double n1, double n2, Vec3& out) {
  const double eta = n1 / n2;
  const double cos_i = -d.dot(n);
  const double sin2_t = eta * eta * std::max(0.0, 1 - cos_i * cos_i);
  if (sin2_t > 1) return false;
  const double cos_t = std::sqrt(1 - sin2_t);
  out = eta * d + (eta * cos_i - cos_t) * n;
  return true;
}

long long TraceStats::rays() const {
  long long s = 0;
  for (long long r : rays_per_level) s += r;
  return s;
}

TraceResult trace(const Scene&, const Camera&, const TraceOptions&, const shade::Textures*) {
  throw std::logic_error("trace: not yet built");
}

}  // namespace sciagraph::trace
