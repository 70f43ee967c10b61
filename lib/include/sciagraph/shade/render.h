// shade/render.h — the raster back end: the exact visible-face map shaded into an image.
//
// Inputs: the scene, the camera, the view pass's exact visible-face map (view/visibility.h) and
// render options. Each pixel takes its face and its lit / shadow state per light from the exact
// regions; the 3D point under a pixel is recovered on the face's plane (the line of sight in
// doubles, Camera::line_of_sight's formula) and shaded in double precision (Eigen) with the
// lecture's models (shade/lighting.h) and textures (shade/texture.h). So a shadow edge is where
// the exact geometry puts it: no acne, no peter-panning, no bias.
// Coverage (antialiasing): Antialias::Analytic — the exact area of each pixel covered by each
// region polygon (converted to pixel doubles), by signed-area accumulation along its edges as font
// rasterizers do, then a prefix sum per row; a pixel is Σ_regions coverage · shade(region, pixel
// centre) + (1 − Σ coverage) · background. Regions are disjoint and cover the faces' union, so the
// weights of a pixel inside it sum to 1 (up to rounding). Antialias::None — one sample at the pixel
// centre (half-open even-odd rule: each centre belongs to exactly one region); Supersample n — n×n
// centre samples per pixel, averaged. Shading methods (Shading): Flat — one normal per face, the
// light's geometry at the face's area centroid (the lecture's constant shading); Gouraud — per face
// corner the ambient term and each light's term from vertex normals (shade/normals.h, crease
// angle), interpolated along the face's edges to the scanline's crossings (IA, IB) and along the
// scanline between them (IP = IA + (IB − IA)(x − xA)/(xB − xA), incrementally per pixel), each
// light's term switched on only inside its lit regions, so interpolation never crosses a shadow
// boundary; Phong — the normals interpolated the same way and lit per pixel. Transparency: the
// overlays of transparent faces (VisibleMap::overlays, back to front) are composited over what is
// behind, I = kp·Ib + (1 − kp)·I0 per covered pixel. Light through glass: a region's per-light
// transmission factor (VisibleRegion::transmit, when present) scales that light's term.
// Output: a linear-light float RGB image; `encode` applies exposure, the tone map and the sRGB
// transfer function and quantizes to 8 or 16 bits (background colours are given in sRGB).
// Skip what is not used: no specular term where kz = 0 (lighting.h), no texture lookups without
// textures, no compositing without overlays, nothing for faces the map says are hidden (they have
// no regions), the flat colour of an untextured region computed once per region.
// Work: rows in bands over threads (`threads`, 0 = every core); the exact map is converted to
// doubles first, in this thread; the shading reads only doubles.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/render/raster.h"
#include "sciagraph/shade/lighting.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sciagraph {
struct Camera;
struct VisibleMap;
}  // namespace sciagraph

namespace sciagraph::shade {

class Textures;

enum class Shading { Flat, Gouraud, Phong };
enum class Antialias { Analytic, None, Supersample };
enum class ToneMap { Clamp, Reinhard };

/// "flat" | "gouraud" | "phong"; "analytic" | "none" | "ss2".."ss16" (n = the number);
/// "clamp" | "reinhard". \throws InputError (element = `what`) on anything else.
Shading parse_shading(const std::string& s, const std::string& what = "shading");
Antialias parse_antialias(const std::string& s, int& samples, const std::string& what = "antialias");
ToneMap parse_tone_map(const std::string& s, const std::string& what = "tone-map");
const char* to_string(Shading s);
const char* to_string(ToneMap t);

struct RenderOptions {
  Shading shading = Shading::Phong;
  Antialias antialias = Antialias::Analytic;
  int samples = 4;                 ///< Supersample: n (n×n per pixel), 2..16
  double crease_deg = 30;          ///< Gouraud / Phong: sharper edges keep their faces' normals
  double exposure = 1.0;           ///< linear scale before the tone map (> 0)
  ToneMap tone_map = ToneMap::Clamp;
  double white = 4.0;              ///< Reinhard: the linear value that maps to 1 (> 0)
  bool srgb = true;                ///< false: the linear values written as they are (no gamma)
  int bits = 8;                    ///< 8 or 16 per channel (PNG)
  std::array<std::uint8_t, 3> background{255, 255, 255};  ///< sRGB bytes
  bool textures = true;            ///< false: materials' textures ignored (benchmark: feature off)
  bool transparency = true;        ///< false: overlays ignored
  int threads = 0;                 ///< 0 = every core
  /// The scene's It and d0 (Scene::ambient / d0) unless overridden (< 0 = the scene's).
  double ambient = -1, d0 = -1;
  /// Point lights: d + d0 or r² (the scene file's "shading.attenuation").
  Attenuation attenuation = Attenuation::Linear;
};

struct RenderStats {
  long long pixels = 0;          ///< width · height
  long long shaded = 0;          ///< (region, pixel) shadings evaluated
  long long flat_regions = 0;    ///< regions shaded once (flat, untextured)
  long long texture_lookups = 0; ///< Textures::apply calls
  long long composited = 0;      ///< overlay pixels blended
  long long complex_faces = 0;   ///< vertex normals: faces OpenMesh refused (normals.h)
  int threads = 1;
  double seconds_prepare = 0, seconds_shade = 0, seconds_total = 0;
};

/// A linear-light RGB float image, rows top to bottom.
struct LinearImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  ///< width · height · 3
  std::array<float, 3> at(int x, int y) const {
    const std::size_t k = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

/// Shade `map` of `camera` (see the contract). `textures` may be null (no textures then).
/// \throws InputError on bad options (element = the option's name), std::invalid_argument when the
/// map does not match the scene.
LinearImage render(const Scene& scene, const Camera& camera, const VisibleMap& map, const RenderOptions& opt,
                   const Textures* textures = nullptr, RenderStats* stats = nullptr);

/// An encoded image: 8-bit (Image, render/raster.h) or 16-bit samples.
struct EncodedImage {
  int width = 0, height = 0, bits = 8;
  std::vector<std::uint16_t> samples;  ///< width · height · 3, in [0, 2^bits − 1]
  /// The 8-bit image (bits == 8; a 16-bit one is rounded to 8).
  Image to_image8() const;
};

/// Exposure, tone map, sRGB (or linear) and quantization of `img` (see the contract).
EncodedImage encode(const LinearImage& img, const RenderOptions& opt);

/// sRGB transfer function and its inverse (IEC 61966-2-1), on [0, 1].
double srgb_encode(double linear);
double srgb_decode(double encoded);

}  // namespace sciagraph::shade
