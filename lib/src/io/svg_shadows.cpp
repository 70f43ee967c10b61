// io/svg.cpp — the shadow map as an SVG drawing (see io/svg.h for the layout and the views).
//
// Exact until the last step: every piece vertex is lifted to 3D with Face::lift (exact), then
// converted to double and projected by the view. Culling of faces turned away from the viewer is
// an exact sign test on the exact normal; depth sorting and everything after are doubles. The
// views, the culling, the order and the fit live in drawing.h, shared with the raster writer.
#include "sciagraph/io/svg.h"

#include "sciagraph/core/error.h"
#include "sciagraph/render/drawing.h"
#include "io/svg_common.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sciagraph::io {

namespace {

using drawing::Projection;
using drawing::parse_projection;
using drawing::project;
using drawing::projection_caption;

using viewsvg::num;
using viewsvg::short_num;
using viewsvg::xml_escape;

using Rgb = std::array<double, 3>;

std::string hex(const Rgb& c) {
  char buf[8];
  auto b = [](double v) {
    v = std::clamp(v, 0.0, 1.0);
    return static_cast<int>(std::lround(v * 255.0));
  };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(c[0]), b(c[1]), b(c[2]));
  return buf;
}

Rgb scaled(const Rgb& c, double f) { return {c[0] * f, c[1] * f, c[2] * f}; }

// Shadow colour of a material colour: darker, slightly cool, never pure black.
Rgb shadow_of(const Rgb& c) { return {0.38 * c[0] + 0.05, 0.38 * c[1] + 0.06, 0.38 * c[2] + 0.10}; }

// Overlay colours of the shadows of the second and further lights.
const char* kOverlay[] = {"#1b3b6f", "#7a1f5c", "#1e5631", "#7a4a00", "#3d2b7a", "#005f6b"};
constexpr double kOverlayOpacity = 0.35;

std::string overlay_colour(int l) { return kOverlay[(l - 1) % 6]; }

// 1, 2 or 5 × 10^k, the largest not above x (x > 0).
double round_length(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  const double e = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / e;
  double r = m >= 5 ? 5 : (m >= 2 ? 2 : 1);
  return r * e;
}

using viewsvg::light_caption;

// Diffuse factor of the lit colour of a face for the map's light: 0.7 + 0.3 max(0, n̂·l̂) for a sun
// (|n̂·l̂| for a two-sided face), 1 for a point light.
double shade_factor(const Scene& scene, const Face& f, int light) {
  if (light < 0 || light >= static_cast<int>(scene.lights.size())) return 1;
  const Light& L = scene.lights[light];
  if (!L.is_sun()) return 1;
  const double nx = to_double(f.normal.x()), ny = to_double(f.normal.y()), nz = to_double(f.normal.z());
  const double lx = to_double(L.direction.x()), ly = to_double(L.direction.y()),
               lz = to_double(L.direction.z());
  const double nn = std::sqrt(nx * nx + ny * ny + nz * nz), ll = std::sqrt(lx * lx + ly * ly + lz * lz);
  if (!(nn > 0) || !(ll > 0)) return 1;
  double c = (nx * lx + ny * ly + nz * lz) / (nn * ll);
  const bool two_sided = scene.meshes.at(f.mesh_id).material.two_sided;
  if (two_sided) c = std::abs(c);
  return 0.7 + 0.3 * std::max(0.0, c);
}

}  // namespace

void write_shadows_svg(const std::string& path, const Scene& scene, const std::vector<OcclusionMap>& maps,
                       const SvgOptions& opt) {
  const Projection view = parse_projection(opt.view);
  for (std::size_t m = 0; m < maps.size(); ++m)
    if (maps[m].faces.size() != scene.faces.size())
      throw std::invalid_argument("write_shadows_svg: shadow map " + std::to_string(m) + " has " +
                                  std::to_string(maps[m].faces.size()) + " faces, the scene " +
                                  std::to_string(scene.faces.size()));

  // The faces drawn, back to front, and the fit of the drawing (shared with the raster writer).
  const int nf = static_cast<int>(scene.faces.size());
  const drawing::Layout lay = drawing::layout(scene, view);
  const std::vector<int>& order = lay.order;
  const drawing::Fit ft = drawing::fit(lay, opt.scale, opt.width);
  const double margin = ft.margin;
  const double scale = ft.scale;
  const double draw_w = ft.draw_w, draw_h = ft.draw_h;
  auto X = [&](double u) { return ft.x(u); };
  auto Y = [&](double w) { return ft.y(w); };

  const int nl = static_cast<int>(maps.size());
  std::vector<std::string> legend_lines;
  const std::string title = opt.title.empty() ? "sciagraph shadow map" : opt.title;
  const std::string info = std::string(projection_caption(view)) + " \u00b7 " + std::to_string(order.size()) +
                           " of " + std::to_string(nf) + " faces drawn, back to front";
  std::vector<std::string> light_lines;
  for (int l = 0; l < nl; ++l) light_lines.push_back(light_caption(scene, maps[l].light));
  std::size_t longest = std::max(title.size(), info.size());
  for (const auto& s : light_lines) longest = std::max(longest, s.size() + 24);
  const double legend_w = 6.6 * static_cast<double>(longest) + 20;
  const double row = 18;
  const double total_w = std::max(2 * margin + draw_w, legend_w + 2 * margin);
  const double bar_y = margin + draw_h + 22;
  const double legend_y = bar_y + 34;
  const double legend_rows = 2 + std::max(nl, 1) + (nl > 1 ? 1 : 0);
  const double total_h = legend_y + legend_rows * row + margin;

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(total_w)
    << "\" height=\"" << num(total_h) << "\" viewBox=\"0 0 " << num(total_w) << ' ' << num(total_h)
    << "\" data-view=\"" << xml_escape(opt.view) << "\" data-scale=\"" << short_num(scale) << "\">\n";
  o << "<title>" << xml_escape(title) << "</title>\n";
  o << "<desc>sciagraph shadow map, view " << xml_escape(opt.view)
    << ". Faces back to front; per face, the lit and shadow pieces of the first light in solid "
       "colours, the shadows of further lights as translucent overlays.</desc>\n";
  o << "<style>text{font-family:sans-serif;font-size:12px;fill:#222}"
       ".face-outline{fill:none;stroke:#333;stroke-width:0.6;stroke-linejoin:round}"
       ".legend-title{font-weight:bold;font-size:14px}</style>\n";
  o << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << num(total_w) << "\" height=\""
    << num(total_h) << "\" fill=\"#ffffff\"/>\n";

  auto ring_d = [&](std::ostringstream& d, const Face& f, const Polygon2& ring) {
    bool first = true;
    for (auto v = ring.vertices_begin(); v != ring.vertices_end(); ++v) {
      const Point3 p = f.lift(*v);
      const auto q = project(view, to_double(p.x()), to_double(p.y()), to_double(p.z()));
      d << (first ? "M" : " L") << num(X(q[0])) << ' ' << num(Y(q[1]));
      first = false;
    }
    if (!first) d << " Z";
  };
  auto piece_d = [&](const Face& f, const PolygonWithHoles2& p) {
    std::ostringstream d;
    ring_d(d, f, p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      d << ' ';
      ring_d(d, f, *h);
    }
    return d.str();
  };
  auto outline_d = [&](const Face& f) {
    std::ostringstream d;
    bool first = true;
    for (const auto& p : f.vertices) {
      const auto q = project(view, to_double(p.x()), to_double(p.y()), to_double(p.z()));
      d << (first ? "M" : " L") << num(X(q[0])) << ' ' << num(Y(q[1]));
      first = false;
    }
    d << " Z";
    return d.str();
  };

  o << "<g id=\"faces\">\n";
  for (const int i : order) {
    const Face& f = scene.faces[i];
    const Mesh& mesh = scene.meshes.at(f.mesh_id);
    const Rgb base = mesh.material.color;
    const std::string fid = std::to_string(f.face_id), mid = std::to_string(f.mesh_id);
    o << "<g id=\"face-" << i << "\" class=\"face\" data-face-index=\"" << i << "\" data-face-id=\""
      << fid << "\" data-part=\"" << f.part << "\" data-mesh-id=\"" << mid << "\" data-mesh=\""
      << xml_escape(mesh.name) << "\">\n";
    if (maps.empty()) {
      o << "<path class=\"face-fill\" d=\"" << outline_d(f) << "\" fill=\"" << hex(base)
        << "\" data-face-id=\"" << fid << "\" data-mesh-id=\"" << mid << "\"/>\n";
    }
    for (int l = 0; l < nl; ++l) {
      const FaceOcclusion& fs = maps[l].faces[i];
      const std::string lid = std::to_string(maps[l].light);
      o << "<g id=\"face-" << i << "-light-" << l << "\" class=\"light light-" << l
        << "\" data-light-id=\"" << lid << "\" data-state=\"" << to_string(fs.state) << "\">\n";
      const std::string lit_fill = hex(scaled(base, shade_factor(scene, f, maps[l].light)));
      const std::string sh_fill = hex(shadow_of(base));
      for (int kind = 0; kind < 2; ++kind) {
        const auto& pieces = kind == 0 ? fs.exposed : fs.hidden;
        const char* name = kind == 0 ? "lit" : "shadow";
        for (std::size_t k = 0; k < pieces.size(); ++k) {
          o << "<path id=\"face-" << i << "-light-" << l << '-' << name << '-' << k << "\" class=\"piece "
            << name << ' ' << name << '-' << l << "\" data-face-id=\"" << fid << "\" data-mesh-id=\""
            << mid << "\" data-light-id=\"" << lid << "\" fill-rule=\"evenodd\" d=\""
            << piece_d(f, pieces[k]) << "\" ";
          if (l == 0) {
            // Solid; a hairline stroke of the same colour closes antialiasing seams between pieces.
            const std::string& c = kind == 0 ? lit_fill : sh_fill;
            o << "fill=\"" << c << "\" stroke=\"" << c << "\" stroke-width=\"0.4\" stroke-linejoin=\"round\"";
          } else if (kind == 0) {
            o << "fill=\"none\" stroke=\"none\"";  // kept for selection; the first light paints the face
          } else {
            o << "fill=\"" << overlay_colour(l) << "\" fill-opacity=\"" << kOverlayOpacity
              << "\" stroke=\"none\"";
          }
          o << "/>\n";
        }
      }
      o << "</g>\n";
    }
    o << "<path class=\"face-outline\" d=\"" << outline_d(f) << "\" data-face-id=\"" << fid << "\"/>\n";
    o << "</g>\n";
  }
  o << "</g>\n";

  // Scale bar: a round length near a fifth of the drawing width.
  {
    const double target = std::max(draw_w, 100.0) / 5.0 / scale;
    const double len = round_length(target);
    const double px = len * scale;
    const double x0 = margin, y0 = bar_y;
    o << "<g id=\"scale-bar\" data-length=\"" << short_num(len) << "\">\n";
    o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(px / 2)
      << "\" height=\"5\" fill=\"#222\"/>\n";
    o << "<rect x=\"" << num(x0 + px / 2) << "\" y=\"" << num(y0) << "\" width=\"" << num(px / 2)
      << "\" height=\"5\" fill=\"#fff\" stroke=\"#222\" stroke-width=\"0.8\"/>\n";
    o << "<text x=\"" << num(x0) << "\" y=\"" << num(y0 - 4) << "\" text-anchor=\"middle\">0</text>\n";
    o << "<text x=\"" << num(x0 + px) << "\" y=\"" << num(y0 - 4) << "\" text-anchor=\"middle\">"
      << short_num(len) << "</text>\n";
    o << "<text x=\"" << num(x0 + px + 10) << "\" y=\"" << num(y0 + 6) << "\">scene units</text>\n";
    o << "</g>\n";
  }

  // Legend.
  {
    const Rgb neutral = Material{}.color;
    double y = legend_y;
    o << "<g id=\"legend\">\n";
    o << "<text class=\"legend-title\" x=\"" << num(margin) << "\" y=\"" << num(y + 12) << "\">"
      << xml_escape(title) << "</text>\n";
    y += row;
    o << "<text class=\"legend-info\" x=\"" << num(margin) << "\" y=\"" << num(y + 12) << "\">"
      << xml_escape(info) << "</text>\n";
    y += row;
    auto swatch = [&](double x, const std::string& fill, double opacity, const std::string& label) {
      o << "<rect x=\"" << num(x) << "\" y=\"" << num(y + 2) << "\" width=\"14\" height=\"11\" fill=\""
        << fill << "\"";
      if (opacity < 1) o << " fill-opacity=\"" << opacity << "\"";
      o << " stroke=\"#333\" stroke-width=\"0.5\"/>\n";
      o << "<text x=\"" << num(x + 18) << "\" y=\"" << num(y + 12) << "\">" << label << "</text>\n";
    };
    for (int l = 0; l < nl; ++l) {
      o << "<g class=\"legend-light\" data-light-id=\"" << maps[l].light << "\">\n";
      double x = margin;
      if (l == 0) {
        swatch(x, hex(neutral), 1, "lit");
        x += 50;
        swatch(x, hex(shadow_of(neutral)), 1, "shadow");
        x += 72;
      } else {
        swatch(x + 50, overlay_colour(l), kOverlayOpacity, "shadow");
        x += 122;
      }
      o << "<text class=\"light-name\" x=\"" << num(x) << "\" y=\"" << num(y + 12) << "\">light "
        << l << ": " << xml_escape(light_lines[l]) << "</text>\n";
      o << "</g>\n";
      y += row;
    }
    if (nl == 0) {
      o << "<text x=\"" << num(margin) << "\" y=\"" << num(y + 12) << "\">no lights: faces only</text>\n";
      y += row;
    }
    if (nl > 1) {
      o << "<text class=\"legend-note\" x=\"" << num(margin) << "\" y=\"" << num(y + 12)
        << "\">faces lit/shadowed by light 0; shadows of further lights overlaid translucent</text>\n";
    }
    o << "</g>\n";
  }
  o << "</svg>\n";

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write");
  out << o.str();
  out.flush();
  if (!out) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::io
