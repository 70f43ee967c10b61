// io/attributes.h (private) — the city attributes every writer carries per face (io/json.h,
// io/vtk.h, io/svg.h): the CityObject (Mesh::name of a mesh with an object type), its type and
// parents, the face's semantic surface type (Scene::semantics), and the scene's origin.
#pragma once

#include "sciagraph/core/scene.h"

#include <string>
#include <vector>

namespace sciagraph::io::attrs {

/// A mesh read from a city model (CityJSON object, GeoJSON feature or ground): it has a type.
inline bool is_city_object(const Mesh& m) { return !m.object_type.empty(); }

/// The face's semantic surface type, or nullptr.
inline const std::string* semantic(const Scene& scene, const Face& f) {
  return f.semantic >= 0 && f.semantic < static_cast<int>(scene.semantics.size()) ? &scene.semantics[f.semantic]
                                                                                    : nullptr;
}

/// The face's CityObject id, or nullptr (not a city model's face).
inline const Mesh* city_object(const Scene& scene, const Face& f) {
  if (f.mesh_id < 0 || f.mesh_id >= static_cast<int>(scene.meshes.size())) return nullptr;
  const Mesh& m = scene.meshes[f.mesh_id];
  return is_city_object(m) ? &m : nullptr;
}

/// Index of each mesh among the city objects (meshes with a type), -1 for other meshes.
inline std::vector<int> object_indices(const Scene& scene) {
  std::vector<int> idx(scene.meshes.size(), -1);
  int n = 0;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (is_city_object(scene.meshes[m])) idx[m] = n++;
  return idx;
}

/// The distinct files the meshes came from ("scene.json#meshes[1]" counts as scene.json), in order.
inline std::vector<std::string> sources(const Scene& scene) {
  std::vector<std::string> out;
  for (const Mesh& m : scene.meshes) {
    const std::string s = m.source.substr(0, m.source.find('#'));
    bool seen = false;
    for (const auto& o : out) seen = seen || o == s;
    if (!seen && !s.empty()) out.push_back(s);
  }
  return out;
}

}  // namespace sciagraph::io::attrs
