// The ray tracer against the exact visible-face map (trace/crosscheck.h).
#include "sciagraph/trace/crosscheck.h"

#include "sciagraph/render/raster.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <stdexcept>

namespace sciagraph::trace {

CrossCheck cross_check(const Scene& scene, const Camera& camera, const VisibleMap& map, const TraceResult& res) {
  const std::size_t N = static_cast<std::size_t>(camera.width) * camera.height;
  if (res.face.size() != N || res.lit.size() != N)
    throw std::invalid_argument("cross_check: the trace has no primary records of this camera's size");
  const RegionPixels rp = region_pixels(camera, map);
  // The exact flags of a region as a mask over scene lights (VisibleMap::shadows[k].light).
  auto exact_lit = [&](const VisibleRegion& r) {
    std::uint32_t m = 0;
    for (std::size_t k = 0; k < r.lit.size() && k < map.shadows.size(); ++k)
      if (r.lit[k] && map.shadows[k].light < 32) m |= 1u << map.shadows[k].light;
    return m;
  };
  CrossCheck cc;
  cc.pixels = static_cast<long long>(N);
  // Curved surfaces cast curved shadows in the tracer and their tessellations' in the exact map.
  cc.shadows_compared = scene.surfaces.empty();
  for (std::size_t p = 0; p < N; ++p) {
    const int ri = rp.region[p];
    const int ef = ri >= 0 ? map.regions[static_cast<std::size_t>(ri)].face : -1;
    const std::uint32_t el = ri >= 0 ? exact_lit(map.regions[static_cast<std::size_t>(ri)]) : 0;
    const int tf = res.face[p];
    const bool transparent = tf >= 0 && scene.material_of(scene.faces[static_cast<std::size_t>(tf)]).kp > 0;
    if (rp.boundary[p]) {
      ++cc.boundary;
      if (ef != tf || (cc.shadows_compared && el != res.lit[p])) ++cc.boundary_disagreements;
      continue;
    }
    if (transparent) {
      ++cc.transparent;
      continue;
    }
    if (tf == -2 || (ef >= 0 && scene.meshes[static_cast<std::size_t>(scene.faces[static_cast<std::size_t>(ef)].mesh_id)].surface >= 0)) {
      ++cc.curved;
      continue;
    }
    ++cc.compared;
    if (ef != tf) ++cc.face_mismatches;
    else if (cc.shadows_compared && el != res.lit[p]) ++cc.lit_mismatches;
  }
  cc.boundary_fraction = N ? static_cast<double>(cc.boundary) / static_cast<double>(N) : 0;
  cc.boundary_bound = N ? rp.boundary_cells_bound / static_cast<double>(N) : 0;
  return cc;
}

}  // namespace sciagraph::trace
