// light/units.cpp — phase 2 of the light pass: occluder units (phases.h).
//
// Edge-on faces cast nothing of area; back faces of closed (or capped, with every cap facing
// away) solids that bound a volume (Solid::encloses: no self-intersection, not inside out) are
// hidden behind their front faces; a closed convex solid is cast as one hull or
// silhouette. Solids are the connected components of the meshes (core/scene.h, Solid), so a city
// written as one mesh gives the units of a city of one mesh per building. Both shortcuts assume
// the light outside the solid: for a point light inside a solid's bounding box the solid is
// treated as open (every face occludes). A solid with a see-through face (OcclusionOptions::
// see_through: transparency) is open too, and its see-through faces are no units at all.
#include "light/phases.h"

#include <algorithm>
#include <map>

namespace sciagraph::detail {

namespace {

// Closed, or capped with every cap facing away from the light, bounding a volume (Solid::encloses:
// embedded, outward), and the light outside its box: back faces never occlude.
bool acts_as_solid(const Solid& S, const Light& light) {
  if (!S.encloses) return false;
  bool solid = S.closed;
  if (S.capped) {
    bool away = true;
    for (std::size_t c = 0; c < S.caps.size() && away; ++c)
      away = light.is_sun() ? !CGAL::is_positive(S.caps[c] * light.direction)
                            : S.cap_planes[c].oriented_side(light.position) != CGAL::ON_POSITIVE_SIDE;
    solid = away;
  }
  if (solid && !light.is_sun()) {
    CGAL::Bbox_3 b = S.vertices.front().bbox();
    for (const auto& p : S.vertices) b += p.bbox();
    if (CGAL::do_overlap(b, light.position.bbox())) solid = false;
  }
  return solid;
}

// Silhouette loop of a convex closed or capped solid for a light (indices into Solid::vertices),
// or empty when some face is edge-on or the edges do not form one loop: the edges of front faces
// whose neighbour is a back face or a cap (which faces away), in front-face order, seen from the
// light. Every ring counts (a hole's edges meet the face that fills it).
std::vector<int> silhouette_loop(const Solid& S, const std::vector<CGAL::Sign>& sgn) {
  for (int j : S.faces)
    if (sgn[j] == CGAL::ZERO) return {};
  std::map<std::pair<int, int>, int> owner;  // directed edge -> face
  S.for_each_edge([&](int k, int a, int b) { owner[{a, b}] = S.faces[k]; });
  std::map<int, int> next;
  for (const auto& [e, j] : owner) {
    if (sgn[j] != CGAL::POSITIVE) continue;
    auto it = owner.find({e.second, e.first});
    const bool other_back = it == owner.end() || sgn[it->second] == CGAL::NEGATIVE;  // cap or back
    if (!other_back) continue;
    if (next.count(e.first)) return {};
    next[e.first] = e.second;
  }
  if (next.size() < 3) return {};
  std::vector<int> loop;
  int v = next.begin()->first;
  do {
    loop.push_back(v);
    auto it = next.find(v);
    if (it == next.end()) return {};
    v = it->second;
  } while (v != loop.front() && loop.size() <= next.size());
  if (v != loop.front() || loop.size() != next.size()) return {};
  return loop;
}

// May some face of solid S occlude (OcclusionOptions::occluders)?
bool any_occluder(const Solid& S, const OcclusionOptions& opt) {
  if (opt.occluders.empty()) return true;
  for (int j : S.faces)
    if (opt.occluders[j]) return true;
  return false;
}

// Has solid S a see-through face (OcclusionOptions::see_through)? Then neither shortcut holds:
// a segment may cross a see-through front face and then an opaque back face, and the hull of
// the solid would cast its see-through faces too. Such a solid is cast face by face, as open.
bool has_see_through(const Solid& S, const OcclusionOptions& opt) {
  if (opt.see_through.empty()) return false;
  for (int j : S.faces)
    if (opt.see_through[j]) return true;
  return false;
}

}  // namespace

OccluderUnits occluder_units(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                             const std::vector<CGAL::Sign>& sgn) {
  const std::size_t ns = scene.solids.size();
  OccluderUnits u;
  u.solid_unit.assign(ns, 0);
  u.silhouette.resize(ns);
  std::vector<char> solid(ns, 0);
  for (std::size_t s = 0; s < ns; ++s)
    solid[s] = acts_as_solid(scene.solids[s], light) && !has_see_through(scene.solids[s], opt);
  for (std::size_t s = 0; s < ns; ++s)
    if (opt.convex_hulls && scene.solids[s].convex && solid[s]) {
      u.solid_unit[s] = 1;  // its faces are never units of their own
      if (any_occluder(scene.solids[s], opt)) u.units.push_back({-1, static_cast<int>(s)});
    }
  for (int j = 0; j < static_cast<int>(scene.faces.size()); ++j) {
    const Face& f = scene.faces[j];
    if (u.solid_unit[f.solid]) continue;
    if (!opt.occluders.empty() && !opt.occluders[j]) continue;
    if (!opt.see_through.empty() && opt.see_through[j]) continue;
    if (sgn[j] == CGAL::ZERO) continue;
    if (sgn[j] == CGAL::NEGATIVE && (solid[f.solid] || !opt.back_faces_occlude) &&
        !scene.meshes[f.mesh_id].material.two_sided)
      continue;
    u.units.push_back({j, -1});
  }
  for (std::size_t s = 0; s < ns; ++s)
    if (u.solid_unit[s]) u.silhouette[s] = silhouette_loop(scene.solids[s], sgn);
  return u;
}

}  // namespace sciagraph::detail
