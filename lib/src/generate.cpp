#include "sciagraph/generate.h"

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

}  // namespace sciagraph
