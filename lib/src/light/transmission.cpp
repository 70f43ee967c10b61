// light/transmission.cpp — light through glass (see transmission.h and docs/transparency.md):
// the opaque faces' light pass, then one pass per transparent face with that face as the only
// occluder, on the receivers the opaque pass leaves lit somewhere.
#include "sciagraph/light/transmission.h"

#include "sciagraph/core/polygons.h"

#include <chrono>

namespace sciagraph {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A box around a region (from the coordinates' interval enclosures: conservative).
CGAL::Bbox_2 bbox(const Region& r) {
  CGAL::Bbox_2 b;
  for (const auto& pwh : r) b += pwh.outer_boundary().bbox();
  return b;
}
}  // namespace

std::vector<char> transparent_faces(const Scene& scene) {
  std::vector<char> t(scene.faces.size(), 0);
  for (std::size_t i = 0; i < scene.faces.size(); ++i) t[i] = scene.material_of(scene.faces[i]).kp > 0;
  return t;
}

TransmissionMap compute_transmission(const Scene& scene, int light_index, const std::vector<char>& transparent,
                                     const OcclusionOptions& opt) {
  const auto t0 = Clock::now();
  const std::size_t nf = scene.faces.size();
  TransmissionMap tm;
  tm.faces.resize(nf);
  OcclusionOptions o = opt;
  o.see_through = transparent;
  if (!opt.see_through.empty())
    for (std::size_t i = 0; i < nf; ++i) o.see_through[i] = o.see_through[i] || opt.see_through[i];
  tm.opaque = compute_shadows(scene, light_index, o);
  tm.stats.seconds_opaque = since(t0);

  const auto tp = Clock::now();
  std::vector<char> lit(nf, 0);
  bool any = false;
  for (std::size_t i = 0; i < nf; ++i) {
    const FaceOcclusion& f = tm.opaque.faces[i];
    lit[i] = f.state == FaceState::Facing && !f.exposed.empty();
    any |= lit[i] != 0;
  }
  for (std::size_t t = 0; t < nf && any; ++t) {
    if (!transparent[t] || (!opt.see_through.empty() && opt.see_through[t])) continue;
    if (!opt.occluders.empty() && !opt.occluders[t]) continue;
    OcclusionOptions p = opt;
    p.receivers = lit;
    p.see_through.assign(nf, 1);  // the pane is the only occluder, exactly (no hull of its solid)
    p.see_through[t] = 0;
    p.early_cover = false;
    p.progress = {};
    const OcclusionMap m = compute_shadows(scene, light_index, p);
    ++tm.stats.passes;
    for (std::size_t i = 0; i < nf; ++i) {
      const FaceOcclusion& f = m.faces[i];
      if (!lit[i] || f.state != FaceState::Facing || f.hidden.empty()) continue;
      tm.faces[i].faces.push_back(static_cast<int>(t));
      tm.faces[i].shadows.push_back(f.hidden);
      ++tm.stats.pane_shadows;
    }
  }
  tm.stats.seconds_panes = since(tp);
  return tm;
}

std::vector<TransmittedPart> transmitted_parts(const Scene& scene, const TransmissionMap& map, int face,
                                               const std::vector<PolygonWithHoles2>& part) {
  std::vector<TransmittedPart> out;
  if (part.empty()) return out;
  const FaceOcclusion& o = map.opaque.faces[face];
  if (o.state != FaceState::Facing || o.exposed.empty()) {
    out.push_back({part, 0.0});
    return out;
  }
  std::vector<TransmittedPart> parts;
  if (o.hidden.empty()) {
    parts.push_back({part, 1.0});
  } else {
    Region blocked = intersection(part, o.hidden);
    Region open = difference(part, o.hidden);
    if (!blocked.empty()) out.push_back({std::move(blocked), 0.0});
    if (!open.empty()) parts.push_back({std::move(open), 1.0});
  }
  const FaceTransmission& ft = map.faces[face];
  for (std::size_t k = 0; k < ft.faces.size(); ++k) {
    const double kp = scene.material_of(scene.faces[ft.faces[k]]).kp;
    const CGAL::Bbox_2 box = bbox(ft.shadows[k]);
    std::vector<TransmittedPart> next;
    for (auto& p : parts) {
      if (!CGAL::do_overlap(box, bbox(p.region))) {  // apart: no Boolean
        next.push_back(std::move(p));
        continue;
      }
      Region in = intersection(p.region, ft.shadows[k]);
      if (in.empty()) {
        next.push_back(std::move(p));
        continue;
      }
      Region rest = difference(p.region, ft.shadows[k]);
      next.push_back({std::move(in), p.factor * kp});
      if (!rest.empty()) next.push_back({std::move(rest), p.factor});
    }
    parts = std::move(next);
  }
  for (auto& p : parts) out.push_back(std::move(p));
  return out;
}

}  // namespace sciagraph
