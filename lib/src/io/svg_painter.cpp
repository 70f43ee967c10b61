// io/svg_painter.cpp — the painter's picture (see io/svg.h): every piece of the depth order
// drawn whole, farthest first, with its shadow cells on top.
//
// Per piece: the chart polygon is clipped exactly to the frustum planes in the face's chart
// (Sutherland–Hodgman on the lines where the planes cut the face's plane, which is the 3D clip
// of the lifted polygon; clipping before projecting is what makes a piece partly behind a
// perspective eye project correctly), lifted, projected exactly and converted to pixels. Its
// fill is the colour of the piece lit by every light that reaches the face (state Lit with a lit
// part); the cells where some of those lights do not reach are cut exactly from the light maps
// (polygons.h intersection / difference; a whole face under one such light needs no Boolean:
// its shadow pieces are the cells) and drawn on top in their own colours, each ring clipped the
// same way. Then the piece's outline where it runs along the face's boundary (exact tests), so
// split lines and the window's border are not drawn as edges.
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/io/json.h"

#include "sciagraph/core/polygons.h"

#include "io/svg_common.h"
#include "render/map_checks.h"

#include <sstream>
#include <stdexcept>

namespace sciagraph::io {

using namespace svg_common;

namespace {

struct Cell {
  Region region;
  std::vector<char> flags;
};

// Is chart segment ab on the boundary of face f's polygon (within one of its edges)?
bool on_face_boundary(const Face& f, const Point2& a, const Point2& b) {
  const std::size_t n = f.polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Segment2 s(f.polygon[k], f.polygon[(k + 1) % n]);
    if (s.has_on(a) && s.has_on(b)) return true;
  }
  return false;
}

// The lights that reach some of face i (state Facing with a lit part): the flags of its fill.
std::vector<char> base_flags(const std::vector<OcclusionMap>& shadows, int i) {
  std::vector<char> base(shadows.size(), 0);
  for (std::size_t l = 0; l < shadows.size(); ++l) {
    const FaceOcclusion& fs = shadows[l].faces[i];
    base[l] = fs.state == FaceState::Facing && !fs.exposed.empty();
  }
  return base;
}

// The cells of a piece by the lights that reach its face (`base`): lit / shadow of each, cut
// exactly from the maps; `whole`: the piece is the whole face, so the first light's pieces are its
// cells without a Boolean.
// The region a piece paints: its chart polygon, minus its face's holes.
Region piece_region(const DepthPiece& piece, const Face& f) {
  Polygon2 ccw = piece.chart;
  if (ccw.orientation() == CGAL::CLOCKWISE) ccw.reverse_orientation();
  if (!f.has_holes()) return Region{PolygonWithHoles2(ccw)};
  Region holes;
  for (Polygon2 h : f.hole_polygons) {
    h.reverse_orientation();
    holes.emplace_back(std::move(h));
  }
  return difference(Region{PolygonWithHoles2(ccw)}, holes);
}

std::vector<Cell> piece_cells(const DepthPiece& piece, const Face& f, const std::vector<OcclusionMap>& shadows,
                              const std::vector<char>& base, bool whole) {
  std::vector<Cell> cells{{piece_region(piece, f), base}};
  bool first = true;
  for (std::size_t l = 0; l < shadows.size(); ++l) {
    const FaceOcclusion& fs = shadows[l].faces[piece.face];
    if (!base[l] || fs.hidden.empty()) continue;
    std::vector<Cell> next;
    for (Cell& c : cells) {
      Region in, out;
      split_region(c.region, fs.hidden, fs.exposed, whole && first, in, out);
      if (!in.empty()) {
        std::vector<char> fl = c.flags;
        fl[l] = 0;
        next.push_back({std::move(in), std::move(fl)});
      }
      if (!out.empty()) next.push_back({std::move(out), c.flags});
    }
    cells = std::move(next);
    first = false;
  }
  return cells;
}

// What every path of one drawn piece needs: the camera, its face and the face's window.
struct PieceFrame {
  const Camera& camera;
  const Face& f;
  ChartWindow w;
  std::string fid, mid;
};

// The cells that differ from the fill (`base`), on top of it: piece-V-cell-K, each ring clipped.
void cell_paths(std::ostringstream& o, const PieceFrame& pf, int v, const std::vector<Cell>& cells,
                const std::vector<char>& base, const shading::FaceShade& shade) {
  int k = 0;
  for (const Cell& c : cells) {
    if (c.flags == base) continue;
    std::ostringstream d;
    auto ring = [&](const Polygon2& r) {
      const std::vector<Point2> q = clip_ring(ring_points(r), pf.w);
      std::vector<std::array<double, 2>> qp;
      if (q.size() >= 3 && to_pixels(pf.camera, pf.f, q, qp)) ring_d(d, qp);
    };
    for (const auto& pwh : c.region) {
      ring(pwh.outer_boundary());
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) ring(*h);
    }
    if (d.tellp() == 0) continue;
    o << "<path id=\"piece-" << v << "-cell-" << k++ << "\" class=\"" << flag_classes("cell", c.flags)
      << "\" data-face-id=\"" << pf.fid << "\" data-mesh-id=\"" << pf.mid << "\" data-lit=\"" << flags_string(c.flags)
      << "\" fill-rule=\"evenodd\" d=\"" << d.str() << "\" " << fill_attrs(hex(shade.rgb(c.flags))) << "/>\n";
  }
}

// What all pieces of one picture share: the inputs, the maps' lights, the frustum and the number
// of pieces of each face.
struct Picture {
  const Scene& scene;
  const Camera& camera;
  const DepthOrder& dord;
  const std::vector<OcclusionMap>& shadows;
  const ViewSvgOptions& opt;
  std::vector<int> lights;
  std::vector<Plane3> frustum;
  std::vector<int> pieces_of;
};

// The group of the piece at `rank` in the order: its fill, its cells, its outline along the
// face's boundary. False when nothing of it is in the window (nothing written).
bool piece_group(std::ostringstream& o, const Picture& pic, std::size_t rank) {
  const Camera& camera = pic.camera;
  const int v = pic.dord.order[rank];
  const DepthPiece& piece = pic.dord.pieces[v];
  const int i = piece.face;
  const Face& f = pic.scene.faces[i];
  const PieceFrame pf{camera, f, chart_window(f, pic.frustum), std::to_string(f.face_id), std::to_string(f.mesh_id)};
  const std::vector<Point2> chart = ring_points(piece.chart);
  const std::vector<Point2> outline = clip_ring(chart, pf.w);
  std::vector<std::array<double, 2>> px;
  if (outline.size() < 3 || !to_pixels(camera, f, outline, px)) return false;
  const bool whole = pic.pieces_of[i] == 1 && piece.chart.container() == f.polygon.container();
  const ViewSvgOptions& opt = pic.opt;
  const shading::FaceShade shade = shading::face_shade(pic.scene, f, pic.lights, opt.ambient, opt.d0);
  const std::vector<char> base = base_flags(pic.shadows, i);
  std::ostringstream fill_d;
  if (!f.has_holes()) {
    ring_d(fill_d, px);
  } else {  // the piece minus the face's holes (evenodd): what lies behind a hole shows
    auto ring = [&](const Polygon2& r) {
      const std::vector<Point2> q = clip_ring(ring_points(r), pf.w);
      std::vector<std::array<double, 2>> qp;
      if (q.size() >= 3 && to_pixels(camera, f, q, qp)) ring_d(fill_d, qp);
    };
    for (const auto& pwh : piece_region(piece, f)) {
      ring(pwh.outer_boundary());
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) ring(*h);
    }
  }
  o << "<g id=\"piece-" << v << "\" class=\"piece" << face_classes(pic.scene, f) << "\" data-piece=\"" << v
    << "\" data-order=\"" << rank << "\" data-face-index=\"" << i << "\" data-face-id=\"" << pf.fid
    << "\" data-part=\"" << f.part << "\" data-mesh-id=\"" << pf.mid << "\" data-split=\"" << (whole ? 0 : 1) << "\""
    << face_data(pic.scene, f) << ">\n";
  o << "<path id=\"piece-" << v << "-fill\" class=\"" << flag_classes("piece-fill", base) << "\" data-face-id=\""
    << pf.fid << "\" data-mesh-id=\"" << pf.mid << "\" data-lit=\"" << flags_string(base)
    << "\" fill-rule=\"evenodd\" d=\"" << fill_d.str() << "\" " << fill_attrs(hex(shade.rgb(base))) << "/>\n";
  cell_paths(o, pf, v, piece_cells(piece, f, pic.shadows, base, whole), base, shade);
  if (opt.edges) {  // the outline where it runs along the face's boundary
    std::ostringstream d;
    const std::size_t n = outline.size();
    const bool clipped = outline.size() != chart.size() || outline != chart;
    edges_d(d, px, [&](std::size_t e) {
      if (whole && !clipped) return true;
      return on_face_boundary(f, outline[e], outline[(e + 1) % n]);
    });
    if (d.tellp() > 0)
      o << "<path id=\"piece-" << v << "-edge\" class=\"edge\" " << edge_style(opt.edge_width) << " d=\"" << d.str()
        << "\"/>\n";
  }
  o << "</g>\n";
  return true;
}

}  // namespace

void write_painter_svg(const std::string& path, const Scene& scene, const Camera& camera, const DepthOrder& dord,
                       const std::vector<OcclusionMap>& shadows, const ViewSvgOptions& opt) {
  detail::check_map_faces("write_painter_svg", scene, shadows);
  detail::check_depth_pieces("write_painter_svg", scene, dord);
  detail::check_depth_order("write_painter_svg", dord);
  const int np = static_cast<int>(dord.pieces.size());
  Picture pic{scene, camera, dord, shadows, opt, light_indices(shadows), camera.frustum(),
              std::vector<int>(scene.faces.size(), 0)};
  for (const auto& p : dord.pieces) pic.pieces_of[p.face]++;
  const std::string title = opt.title.empty() ? "sciagraph painter's view" : opt.title;
  const std::string cam_name = camera_kind(camera);

  std::ostringstream o;
  open_svg(o, camera, title,
           "sciagraph painter's picture (" + cam_name +
               " camera): every piece of the depth order drawn whole, farthest first, its shadows on top.",
           "painter");
  o << "<g id=\"pieces\">\n";
  int drawn = 0;
  for (std::size_t rank = 0; rank < dord.order.size(); ++rank) drawn += piece_group(o, pic, rank);
  o << "</g>\n";

  // Hidden edges: on top here (the pieces cover each other), dashed and light.
  if (opt.hidden_edges) hidden_edges_layer(o, scene, camera, pic.frustum);
  if (opt.legend) {
    int cycles = static_cast<int>(dord.cycles.size());
    std::vector<std::string> info{
        cam_name + " camera, " + std::to_string(camera.width) + " x " + std::to_string(camera.height) + " px",
        std::to_string(drawn) + " of " + std::to_string(np) + " pieces drawn whole, farthest first",
        std::to_string(cycles) + " cycle(s), " + std::to_string(dord.splits) + " split(s)" +
            (dord.resolved ? "" : ", NOT resolved: the order is not a valid painter's order")};
    legend(o, scene, pic.lights, title, info, opt.ambient);
  }
  o << "</svg>\n";
  save(path, o.str());
}

}  // namespace sciagraph::io
