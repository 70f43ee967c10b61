// drawing.h (private) — the 2D views of the shadow-map writers: projection, culling, painter's
// order and the fit of the drawing into a width. Shared by io/svg.cpp and raster.cpp so that the
// SVG and the PNG of the same view and width line up pixel for pixel.
//
// Views (screen x right, y down, scene units): see io/svg.h. Culling is an exact sign test on
// the exact normal (faces turned away from the viewer or edge-on are culled; two-sided faces
// only when edge-on); the order is back to front by the farthest vertex along the view
// direction, ties by face index. Everything after the sign test is double.
#pragma once

#include "sciagraph/core/scene.h"

#include <array>
#include <string>
#include <vector>

namespace sciagraph::drawing {

enum class Projection { Plan, Front, Back, Left, Right, Oblique };

/// "plan" | "front" | "back" | "left" | "right" | "oblique". \throws InputError (element "view").
Projection parse_projection(const std::string& v);

/// Human-readable name of the view (legend text).
const char* projection_caption(Projection v);

/// Screen coordinates (x right, y down; scene units) of a 3D point.
std::array<double, 2> project(Projection v, double x, double y, double z);
/// Idem for an exact point, converted to double first.
std::array<double, 2> project(Projection v, const Point3& p);

/// Distance along the viewing direction (larger = farther from the viewer), up to a positive factor.
double depth(Projection v, double x, double y, double z);

/// Exact sign of n·d, d the viewing direction (the viewer looks along d).
int facing_sign(Projection v, const Vector3& n);

/// Is face f drawn in view v (not culled)?
bool is_drawn(Projection v, const Scene& scene, const Face& f);

/// The faces drawn in a view, back to front, and the screen bounds of their vertices.
struct Layout {
  std::vector<int> order;  ///< indices into Scene::faces, farthest first, ties by index
  double umin = 0, umax = 1, wmin = 0, wmax = 1;  ///< screen bounds (0..1 when nothing is drawn)
};
Layout layout(const Scene& scene, Projection v);

/// Screen (scene units) to pixels: x = margin + (u − umin)·scale, y = margin + (w − wmin)·scale.
struct Fit {
  double margin = 20;  ///< pixels around the drawing
  double scale = 1;    ///< pixels per scene unit
  double umin = 0, wmin = 0;
  double draw_w = 0, draw_h = 0;  ///< size of the drawing in pixels (without margins)
  double x(double u) const { return margin + (u - umin) * scale; }
  double y(double w) const { return margin + (w - wmin) * scale; }
};

/// scale > 0: that many pixels per unit; else the drawing fitted into `width` pixels (width <= 0
/// means 1000) less two margins, and very tall drawings limited to 4 × that height.
Fit fit(const Layout& lay, double scale, int width);

}  // namespace sciagraph::drawing
