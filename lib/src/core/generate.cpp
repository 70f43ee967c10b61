#include "sciagraph/core/generate.h"

#include <cmath>
#include <map>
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

namespace {

using Loop = std::vector<Vec3d>;

// A building part as polygons (counter-clockwise seen from outside), without a bottom.
struct Part {
  std::vector<Loop> faces;
};

// A box part on the footprint [x0,x1]×[y0,y1] up to height h: flat roof, then the walls south,
// east, north, west.
Part box_part(double x0, double y0, double x1, double y1, double h) {
  Part p;
  p.faces.push_back({{x0, y0, h}, {x1, y0, h}, {x1, y1, h}, {x0, y1, h}});  // flat roof
  p.faces.push_back({{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}});  // south (-y)
  p.faces.push_back({{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}});  // east (+x)
  p.faces.push_back({{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}});  // north (+y)
  p.faces.push_back({{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}});  // west (-x)
  return p;
}

// A gabled house: ridge along x at y = (y0+y1)/2, height h + r; gable walls east and west.
Part gabled_part(double x0, double y0, double x1, double y1, double h, double r) {
  const double ym = (y0 + y1) / 2, t = h + r;
  Part p;
  p.faces.push_back({{x0, y0, h}, {x1, y0, h}, {x1, ym, t}, {x0, ym, t}});  // south roof
  p.faces.push_back({{x1, y1, h}, {x0, y1, h}, {x0, ym, t}, {x1, ym, t}});  // north roof
  p.faces.push_back({{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}});
  p.faces.push_back({{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, ym, t}, {x1, y0, h}});
  p.faces.push_back({{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}});
  p.faces.push_back({{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, ym, t}, {x0, y1, h}});
  return p;
}

// A hipped house: ridge along x from x0 + i to x1 − i at height h + r.
Part hipped_part(double x0, double y0, double x1, double y1, double h, double r, double i) {
  const double ym = (y0 + y1) / 2, t = h + r;
  Part p = box_part(x0, y0, x1, y1, h);
  p.faces.erase(p.faces.begin());  // no flat roof
  p.faces.push_back({{x0, y0, h}, {x1, y0, h}, {x1 - i, ym, t}, {x0 + i, ym, t}});  // south
  p.faces.push_back({{x1, y1, h}, {x0, y1, h}, {x0 + i, ym, t}, {x1 - i, ym, t}});  // north
  p.faces.push_back({{x1, y0, h}, {x1, y1, h}, {x1 - i, ym, t}});                  // east
  p.faces.push_back({{x0, y1, h}, {x0, y0, h}, {x0 + i, ym, t}});                  // west
  return p;
}

// The parts of one building site at plot origin (ox, oy).
std::vector<Part> site_parts(int kind, double ox, double oy, std::mt19937& rng) {
  auto grid = [](double v) { return std::round(v * 64.0) / 64.0; };
  std::uniform_real_distribution<double> u(0, 1);
  auto in = [&](double a, double b) { return grid(a + (b - a) * u(rng)); };
  std::vector<Part> parts;
  switch (kind) {
    case 0: {  // row houses sharing walls, stepped eaves
      const int n = 2 + static_cast<int>(u(rng) * 4);
      const double w = in(5, 7), d = in(8, 11), y0 = oy + in(2, 6);
      for (int k = 0; k < n; ++k)
        parts.push_back(gabled_part(ox + 2 + k * w, y0, ox + 2 + (k + 1) * w, y0 + d, in(5, 9), in(2, 4)));
      break;
    }
    case 1: {  // L: two overlapping boxes
      const double x0 = ox + in(2, 6), y0 = oy + in(2, 6), a = in(14, 24), b = in(6, 9), c = in(14, 24);
      parts.push_back(box_part(x0, y0, x0 + a, y0 + b, in(6, 20)));
      parts.push_back(box_part(x0, y0, x0 + b, y0 + c, in(6, 20)));
      break;
    }
    case 2: {  // courtyard: four boxes touching along wall segments
      const double x0 = ox + in(2, 5), y0 = oy + in(2, 5), s = in(22, 30), t = in(5, 7);
      parts.push_back(box_part(x0, y0, x0 + s, y0 + t, in(8, 16)));
      parts.push_back(box_part(x0, y0 + s - t, x0 + s, y0 + s, in(8, 16)));
      parts.push_back(box_part(x0, y0 + t, x0 + t, y0 + s - t, in(8, 16)));
      parts.push_back(box_part(x0 + s - t, y0 + t, x0 + s, y0 + s - t, in(8, 16)));
      break;
    }
    case 3: {  // hipped house
      const double x0 = ox + in(4, 10), y0 = oy + in(4, 10), w = in(10, 18), d = in(8, 12);
      parts.push_back(hipped_part(x0, y0, x0 + w, y0 + d, in(4, 8), in(2, 5), grid(std::min(d, w - 2) / 2)));
      break;
    }
    default: {  // gabled house and a lean-to against its south wall (coplanar touching walls)
      const double x0 = ox + in(4, 10), y0 = oy + in(10, 14), w = in(10, 16), d = in(8, 11), h = in(5, 8);
      parts.push_back(gabled_part(x0, y0, x0 + w, y0 + d, h, in(2, 4)));
      parts.push_back(box_part(x0 + 2, y0 - in(3, 5), x0 + w - 2, y0, grid(h / 2)));
      break;
    }
  }
  return parts;
}

void append_part(RawMesh& m, const Part& p, bool triangulate) {
  for (const Loop& f : p.faces) {
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), f.begin(), f.end());
    const int n = static_cast<int>(f.size());
    if (!triangulate) {
      std::vector<int> idx;
      for (int k = 0; k < n; ++k) idx.push_back(base + k);
      m.faces.push_back(idx);
    } else {
      for (int k = 1; k + 1 < n; ++k) m.faces.push_back({base, base + k, base + k + 1});
    }
  }
}

// Merge equal vertices of a mesh (exact double equality), so that parts are closed meshes.
void weld(RawMesh& m) {
  std::map<Vec3d, int> index;
  std::vector<Vec3d> verts;
  std::vector<int> remap(m.vertices.size());
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    auto it = index.emplace(m.vertices[v], static_cast<int>(verts.size())).first;
    if (it->second == static_cast<int>(verts.size())) verts.push_back(m.vertices[v]);
    remap[v] = it->second;
  }
  for (auto& f : m.faces)
    for (auto& v : f) v = remap[v];
  m.vertices = std::move(verts);
}

}  // namespace

Scene generate_realistic_city(const RealisticCityOptions& opt) {
  std::mt19937 rng(opt.seed);
  const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max(opt.buildings, 1))))));
  const double plot = 40;
  Scene s;
  add_mesh(s, make_quad(-10, -10, side * plot + 10, side * plot + 10, 0, false, "ground"));
  RawMesh all;
  all.name = all.source = "city";
  for (int b = 0; b < opt.buildings; ++b) {
    const double ox = (b % side) * plot, oy = (b / side) * plot;
    const int kind = static_cast<int>(rng() % 5);
    int k = 0;
    for (const Part& p : site_parts(kind, ox, oy, rng)) {
      if (opt.one_mesh) {
        append_part(all, p, opt.triangulate);
        continue;
      }
      RawMesh m;
      m.name = m.source = "b" + std::to_string(b) + "." + std::to_string(k++);
      append_part(m, p, opt.triangulate);
      weld(m);
      m.closed = false;  // capped by the ground: the scene finds the cap
      add_mesh(s, m);
    }
  }
  if (opt.one_mesh) {
    weld(all);
    add_mesh(s, all);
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
    const Point2& p = f.chart_corner(t[0]);
    const Point2& q = f.chart_corner(t[1]);
    const Point2& r = f.chart_corner(t[2]);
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
