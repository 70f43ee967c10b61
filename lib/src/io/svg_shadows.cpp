// io/svg_shadows.cpp — the shadow map as an SVG drawing (see io/svg.h for the layout and the
// colours).
//
// Exact until the last step: every piece vertex is lifted to 3D with Face::lift (exact), then
// converted to double and projected. The cells of a face by the lights that reach it are cut
// exactly from the maps (polygons.h intersection / difference; a face wholly lit or wholly in
// shadow under a light needs no Boolean). The projections, the culling, the order and the fit live
// in render/drawing.h and the colours in render/shading.h, both shared with the raster writer, so
// that shadows.svg and shadows.png agree region by region.
#include "sciagraph/io/svg.h"

#include "sciagraph/core/error.h"
#include "sciagraph/core/polygons.h"
#include "sciagraph/render/drawing.h"
#include "sciagraph/render/shading.h"
#include "core/lift_frame.h"
#include "io/svg_common.h"
#include "render/map_checks.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sciagraph::io {

namespace {

using svg_common::fill_attrs;
using svg_common::flag_classes;
using svg_common::flags_string;
using svg_common::hex;
using svg_common::light_caption;
using svg_common::num;
using svg_common::short_num;
using svg_common::xml_escape;

constexpr double kRow = 18;  // legend row height, px

// 1, 2 or 5 × 10^k, the largest not above x (x > 0).
double round_length(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  const double e = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / e;
  double r = m >= 5 ? 5 : (m >= 2 ? 2 : 1);
  return r * e;
}

// The page: the drawing's projection and fit, the legend's texts, and where the scale bar and
// the legend go below the drawing (px).
struct Page {
  drawing::Projection proj{};
  drawing::Layout lay;
  drawing::Fit ft;    // pixels per scene unit
  double unit = 1;    // Scene::unit: ft.scale / unit pixels per real unit (the scale bar, data-scale)
  std::string title, info;
  std::vector<std::string> light_lines;  // one caption per map
  double total_w = 0, total_h = 0, bar_y = 0, legend_y = 0;
};

// Lays out the page of `maps` for `opt`: the drawing, then the scale bar, then the legend (title,
// info, one row per light, a note row for several lights), wide enough for the legend's text.
Page page_layout(const Scene& scene, const std::vector<OcclusionMap>& maps, const SvgOptions& opt) {
  Page p;
  p.proj = drawing::parse_projection(opt.view);
  p.lay = drawing::layout(scene, p.proj);
  p.unit = scene.unit;
  p.ft = drawing::fit(p.lay, opt.scale * scene.unit, opt.width);  // opt.scale: pixels per real unit
  const int nl = static_cast<int>(maps.size());
  p.title = opt.title.empty() ? "sciagraph shadow map" : opt.title;
  p.info = std::string(drawing::projection_caption(p.proj)) + " \u00b7 " + std::to_string(p.lay.order.size()) +
           " of " + std::to_string(scene.faces.size()) + " faces drawn, back to front";
  for (int l = 0; l < nl; ++l) p.light_lines.push_back(light_caption(scene, maps[l].light));
  std::size_t longest = std::max(p.title.size(), p.info.size());
  for (const auto& s : p.light_lines) longest = std::max(longest, s.size() + 24);
  const double legend_w = 6.6 * static_cast<double>(longest) + 20;
  const double margin = p.ft.margin;
  p.total_w = std::max(2 * margin + p.ft.draw_w, legend_w + 2 * margin);
  p.bar_y = margin + p.ft.draw_h + 22;
  p.legend_y = p.bar_y + 34;
  const double legend_rows = 2 + std::max(nl, 1) + (nl > 1 ? 1 : 0);
  p.total_h = p.legend_y + legend_rows * kRow + margin;
  return p;
}

// The document head: size, viewBox, title, description, style sheet, white background.
void open_document(std::ostringstream& o, const Page& p, const SvgOptions& opt) {
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(p.total_w) << "\" height=\""
    << num(p.total_h) << "\" viewBox=\"0 0 " << num(p.total_w) << ' ' << num(p.total_h) << "\" data-view=\""
    << xml_escape(opt.view) << "\" data-scale=\"" << short_num(p.ft.scale / p.unit) << "\">\n";
  o << "<title>" << xml_escape(p.title) << "</title>\n";
  o << "<desc>sciagraph shadow map, view " << xml_escape(opt.view)
    << ". Faces back to front, flat-shaded as shadows.png; per face, the lit and shadow pieces of the "
       "first light, then the cells where each further light adds its light, repainted.</desc>\n";
  o << "<style>text{font-family:sans-serif;font-size:12px;fill:#222}"
       ".face-outline{fill:none;stroke:#333;stroke-width:0.6;stroke-linejoin:round}"
       ".legend-title{font-weight:bold;font-size:14px}</style>\n";
  o << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << num(p.total_w) << "\" height=\"" << num(p.total_h)
    << "\" fill=\"#ffffff\"/>\n";
}

// Path data ("M x y L … Z", rings separated by a space) of chart rings of face f on the page.
struct PagePaths {
  const Page& page;
  const Face& f;
  // Lifted in interval arithmetic from the approximations (core/lift_frame.h), not as an exact
  // Point3 per vertex (perf, the SVG of a one-mesh OBJ city of 10,000 boxes: those lazy
  // constructions were a quarter of the writer). Printed at three decimals either way.
  const detail::LiftFrame frame{f, false};

  void ring(std::ostringstream& d, const Polygon2& r) const {
    bool first = true;
    for (auto v = r.vertices_begin(); v != r.vertices_end(); ++v) {
      const auto& a = CGAL::approx(*v);
      const std::array<double, 3> p = frame.lift(a.x(), a.y());
      const auto q = drawing::project(page.proj, p[0], p[1], p[2]);
      d << (first ? "M" : " L") << num(page.ft.x(q[0])) << ' ' << num(page.ft.y(q[1]));
      first = false;
    }
    if (!first) d << " Z";
  }
  void piece(std::ostringstream& d, const PolygonWithHoles2& p) const {
    if (d.tellp() > 0) d << ' ';
    ring(d, p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      d << ' ';
      ring(d, *h);
    }
  }
  std::string piece(const PolygonWithHoles2& p) const {
    std::ostringstream d;
    piece(d, p);
    return d.str();
  }
  std::string region(const Region& r) const {
    std::ostringstream d;
    for (const auto& p : r) piece(d, p);
    return d.str();
  }
  // The face's outline from its exact 3D vertices, then its holes (drawn even-odd).
  std::string outline() const {
    std::ostringstream d;
    auto loop = [&](const std::vector<Point3>& ring) {
      bool first = true;
      for (const auto& p : ring) {
        const auto& a = CGAL::approx(p);  // p.x() would make a lazy node per coordinate
        const auto q = drawing::project(page.proj, CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z()));
        d << (first ? (d.tellp() > 0 ? " M" : "M") : " L") << num(page.ft.x(q[0])) << ' ' << num(page.ft.y(q[1]));
        first = false;
      }
      d << " Z";
    };
    loop(f.vertices);
    for (const auto& h : f.holes) loop(h);
    return d.str();
  }
};

using Cell = LightCells::Cell;

// The attributes common to the paths of face i under map l (after the id and class).
std::string piece_data(const Face& f, const OcclusionMap& m) {
  return "data-face-id=\"" + std::to_string(f.face_id) + "\" data-mesh-id=\"" + std::to_string(f.mesh_id) +
         "\" data-light-id=\"" + std::to_string(m.light) + "\"";
}

// The group of face i under map l: one path per lit and shadow piece (ids face-i-light-l-lit-k /
// -shadow-k); map 0's pieces are filled (lit: ambient + light 0's term; shadow: ambient), later
// maps' pieces are unfilled (kept for selection) and followed by `painted`, the cells of the face
// that light l reaches, filled with the colour of the lights so far that reach them.
void light_group(std::ostringstream& o, const PagePaths& paths, int i, int l, const OcclusionMap& m,
                 const shading::FaceShade& shade, const std::vector<Cell>& painted) {
  const FaceOcclusion& fs = m.faces[i];
  const std::string data = piece_data(paths.f, m);
  const std::string gid = "face-" + std::to_string(i) + "-light-" + std::to_string(l);
  o << "<g id=\"" << gid << "\" class=\"light light-" << l << "\" data-light-id=\"" << m.light
    << "\" data-state=\"" << to_string(fs.state) << "\">\n";
  for (int kind = 0; kind < 2; ++kind) {
    const auto& pieces = kind == 0 ? fs.exposed : fs.hidden;
    const char* name = kind == 0 ? "lit" : "shadow";
    const std::string fill = l > 0 ? "fill=\"none\" stroke=\"none\"" : fill_attrs(hex(shade.rgb({kind == 0})));
    for (std::size_t k = 0; k < pieces.size(); ++k)
      o << "<path id=\"" << gid << '-' << name << '-' << k << "\" class=\"piece " << name << ' ' << name << '-' << l
        << "\" " << data << " fill-rule=\"evenodd\" d=\"" << paths.piece(pieces[k]) << "\" " << fill << "/>\n";
  }
  for (std::size_t k = 0; k < painted.size(); ++k)
    o << "<path id=\"" << gid << "-cell-" << k << "\" class=\"" << flag_classes("cell", painted[k].lit) << "\" "
      << data << " data-lit=\"" << flags_string(painted[k].lit) << "\" fill-rule=\"evenodd\" d=\""
      << paths.region(painted[k].region) << "\" " << fill_attrs(hex(shade.rgb(painted[k].lit))) << "/>\n";
  o << "</g>\n";
}

// The group of drawn face i: its light groups in map order (no map: the face in its ambient
// colour), then its outline.
void face_group(std::ostringstream& o, const Page& page, const Scene& scene, const std::vector<OcclusionMap>& maps,
                int i, const SvgOptions& opt) {
  const Face& f = scene.faces[i];
  const PagePaths paths{page, f};
  const std::string fid = std::to_string(f.face_id), mid = std::to_string(f.mesh_id);
  o << "<g id=\"face-" << i << "\" class=\"face" << svg_common::face_classes(scene, f) << "\" data-face-index=\"" << i
    << "\" data-face-id=\"" << fid << "\" data-part=\"" << f.part << "\" data-mesh-id=\"" << mid << "\" data-mesh=\""
    << xml_escape(scene.meshes.at(f.mesh_id).name) << "\"" << svg_common::face_data(scene, f) << ">\n";
  const shading::FaceShade shade =
      shading::face_shade(scene, f, svg_common::light_indices(maps), opt.ambient, opt.d0);
  if (maps.empty())
    o << "<path class=\"face-fill\"" << (f.has_holes() ? " fill-rule=\"evenodd\"" : "") << " d=\"" << paths.outline() << "\" fill=\"" << hex(shade.rgb({}))
      << "\" data-face-id=\"" << fid << "\" data-mesh-id=\"" << mid << "\"/>\n";
  // The cells of the face by the lights that reach them (core/polygons.h LightCells): after light
  // l, `painted` holds the cells it reaches.
  std::unique_ptr<LightCells> cells;
  std::vector<Cell> painted;
  for (int l = 0; l < static_cast<int>(maps.size()); ++l) {
    const FaceOcclusion& fs = maps[l].faces[i];
    if (l == 0) cells = std::make_unique<LightCells>(fs.exposed, fs.hidden);
    else painted = cells->add(fs.exposed, fs.hidden);
    light_group(o, paths, i, l, maps[l], shade, painted);
  }
  o << "<path class=\"face-outline\" d=\"" << paths.outline() << "\" data-face-id=\"" << fid << "\"/>\n";
  o << "</g>\n";
}

// Scale bar below the drawing: a round length near a fifth of the drawing's width, half black,
// half white, labelled 0 and the length.
void scale_bar(std::ostringstream& o, const Page& p) {
  const double scale = p.ft.scale / p.unit;  // pixels per real unit
  const double target = std::max(p.ft.draw_w, 100.0) / 5.0 / scale;
  const double len = round_length(target);
  const double px = len * scale;
  const double x0 = p.ft.margin, y0 = p.bar_y;
  o << "<g id=\"scale-bar\" data-length=\"" << short_num(len) << "\">\n";
  o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(px / 2)
    << "\" height=\"5\" fill=\"#222\"/>\n";
  o << "<rect x=\"" << num(x0 + px / 2) << "\" y=\"" << num(y0) << "\" width=\"" << num(px / 2)
    << "\" height=\"5\" fill=\"#fff\" stroke=\"#222\" stroke-width=\"0.8\"/>\n";
  o << "<text x=\"" << num(x0) << "\" y=\"" << num(y0 - 4) << "\" text-anchor=\"middle\">0</text>\n";
  o << "<text x=\"" << num(x0 + px) << "\" y=\"" << num(y0 - 4) << "\" text-anchor=\"middle\">" << short_num(len)
    << "</text>\n";
  o << "<text x=\"" << num(x0 + px + 10) << "\" y=\"" << num(y0 + 6) << "\">scene units</text>\n";
  o << "</g>\n";
}

// The legend below the scale bar: title, info, one row per light (light 0's with the swatches of
// the default material facing a light at unit intensity and in shadow), a note for several lights.
void legend(std::ostringstream& o, const Page& p, const std::vector<OcclusionMap>& maps, double ambient) {
  const int nl = static_cast<int>(maps.size());
  const double x0 = p.ft.margin;
  double y = p.legend_y;
  auto text = [&](const char* cls, double x, const std::string& s) {
    o << "<text" << (cls ? std::string(" class=\"") + cls + "\"" : "") << " x=\"" << num(x) << "\" y=\""
      << num(y + 12) << "\">" << s << "</text>\n";
  };
  o << "<g id=\"legend\">\n";
  text("legend-title", x0, xml_escape(p.title));
  y += kRow;
  text("legend-info", x0, xml_escape(p.info));
  y += kRow;
  auto swatch = [&](double x, const shading::Rgb& fill, const std::string& label) {
    o << "<rect x=\"" << num(x) << "\" y=\"" << num(y + 2) << "\" width=\"14\" height=\"11\" fill=\"" << hex(fill)
      << "\" stroke=\"#333\" stroke-width=\"0.5\"/>\n";
    text(nullptr, x + 18, label);
  };
  const svg_common::Swatches sw = svg_common::neutral_swatches(ambient);
  for (int l = 0; l < nl; ++l) {
    o << "<g class=\"legend-light\" data-light-id=\"" << maps[l].light << "\">\n";
    if (l == 0) {
      swatch(x0, sw.lit, "lit");
      swatch(x0 + 50, sw.shadow, "shadow");
    }
    text("light-name", x0 + 122, "light " + std::to_string(l) + ": " + xml_escape(p.light_lines[l]));
    o << "</g>\n";
    y += kRow;
  }
  if (nl == 0) {
    text(nullptr, x0, "no lights: ambient only");
    y += kRow;
  }
  if (nl > 1)
    text("legend-note", x0, "light 0 paints the faces; each further light repaints the parts it reaches");
  o << "</g>\n";
}

}  // namespace

void write_shadows_svg(const std::string& path, const Scene& scene, const std::vector<OcclusionMap>& maps,
                       const SvgOptions& opt) {
  const Page page = page_layout(scene, maps, opt);  // InputError on an unknown view first
  detail::check_map_faces("write_shadows_svg", scene, maps);
  if (!std::isfinite(opt.ambient) || opt.ambient < 0)
    throw InputError("", "ambient", "ambient intensity must be finite and >= 0");
  if (!std::isfinite(opt.d0) || opt.d0 < 0) throw InputError("", "d0", "d0 must be finite and >= 0");
  std::ostringstream o;
  open_document(o, page, opt);
  o << "<g id=\"faces\">\n";
  for (const int i : page.lay.order) face_group(o, page, scene, maps, i, opt);
  o << "</g>\n";
  scale_bar(o, page);
  legend(o, page, maps, opt.ambient);
  o << "</svg>\n";
  svg_common::save(path, o.str());
}

}  // namespace sciagraph::io
