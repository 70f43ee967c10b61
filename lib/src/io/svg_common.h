// io/svg_common.h (private) — what the SVG writers share (io/svg.h): number, colour and XML
// formatting, the legend's swatches and light captions and writing the file (all three writers);
// the exact clip of a chart ring to the camera's frustum and its projection to pixels, the style
// sheet and the legend box (the two observer's-pass writers). The colours come from
// render/shading.h (the raster's formula), so every SVG agrees with its PNG.
#pragma once

#include "sciagraph/view/camera.h"
#include "sciagraph/core/error.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/io/json.h"
#include "sciagraph/io/xml.h"
#include "sciagraph/core/polygons.h"
#include "sciagraph/core/scene.h"

#include "sciagraph/render/shading.h"
#include "io/attributes.h"
#include "sciagraph/view/window.h"

#include <algorithm>
#include <cctype>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sciagraph::io::svg_common {

// std::to_chars rounds as printf("%.3f") does, from the exact binary value, without the
// formatted-output machinery (perf, the SVG of a one-mesh OBJ city of 10,000 boxes: snprintf was a
// fifth of the writer).
inline std::string num(double x) {
  if (std::abs(x) < 5e-4) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, 3);
  std::string s(buf, r.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

inline std::string short_num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

using sciagraph::io::xml_escape;

/// "#rrggbb" of a colour, rounded as the raster rounds it (shading::to_byte).
inline std::string hex(const shading::Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", shading::to_byte(c[0]), shading::to_byte(c[1]),
                shading::to_byte(c[2]));
  return buf;
}

/// "1,0,1": the lit flags of a region.
inline std::string flags_string(const std::vector<char>& lit) {
  std::string s;
  for (std::size_t l = 0; l < lit.size(); ++l) {
    if (l) s += ',';
    s += lit[l] ? '1' : '0';
  }
  return s;
}

/// "region lit lit-0 shadow-1": the classes of a region (or cell) with these flags.
inline std::string flag_classes(const char* kind, const std::vector<char>& lit) {
  std::string s = kind;
  const bool any = std::any_of(lit.begin(), lit.end(), [](char c) { return c != 0; });
  s += any ? " lit" : " shadow";
  for (std::size_t l = 0; l < lit.size(); ++l) s += (lit[l] ? " lit-" : " shadow-") + std::to_string(l);
  return s;
}

inline std::string light_caption(const Scene& scene, int l) {
  if (l < 0 || l >= static_cast<int>(scene.lights.size())) return "light " + std::to_string(l);
  const Light& L = scene.lights[l];
  std::string s = L.name.empty() ? "light " + std::to_string(l) : L.name;
  if (L.is_sun()) {
    s += " (sun, toward " + short_num(to_double(L.direction.x())) + ", " +
         short_num(to_double(L.direction.y())) + ", " + short_num(to_double(L.direction.z())) + ")";
  } else {
    const double u = scene.unit;  // real lengths
    s += " (point light at " + short_num(to_double(L.position.x()) * u) + ", " +
         short_num(to_double(L.position.y()) * u) + ", " + short_num(to_double(L.position.z()) * u) + ")";
  }
  return s;
}

/// The frustum planes as lines in a face's chart. `outside`: the face lies wholly on or outside
/// a plane parallel to it (nothing of it is visible).
struct ChartWindow {
  std::vector<detail::ChartLine> lines;
  bool outside = false;
};

inline ChartWindow chart_window(const Face& f, const std::vector<Plane3>& frustum) {
  ChartWindow w;
  for (const Plane3& pl : frustum) {
    const detail::ChartLine g = detail::chart_line(f, pl);
    if (CGAL::is_zero(g.A) && CGAL::is_zero(g.B)) {
      if (!CGAL::is_positive(g.C)) w.outside = true;
      continue;
    }
    w.lines.push_back(g);
  }
  return w;
}

/// Sutherland–Hodgman of a chart ring (any simple ring; the result may have zero-width spikes
/// along the clip lines, harmless for even-odd fills) against the window: exact, and the same as
/// clipping the lifted ring in 3D by the frustum planes. Empty when less than a triangle is left.
inline std::vector<Point2> clip_ring(const std::vector<Point2>& ring, const ChartWindow& w) {
  if (w.outside) return {};
  std::vector<Point2> r = ring;
  for (const auto& g : w.lines) {
    bool all_in = true;
    for (const auto& p : r)
      if (!CGAL::is_positive(g.at(p))) {
        all_in = false;
        break;
      }
    if (all_in) continue;
    r = detail::clip_halfplane(r, g);
    if (r.size() < 3) return {};
  }
  return r;
}

inline std::vector<Point2> ring_points(const Polygon2& p) { return {p.vertices_begin(), p.vertices_end()}; }

/// Pixels of chart points of face f; false when a point is not strictly in front of the eye (only
/// possible on a face whose plane contains the eye: it projects to a segment).
inline bool to_pixels(const Camera& cam, const Face& f, const std::vector<Point2>& chart,
                      std::vector<std::array<double, 2>>& out) {
  out.clear();
  out.reserve(chart.size());
  for (const auto& p : chart) {
    const Point3 X = f.lift(p);
    if (!cam.in_front(X)) return false;
    out.push_back(cam.to_pixel(cam.image(X)));
  }
  return true;
}

/// Appends "M x y L … Z" of a closed ring of pixels.
inline void ring_d(std::ostringstream& d, const std::vector<std::array<double, 2>>& px) {
  if (px.size() < 3) return;
  if (d.tellp() > 0) d << ' ';
  bool first = true;
  for (const auto& q : px) {
    d << (first ? "M" : " L") << num(q[0]) << ' ' << num(q[1]);
    first = false;
  }
  d << " Z";
}

/// Appends the edges k → k+1 of a closed ring of pixels for which keep(k) holds, as open
/// subpaths ("M a L b L c M …").
template <class Keep>
void edges_d(std::ostringstream& d, const std::vector<std::array<double, 2>>& px, Keep&& keep) {
  const std::size_t n = px.size();
  if (n < 2) return;
  // Start at an edge that is not kept (if any) so that runs are not cut at index 0.
  std::size_t s = 0;
  while (s < n && keep(s)) ++s;
  const bool all = s == n;
  if (all) s = 0;
  bool open = false;
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t k = (s + t) % n, k1 = (k + 1) % n;
    if (!keep(k)) {
      open = false;
      continue;
    }
    if (!open) {
      if (d.tellp() > 0) d << ' ';
      d << 'M' << num(px[k][0]) << ' ' << num(px[k][1]);
      open = true;
    }
    d << " L" << num(px[k1][0]) << ' ' << num(px[k1][1]);
  }
  if (all) d << " Z";
}

/// "perspective" or "parallel".
inline const char* camera_kind(const Camera& cam) {
  return cam.type == CameraSpec::Type::Perspective ? "perspective" : "parallel";
}

/// The document head: viewBox = the camera's pixels, title, description, background.
inline void open_svg(std::ostringstream& o, const Camera& cam, const std::string& title,
                     const std::string& desc, const std::string& kind) {
  const std::string w = std::to_string(cam.width), h = std::to_string(cam.height);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << w << "\" height=\"" << h
    << "\" viewBox=\"0 0 " << w << ' ' << h << "\" data-kind=\"" << kind << "\" data-camera=\""
    << camera_kind(cam) << "\">\n";
  o << "<title>" << xml_escape(title) << "</title>\n";
  o << "<desc>" << xml_escape(desc) << "</desc>\n";
  o << "<style>text{font-family:sans-serif;font-size:12px;fill:#222}"
       ".legend-title{font-weight:bold;font-size:14px}</style>\n";
  o << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"#ffffff\"/>\n";
}

/// Group attributes of the edge layers.
inline std::string edge_style(double width) {
  return "fill=\"none\" stroke=\"#1e1e1e\" stroke-width=\"" + num(width) +
         "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
}
inline const char* hidden_edge_style() {
  return "fill=\"none\" stroke=\"#5a5a5a\" stroke-width=\"0.6\" stroke-dasharray=\"4 3\"";
}

/// Attributes of a filled region: its colour, and a hairline stroke of the same colour that closes
/// antialiasing seams between neighbours (as every SVG writer does).
inline std::string fill_attrs(const std::string& colour) {
  return "fill=\"" + colour + "\" stroke=\"" + colour + "\" stroke-width=\"0.4\" stroke-linejoin=\"round\"";
}

/// The legend's swatches: the default material facing a light at unit intensity (cosine 1,
/// attenuation 1), and in shadow (ambient only), for ambient intensity `ambient`.
struct Swatches {
  shading::Rgb lit, shadow;
};
inline Swatches neutral_swatches(double ambient) {
  const Material neutral;
  const shading::Rgb c = neutral.color;
  const double amb = neutral.kt * ambient, lit = amb + neutral.kr;
  return {{c[0] * lit, c[1] * lit, c[2] * lit}, {c[0] * amb, c[1] * amb, c[2] * amb}};
}

/// The legend box in the top-left corner: title, info lines, a swatch row (neutral_swatches), one
/// line per light.
inline void legend(std::ostringstream& o, const Scene& scene, const std::vector<int>& lights,
                   const std::string& title, const std::vector<std::string>& info, double ambient) {
  std::vector<std::string> light_lines;
  for (std::size_t l = 0; l < lights.size(); ++l)
    light_lines.push_back("light " + std::to_string(l) + ": " + light_caption(scene, lights[l]));
  std::size_t longest = title.size() + 4;
  for (const auto& s : info) longest = std::max(longest, s.size());
  for (const auto& s : light_lines) longest = std::max(longest, s.size());
  const double row = 18, x0 = 8, y0 = 8;
  const double rows = 1 + info.size() + 1 + std::max<std::size_t>(light_lines.size(), 1);
  const double w = std::max(6.6 * static_cast<double>(longest) + 20, 340.0), h = rows * row + 10;
  o << "<g id=\"legend\">\n";
  o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(w) << "\" height=\"" << num(h)
    << "\" fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#999\" stroke-width=\"0.5\"/>\n";
  double y = y0 + 5;
  const double x = x0 + 8;
  o << "<text class=\"legend-title\" x=\"" << num(x) << "\" y=\"" << num(y + 12) << "\">" << xml_escape(title)
    << "</text>\n";
  y += row;
  for (const auto& s : info) {
    o << "<text class=\"legend-info\" x=\"" << num(x) << "\" y=\"" << num(y + 12) << "\">" << xml_escape(s)
      << "</text>\n";
    y += row;
  }
  auto swatch = [&](double sx, const shading::Rgb& col, const std::string& label) {
    o << "<rect x=\"" << num(sx) << "\" y=\"" << num(y + 2) << "\" width=\"14\" height=\"11\" fill=\""
      << hex(col) << "\" stroke=\"#333\" stroke-width=\"0.5\"/>\n";
    o << "<text x=\"" << num(sx + 18) << "\" y=\"" << num(y + 12) << "\">" << label << "</text>\n";
  };
  o << "<g class=\"legend-swatches\">\n";
  const Swatches sw = neutral_swatches(ambient);
  swatch(x, sw.lit, "lit (facing the light)");
  swatch(x + 170, sw.shadow, "shadow (ambient only)");
  o << "</g>\n";
  y += row;
  for (std::size_t l = 0; l < light_lines.size(); ++l) {
    o << "<text class=\"light-name\" data-light-id=\"" << lights[l] << "\" x=\"" << num(x) << "\" y=\""
      << num(y + 12) << "\">" << xml_escape(light_lines[l]) << "</text>\n";
    y += row;
  }
  if (light_lines.empty())
    o << "<text x=\"" << num(x) << "\" y=\"" << num(y + 12) << "\">no lights: ambient only</text>\n";
  o << "</g>\n";
}

/// Is chart segment ab on the window's border (both ends on one frustum line)? Exact.
inline bool on_window_border(const ChartWindow& w, const Point2& a, const Point2& b) {
  for (const auto& g : w.lines)
    if (CGAL::is_zero(g.at(a)) && CGAL::is_zero(g.at(b))) return true;
  return false;
}

/// The hidden-edge layer: every face's outline clipped to the frustum, without the window's
/// border, dashed.
inline void hidden_edges_layer(std::ostringstream& o, const Scene& scene, const Camera& camera,
                               const std::vector<Plane3>& frustum) {
  std::vector<std::array<double, 2>> px;
  o << "<g id=\"hidden-edges\" " << hidden_edge_style() << ">\n";
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    const ChartWindow w = chart_window(f, frustum);
    std::ostringstream d;
    auto ring = [&](const Polygon2& loop) {
      const std::vector<Point2> r = clip_ring(ring_points(loop), w);
      if (r.size() < 3 || !to_pixels(camera, f, r, px)) return;
      const bool clipped = r.size() != loop.size();
      edges_d(d, px, [&](std::size_t k) { return !clipped || !on_window_border(w, r[k], r[(k + 1) % r.size()]); });
    };
    ring(f.polygon);
    for (const auto& h : f.hole_polygons) ring(h);
    if (d.tellp() == 0) continue;
    o << "<path id=\"hidden-edge-" << i << "\" class=\"hidden-edge\" data-face-id=\"" << f.face_id << "\" d=\""
      << d.str() << "\"/>\n";
  }
  o << "</g>\n";
}

inline void save(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write");
  out << text;
  out.flush();
  if (!out) throw InputError(path, "", "cannot write");
}

/// Splits `cell`, a part of a face's chart, exactly by that face's pieces `by` (a light map's lit
/// or shadow pieces; `rest` the others, so that by ∪ rest is the face): in = cell ∩ by, out =
/// cell − by (polygons.h). `whole`: the cell is the whole face, so in = by and out = rest, no
/// Boolean.
inline void split_region(const Region& cell, const Region& by, const Region& rest, bool whole, Region& in,
                         Region& out) {
  if (whole) {
    in = by;
    out = rest;
  } else {
    in = intersection(cell, by);
    out = difference(cell, by);
  }
}

/// A class token from a name: characters other than letters, digits, '-' and '_' become '_'.
inline std::string class_token(const std::string& s) {
  std::string t = s;
  for (char& c : t)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return t;
}

/// The city attributes of face f as classes to append (" semantic-RoofSurface
/// type-BuildingPart"; nothing for a plain mesh's face without semantic), and " tessellated" for a
/// face of an algebraic surface's tessellation.
inline std::string face_classes(const Scene& scene, const Face& f) {
  std::string s;
  if (const std::string* sem = attrs::semantic(scene, f)) s += " semantic-" + class_token(*sem);
  if (const Mesh* m = attrs::city_object(scene, f)) s += " type-" + class_token(m->object_type);
  // A face of an algebraic surface's tessellation (core/algebraic.h): a drawing of the surface.
  if (f.mesh_id >= 0 && f.mesh_id < static_cast<int>(scene.meshes.size()) &&
      scene.meshes[static_cast<std::size_t>(f.mesh_id)].surface >= 0)
    s += " tessellated";
  return s;
}

/// The city attributes of face f as attributes to append (` data-object="…" data-object-type="…"
/// data-semantic="…"`, each only when known).
inline std::string face_data(const Scene& scene, const Face& f) {
  std::string s;
  if (const Mesh* m = attrs::city_object(scene, f))
    s += " data-object=\"" + xml_escape(m->name) + "\" data-object-type=\"" + xml_escape(m->object_type) + "\"";
  if (const std::string* sem = attrs::semantic(scene, f)) s += " data-semantic=\"" + xml_escape(*sem) + "\"";
  return s;
}

/// Light indices of the maps (VisibleRegion::lit[l] is for maps[l].light).
inline std::vector<int> light_indices(const std::vector<OcclusionMap>& maps) {
  std::vector<int> out;
  for (const auto& m : maps) out.push_back(m.light);
  return out;
}

}  // namespace sciagraph::io::svg_common
