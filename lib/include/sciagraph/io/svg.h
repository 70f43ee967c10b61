// io/svg.h — the shadow map as an SVG drawing (vector, layered, ids per face).
//
// Input: the scene, its shadow maps (one per light) and a view. Output: an SVG file with, per
// light, layers <g id="faces">, <g id="lit-L">, <g id="shadow-L">; one <path> per piece with
// data-face-id / data-mesh-id / data-light-id attributes, fill-rule="evenodd" for holes; a legend
// and a scale bar. Views: "plan" (top orthographic, looking down -z), "front" (looking +y),
// "back" (-y), "left" (+x), "right" (-x), "oblique" (cavalier, 45°). Faces are drawn back to front
// along the view direction (the exact visible map is the view pass's job); faces turned away from
// the viewer are culled. Coordinates are converted to double here, at the end.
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
