// raster.cpp — the shadow map as a flat-shaded raster image (see raster.h).
//
// Per drawn face, back to front (drawing: the SVG writer's culling, order and fit): the runs of
// pixel centres inside the face outline, and inside each map's lit pieces (with that map's
// diffuse term), are collected; then row by row a one-row buffer sums the diffuse terms over the
// outline's runs and the face's pixels get colour · (ambient + sum). Memory: the image and a row.
// Pixels are filled by a scanline fill at pixel centres, even-odd rule over all rings of a piece
// (outer and holes), half-open in x and y (a centre on a left or top edge is inside, on a right
// or bottom edge outside), so two pieces sharing an edge never both take, or both miss, a centre.
// rasterize_view fills the view pass's regions (disjoint, in image coordinates) the same way, each
// with one colour. The colour formula lives in render/shading.h, shared with the SVG writers.
#include "sciagraph/render/raster.h"

#include "sciagraph/view/camera.h"
#include "sciagraph/core/error.h"
#include "sciagraph/view/visibility.h"
#include "sciagraph/render/shading.h"
#include "sciagraph/render/drawing.h"
#include "core/lift_frame.h"
#include "render/map_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sciagraph {

namespace {

using Pt = std::array<double, 2>;
using Ring = std::vector<Pt>;

struct Edge {
  double x0, y0, x1, y1;  // y0 < y1
  int r0, r1;             // rows whose centre y lies in [y0, y1), clipped
};

// Calls span(row, c0, c1) for every maximal run of pixel centres (c + 0.5, row + 0.5), c0 <= c < c1,
// inside the rings by the even-odd rule. Pixel coordinates; the image is W x H.
template <class Span>
void fill_even_odd(const std::vector<Ring>& rings, int W, int H, Span&& span) {
  std::vector<Edge> edges;
  for (const Ring& r : rings) {
    const std::size_t n = r.size();
    if (n < 3) continue;
    for (std::size_t k = 0; k < n; ++k) {
      Pt a = r[k], b = r[(k + 1) % n];
      if (a[1] == b[1]) continue;  // horizontal: never crossed by a centre line (half-open rule)
      if (a[1] > b[1]) std::swap(a, b);
      // First and last row with a[1] <= row + 0.5 < b[1].
      const double f0 = std::ceil(a[1] - 0.5), f1 = std::ceil(b[1] - 0.5) - 1;
      if (f1 < 0 || f0 > H - 1 || f0 > f1) continue;
      Edge e{a[0], a[1], b[0], b[1], static_cast<int>(std::max(f0, 0.0)),
             static_cast<int>(std::min(f1, static_cast<double>(H - 1)))};
      edges.push_back(e);
    }
  }
  if (edges.empty()) return;
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.r0 < b.r0; });
  int last = 0;
  for (const Edge& e : edges) last = std::max(last, e.r1);
  std::vector<const Edge*> active;
  std::vector<double> xs;
  std::size_t next = 0;
  for (int row = edges.front().r0; row <= last; ++row) {
    while (next < edges.size() && edges[next].r0 == row) active.push_back(&edges[next++]);
    active.erase(std::remove_if(active.begin(), active.end(), [row](const Edge* e) { return e->r1 < row; }),
                 active.end());
    if (active.empty()) {
      if (next < edges.size()) row = edges[next].r0 - 1;  // skip empty rows
      continue;
    }
    const double yc = row + 0.5;
    xs.clear();
    for (const Edge* e : active) xs.push_back(e->x0 + (yc - e->y0) * (e->x1 - e->x0) / (e->y1 - e->y0));
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Centres c + 0.5 in [xa, xb).
      const double c0 = std::max(std::ceil(xs[k] - 0.5), 0.0);
      const double c1 = std::min(std::ceil(xs[k + 1] - 0.5), static_cast<double>(W));
      if (c0 < c1) span(row, static_cast<int>(c0), static_cast<int>(c1));
    }
  }
}

// The rings of a visible region (outer boundary, then holes) in pixel coordinates, appended.
void region_rings(const Camera& camera, const VisibleRegion& reg, std::vector<Ring>& rings) {
  auto add = [&](const Polygon2& ring) {
    Ring r;
    r.reserve(ring.size());
    for (auto v = ring.vertices_begin(); v != ring.vertices_end(); ++v) r.push_back(camera.to_pixel(*v));
    rings.push_back(std::move(r));
  };
  add(reg.image.outer_boundary());
  for (auto h = reg.image.holes_begin(); h != reg.image.holes_end(); ++h) add(*h);
}

using shading::diffuse;
using shading::to_byte;

// Refuses a negative or non-finite ambient intensity or d0 (InputError naming the option).
void check_shading_options(const RasterOptions& opt) {
  if (!std::isfinite(opt.ambient) || opt.ambient < 0)
    throw InputError("", "ambient", "ambient intensity must be finite and >= 0");
  if (!std::isfinite(opt.d0) || opt.d0 < 0) throw InputError("", "d0", "d0 must be finite and >= 0");
}

// A W x H image filled with `background`.
Image blank_image(int W, int H, const std::array<std::uint8_t, 3>& background) {
  Image img;
  img.width = W;
  img.height = H;
  const std::size_t npix = static_cast<std::size_t>(W) * H;
  img.rgb.resize(npix * 3);
  for (std::size_t p = 0; p < npix; ++p)
    for (int c = 0; c < 3; ++c) img.rgb[p * 3 + c] = background[c];
  return img;
}

// The blank image of a drawing: the SVG's page (the drawing plus two margins; 1e-6 px of slack so
// that a fitted width comes out exact) and its world-to-pixel map. InputError over the pixel limit.
Image drawing_image(const drawing::Fit& ft, const std::array<std::uint8_t, 3>& background) {
  const double wd = std::ceil(2 * ft.margin + ft.draw_w - 1e-6), hd = std::ceil(2 * ft.margin + ft.draw_h - 1e-6);
  if (!(wd * hd <= static_cast<double>(kMaxRasterPixels))) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "image of %.0f x %.0f pixels is over the limit of %lld (lower the scale or the width)",
                  wd, hd, kMaxRasterPixels);
    throw InputError("", "raster size", buf);
  }
  Image img = blank_image(std::max(1, static_cast<int>(wd)), std::max(1, static_cast<int>(hd)), background);
  img.scale = ft.scale;
  img.u0 = ft.umin - ft.margin / ft.scale;
  img.w0 = ft.wmin - ft.margin / ft.scale;
  return img;
}

// A run of pixel centres (c, row), c0 <= c < c1, and a lit run with its diffuse term.
struct Run {
  int row, c0, c1;
};
struct LitRun {
  int row, c0, c1;
  std::array<double, 3> d;
};

// One face of a drawing, in pixels: its outline and its pieces, projected and fitted.
struct FacePixels {
  drawing::Projection proj;
  const drawing::Fit& ft;
  const Face& f;
  // The chart points lifted in interval arithmetic from their approximations (core/lift_frame.h),
  // the same operations as Face::lift's lazy construction, whose DAG per vertex was built only to
  // be converted to doubles (perf: 2.5 % of a 1,000-box city's command).
  detail::LiftFrame frame{f, false};

  Ring ring(const Polygon2& chart) const {
    Ring r;
    r.reserve(chart.size());
    for (auto v = chart.vertices_begin(); v != chart.vertices_end(); ++v) {
      const auto& a = CGAL::approx(*v);
      const std::array<double, 3> p = frame.lift(a.x(), a.y());
      const auto q = drawing::project(proj, p[0], p[1], p[2]);
      r.push_back({ft.x(q[0]), ft.y(q[1])});
    }
    return r;
  }
  /// The face's rings (outline, then its holes), for an even-odd fill.
  std::vector<Ring> outline() const {
    std::vector<Ring> rings;
    auto add = [&](const std::vector<Point3>& loop) {
      Ring r;
      r.reserve(loop.size());
      for (const auto& v : loop) {
        const auto q = drawing::project(proj, v);
        r.push_back({ft.x(q[0]), ft.y(q[1])});
      }
      rings.push_back(std::move(r));
    };
    add(f.vertices);
    for (const auto& h : f.holes) add(h);
    return rings;
  }
};

// The runs of face fi's lit pieces, map by map (in map order, so that the diffuse terms are
// summed in the lights' order), each with its map's diffuse term; maps whose term is zero add
// nothing and are skipped. Sorted by row, stably.
void lit_runs_of_face(const Scene& scene, const std::vector<OcclusionMap>& maps, int fi, const FacePixels& px,
                      double d0, int W, int H, std::vector<LitRun>& out) {
  out.clear();
  std::vector<Ring> rings;
  for (const OcclusionMap& m : maps) {
    const FaceOcclusion& fs = m.faces[fi];
    if (fs.exposed.empty()) continue;
    const auto d = diffuse(scene, px.f, scene.lights[m.light], d0);
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
    for (const PolygonWithHoles2& piece : fs.exposed) {
      rings.clear();
      rings.push_back(px.ring(piece.outer_boundary()));
      for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) rings.push_back(px.ring(*h));
      fill_even_odd(rings, W, H, [&](int row, int c0, int c1) { out.push_back({row, c0, c1, d}); });
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const LitRun& a, const LitRun& b) { return a.row < b.row; });
}

// Writes the pixels of one face: row by row (face runs come in row order), zero the row buffer
// `acc` (W · 3 doubles) over the face's runs, add the lit runs of the row (outside the face's runs
// the buffer is never read, and is zeroed before its next use), then colour · (ambient + sum).
void shade_face(Image& img, const Material& mat, double ambient, const std::vector<Run>& face_runs,
                const std::vector<LitRun>& lit_runs, std::vector<double>& acc) {
  const int W = img.width;
  const double amb = mat.kt * ambient;
  std::size_t li = 0;
  for (std::size_t a = 0; a < face_runs.size();) {
    const int row = face_runs[a].row;
    std::size_t b = a;
    while (b < face_runs.size() && face_runs[b].row == row) ++b;
    for (std::size_t r = a; r < b; ++r)
      std::fill(acc.begin() + face_runs[r].c0 * 3, acc.begin() + face_runs[r].c1 * 3, 0.0);
    while (li < lit_runs.size() && lit_runs[li].row < row) ++li;
    for (; li < lit_runs.size() && lit_runs[li].row == row; ++li) {
      const LitRun& L = lit_runs[li];
      for (int c = L.c0; c < L.c1; ++c)
        for (int ch = 0; ch < 3; ++ch) acc[c * 3 + ch] += L.d[ch];
    }
    for (std::size_t r = a; r < b; ++r) {
      for (int c = face_runs[r].c0; c < face_runs[r].c1; ++c) {
        std::uint8_t* out = &img.rgb[(static_cast<std::size_t>(row) * W + c) * 3];
        for (int ch = 0; ch < 3; ++ch) out[ch] = to_byte(mat.color[ch] * (amb + acc[c * 3 + ch]));
      }
    }
    a = b;
  }
}

}  // namespace

Image rasterize_shadows(const Scene& scene, const std::vector<OcclusionMap>& maps, const RasterOptions& opt) {
  const drawing::Projection proj = drawing::parse_projection(opt.view);
  check_shading_options(opt);
  if (!std::isfinite(opt.scale) || opt.scale < 0)
    throw InputError("", "scale", "scale must be finite and >= 0 (0 = fit into the width)");
  detail::check_map_faces("rasterize_shadows", scene, maps);
  detail::check_map_lights("rasterize_shadows", scene, maps);

  const drawing::Layout lay = drawing::layout(scene, proj);
  const drawing::Fit ft = drawing::fit(lay, opt.scale * scene.unit, opt.width);  // opt.scale: per real unit
  Image img = drawing_image(ft, opt.background);
  const int W = img.width, H = img.height;
  std::vector<Run> face_runs;
  std::vector<LitRun> lit_runs;
  std::vector<double> acc(static_cast<std::size_t>(W) * 3);  // diffuse sum of one row
  for (const int fi : lay.order) {
    const Face& f = scene.faces[fi];
    const FacePixels px{proj, ft, f};
    lit_runs_of_face(scene, maps, fi, px, opt.d0, W, H, lit_runs);
    face_runs.clear();
    fill_even_odd(px.outline(), W, H,
                  [&](int row, int c0, int c1) { face_runs.push_back({row, c0, c1}); });
    shade_face(img, scene.meshes.at(f.mesh_id).material, opt.ambient, face_runs, lit_runs, acc);
  }
  return img;
}

Image rasterize_view(const Scene& scene, const Camera& camera, const VisibleMap& map,
                     const RasterOptions& opt) {
  check_shading_options(opt);
  const double wd = camera.width, hd = camera.height;
  if (!(wd >= 1 && hd >= 1 && wd * hd <= static_cast<double>(kMaxRasterPixels))) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "image of %.0f x %.0f pixels is outside 1 .. %lld pixels", wd, hd,
                  kMaxRasterPixels);
    throw InputError("", "raster size", buf);
  }
  Image img = blank_image(camera.width, camera.height, opt.background);
  const int W = img.width, H = img.height;

  // The lights of the flags: VisibleMap::shadows[l].light.
  std::vector<int> lights;
  for (const OcclusionMap& m : map.shadows) lights.push_back(m.light);
  std::vector<int> shade_of(scene.faces.size(), -1);
  std::vector<shading::FaceShade> shades;

  std::vector<Ring> rings;
  for (const VisibleRegion& reg : map.regions) {
    if (reg.face < 0 || reg.face >= static_cast<int>(scene.faces.size()))
      throw std::invalid_argument("rasterize_view: region names face " + std::to_string(reg.face) +
                                  ", the scene has " + std::to_string(scene.faces.size()));
    int& si = shade_of[reg.face];
    if (si < 0) {
      si = static_cast<int>(shades.size());
      shades.push_back(shading::face_shade(scene, scene.faces[reg.face], lights, opt.ambient, opt.d0));
    }
    const std::array<std::uint8_t, 3> c = shades[si].bytes(reg.lit);
    rings.clear();
    region_rings(camera, reg, rings);
    fill_even_odd(rings, W, H, [&](int row, int c0, int c1) {
      std::uint8_t* out = &img.rgb[(static_cast<std::size_t>(row) * W + c0) * 3];
      for (int x = c0; x < c1; ++x, out += 3) {
        out[0] = c[0];
        out[1] = c[1];
        out[2] = c[2];
      }
    });
  }
  return img;
}

RegionPixels region_pixels(const Camera& camera, const VisibleMap& map) {
  RegionPixels out;
  out.width = camera.width;
  out.height = camera.height;
  const int W = out.width, H = out.height;
  out.region.assign(static_cast<std::size_t>(W) * H, -1);
  out.boundary.assign(static_cast<std::size_t>(W) * H, 0);
  std::vector<Ring> rings;
  auto mark = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < W && y < H) out.boundary[static_cast<std::size_t>(y) * W + x] = 1;
  };
  for (std::size_t ri = 0; ri < map.regions.size(); ++ri) {
    const VisibleRegion& reg = map.regions[ri];
    rings.clear();
    region_rings(camera, reg, rings);
    fill_even_odd(rings, W, H, [&](int row, int c0, int c1) {
      int* o = &out.region[static_cast<std::size_t>(row) * W + c0];
      for (int x = c0; x < c1; ++x) *o++ = static_cast<int>(ri);
    });
    // Boundary pixels: every pixel whose closed square an edge meets (its x range per row of
    // pixels), the ranges widened by 1e-9 px against the rounding of the vertices to doubles.
    constexpr double e = 1e-9;
    for (const Ring& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Pt a = r[k], b = r[(k + 1) % r.size()];
        ++out.edges;
        out.boundary_length += std::hypot(b[0] - a[0], b[1] - a[1]);
        out.boundary_cells_bound += std::abs(b[0] - a[0]) + 2 * std::abs(b[1] - a[1]) + 6;
        const double ylo = std::min(a[1], b[1]), yhi = std::max(a[1], b[1]);
        auto x_at = [&](double y) { return a[1] == b[1] ? a[0] : a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]); };
        const int r0 = std::max(static_cast<int>(std::floor(ylo - e)), 0);
        const int r1 = std::min(static_cast<int>(std::floor(yhi + e)), H - 1);
        for (int row = r0; row <= r1; ++row) {
          const double y0 = std::clamp(static_cast<double>(row), ylo, yhi), y1 = std::clamp(row + 1.0, ylo, yhi);
          const double xa = a[1] == b[1] ? std::min(a[0], b[0]) : std::min(x_at(y0), x_at(y1));
          const double xb = a[1] == b[1] ? std::max(a[0], b[0]) : std::max(x_at(y0), x_at(y1));
          for (int x = std::max(static_cast<int>(std::floor(xa - e)), 0); x <= std::min(static_cast<int>(std::floor(xb + e)), W - 1); ++x)
            mark(x, row);
        }
      }
  }
  for (char b : out.boundary) out.boundary_pixels += b;
  return out;
}

}  // namespace sciagraph
