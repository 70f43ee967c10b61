// drawing.cpp — the 2D drawing projections shared by the SVG and raster writers (see drawing.h).
#include "sciagraph/render/drawing.h"

#include "sciagraph/core/error.h"

#include <algorithm>
#include <limits>

namespace sciagraph::drawing {

namespace {
constexpr double kCos45 = 0.70710678118654752440;
}  // namespace

const NamedView& named_view(Projection v) {
  int k = 0;
  for (const NamedView& nv : named_views())
    if (nv.drawing && k++ == static_cast<int>(v)) return nv;
  return named_views().front();  // not reached: one drawn entry per Projection (tests: drawing)
}

Projection parse_projection(const std::string& v) {
  int k = 0;
  std::string names;
  for (const NamedView& nv : named_views()) {
    if (!nv.drawing) continue;
    if (v == nv.name) return static_cast<Projection>(k);
    names += (k++ ? ", " : "") + std::string(nv.name);
  }
  throw InputError("", "view", "unknown view '" + v + "' (" + names + ")");
}

const char* projection_caption(Projection v) { return named_view(v).caption; }

std::array<double, 2> project(Projection v, double x, double y, double z) {
  switch (v) {
    case Projection::Plan: return {x, -y};
    case Projection::Front: return {x, -z};
    case Projection::Back: return {-x, -z};
    case Projection::Left: return {-y, -z};
    case Projection::Right: return {y, -z};
    case Projection::Oblique: return {x + kCos45 * z, -(y + kCos45 * z)};
  }
  return {x, -y};
}

std::array<double, 2> project(Projection v, const Point3& p) {
  return project(v, to_double(p.x()), to_double(p.y()), to_double(p.z()));
}

double depth(Projection v, double x, double y, double z) {
  switch (v) {
    case Projection::Plan: return -z;
    case Projection::Front: return y;
    case Projection::Back: return -y;
    case Projection::Left: return x;
    case Projection::Right: return -x;
    case Projection::Oblique: return kCos45 * x + kCos45 * y - z;
  }
  return -z;
}

int facing_sign(Projection v, const Vector3& n) {
  switch (v) {
    case Projection::Plan: return -CGAL::sign(n.z());
    case Projection::Front: return CGAL::sign(n.y());
    case Projection::Back: return -CGAL::sign(n.y());
    case Projection::Left: return CGAL::sign(n.x());
    case Projection::Right: return -CGAL::sign(n.x());
    case Projection::Oblique: {
      // d = (c, c, -1), c = sqrt(1/2): sign(c s - nz) with s = nx + ny, decided exactly.
      const FT s = n.x() + n.y();
      const FT nz = n.z();
      const int ss = CGAL::sign(s), sz = CGAL::sign(nz);
      if (ss == 0) return -sz;
      if (ss > 0 && sz <= 0) return 1;
      if (ss < 0 && sz >= 0) return -1;
      const int cmp = CGAL::sign(s * s / 2 - nz * nz);  // c²s² vs nz²
      return ss > 0 ? cmp : -cmp;
    }
  }
  return 0;
}

bool is_drawn(Projection v, const Scene& scene, const Face& f) {
  const bool two_sided = scene.meshes.at(f.mesh_id).material.two_sided;
  const int s = facing_sign(v, f.normal);
  return two_sided ? s != 0 : s < 0;  // culled: turned away from the viewer, or edge-on
}

Layout layout(const Scene& scene, Projection proj) {
  struct Projected {
    int index = 0;
    double max_depth = 0;
  };
  const int nf = static_cast<int>(scene.faces.size());
  std::vector<Projected> order;
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, wmin = umin, wmax = -umin;
  for (int i = 0; i < nf; ++i) {
    const Face& f = scene.faces[i];
    if (!is_drawn(proj, scene, f)) continue;
    Projected p;
    p.index = i;
    p.max_depth = -std::numeric_limits<double>::infinity();
    for (const auto& v : f.vertices) {
      const double x = to_double(v.x()), y = to_double(v.y()), z = to_double(v.z());
      const auto q = project(proj, x, y, z);
      umin = std::min(umin, q[0]);
      umax = std::max(umax, q[0]);
      wmin = std::min(wmin, q[1]);
      wmax = std::max(wmax, q[1]);
      p.max_depth = std::max(p.max_depth, depth(proj, x, y, z));
    }
    order.push_back(p);
  }
  std::stable_sort(order.begin(), order.end(), [](const Projected& a, const Projected& b) {
    if (a.max_depth != b.max_depth) return a.max_depth > b.max_depth;  // farthest first
    return a.index < b.index;
  });
  Layout lay;
  if (!order.empty()) lay.umin = umin, lay.umax = umax, lay.wmin = wmin, lay.wmax = wmax;
  lay.order.reserve(order.size());
  for (const auto& p : order) lay.order.push_back(p.index);
  return lay;
}

Fit fit(const Layout& lay, double scale, int width) {
  Fit ft;
  const double ext_u = std::max(lay.umax - lay.umin, 0.0), ext_w = std::max(lay.wmax - lay.wmin, 0.0);
  const double margin = ft.margin;
  width = width > 0 ? width : 1000;
  if (!(scale > 0)) {
    const double avail = std::max(width - 2 * margin, 10.0);
    scale = ext_u > 0 ? avail / ext_u : (ext_w > 0 ? avail / ext_w : 1.0);
    if (ext_w * scale > 4.0 * avail && ext_w > 0) scale = 4.0 * avail / ext_w;  // very tall drawings
  }
  ft.scale = scale;
  ft.umin = lay.umin;
  ft.wmin = lay.wmin;
  ft.draw_w = ext_u * scale;
  ft.draw_h = ext_w * scale;
  return ft;
}

}  // namespace sciagraph::drawing
