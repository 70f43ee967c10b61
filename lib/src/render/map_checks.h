// render/map_checks.h (private) — the preconditions that every consumer of light maps and depth
// orders states in its contract ("std::invalid_argument when its inputs do not match the scene"):
// one wording for the rasterizer (raster.h) and the writers above it (io/svg.h, io/vtk.h,
// io/json.h). Each check throws std::invalid_argument("<who>: …") naming the first offending
// element, so a caller's message says which function refused what. Bad input files never reach
// here (the readers refuse them); these are programming errors of a caller.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/light/occlusion.h"
#include "sciagraph/view/depth_order.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace sciagraph::detail {

/// \throws std::invalid_argument("<who>: <what> m has N faces, the scene M") for the first map m
/// whose face count is not the scene's.
inline void check_map_faces(const char* who, const Scene& scene, const std::vector<OcclusionMap>& maps,
                            const char* what = "shadow map") {
  for (std::size_t m = 0; m < maps.size(); ++m)
    if (maps[m].faces.size() != scene.faces.size())
      throw std::invalid_argument(std::string(who) + ": " + what + " " + std::to_string(m) + " has " +
                                  std::to_string(maps[m].faces.size()) + " faces, the scene " +
                                  std::to_string(scene.faces.size()));
}

/// \throws std::invalid_argument("<who>: shadow map m names light L, the scene has K") for the first
/// map whose light is not an index into scene.lights.
inline void check_map_lights(const char* who, const Scene& scene, const std::vector<OcclusionMap>& maps) {
  for (std::size_t m = 0; m < maps.size(); ++m)
    if (maps[m].light < 0 || maps[m].light >= static_cast<int>(scene.lights.size()))
      throw std::invalid_argument(std::string(who) + ": shadow map " + std::to_string(m) + " names light " +
                                  std::to_string(maps[m].light) + ", the scene has " +
                                  std::to_string(scene.lights.size()));
}

/// \throws std::invalid_argument("<who>: piece v names face F, the scene has M") for the first piece
/// of `d` whose face is not in the scene.
inline void check_depth_pieces(const char* who, const Scene& scene, const DepthOrder& d) {
  const int nf = static_cast<int>(scene.faces.size());
  for (std::size_t v = 0; v < d.pieces.size(); ++v)
    if (d.pieces[v].face < 0 || d.pieces[v].face >= nf)
      throw std::invalid_argument(std::string(who) + ": piece " + std::to_string(v) + " names face " +
                                  std::to_string(d.pieces[v].face) + ", the scene has " + std::to_string(nf));
}

/// \throws std::invalid_argument("<who>: the order names piece v of P") for the first entry of
/// d.order that is not an index into d.pieces.
inline void check_depth_order(const char* who, const DepthOrder& d) {
  const int np = static_cast<int>(d.pieces.size());
  for (const int v : d.order)
    if (v < 0 || v >= np)
      throw std::invalid_argument(std::string(who) + ": the order names piece " + std::to_string(v) + " of " +
                                  std::to_string(np));
}

}  // namespace sciagraph::detail
