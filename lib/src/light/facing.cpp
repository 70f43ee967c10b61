// light/facing.cpp — phase 1 of the light pass: facing signs and the faces that need no Boolean
// (phases.h).
#include "light/phases.h"

namespace sciagraph::detail {

CGAL::Sign facing(const Face& f, const Light& light) {
  if (light.is_sun()) return CGAL::sign(f.normal * light.direction);
  switch (f.plane.oriented_side(light.position)) {
    case CGAL::ON_POSITIVE_SIDE: return CGAL::POSITIVE;
    case CGAL::ON_NEGATIVE_SIDE: return CGAL::NEGATIVE;
    default: return CGAL::ZERO;
  }
}

std::vector<int> classify_faces(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                                OcclusionMap& map, std::vector<CGAL::Sign>& sgn) {
  const int nf = static_cast<int>(scene.faces.size());
  sgn.assign(static_cast<std::size_t>(nf), CGAL::ZERO);
  std::vector<int> receivers;
  for (int i = 0; i < nf; ++i) {
    const Face& f = scene.faces[i];
    FaceOcclusion& out = map.faces[i];
    out.area = f.area();
    const CGAL::Sign s = facing(f, light);
    sgn[i] = s;
    const bool two = scene.meshes[f.mesh_id].material.two_sided;
    if (!opt.receivers.empty() && !opt.receivers[i]) {
      out.state = FaceState::Skipped;
      out.exposed_area = out.hidden_area = ExactArea{ft_zero(), out.area.scale_sq};
    } else if (s == CGAL::ZERO || (s == CGAL::NEGATIVE && !two)) {
      out.state = s == CGAL::ZERO ? FaceState::EdgeOn : FaceState::TurnedAway;
      out.hidden.push_back(f.region());
      out.hidden_area = out.area;
      out.exposed_area = ExactArea{ft_zero(), out.area.scale_sq};
      map.stats.attached++;
    } else {
      receivers.push_back(i);
    }
  }
  return receivers;
}

}  // namespace sciagraph::detail
