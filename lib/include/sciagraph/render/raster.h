// raster.h — the shadow map as a flat-shaded raster image (for PNG output, io/png.h).
//
// Inputs: the scene, its shadow maps (OcclusionMap::light names the light of each) and a drawing
// projection (RasterOptions::view), the shadow-map drawings' of render/drawing.h (plan, front,
// back, left, right, oblique), with the same culling (exact sign of n·viewing direction), the
// same painter's order (back to front by the farthest vertex, ties by face index) and the same
// fit as io/svg.h's shadows.svg: a 20 px margin and `scale` px per unit, or the drawing fitted
// into `width` px, so the SVG and the PNG of one projection and width line up (PNG pixel (x, y)
// covers SVG user units [x, x+1] × [y, y+1]; the PNG has no legend or scale bar) and have the
// same colours region by region. Output: an 8-bit RGB image, white where no face is drawn. Shading, flat per face and per
// piece (the lecture's model without specular term): colour = C · (kt·It + Σ kr·IZ·Lc·max(0, n̂·l̂)
// / a), per channel, clamped to [0, 1], rounded to a byte (no gamma: colours are written as
// given, as in the SVG); C, kt, kr from the face's material, It = `ambient`, IZ and Lc the
// light's intensity and colour; the sum runs over the maps whose lit pieces contain the pixel
// centre (render/shading.h, shared with the SVG writers); l̂ toward the light from the face's area centroid; a = 1 for a sun, a = d + d0 for a
// point light, d the distance from the light to the centroid; |n̂·l̂| for a two-sided face. With
// no map, faces get the ambient term only. Exact and approximate: the pieces are the exact map;
// the raster is a floating-point image of it: each vertex is lifted exactly, converted to double
// and projected; pixel centres are sampled (no antialiasing), and a pixel takes the colour of the
// piece covering its centre (scanline fill, even-odd rule, half-open so that pieces sharing an
// edge neither overlap nor leave gaps), faces drawn back to front as in the SVG. So pixel counts
// approximate exact areas to within about the boundary length in pixels, and the painter's order
// is the SVG's heuristic, not the exact visible map (the view pass's job).
// `rasterize_view` rasterizes the view pass's exact visible-face map instead (visibility.h): an
// image of the camera's width × height, pixel (x, y) covering [x, x+1] × [y, y+1] of
// Camera::to_pixel (so it lines up with io/svg.h's view.svg and painter.svg, whose viewBox is the same), each
// region filled at pixel centres (same scanline fill) with the colour above for its lit flags
// (VisibleRegion::lit[l] for the light of VisibleMap::shadows[l]). Regions are disjoint: no order.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/light/occlusion.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sciagraph {

struct Camera;
struct VisibleMap;

/// An 8-bit RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width · height · 3 bytes
  /// World-to-pixel map of the drawing: pixel coordinates (x right, y down; pixel (i, j) spans
  /// [i, i+1] × [j, j+1]) of page point (u, w) (render/drawing.h's project, scene units) are
  /// ((u − u0)·scale, (w − w0)·scale).
  double scale = 0;
  double u0 = 0, w0 = 0;

  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t k = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

struct RasterOptions {
  std::string view = "plan";  ///< drawing projection: plan | front | back | left | right | oblique (render/drawing.h)
  int width = 1000;           ///< fit the drawing into this width (px) when scale = 0
  double scale = 0;           ///< pixels per real unit (Scene::unit scene units); 0 = fit into width
  double ambient = 1.0;       ///< It, ambient intensity (>= 0)
  double d0 = 1.0;            ///< point-light attenuation offset: divide by d + d0 (>= 0)
  std::array<std::uint8_t, 3> background{255, 255, 255};
};

/// Largest image rasterize_shadows makes, in pixels.
constexpr long long kMaxRasterPixels = 1LL << 26;

/// Rasterize `maps` of `scene` (see the contract above).
/// \throws InputError on an unknown view (element "view"), a negative or non-finite ambient, d0
/// or scale, or an image over kMaxRasterPixels; std::invalid_argument when a map does not match the
/// scene (face count, light index).
Image rasterize_shadows(const Scene& scene, const std::vector<OcclusionMap>& maps,
                        const RasterOptions& opt = {});

/// Rasterize the visible-face map `map` of `camera` (see the contract above). Reads `ambient`,
/// `d0` and `background` of `opt`; the image is camera.width × camera.height (Image::scale = 0:
/// no world-to-pixel map of a 2D view). \throws InputError on a negative or non-finite ambient or
/// d0, or an image over kMaxRasterPixels; std::invalid_argument when a region names a face that is
/// not in the scene.
Image rasterize_view(const Scene& scene, const Camera& camera, const VisibleMap& map,
                     const RasterOptions& opt = {});

/// Which region of the visible-face map covers each pixel centre (the same scanline fill as
/// rasterize_view), and which pixels a region boundary crosses — for comparisons with methods that
/// sample pixel centres (the ray tracer, trace/crosscheck.h). A pixel is a boundary pixel when an
/// edge of a region ring (converted to pixel doubles) meets its closed square (widened by 1e-9 px
/// for the rounding of the vertices): the centre of an unmarked pixel is at least half a pixel from
/// every boundary, so its exact region is the one filled here. A segment with extents (dx, dy)
/// meets at most |dy| + 3 rows of squares (widening included) and in each row at most its x extent
/// there + 2 squares, so at most |dx| + 2|dy| + 6: `boundary_cells_bound` sums that over the
/// edges, a bound on `boundary_pixels`.
struct RegionPixels {
  int width = 0, height = 0;
  std::vector<int> region;     ///< per pixel: index in VisibleMap::regions, -1 = none
  std::vector<char> boundary;  ///< per pixel: 1 where a boundary passes (see above)
  long long boundary_pixels = 0, edges = 0;
  double boundary_length = 0;       ///< total length of the region rings, pixels
  double boundary_cells_bound = 0;  ///< Σ over edges (|dx| + 2|dy| + 6) ≥ boundary_pixels
};
RegionPixels region_pixels(const Camera& camera, const VisibleMap& map);

}  // namespace sciagraph
