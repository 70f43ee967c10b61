// io/geojson.h — GeoJSON footprints extruded to prisms (nlohmann-json; docs/cityjson.md).
//
// Input: a GeoJSON FeatureCollection (or one Feature) whose features are Polygon or MultiPolygon
// footprints (holes kept), each with a height property (name chosen by option, default
// "height"; a number or a numeric string) and optionally a ground-level property (default none:
// ground 0). Output: prisms as RawMesh polygons — bottom facing down, top facing up, one quad
// per ring edge facing outward (all counter-clockwise seen from outside; the orientation comes
// from each ring's exact signed area, since GeoJSON rings may run either way: exteriors are made
// counter-clockwise, holes clockwise, seen from above) — with a record per face (feature,
// polygon, ring, edge, part) and, optionally, a ground quad under the extent grown by a
// margin. Frame: x and y are local, real = local + origin, origin = floor(min) of the footprints'
// x and y when every subtraction is exact (checked with rationals; an axis where it would round
// keeps origin 0, with a diagnostic); z is real (origin z = 0): bottom = ground, top =
// ground + height rounded once to a double (exact when ground is 0; the rounded tops are
// counted in one diagnostic). A position's third coordinate is ignored (one diagnostic). The
// ground quad's corners are a construction, rounded to doubles. Reported in `diagnostics` with
// the JSON path: features without a usable height (or ground), features whose geometry is null
// or not polygonal, unclosed rings (closed implicitly), repeated consecutive positions (removed),
// rings with fewer than 3 distinct positions or exactly zero area (dropped; a dropped exterior
// drops its polygon), coordinates that look like longitude/latitude. Holes: the RawMesh top and
// bottom faces are the exterior rings, their holes in RawMesh::holes. City attributes per mesh
// and face: object_type "Footprint" (the ground quad: "Ground"), semantics "RoofSurface" (top),
// "GroundSurface" (bottom), "WallSurface" (walls), "" (the ground quad), and face_paths naming
// the ring in the file (`features[2].geometry.coordinates[0] (top)`). Malformed files (not
// JSON, not a FeatureCollection, a missing or mistyped member, a position with fewer than 2
// numbers, a number outside the double range, an unknown geometry type) throw
// InputError(file, JSON path, reason), e.g. `features[2].geometry.coordinates[0][3]`. No CGAL code here (as in io/cityjson.h).
#pragma once

#include "sciagraph/io/cityjson.h"  // FrameMap
#include "sciagraph/core/scene.h"

#include <string>
#include <vector>

namespace sciagraph::io {

struct GeoReadOptions {
  std::string height = "height";  ///< property holding the prism height (> 0)
  std::string ground;             ///< property holding the ground level; "" = ground 0
  bool ground_plane = false;      ///< add a ground quad (normal up) at the lowest ground level
  double margin = 0;              ///< ground quad: the footprints' extent grown by this (>= 0)
  bool one_mesh = false;          ///< one RawMesh for all features, else one per feature
};

struct GeoFeature {
  std::string id;             ///< the feature's "id" (a number as written), "" when absent
  std::string properties;     ///< the "properties" member as JSON text ("null" when absent)
  std::string geometry_type;  ///< "Polygon", "MultiPolygon", "Point", …; "" for a null geometry
  bool extruded = false;      ///< a prism was made
  double ground = 0, height = 0;
  int polygons = 0, holes = 0;  ///< polygons and holes extruded
};

enum class PrismPart { Bottom, Top, Wall, Ground };

/// Per RawMesh face: where it came from.
struct GeoFace {
  int feature = -1;     ///< index in GeoModel::features (= in the file's "features"); -1 = ground
  int polygon = 0;      ///< polygon index in a MultiPolygon (0 for a Polygon)
  int ring = -1;        ///< Wall: the ring of the edge (0 = exterior, > 0 = hole, file order)
  int edge = -1;        ///< Wall: edge index in the cleaned, oriented ring
  PrismPart part = PrismPart::Top;
};

struct GeoModel {
  std::string source;
  std::string crs;              ///< the pre-RFC 7946 "crs" member's name, "" when absent
  Vec3d origin{0, 0, 0};        ///< real = local + origin (origin z = 0)
  std::vector<GeoFeature> features;     ///< every feature, in file order
  std::vector<RawMesh> meshes;          ///< local frame; name = feature id (or "feature<i>")
  std::vector<std::vector<GeoFace>> faces;  ///< faces[m][f] describes meshes[m].faces[f]
  int reversed_rings = 0;       ///< rings reversed to counter-clockwise exteriors / clockwise holes
  std::vector<Diagnostic> diagnostics;
};

/// Read a GeoJSON file (see above). \throws InputError.
GeoModel read_geojson(const std::string& path, const GeoReadOptions& opt = {});
/// Parse GeoJSON text; `origin` names it in messages. \throws InputError.
GeoModel parse_geojson(const std::string& text, const std::string& origin, const GeoReadOptions& opt = {});

/// True for a file named *.geojson (any case) or a JSON file whose top-level "type" is
/// "FeatureCollection" or "Feature" (a streaming scan).
bool is_geojson(const std::string& path);

/// x -> x + (origin − offset): local to real coordinates minus `offset` (exact flag as for
/// CityJSON; exact for offset = origin or 0).
FrameMap local_to_real(const GeoModel& model, const Vec3d& offset = {0, 0, 0});

}  // namespace sciagraph::io
