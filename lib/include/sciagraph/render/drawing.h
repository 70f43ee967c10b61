// render/drawing.h — the 2D drawing projections of the shadow-map writers (shadows.svg through
// io/svg.h's write_shadows_svg, shadows.png through raster.h's rasterize_shadows): the projection
// of a named parallel view to the page, culling, the painter's order and the fit of the drawing
// into a width. One implementation for both, so that the SVG and the PNG of one projection and
// width line up pixel for pixel. (The observer's pass — cameras, the exact visible map — is
// view/; these drawings are the light pass's pictures and make no visibility claim.)
//
// Projections (page x right, y down, scene units), by the named views of view/camera.h
// (named_views(), the entries with `drawing` set): plan (x, −y), looking down −z; front (x, −z),
// looking +y; back (−x, −z), looking −y; left (−y, −z), looking +x; right (y, −z), looking −x;
// oblique (x + z cos45°, −(y + z sin45°)), the cavalier plan oblique looking along
// (cos45°, sin45°, −1). Culling is an exact sign test on the exact normal (faces turned away from
// the viewer or edge-on are culled; two-sided faces only when edge-on); the order is back to
// front by the farthest vertex along the viewing direction, ties by face index. Everything after
// the sign test is double.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/view/camera.h"

#include <array>
#include <string>
#include <vector>

namespace sciagraph::drawing {

/// The drawing projections: the named views of view/camera.h that have a drawing, in the table's
/// order.
enum class Projection { Plan, Front, Back, Left, Right, Oblique };

/// The entry of view/camera.h's named_views() that `v` draws.
const NamedView& named_view(Projection v);

/// "plan" | "front" | "back" | "left" | "right" | "oblique" (the names of named_views() with a
/// drawing). \throws InputError (element "view") on any other name.
Projection parse_projection(const std::string& v);

/// Human-readable name of the projection (legend text): its named view's caption.
const char* projection_caption(Projection v);

/// Page coordinates (x right, y down; scene units) of a 3D point.
std::array<double, 2> project(Projection v, double x, double y, double z);
/// Idem for an exact point, converted to double first.
std::array<double, 2> project(Projection v, const Point3& p);

/// Distance along the viewing direction (larger = farther from the viewer), up to a positive factor.
double depth(Projection v, double x, double y, double z);

/// Exact sign of n·d, d the viewing direction (the viewer looks along d).
int facing_sign(Projection v, const Vector3& n);

/// Is face f drawn in projection v (not culled)?
bool is_drawn(Projection v, const Scene& scene, const Face& f);

/// The faces drawn in a projection, back to front, and the page bounds of their vertices.
struct Layout {
  std::vector<int> order;  ///< indices into Scene::faces, farthest first, ties by index
  double umin = 0, umax = 1, wmin = 0, wmax = 1;  ///< page bounds (0..1 when nothing is drawn)
};
Layout layout(const Scene& scene, Projection v);

/// Page (scene units) to pixels: x = margin + (u − umin)·scale, y = margin + (w − wmin)·scale.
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
