// io/scene_json.h — the scene file (JSON, nlohmann-json); format in docs/formats.md.
//
// Input: a path. Output: a Scene (meshes converted exactly through add_mesh, lights, camera) and
// the output options it names. Mesh paths are relative to the scene file; a mesh entry may name
// a CityJSON or GeoJSON file (io/load.h add_city_file: one mesh per object, its own keys `lod`,
// `types`, `height`, `ground`, `ground_plane`, `margin`). Every key is checked:
// an unknown key, a wrong type, a value out of range (m outside [1,200], kp outside [0,1], …), a
// missing mesh file or a NaN throws InputError naming the file and the JSON path of the element
// (e.g. "meshes[2].material.kz"). Materials carry the shading models and textures (an image
// texture's file is relative to the scene file, checked to exist and stored absolute); a mesh may
// give per-face materials (`face_materials`) and, inline, per-vertex texture coordinates (`uv`);
// `shading` sets Scene::ambient, Scene::d0 and SceneShading. Shading values are doubles.
#pragma once

#include "sciagraph/core/scene.h"

#include <string>

namespace sciagraph::io {

struct SceneOutput {
  std::string view = "plan";  ///< SVG view of the shadow map: plan | front | back | left | right | oblique
  double scale = 0;           ///< SVG pixels per scene unit; 0 = fit into `width`
  int width = 1000;           ///< SVG width in pixels when scale = 0
};

/// The scene file's "shading" settings that have no place in Scene (whose `ambient` and `d0`
/// it sets): how a point light's terms fall off with distance.
struct SceneShading {
  std::string attenuation = "linear";  ///< "linear": d + d0 (the lecture's practical form); "inverse-square": r²
};

struct SceneFile {
  Scene scene;
  SceneOutput output;
  SceneShading shading;
};

struct LoadOptions;  // io/load.h

/// Read and validate a scene file. \throws InputError.
SceneFile read_scene(const std::string& path);
/// The same; `city_defaults` are the options of `meshes` entries naming a city file (CityJSON
/// lod and types, GeoJSON attributes) for the keys the entry does not give.
SceneFile read_scene(const std::string& path, const LoadOptions& city_defaults);

/// Parse a scene from JSON text; `origin` names it in messages and mesh paths are resolved
/// against `base_dir`. \throws InputError.
SceneFile parse_scene(const std::string& text, const std::string& origin, const std::string& base_dir);
SceneFile parse_scene(const std::string& text, const std::string& origin, const std::string& base_dir,
                      const LoadOptions& city_defaults);

}  // namespace sciagraph::io
