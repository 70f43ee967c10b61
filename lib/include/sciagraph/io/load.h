// io/load.h — any input as a scene: a scene file, a mesh file, a CityJSON model or GeoJSON
// footprints (docs/formats.md).
//
// Input: a path and LoadOptions (the CityJSON LoD and object types, the GeoJSON height and ground
// attribute names and ground plane). Output: a SceneFile. A scene file is read by read_scene (its
// `meshes` may name city files too; these options are the defaults of such entries), a mesh file
// becomes a one-mesh scene, a city model a scene of one mesh per CityObject with surfaces (per
// extruded GeoJSON feature, plus the ground quad) through add_city_file.
// City models: the meshes carry the object's id (Mesh::name), type, parents, and per face the
// semantic surface type (Face::semantic), the holes and the surface's JSON path (for add_mesh's
// messages: `file: CityObjects["id"].geometry[0].boundaries[0][3]: …`); they are lenient (a
// self-intersecting ring is dropped with a diagnostic, not an error). Coordinates are relative to
// an exact real origin, real = scene + Scene::origin, exactly (or unit · scene + origin with
// LoadOptions::grid_units): the first city model of a scene
// sets Scene::origin (CityJSON: real_origin(model), GeoJSON: its origin) and Scene::crs, a later
// one is placed relative to that origin (its translation rounded to doubles if not exact, with a
// diagnostic; a different CRS is reported too). The reader's diagnostics precede add_mesh's for
// the same file. Bad input throws InputError naming the file and element; a city file that gives
// no surface to the scene (every object filtered out by lod / types) is an error too.
#pragma once

#include "sciagraph/io/scene_json.h"
#include "sciagraph/core/scene.h"

#include <string>
#include <vector>

namespace sciagraph::io {

struct LoadOptions {
  /// CityJSON: "" = each CityObject's highest LoD, else only geometries with this LoD
  /// (CityReadOptions::lod).
  std::string lod;
  /// CityJSON: only the geometry of these CityObject types (literal; empty = all).
  std::vector<std::string> types;
  std::string height = "height";  ///< GeoJSON: the property holding a feature's height
  std::string ground;             ///< GeoJSON: the property holding its ground level ("" = 0)
  bool ground_plane = true;       ///< GeoJSON: a ground quad under the footprints' extent
  double margin = 0;              ///< GeoJSON: the ground quad's margin around the extent (>= 0)
  /// CityJSON read alone (load_input of a city file, not a scene file's entry) whose transform
  /// scales the three axes alike: the scene keeps the file's integer vertices as coordinates,
  /// Scene::unit = the scale and Scene::origin = the translation (real = unit · scene + origin,
  /// the same rationals as without it). Every exact step then works on small integers (the 3DBAG
  /// tile's light pass: docs/benchmarks.md). Only for callers whose every consumer of the scene's
  /// lengths honours Scene::unit (`sciagraph shadows` and its writers); off by default.
  bool grid_units = false;
};

enum class InputKind { Scene, Mesh, CityJSON, GeoJSON };

/// .obj .off .ply .stl (case-insensitive).
bool is_mesh_file(const std::string& path);

/// What `path` holds: a mesh file by extension, CityJSON or GeoJSON by name or top-level type
/// (io/cityjson.h is_cityjson, io/geojson.h is_geojson), else a scene file (.json).
/// \throws InputError on any other extension.
InputKind input_kind(const std::string& path);

/// The input as a scene (see the contract above). \throws InputError.
SceneFile load_input(const std::string& path, const LoadOptions& opt = {});

/// Appends the CityJSON or GeoJSON file `path` to `scene` (see the contract above): one mesh per
/// object with `material`, then `xf` applied after the origin shift (composed exactly, each entry
/// rounded once to a double, as a scene file's transform; a mirroring xf reverses every face so
/// that fronts stay fronts). \returns the number of meshes added. \throws InputError.
int add_city_file(Scene& scene, const std::string& path, const LoadOptions& opt = {},
                  const Material& material = {}, const Transform& xf = {});

}  // namespace sciagraph::io
