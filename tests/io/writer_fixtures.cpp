#include "io/writer_fixtures.h"

#include <vtkXMLPolyDataReader.h>

#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace sciagraph::test {

Polygon2 chart_poly(const Face& f, const std::vector<std::array<double, 3>>& pts, bool ccw) {
  Polygon2 p;
  for (const auto& q : pts) p.push_back(f.chart(Point3(q[0], q[1], q[2])));
  if ((p.orientation() == CGAL::COUNTERCLOCKWISE) != ccw) p.reverse_orientation();
  return p;
}

Polygon2 chart_poly_exact(const Face& f, const std::vector<Point3>& pts) {
  Polygon2 p;
  for (const auto& q : pts) p.push_back(f.chart(q));
  if (p.orientation() != CGAL::COUNTERCLOCKWISE) p.reverse_orientation();
  return p;
}

Polygon2 square(const Face& f, double x0, double y0, double x1, double y1, double z, bool ccw) {
  return chart_poly(f, {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}}, ccw);
}

FaceOcclusion make_fs(const Face& f, FaceState st, std::vector<PolygonWithHoles2> lit,
                      std::vector<PolygonWithHoles2> shadow, std::vector<int> occ) {
  FaceOcclusion s;
  s.state = st;
  s.exposed = std::move(lit);
  s.hidden = std::move(shadow);
  s.area = f.area();
  s.exposed_area = ExactArea{area(s.exposed), f.area_scale_sq()};
  s.hidden_area = ExactArea{area(s.hidden), f.area_scale_sq()};
  s.occluders = std::move(occ);
  return s;
}

FaceOcclusion whole_lit(const Face& f) { return make_fs(f, FaceState::Facing, {PolygonWithHoles2(f.polygon)}, {}); }

FaceOcclusion whole_shadow(const Face& f) {
  return make_fs(f, FaceState::TurnedAway, {}, {PolygonWithHoles2(f.polygon)});
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> all_matches(const std::string& text, const std::string& re, int group) {
  std::vector<std::string> out;
  std::regex r(re);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), r); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[group].str());
  return out;
}

std::string attr(const std::string& element, const std::string& name) {
  std::smatch m;
  if (std::regex_search(element, m, std::regex("\\s" + name + "=\"([^\"]*)\""))) return m[1].str();
  return "";
}

std::string element(const std::string& svg, const std::string& id) {
  const auto k = svg.find("id=\"" + id + "\"");
  if (k == std::string::npos) return "";
  const auto a = svg.rfind('<', k), b = svg.find('>', k);
  return svg.substr(a, b - a + 1);
}

std::string hex(const std::array<std::uint8_t, 3>& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

std::vector<PathRing> path_rings(const std::string& d) {
  std::vector<PathRing> out;
  std::regex cmd("([MLZ])\\s*(-?[0-9.]+(e-?[0-9]+)?)?\\s*(-?[0-9.]+(e-?[0-9]+)?)?");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), cmd); it != std::sregex_iterator(); ++it) {
    const std::string c = (*it)[1].str();
    if (c == "Z") continue;
    if (c == "M" || out.empty()) out.emplace_back();
    out.back().push_back({std::stod((*it)[2].str()), std::stod((*it)[4].str())});
  }
  return out;
}

std::vector<std::array<double, 2>> path_points(const std::string& d) {
  std::vector<std::array<double, 2>> out;
  std::regex num("-?[0-9]+(\\.[0-9]+)?(e-?[0-9]+)?");
  std::vector<double> v;
  for (auto it = std::sregex_iterator(d.begin(), d.end(), num); it != std::sregex_iterator(); ++it)
    v.push_back(std::stod(it->str()));
  for (std::size_t k = 0; k + 1 < v.size(); k += 2) out.push_back({v[k], v[k + 1]});
  return out;
}

bool inside_even_odd(const std::vector<PathRing>& rings, double x, double y) {
  bool in = false;
  for (const PathRing& r : rings)
    for (std::size_t k = 0; k < r.size(); ++k) {
      const auto& a = r[k];
      const auto& b = r[(k + 1) % r.size()];
      if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
    }
  return in;
}

double distance_to_edges(const std::vector<PathRing>& rings, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (const PathRing& r : rings)
    for (std::size_t k = 0; k < r.size(); ++k) {
      const auto& a = r[k];
      const auto& b = r[(k + 1) % r.size()];
      const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
      const double t = len2 > 0 ? std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(x - a[0] - t * dx, y - a[1] - t * dy));
    }
  return best;
}

vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  BOOST_REQUIRE_MESSAGE(pd != nullptr, "cannot read " << path);
  return pd;
}

}  // namespace sciagraph::test
