// io/svg_view.cpp — the visible-face map as SVG (see io/svg.h for the layout).
//
// Exact until the last step: region vertices are exact image points (VisibleRegion::image) and
// are converted by Camera::to_pixel; edges and hidden edges are exact chart rings (clipped
// exactly to the frustum for the hidden ones) lifted with Face::lift and projected exactly, then
// converted. Which edges of a visible part lie on the window's border is an exact test.
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/io/json.h"

#include "io/svg_common.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace sciagraph::io {

using namespace svg_common;

namespace {

// Region indices per face; std::invalid_argument when a region names a face not in the scene.
std::vector<std::vector<int>> regions_per_face(const Scene& scene, const VisibleMap& map) {
  const int nf = static_cast<int>(scene.faces.size());
  std::vector<std::vector<int>> regions_of(nf);
  for (std::size_t k = 0; k < map.regions.size(); ++k) {
    const int f = map.regions[k].face;
    if (f < 0 || f >= nf)
      throw std::invalid_argument("write_view_svg: region " + std::to_string(k) + " names face " +
                                  std::to_string(f) + ", the scene has " + std::to_string(nf));
    regions_of[f].push_back(static_cast<int>(k));
  }
  return regions_of;
}

// The path data of a region in pixels: its outer ring, then its holes (even-odd).
std::string region_d(const Camera& camera, const VisibleRegion& r) {
  std::ostringstream d;
  std::vector<std::array<double, 2>> px;
  auto ring = [&](const Polygon2& p) {
    px.clear();
    for (const auto& v : p.container()) px.push_back(camera.to_pixel(v));
    ring_d(d, px);
  };
  ring(r.image.outer_boundary());
  for (auto h = r.image.holes_begin(); h != r.image.holes_end(); ++h) ring(*h);
  return d.str();
}

// The group of face i: one path per region (region-K), flat-shaded for its lit flags.
void face_regions(std::ostringstream& o, const Scene& scene, const Camera& camera, const VisibleMap& map,
                  const std::vector<int>& lights, int i, const std::vector<int>& regions, const ViewSvgOptions& opt) {
  const Face& f = scene.faces[i];
  const shading::FaceShade shade = shading::face_shade(scene, f, lights, opt.ambient, opt.d0);
  const std::string fid = std::to_string(f.face_id), mid = std::to_string(f.mesh_id);
  o << "<g id=\"face-" << i << "\" class=\"face" << face_classes(scene, f) << "\" data-face-index=\"" << i
    << "\" data-face-id=\"" << fid << "\" data-part=\"" << f.part << "\" data-mesh-id=\"" << mid << "\""
    << face_data(scene, f) << ">\n";
  for (const int k : regions) {
    const VisibleRegion& r = map.regions[k];
    const std::string d = region_d(camera, r);
    o << "<path id=\"region-" << k << "\" class=\"" << flag_classes("region", r.lit) << "\" data-face-id=\""
      << fid << "\" data-part=\"" << f.part << "\" data-mesh-id=\"" << mid << "\" data-lit=\""
      << flags_string(r.lit) << "\" fill-rule=\"evenodd\" d=\"" << d << "\" "
      << fill_attrs(hex(shade.rgb(r.lit))) << "/>\n";
  }
  o << "</g>\n";
}

// The overlays layer: the transparent faces' visible parts (VisibleMap::overlays), back to front,
// each drawn over what lies behind it with opacity 1 − kp (the lecture's I = kp·Ib + (1 − kp)·I0).
void overlays_layer(std::ostringstream& o, const Scene& scene, const Camera& camera, const VisibleMap& map,
                    const ViewSvgOptions& opt) {
  if (map.overlays.empty()) return;
  std::vector<int> lights;
  for (const auto& m : map.shadows) lights.push_back(m.light);
  o << "<g id=\"overlays\">\n";
  for (std::size_t k = 0; k < map.overlays.size(); ++k) {
    const VisibleRegion& r = map.overlays[k];
    const Face& f = scene.faces[static_cast<std::size_t>(r.face)];
    const shading::FaceShade shade = shading::face_shade(scene, f, lights, opt.ambient, opt.d0);
    const std::string d = region_d(camera, r);
    const double kp = scene.material_of(f).kp;
    char op[32];
    std::snprintf(op, sizeof op, "%.4g", 1 - kp);
    o << "<path id=\"overlay-" << k << "\" class=\"" << flag_classes("overlay", r.lit) << "\" data-face-index=\""
      << r.face << "\" data-face-id=\"" << f.face_id << "\" data-mesh-id=\"" << f.mesh_id << "\" data-kp=\"" << kp
      << "\" data-lit=\"" << flags_string(r.lit) << "\" fill-rule=\"evenodd\" opacity=\"" << op << "\" d=\""
      << d << "\" " << fill_attrs(hex(shade.rgb(r.lit))) << "/>\n";
  }
  o << "</g>\n";
}

// The regions layer: per mesh with visible faces a group (mesh-M), inside it face_regions.
void regions_layer(std::ostringstream& o, const Scene& scene, const Camera& camera, const VisibleMap& map,
                   const std::vector<std::vector<int>>& regions_of, const ViewSvgOptions& opt) {
  const int nf = static_cast<int>(scene.faces.size());
  const std::vector<int> lights = light_indices(map.shadows);
  o << "<g id=\"regions\">\n";
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    bool any = false;
    for (int i = mesh.first_face; i < mesh.first_face + mesh.face_count && i < nf; ++i) any |= !regions_of[i].empty();
    if (!any) continue;
    o << "<g id=\"mesh-" << m << "\" class=\"mesh\" data-mesh-id=\"" << m << "\" data-mesh=\""
      << xml_escape(mesh.name) << "\">\n";
    for (int i = mesh.first_face; i < mesh.first_face + mesh.face_count && i < nf; ++i)
      if (!regions_of[i].empty()) face_regions(o, scene, camera, map, lights, i, regions_of[i], opt);
    o << "</g>\n";
  }
  o << "</g>\n";
}

// The visible edges: the boundary rings of each face's visible part, without the window's border.
void edges_layer(std::ostringstream& o, const Scene& scene, const Camera& camera, const VisibleMap& map,
                 const std::vector<Plane3>& frustum, double edge_width) {
  std::vector<std::array<double, 2>> px;
  o << "<g id=\"edges\" " << edge_style(edge_width) << ">\n";
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const FaceVisibility& fv = map.faces[i];
    if (fv.visible.empty()) continue;
    const Face& f = scene.faces[i];
    const ChartWindow w = chart_window(f, frustum);
    std::ostringstream d;
    auto ring = [&](const Polygon2& p) {
      const std::vector<Point2> pts = ring_points(p);
      if (pts.size() < 3 || !to_pixels(camera, f, pts, px)) return;
      const std::size_t n = pts.size();
      edges_d(d, px, [&](std::size_t k) { return !on_window_border(w, pts[k], pts[(k + 1) % n]); });
    };
    for (const auto& pwh : fv.visible) {
      ring(pwh.outer_boundary());
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) ring(*h);
    }
    if (d.tellp() == 0) continue;
    o << "<path id=\"edge-" << i << "\" class=\"edge\" data-face-id=\"" << f.face_id << "\" d=\"" << d.str()
      << "\"/>\n";
  }
  o << "</g>\n";
}

}  // namespace

void write_view_svg(const std::string& path, const Scene& scene, const Camera& camera, const VisibleMap& map,
                    const ViewSvgOptions& opt) {
  const int nf = static_cast<int>(scene.faces.size());
  if (!map.faces.empty() && static_cast<int>(map.faces.size()) != nf)
    throw std::invalid_argument("write_view_svg: the visible map has " + std::to_string(map.faces.size()) +
                                " faces, the scene " + std::to_string(nf));
  const std::vector<std::vector<int>> regions_of = regions_per_face(scene, map);
  const std::vector<Plane3> frustum = camera.frustum();
  int visible_faces = 0;
  for (int i = 0; i < nf; ++i) visible_faces += !regions_of[i].empty();
  const std::string title = opt.title.empty() ? "sciagraph view" : opt.title;
  const std::string cam_name = camera_kind(camera);

  std::ostringstream o;
  open_svg(o, camera, title,
           "sciagraph visible-face map (" + cam_name +
               " camera): the exact visible part of every face, split by light and shadow, flat-shaded; "
               "visible edges solid" + (opt.hidden_edges ? ", hidden edges dashed." : "."),
           "visible-map");
  regions_layer(o, scene, camera, map, regions_of, opt);
  overlays_layer(o, scene, camera, map, opt);
  if (opt.hidden_edges) hidden_edges_layer(o, scene, camera, frustum);  // every outline, dashed
  if (opt.edges && !map.faces.empty()) edges_layer(o, scene, camera, map, frustum, opt.edge_width);
  if (opt.legend) {
    std::vector<std::string> info{cam_name + " camera, " + std::to_string(camera.width) + " x " +
                                  std::to_string(camera.height) + " px",
                                  std::to_string(map.regions.size()) + " regions on " +
                                      std::to_string(visible_faces) + " of " + std::to_string(nf) +
                                      " faces (the exact visible map)"};
    legend(o, scene, light_indices(map.shadows), title, info, opt.ambient);
  }
  o << "</svg>\n";
  save(path, o.str());
}

}  // namespace sciagraph::io
