// io/svg.h — the shadow map as an SVG drawing (vector, layered, ids per face).
//
// Input: the scene, its shadow maps (one per light) and a view. Output: an SVG file.
// Structure: <g id="faces"> holds one <g id="face-N" class="face" data-face-id data-part
// data-mesh-id> per drawn face (N = index in Scene::faces), in drawing order; inside it, one
// <g id="face-N-light-L" class="light light-L" data-light-id data-state> per map, holding one
// <path> per piece (class "piece lit lit-L" or "piece shadow shadow-L", data-face-id /
// data-mesh-id / data-light-id, fill-rule="evenodd", d = outer ring then hole rings), then the
// face outline. Grouping per face (not per light) keeps the painter's order right; the per-light
// layers are selectable through the classes. Several lights: the first map paints the face (lit
// pieces in the material colour shaded by 0.7 + 0.3·max(0, n̂·l̂) for a sun, shadow pieces in a
// darker solid colour); every further map adds its shadow pieces as a translucent overlay (one
// colour per light, opacity 0.35, so overlapping shadows read darker) and keeps its lit pieces
// as unfilled paths. Then a scale bar (1, 2 or 5 × 10^k scene units) and a legend (title, view,
// faces drawn, one line per light with its swatches); the viewBox is fitted to the drawing plus
// a 20 px margin (scale = opt.scale px per unit, or the drawing fitted into opt.width).
// Views (screen x right, y down): "plan" (x, −y): looking down −z, north up; "front" looking +y
// (x, −z); "back" looking −y (−x, −z); "left" looking +x (−y, −z); "right" looking −x (y, −z);
// "oblique": plan oblique, cavalier 45° — the plan at true shape, heights at true length drawn
// up-right at 45°: (x + z cos45°, −(y + z sin45°)); seen from the south-west and above (view
// direction (cos45°, sin45°, −1)), so roofs and south- and west-facing walls show.
// Faces turned away from the viewer (exact sign of n·view direction ≥ 0; edge-on faces too, e.g.
// walls in the plan) are culled, except that two-sided faces are culled only edge-on. The rest
// is drawn back to front by its farthest vertex along the view direction, ties by face index
// (the exact visible map is the view pass's job). Coordinates are lifted exactly
// (Face::lift) and converted to double here, at the end.
#pragma once

#include "sciagraph/shadows.h"

#include <string>
#include <vector>

namespace sciagraph::io {

struct SvgOptions {
  std::string view = "plan";
  double scale = 0;   ///< pixels per scene unit; 0 = fit into width
  int width = 1000;
  std::string title;  ///< shown in the legend
};

/// Write `maps` of `scene` as SVG to `path`. \throws InputError on an unknown view or an
/// unwritable path.
void write_shadows_svg(const std::string& path, const Scene& scene,
                       const std::vector<ShadowMap>& maps, const SvgOptions& opt = {});

}  // namespace sciagraph::io
