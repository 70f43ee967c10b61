// The scene and the lights rounded once to doubles, and the grid samples of a face (baselines.h).
#include "baselines/sampling.h"

#include "sciagraph/baselines/baselines.h"

namespace sciagraph::baselines {

using detail::cross;
using detail::norm;
using detail::sub;

FloatScene to_float(const Scene& scene) {
  FloatScene fs;
  fs.faces.reserve(scene.faces.size());
  fs.bbox = {INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY};
  for (const Face& f : scene.faces) {
    FloatFace g;
    g.v = to_doubles(f.vertices);
    g.ring = static_cast<int>(g.v.size());
    g.holes = f.has_holes();
    g.ring_ends.push_back(g.ring);
    for (const auto& h : f.holes) {
      for (const Vec3d& p : to_doubles(h)) g.v.push_back(p);
      g.ring_ends.push_back(static_cast<int>(g.v.size()));
    }
    const Vec3d n{to_double(f.normal.x()), to_double(f.normal.y()), to_double(f.normal.z())};
    const double len = norm(n);
    g.n = {n[0] / len, n[1] / len, n[2] / len};
    // The plane through the vertices' mean (the rounded vertices are not exactly coplanar).
    Vec3d c{0, 0, 0};
    for (int k = 0; k < g.ring; ++k) c = detail::add(c, g.v[k]);
    c = detail::scale(c, 1.0 / g.ring);
    g.d = -detail::dot(g.n, c);
    g.area = f.area().value();
    g.axis = f.axis, g.ua = f.ua, g.ub = f.ub;
    if (f.convex || f.triangles.empty())
      for (int k = 1; k + 1 < g.ring; ++k) g.tris.push_back({0, k, k + 1});
    else
      g.tris = f.triangles;
    g.two_sided = scene.meshes[f.mesh_id].material.two_sided;
    g.mesh_id = f.mesh_id;
    g.bbox = {INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY};
    for (const Vec3d& p : g.v)
      for (int k = 0; k < 3; ++k) {
        g.bbox[k] = std::min(g.bbox[k], p[k]);
        g.bbox[k + 3] = std::max(g.bbox[k + 3], p[k]);
      }
    for (int k = 0; k < 3; ++k) {
      fs.bbox[k] = std::min(fs.bbox[k], g.bbox[k]);
      fs.bbox[k + 3] = std::max(fs.bbox[k + 3], g.bbox[k + 3]);
    }
    fs.faces.push_back(std::move(g));
  }
  if (fs.faces.empty()) fs.bbox = {0, 0, 0, 0, 0, 0};
  return fs;
}

FloatLight to_float(const Light& light) {
  FloatLight l;
  l.sun = light.is_sun();
  if (l.sun) {
    const Vec3d d{to_double(light.direction.x()), to_double(light.direction.y()),
                  to_double(light.direction.z())};
    l.dir = detail::normalized(d);
  } else {
    l.pos = {to_double(light.position.x()), to_double(light.position.y()), to_double(light.position.z())};
  }
  return l;
}

std::vector<Vec3d> grid_points(const FloatFace& f, int g) {
  std::vector<Vec3d> out;
  detail::for_grid_points(f, g, g, [&](const Vec3d& p) { out.push_back(p); });
  return out;
}

namespace detail {

Vec3d representative_point(const FloatFace& f) {
  double best = -1;
  Vec3d c = f.v.front();
  for (const auto& t : f.tris) {
    const Vec3d &a = f.v[t[0]], &b = f.v[t[1]], &e = f.v[t[2]];
    const double a2 = norm(cross(sub(b, a), sub(e, a)));
    if (a2 > best) {
      best = a2;
      c = {(a[0] + b[0] + e[0]) / 3, (a[1] + b[1] + e[1]) / 3, (a[2] + b[2] + e[2]) / 3};
    }
  }
  return c;
}

double scene_diagonal(const FloatScene& fs) {
  const Vec3d lo{fs.bbox[0], fs.bbox[1], fs.bbox[2]}, hi{fs.bbox[3], fs.bbox[4], fs.bbox[5]};
  return norm(sub(hi, lo));
}

double origin_epsilon(const FloatScene& fs) {
  double m = scene_diagonal(fs);
  for (double c : fs.bbox) m = std::max(m, std::abs(c));
  return std::ldexp(std::max(m, 1e-300), -20);
}

}  // namespace detail

}  // namespace sciagraph::baselines
