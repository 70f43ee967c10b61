// light/units.cpp — phase 2 of the light pass: occluder units (phases.h).
//
// Edge-on faces cast nothing of area; back faces of closed (or capped, with every cap facing
// away) meshes are hidden behind their front faces; a closed convex mesh is cast as one hull or
// silhouette. Both shortcuts assume the light outside the solid: for a point light inside a
// closed mesh's bounding box the mesh is treated as open (every face occludes).
#include "light/phases.h"

#include <algorithm>
#include <map>

namespace sciagraph::detail {

namespace {

// Closed, or capped with every cap facing away from the light, and the light outside its box:
// back faces never occlude.
bool acts_as_solid(const Mesh& M, const Light& light) {
  bool solid = M.closed;
  if (M.capped) {
    bool away = true;
    for (std::size_t c = 0; c < M.caps.size() && away; ++c)
      away = light.is_sun() ? !CGAL::is_positive(M.caps[c] * light.direction)
                            : M.cap_planes[c].oriented_side(light.position) != CGAL::ON_POSITIVE_SIDE;
    solid = away;
  }
  if (solid && !light.is_sun()) {
    CGAL::Bbox_3 b = M.vertices.front().bbox();
    for (const auto& p : M.vertices) b += p.bbox();
    if (CGAL::do_overlap(b, light.position.bbox())) solid = false;
  }
  return solid;
}

// Silhouette loop of a convex closed or capped mesh for a light (vertex indices into
// Mesh::vertices), or empty when some face is edge-on or the edges do not form one loop: the
// edges of front faces whose neighbour is a back face or a cap (which faces away), in
// front-face order, seen from the light.
std::vector<int> silhouette_loop(const Mesh& M, const std::vector<Face>& faces,
                                 const std::vector<CGAL::Sign>& sgn) {
  std::map<std::pair<int, int>, int> owner;  // directed edge -> face
  for (int j = M.first_face; j < M.first_face + M.face_count; ++j) {
    if (sgn[j] == CGAL::ZERO) return {};
    const auto& v = faces[j].vidx;
    for (std::size_t k = 0; k < v.size(); ++k) owner[{v[k], v[(k + 1) % v.size()]}] = j;
  }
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

// May some face of mesh m occlude (OcclusionOptions::occluders)?
bool any_occluder(const Mesh& M, const OcclusionOptions& opt) {
  if (opt.occluders.empty()) return true;
  for (int j = M.first_face; j < M.first_face + M.face_count; ++j)
    if (opt.occluders[j]) return true;
  return false;
}

}  // namespace

OccluderUnits occluder_units(const Scene& scene, const Light& light, const OcclusionOptions& opt,
                             const std::vector<CGAL::Sign>& sgn) {
  const std::size_t nm = scene.meshes.size();
  OccluderUnits u;
  u.mesh_unit.assign(nm, 0);
  u.silhouette.resize(nm);
  std::vector<char> solid(nm, 0);
  for (std::size_t m = 0; m < nm; ++m) solid[m] = acts_as_solid(scene.meshes[m], light);
  for (std::size_t m = 0; m < nm; ++m)
    if (opt.convex_hulls && scene.meshes[m].convex && solid[m]) {
      u.mesh_unit[m] = 1;  // its faces are never units of their own
      if (any_occluder(scene.meshes[m], opt)) u.units.push_back({-1, static_cast<int>(m)});
    }
  for (int j = 0; j < static_cast<int>(scene.faces.size()); ++j) {
    const Face& f = scene.faces[j];
    if (u.mesh_unit[f.mesh_id]) continue;
    if (!opt.occluders.empty() && !opt.occluders[j]) continue;
    if (sgn[j] == CGAL::ZERO) continue;
    if (sgn[j] == CGAL::NEGATIVE && (solid[f.mesh_id] || !opt.back_faces_occlude) &&
        !scene.meshes[f.mesh_id].material.two_sided)
      continue;
    u.units.push_back({j, -1});
  }
  for (std::size_t m = 0; m < nm; ++m)
    if (u.mesh_unit[m]) u.silhouette[m] = silhouette_loop(scene.meshes[m], scene.faces, sgn);
  return u;
}

}  // namespace sciagraph::detail
