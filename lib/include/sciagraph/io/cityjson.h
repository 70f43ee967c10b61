// io/cityjson.h — CityJSON 1.0, 1.1 and 2.0 city models (nlohmann-json; docs/cityjson.md).
//
// Input: a CityJSON file (not CityJSONFeature lines) and options (LoD, CityObject types).
// Output: a CityModel: every CityObject (id, type, parents, children, the LoD read), the
// surfaces of its geometries at the chosen LoD (Solid, CompositeSolid, MultiSolid, MultiSurface,
// CompositeSurface; the first ring of a surface is its exterior, the rest are holes; semantic
// surface type per surface), and the vertices in a *local frame*: real = (local + origin) · scale
// + translate, each term an exact rational of the doubles given. With a `transform` the local
// coordinates are the file's integers minus an integer origin (the per-axis minimum over all
// vertices): small integers, exact as doubles. Without one (CityJSON 1.0, raw floats) the
// origin is floor(min) per axis, scale 1, translate 0, and local = raw − origin is exact (checked
// with rationals; an axis where the difference would round keeps origin 0, with a diagnostic).
// So nothing is rounded: every output coordinate is the exact value of the file's number in the
// local frame. Rings are cleaned, each step reported in `diagnostics` with the file and JSON
// path of the surface or ring: vertices with the same coordinates as an earlier vertex are
// merged into it (rings use the first index; one diagnostic for the file), repeated consecutive
// and closing vertices are removed, rings with fewer than 3 distinct vertices or an exactly zero
// vector area are dropped (a dropped exterior drops the surface, holes included), a ring that
// visits a vertex twice is kept and noted. Non-planar rings are kept as they are: the exact
// scene (add_mesh) triangulates a non-planar face exactly, with its own diagnostic. Geometries
// that have no surfaces (MultiPoint, MultiLineString) and GeometryInstance (templates) are
// skipped with a diagnostic. Bad input (not JSON, `type` not "CityJSON", a missing or mistyped
// member, a vertex index out of range, a number outside the double range, an unknown geometry
// type, a parent or child that is not a CityObject, …) throws InputError(file, JSON path, reason),
// the path written like `CityObjects["NL.IMBAG.Pand.0503100000031316"].geometry[0].boundaries[0][2][0][1]`.
// No CGAL code here (scene.h, included for RawMesh / Transform / Diagnostic, still brings in
// kernel.h): the exact conversion happens in add_mesh.
#pragma once

#include "sciagraph/core/scene.h"

#include <array>
#include <string>
#include <vector>

namespace sciagraph::io {

struct CityReadOptions {
  /// "" = the highest LoD of each CityObject (every geometry with that LoD); else only
  /// geometries with this LoD, compared as numbers ("2" matches 2, "2.0" and "2"; "2.2" does not).
  std::string lod;
  /// CityObject types whose geometry is read ("Building", "BuildingPart", "+Ext"); empty = all.
  /// Objects of other types are still listed in CityModel::objects (selected = false).
  std::vector<std::string> types;
};

enum class CityGeometryType { Solid, CompositeSolid, MultiSolid, MultiSurface, CompositeSurface };

/// One boundary surface as read (after the ring cleaning described above).
struct CitySurface {
  int object = 0;         ///< index in CityModel::objects
  int geometry = 0;       ///< index in the object's "geometry" array
  CityGeometryType type = CityGeometryType::Solid;
  int solid = -1;         ///< solid index in a CompositeSolid / MultiSolid, else -1
  int shell = -1;         ///< shell index in its solid (0 = exterior, > 0 = interior), -1 for surfaces
  int index = 0;          ///< surface index within its shell or multi-surface
  std::string semantic;   ///< semantic surface type ("RoofSurface", …); "" = none (or null value)
  std::string path;       ///< JSON path of the surface, e.g. CityObjects["b"].geometry[0].boundaries[0][3]
  std::vector<std::vector<int>> rings;  ///< vertex indices: rings[0] exterior, the rest holes
};

struct CityObjectInfo {
  std::string id, type;
  std::vector<std::string> parents, children;  ///< CityObject ids, as in the file
  bool selected = true;      ///< passed the type filter
  int geometries = 0;        ///< geometries in the file
  double lod = -1;           ///< LoD read (the number), -1 when no geometry was read
  std::string lod_text;      ///< LoD read as written ("2.2", "1"), "" when none
  int first_surface = 0, surface_count = 0;  ///< range in CityModel::surfaces
};

struct CityModel {
  std::string source;               ///< the path read
  std::string version;              ///< "1.0", "1.1", "2.0"
  std::string crs;                  ///< metadata.referenceSystem as written, "" when absent
  bool has_transform = false;       ///< the file has a "transform" (integer vertices)
  std::array<double, 3> scale{1, 1, 1};      ///< transform.scale (1 without transform)
  std::array<double, 3> translate{0, 0, 0};  ///< transform.translate (0 without transform)
  Vec3d origin{0, 0, 0};            ///< integer-valued local origin, in file units (see above)
  /// Local coordinates of every vertex of the file (index = the file's vertex index; exact).
  std::vector<Vec3d> vertices;
  int merged_vertices = 0;          ///< vertices merged into an earlier one with equal coordinates
  std::vector<CityObjectInfo> objects;  ///< in file order
  std::vector<CitySurface> surfaces;    ///< grouped by object, in file order
  std::vector<Diagnostic> diagnostics;
};

/// Read a CityJSON file (see the contract above). \throws InputError.
CityModel read_cityjson(const std::string& path, const CityReadOptions& opt = {});
/// Parse CityJSON text; `origin` names it in messages. \throws InputError.
CityModel parse_cityjson(const std::string& text, const std::string& origin,
                         const CityReadOptions& opt = {});

/// True for a file named *.city.json (any case) or a JSON file whose top-level "type" is
/// "CityJSON" (a streaming scan: the file is not loaded). False for a missing or unreadable file.
bool is_cityjson(const std::string& path);

/// The affine map from the local frame to real coordinates minus `offset`:
/// x -> diag(scale) x + t, t = origin · scale + translate − offset, as a Transform (scene.h,
/// applied exactly as rationals). `exact` is false when t is not a double (then the nearest).
struct FrameMap {
  Transform transform;
  bool exact = false;
};
FrameMap local_to_real(const CityModel& model, const Vec3d& offset = {0, 0, 0});
/// The doubles nearest to the real position of the local origin (origin · scale + translate):
/// with it as offset, local_to_real's t is the exact remainder (exact in practice; see .exact).
Vec3d real_origin(const CityModel& model);

// ---------------------------------------------------------------------------- to meshes

struct CityMeshOptions {
  bool one_mesh = false;  ///< one RawMesh for all objects, else one per object with surfaces
};

/// Meshes of the model's surfaces: only the vertices used, re-indexed, in the local frame; one
/// per CityObject with surfaces (name = its id, object_type = its type, parents = its parents)
/// or, with one_mesh, one for the file (name = file stem, no object type). Per face, parallel to
/// RawMesh::faces: the exterior ring as the face, the other rings in RawMesh::holes (nothing is
/// triangulated), the semantic surface type in RawMesh::semantics ("" = none) and the surface's
/// JSON path in RawMesh::face_paths (so add_mesh's messages name the CityObject and surface).
/// `closed` is left false (add_mesh decides closedness). Apply local_to_real(...).transform in
/// add_mesh for real coordinates, or stay in the local frame (small numbers, fast) — a shadow
/// direction then maps by diag(1/scale).
std::vector<RawMesh> to_meshes(const CityModel& model, const CityMeshOptions& opt = {});

}  // namespace sciagraph::io
