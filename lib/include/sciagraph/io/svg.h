// io/svg.h — the light pass's shadow map and the observer's pass's pictures as SVG drawings
// (vector, layered, ids per face).
//
// `write_shadows_svg` (shadows.svg). Input: the scene, its shadow maps (one per light) and a
// drawing projection (SvgOptions::view: plan, front, back, left, right or oblique — the 2D
// projections of render/drawing.h, with its culling, back-to-front order and fit, shared with
// shadows.png). Output: an SVG file. Structure: <g id="faces"> holds one <g id="face-N"
// class="face semantic-S type-T" data-face-id data-part data-mesh-id data-mesh data-object
// data-object-type data-semantic> per drawn face (N = index in Scene::faces; the city classes and
// attributes only where known), in drawing order; inside it, one <g id="face-N-light-L"
// class="light light-L" data-light-id data-state> per map, holding one <path> per piece (id
// face-N-light-L-lit-K / -shadow-K, class "piece lit lit-L" or "piece shadow shadow-L",
// data-face-id / data-mesh-id / data-light-id,
// fill-rule="evenodd", d = outer ring then hole rings), then the face outline. Grouping per face
// (not per light) keeps the painter's order right; the per-light layers are selectable through
// the classes. Colours are shadows.png's, region by region: render/shading.h's flat formula
// C·(kt·It + Σ kr·IZ·Lc·max(0, n̂·l̂)/a) over the lights that reach the region, It =
// SvgOptions::ambient, a = d + SvgOptions::d0 for a point light (the same bytes as the raster
// for the same options; PNG pixel (x, y) covers user units [x, x+1] × [y, y+1]). Several lights:
// the first map paints the face — its lit pieces in C·(kt·It + light 0's term), its shadow pieces
// in C·kt·It; every further map L keeps its pieces as unfilled paths (for selection) and then
// overlays, opaque, the cells of the face that light L reaches, each split by the lights before
// it (id face-N-light-L-cell-K, class "cell lit lit-0 shadow-1 …", data-lit = "1,0,…,1" for
// lights 0..L), in the colour of the lights 0..L that reach it. So after the groups of lights
// 0..L the picture is that of those lights alone (hiding the groups of the last lights removes
// their light), and after the last group every region has its final colour. The cells are cut
// exactly (Booleans in the face's chart). No map: each face in its ambient colour C·kt·It. Then a
// scale bar (1, 2 or 5 × 10^k scene units) and a legend (title, projection, faces drawn, one line
// per light; light 0's with swatches of the default material lit at unit intensity and in
// shadow); the viewBox is fitted to the drawing plus a 20 px margin (scale = opt.scale px per
// unit, or the drawing fitted into opt.width). Coordinates are lifted exactly (Face::lift) and
// converted to double here, at the end.
//
// The observer's pass:
// - `write_view_svg`: the visible-face map in pixel coordinates (viewBox = camera width ×
//   height; Camera::to_pixel of every exact vertex of VisibleRegion::image). Layers per mesh
//   (<g id="mesh-M">), inside them one <g id="face-N"> per face (N = index in Scene::faces; city
//   classes and data-object / data-object-type / data-semantic as for shadows.svg) with
//   one <path class="region …"> per region (fill-rule evenodd; data-face-id, data-part,
//   data-mesh-id, data-lit = "1,0,…" per light; classes lit-L / shadow-L per light, and "lit"
//   when lit by some light, else "shadow"), flat-shaded by render/shading.h's formula (ambient
//   kt·It plus, per light that lights the region, kr·IZ·max(0, n̂·l̂), divided by d + d0 for a
//   point light, d from the light to the face's centroid). Then optionally every face's full
//   outline clipped to the frustum, dashed (hidden edges, the drafting convention: above the fills,
//   below the visible edges, so that they show where they run behind surfaces), then the visible
//   edges: the boundary rings (outer and holes) of each face's visible part, FaceVisibility::visible.
//   A legend (title, camera, counts, one line per light) sits in the top-left corner.
// - `write_painter_svg`: the lecture's method, literally: every DepthOrder piece drawn whole, in
//   DepthOrder::order (farthest first), its chart polygon clipped exactly to the camera's frustum
//   planes (in the face's plane, before projecting, so pieces partly behind a perspective eye
//   project correctly), filled with its colour when lit by every light that faces it, then the
//   cells of the piece that some such light does not reach (its shadow polygons, intersected with
//   the piece; one cell per combination of lights for several lights) on top, each in its own
//   colour, then the piece's outline where it runs along the face's boundary (split lines are not
//   edges). Same colours and stroke as the map, so both pictures rasterize alike where the order is
//   right.
// Exactness: geometry is exact up to the writers, which convert to double at the end (pixels,
// VTK points); colours are doubles. Every writer throws InputError(path, "", "cannot write") on
// an unwritable path and std::invalid_argument when its inputs do not match the scene.
#pragma once

#include "sciagraph/light/occlusion.h"
#include "sciagraph/view/visibility.h"
#include "sciagraph/view/depth_order.h"
#include "sciagraph/view/camera.h"

#include <string>
#include <vector>

namespace sciagraph::io {

struct SvgOptions {
  std::string view = "plan";  ///< drawing projection: plan | front | back | left | right | oblique
  double scale = 0;           ///< pixels per real unit (Scene::unit scene units); 0 = fit into width
  int width = 1000;
  std::string title;          ///< shown in the legend
  double ambient = 1.0;       ///< It (>= 0), as RasterOptions::ambient
  double d0 = 1.0;            ///< point-light attenuation offset (>= 0), as RasterOptions::d0
};

/// Write `maps` of `scene` as SVG to `path` (see the contract above). \throws InputError on an
/// unknown view (element "view"), a negative or non-finite ambient or d0, or an unwritable path;
/// std::invalid_argument when a map's face count is not the scene's.
void write_shadows_svg(const std::string& path, const Scene& scene,
                       const std::vector<OcclusionMap>& maps, const SvgOptions& opt = {});

struct ViewSvgOptions {
  std::string title;          ///< legend title (default "sciagraph view" / "sciagraph painter's view")
  bool hidden_edges = false;  ///< draw every face's outline dashed (hidden edges)
  bool edges = true;          ///< draw the visible edges (map) / piece outlines (painter)
  bool legend = true;         ///< legend box in the top-left corner
  double ambient = 1.0;       ///< It
  double d0 = 1.0;            ///< point-light attenuation offset
  double edge_width = 0.8;    ///< stroke width of visible edges, pixels
};

/// The visible-face map as SVG (see the contract above).
void write_view_svg(const std::string& path, const Scene& scene, const Camera& camera,
                    const VisibleMap& map, const ViewSvgOptions& opt = {});

/// The painter's picture: `order`'s pieces back to front with their shadows (`shadows`: one map
/// per light, VisibleMap::shadows).
void write_painter_svg(const std::string& path, const Scene& scene, const Camera& camera,
                       const DepthOrder& order, const std::vector<OcclusionMap>& shadows,
                       const ViewSvgOptions& opt = {});

}  // namespace sciagraph::io
