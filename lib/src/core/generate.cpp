#include "sciagraph/core/generate.h"

#include <cmath>
#include <random>

namespace sciagraph {

RawMesh make_box(double x0, double y0, double z0, double x1, double y1, double z1, bool bottom,
                 const std::string& name) {
  RawMesh m;
  m.name = name;
  m.source = name;
  m.vertices = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
  if (bottom) m.faces.push_back({0, 3, 2, 1});
  for (auto f : std::vector<std::vector<int>>{{4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}})
    m.faces.push_back(f);
  m.closed = bottom;
  return m;
}

RawMesh make_quad(double x0, double y0, double x1, double y1, double z, bool down, const std::string& name) {
  RawMesh m;
  m.name = name;
  m.source = name;
  m.vertices = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  m.faces = {down ? std::vector<int>{0, 3, 2, 1} : std::vector<int>{0, 1, 2, 3}};
  return m;
}

RawMesh make_polygons(const std::vector<std::vector<Vec3d>>& faces, const std::string& name) {
  RawMesh m;
  m.name = name;
  m.source = name;
  for (const auto& f : faces) {
    std::vector<int> idx;
    for (const auto& v : f) {
      idx.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back(v);
    }
    m.faces.push_back(idx);
  }
  return m;
}

Scene generate_city(int n, unsigned seed, double extent, bool bottoms) {
  std::mt19937 rng(seed);
  if (extent <= 0) extent = 30.0 * std::sqrt(static_cast<double>(std::max(n, 1)));
  auto grid = [](double v) { return std::round(v * 64.0) / 64.0; };
  std::uniform_real_distribution<double> pos(0, extent), size(4, 20), height(3, 40);
  Scene s;
  add_mesh(s, make_quad(-50, -50, grid(extent + 70), grid(extent + 70), 0, false, "ground"));
  for (int i = 0; i < n; ++i) {
    const double x = grid(pos(rng)), y = grid(pos(rng));
    const double w = grid(size(rng)), d = grid(size(rng)), h = grid(height(rng));
    add_mesh(s, make_box(x, y, 0, x + w, y + d, h, bottoms, "b" + std::to_string(i)));
  }
  return s;
}

std::vector<Point2> sample_face(const Face& f, int count, std::mt19937& rng) {
  std::vector<std::array<int, 3>> tris = f.triangles;
  if (tris.empty())
    for (int k = 1; k + 1 < static_cast<int>(f.polygon.size()); ++k) tris.push_back({0, k, k + 1});
  std::uniform_int_distribution<int> w(1, 1000003), pick(0, static_cast<int>(tris.size()) - 1);
  std::vector<Point2> out;
  for (int c = 0; c < count; ++c) {
    const auto& t = tris[pick(rng)];
    const FT a = w(rng), b = w(rng), d = w(rng);
    const Point2& p = f.polygon[t[0]];
    const Point2& q = f.polygon[t[1]];
    const Point2& r = f.polygon[t[2]];
    const FT s = a + b + d;
    out.emplace_back((a * p.x() + b * q.x() + d * r.x()) / s, (a * p.y() + b * q.y() + d * r.y()) / s);
  }
  return out;
}

std::vector<Point2> sample_piece(const PolygonWithHoles2& piece, int count, std::mt19937& rng) {
  std::vector<Point2> out;
  const Polygon2& P = piece.outer_boundary();
  if (piece.has_holes() || P.size() < 3 || !P.is_convex()) return out;
  // Fan triangles with non-zero area only (Boolean results may keep collinear vertices).
  std::vector<int> fan;
  for (int k = 1; k + 1 < static_cast<int>(P.size()); ++k)
    if (CGAL::orientation(P[0], P[k], P[k + 1]) != CGAL::COLLINEAR) fan.push_back(k);
  if (fan.empty()) return out;
  std::uniform_int_distribution<int> w(1, 1000003), pick(0, static_cast<int>(fan.size()) - 1);
  for (int c = 0; c < count; ++c) {
    const int k = fan[pick(rng)];
    const FT a = w(rng), b = w(rng), d = w(rng), s = a + b + d;
    const Point2 &p = P[0], &q = P[k], &r = P[k + 1];
    out.emplace_back((a * p.x() + b * q.x() + d * r.x()) / s, (a * p.y() + b * q.y() + d * r.y()) / s);
  }
  return out;
}

}  // namespace sciagraph
