// io/view.h — the observer's pass written out: the visible-face map as SVG and VTK, the
// painter's picture as SVG, the depth order and the light occlusion graphs as JSON.
//
// Inputs: the scene, its ExactCamera (camera.h), the VisibleMap of the view pass (visibility.h),
// its DepthOrder (depth_order.h), and per light a ShadowMap (VisibleMap::shadows; flags
// VisibleRegion::lit[l] refer to the light of shadows[l]). Outputs:
// - `write_view_svg`: the visible-face map in pixel coordinates (viewBox = camera width ×
//   height; ExactCamera::to_pixel of every exact vertex of VisibleRegion::image). Layers per mesh
//   (<g id="mesh-M">), inside them one <g id="face-N"> per face (N = index in Scene::faces) with
//   one <path class="region …"> per region (fill-rule evenodd; data-face-id, data-part,
//   data-mesh-id, data-lit = "1,0,…" per light; classes lit-L / shadow-L per light, and "lit"
//   when lit by some light, else "shadow"), flat-shaded by shading_flat's formula (ambient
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
// - `write_view_vtp`: every region as polygon cells in 3D (VisibleRegion::chart lifted exactly by
//   Face::lift; a region with holes split into convex hole-free cells). Cell data: face_id, part,
//   mesh_id, lit_L (1/0) per light L and `lit` (= lit_0, only when there are lights),
//   visible_area (3D area of the cell, double; summed per face it is FaceVisibility::visible_area).
//   Field data: light_names.
// - `write_depth_order_json`: nodes (piece, face index, face_id, part, mesh_id, split), edges
//   [j, i] (piece j hides part of piece i), order, cycles (face indices and face ids), splits,
//   resolved; per light the occlusion graph from FaceShadow::occluders: edges [occluder face_id,
//   receiver face_id] (deduplicated, sorted) and face_edges [occluder index, receiver index].
// Exactness: geometry is exact up to the writers, which convert to double at the end (pixels,
// VTK points); colours are doubles. Every writer throws InputError(path, "", "cannot write") on
// an unwritable path and std::invalid_argument when its inputs do not match the scene.
#pragma once

#include "sciagraph/camera.h"
#include "sciagraph/depth_order.h"
#include "sciagraph/visibility.h"

#include <string>
#include <vector>

namespace sciagraph::io {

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
void write_view_svg(const std::string& path, const Scene& scene, const ExactCamera& camera,
                    const VisibleMap& map, const ViewSvgOptions& opt = {});

/// The painter's picture: `order`'s pieces back to front with their shadows (`shadows`: one map
/// per light, VisibleMap::shadows).
void write_painter_svg(const std::string& path, const Scene& scene, const ExactCamera& camera,
                       const DepthOrder& order, const std::vector<ShadowMap>& shadows,
                       const ViewSvgOptions& opt = {});

/// The visible regions as VTK PolyData (.vtp).
void write_view_vtp(const std::string& path, const Scene& scene, const VisibleMap& map);

/// The depth order and the per-light occlusion graphs as JSON.
void write_depth_order_json(const std::string& path, const Scene& scene, const DepthOrder& order,
                            const std::vector<ShadowMap>& light_maps);

}  // namespace sciagraph::io
