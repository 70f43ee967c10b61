// scene.h — the exact scene: faces, meshes, materials, lights and the camera.
//
// Inputs: meshes as raw polygons in doubles (from io/mesh.h or io/scene_json.h), optionally with
// holes (inner rings, RawMesh::holes), an affine transform per mesh, a material per mesh, lights.
// `add_mesh` converts every coordinate once, exactly, into Epeck (a NaN or infinite coordinate is
// an InputError naming file and vertex), then per input face: removes repeated consecutive
// vertices (of every ring), computes the exact Newell normal of the exterior, drops a zero-area
// face (Diagnostic); orients each hole clockwise (a hole oriented like the exterior is reversed,
// a zero-area hole dropped: Diagnostics); triangulates a non-planar face exactly, holes kept out
// of the triangles (Diagnostic; every triangle keeps the input face id); keeps a valid planar face
// with holes as one Face with holes. Rings that are no valid polygon with holes are turned into
// exact face parts (Diagnostic each): a self-touching exterior (a ring visiting a point twice) is
// split at its repeated points into loops, counter-clockwise loops the face and clockwise ones
// holes; holes not inside the exterior or overlapping are subtracted (exterior − ∪ holes); a
// self-crossing exterior is an InputError, or, for a lenient mesh (city models), its even-odd
// region. City meshes: faces oriented like their neighbours; RawMesh::semantics interned into
// Face::semantic (pieces keep it), object_type/parents into Mesh, face_paths name faces in messages.
// Then the kept faces are split into solids (connected components, Solid; holes' rings included)
// and each solid's closed, capped and convex decided — the one place, for every mesh source.
// Outputs: `Scene::faces`, each planar, simple (its holes strictly inside, disjoint, touching at
// most at vertices), with non-zero area, its exact plane and its 2D chart (the normal's dominant
// axis dropped, counter-clockwise; holes clockwise). Faces are one-sided: the front is
// the side the normal (right-hand rule on the vertex order) points to, unless the material is
// two-sided. Everything geometric here is exact; materials, light intensities and the camera are
// doubles (they feed shading only). A sun given by azimuth/altitude is rounded once to a double
// direction, which is then exact.
#pragma once

#include "sciagraph/core/error.h"
#include "sciagraph/core/kernel.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sciagraph {

using Vec3d = std::array<double, 3>;

/// A texture χ(u,v) or χ(x,y,z) of a material (shade/texture.h evaluates it): what it drives, where
/// its values come from and how a surface point finds its coordinates. Read from scene files
/// (io/scene_json.h) and `.mtl` files (io/mesh.h); the exact pipeline never reads it.
struct TextureSpec {
  /// What the texture drives: "color" (multiplies Material::color), "kr", "kz", "kp" (replace the
  /// coefficient by the texture's luminance times the coefficient), "opacity" (multiplies 1 − kp:
  /// an .mtl map_d), "bump" (a height map: the normal is perturbed, Blinn 1978; shading only,
  /// never shadows).
  std::string target = "color";
  /// An image file (absolute path, PNG), or a procedural texture: "checker", "bricks" (2D), "wood",
  /// "marble", "noise" (3D solid textures, improved Perlin noise).
  std::string source;
  /// How a point gets (u, v): "uv" (the face's vertex UVs, OBJ `vt`), "planar" (x, y), "box"
  /// (the two axes other than the normal's dominant one), "cylindrical" (around `axis_origin`, +z),
  /// "spherical" (around `axis_origin`), "solid" (x, y, z; for the 3D textures).
  std::string mapping = "uv";
  std::array<double, 2> scale{1, 1};   ///< texture repeats per unit of (u, v) (or of x, y, z)
  std::array<double, 2> offset{0, 0};  ///< added to (u, v) after scaling
  Vec3d axis_origin{0, 0, 0};          ///< centre of the cylindrical / spherical mappings
  Vec3d color_a{0.9, 0.9, 0.9};        ///< procedural textures: first colour (linear RGB)
  Vec3d color_b{0.1, 0.1, 0.1};        ///< procedural textures: second colour (mortar, dark rings)
  double strength = 1.0;               ///< bump: height of a texel value of 1, in scene units
  std::string where;                   ///< where it was declared ("materials.brick.textures[0]")
};

/// The lecture's material coefficients; shading stages read them, the exact pipeline reads only
/// `two_sided`.
struct Material {
  std::string name = "default";
  double kt = 0.2;                ///< ambient reflection coefficient
  double kr = 0.7;                ///< diffuse reflection coefficient
  double kz = 0.0;                ///< specular (Phong) coefficient
  double m = 10.0;                ///< Phong exponent, 1..200
  double kp = 0.0;                ///< transparency
  double refractive_index = 1.0;  ///< for Snell refraction (1 air, 1.33 water, 1.5 glass)
  /// Ideal mirror reflection coefficient (the ray tracer's reflected ray; trace/tracer.h): the
  /// opaque part of a surface is (1 − mirror)·I0 + mirror·I_reflected. The raster back end and the
  /// exact passes ignore it.
  double mirror = 0.0;
  Vec3d color{0.8, 0.8, 0.8};     ///< linear RGB in [0,1]
  bool two_sided = false;         ///< a single polygon that receives light on both sides
  /// The specular term: the lecture's Phong cos^m α, or Torrance–Sparrow microfacets.
  enum class Specular { Phong, TorranceSparrow };
  Specular specular = Specular::Phong;
  /// Phong's k(ψ): constant (= kz), or angle-dependent through the Fresnel equations or Schlick's
  /// approximation, for refractive_index (dielectric), scaled so that k(0) = kz.
  enum class KPsi { Constant, Fresnel, Schlick };
  KPsi k_psi = KPsi::Constant;
  double roughness = 0.3;         ///< Torrance–Sparrow: rms slope of the Beckmann distribution
  Vec3d specular_color{1, 1, 1};  ///< colour of the specular term (white for dielectrics)
  std::vector<TextureSpec> textures;
};

/// Polygons as read from a file, before exact conversion.
struct RawMesh {
  std::string name;                    ///< mesh name (file stem or scene key)
  std::string source;                  ///< file the mesh came from, for messages
  std::vector<Vec3d> vertices;
  std::vector<std::vector<int>> faces;  ///< vertex indices, counter-clockwise seen from the front
  std::vector<int> face_lines;          ///< optional: the source line of each face, for messages
  /// Optional, per face: where it is in the source (city models: the JSON path of the surface,
  /// `CityObjects["id"].geometry[0].boundaries[0][3]`), used in messages instead of "face N".
  std::vector<std::string> face_paths;
  /// Optional, per face: its inner rings (holes), vertex indices, each ring counter-clockwise or
  /// clockwise (add_mesh orients them). holes[f] may be missing (shorter vector) or empty.
  std::vector<std::vector<std::vector<int>>> holes;
  /// Optional, per face: the semantic surface type ("RoofSurface", "WallSurface", …), "" = none.
  std::vector<std::string> semantics;
  /// City models: the object's type ("Building", "BuildingPart", …) and parent object ids.
  std::string object_type;
  std::vector<std::string> parents;
  bool closed = false;                  ///< not read: add_mesh decides Mesh::closed itself.
  /// Optional, per face: texture coordinates of its corners (face_uv[f][k] for corner k of
  /// faces[f]); face_uv[f] empty (or face_uv shorter) = none.
  std::vector<std::vector<std::array<double, 2>>> face_uv;
  /// Optional, per face: an index into `materials` (-1 or missing = the mesh's material); OBJ
  /// `usemtl`, scene files' per-face materials.
  std::vector<int> face_material;
  std::vector<Material> materials;
  /// Real-world data (CityJSON, GeoJSON): a self-crossing face is taken as its even-odd region
  /// (Diagnostic) instead of an InputError, and a non-planar face that cannot be triangulated is
  /// dropped (Diagnostic), so that one bad ring does not reject a city model.
  bool lenient = false;
};

/// Affine map x -> A x + t, applied exactly (entries are the doubles given, as rationals).
struct Transform {
  std::array<double, 9> A{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< row-major 3x3
  Vec3d t{0, 0, 0};
  bool is_identity() const;
};

/// A Polygon2 that moves: CGAL's Polygon_2 declares a copy constructor and so has no move, and a
/// Face holding one could not move without throwing, so every reallocation of Scene::faces
/// copied each face (perf, reading a one-mesh OBJ city of 10,000 boxes: 20 % of reading).
struct MovablePolygon2 : Polygon2 {
  MovablePolygon2() = default;
  MovablePolygon2(const Polygon2& p) : Polygon2(p) {}  // NOLINT: implicit, as a Polygon2
  MovablePolygon2(const MovablePolygon2&) = default;
  MovablePolygon2(MovablePolygon2&& p) noexcept { container().swap(p.container()); }
  MovablePolygon2& operator=(const MovablePolygon2&) = default;
  MovablePolygon2& operator=(MovablePolygon2&& p) noexcept {
    container().swap(p.container());
    return *this;
  }
  MovablePolygon2& operator=(const Polygon2& p) {
    Polygon2::operator=(p);
    return *this;
  }
};

struct Face {
  std::vector<Point3> vertices;  ///< planar, counter-clockwise seen from the front
  Vector3 normal;                ///< exact Newell normal (not unit; twice the area vector)
  Plane3 plane;                  ///< oriented: positive side = front
  int axis = 2;                  ///< dominant axis of `normal`, dropped for the 2D chart
  int ua = 0, ub = 1;            ///< chart axes: chart(p) = (p[ua], p[ub]), counter-clockwise
  std::vector<int> vidx;         ///< indices of `vertices` in Mesh::vertices
  MovablePolygon2 polygon;       ///< the face in its chart, counter-clockwise
  bool convex = false;
  std::vector<std::array<int, 3>> triangles;  ///< exact triangulation when the face is not convex
                                              ///< (or has holes), else empty: indices of corners
                                              ///< (`corner`: `vertices`, then the holes' vertices)
  /// Inner rings (holes), planar in the face's plane, each clockwise seen from the front; the
  /// face is `vertices` minus the holes' interiors. Empty for most faces.
  std::vector<std::vector<Point3>> holes;
  std::vector<std::vector<int>> hole_vidx;  ///< indices of holes' vertices in Mesh::vertices
  std::vector<Polygon2> hole_polygons;      ///< the holes in the chart, clockwise
  int semantic = -1;  ///< index in Scene::semantics ("RoofSurface", …), -1 = none
  int material = -1;  ///< index in Scene::materials, -1 = the mesh's (Scene::material_of)
  /// Texture coordinates of `vertices` (same order), empty when the input had none.
  std::vector<std::array<double, 2>> uv;
  int face_id = 0;   ///< index of the input face across the scene, in input order, 0-based
  int part = 0;      ///< triangle index when a non-planar input face was triangulated, else 0
  int mesh_id = 0;
  int solid = 0;     ///< index in Scene::solids: the connected component the face belongs to
  std::array<double, 6> bbox{};  ///< xmin ymin zmin xmax ymax zmax (enclosing, outward-rounded)

  bool has_holes() const { return !holes.empty(); }
  /// Corner k of the face: vertices[k] for k < vertices.size(), then the holes' vertices in order
  /// (the index space of `triangles`); `chart_corner` is the same corner in the chart.
  const Point3& corner(int k) const;
  const Point2& chart_corner(int k) const;
  /// The face in its chart: `polygon` with `hole_polygons` as holes.
  PolygonWithHoles2 region() const;
  /// Is chart point q on the closed face (inside or on its boundary, not strictly in a hole)?
  bool contains(const Point2& q) const;

  /// |n|² / n_axis²: the factor between chart area² and 3D area².
  FT area_scale_sq() const;
  /// 3D point of the face's plane above chart point p (exact).
  Point3 lift(const Point2& p) const;
  /// Chart coordinates of a 3D point (exact; drops `axis`).
  Point2 chart(const Point3& p) const;
  /// Exact 3D area of the face (holes subtracted).
  ExactArea area() const;
};

/// A solid: one connected component of a mesh's faces, the unit in which the light pass reasons
/// about closed surfaces (light/units.cpp). add_mesh finds them (core/scene.cpp, find_solids):
///  * Vertices are the same when their exact coordinates are equal, not only when their indices
///    are: a file that repeats a point per face (converted models, triangle soups) is as
///    connected as one that shares it. Closedness is a property of the surface.
///  * Two faces are joined across an edge that exactly two ring edges of the mesh use, once in
///    each direction (a manifold edge). Faces that meet only at a vertex are not joined (two
///    boxes touching at a corner are two convex solids), nor across an edge that more faces use
///    (two buildings sharing a wall edge stay two solids, each closed on its own).
///  * Every ring counts: a face's outer ring and its holes' rings (Face::hole_vidx).
/// A mesh's solids are contiguous in Scene::solids, in the order of their first faces; a solid's
/// faces need not be contiguous in Scene::faces.
struct Solid {
  int mesh = 0;
  std::vector<int> faces;           ///< indices in Scene::faces, ascending
  std::vector<Point3> vertices;     ///< the distinct points of those faces' rings, exact
  std::vector<std::vector<int>> loops;  ///< loops[k]: the outer ring of faces[k], indices into `vertices`
  /// Holes' rings: (k, ring) for a hole of faces[k], indices into `vertices`.
  std::vector<std::pair<int, std::vector<int>>> hole_loops;
  /// Watertight and consistently oriented: every directed edge of its rings is used once and
  /// its reverse once. Back faces never occlude (for a light outside it) when it also `encloses`.
  bool closed = false;
  /// Closed once its planar boundary loops are capped (a box without its bottom): `caps` holds
  /// the outward normals of those caps. Back faces never occlude for a light that every cap
  /// faces away from (or is edge-on to). Empty and false for a closed solid.
  bool capped = false;
  std::vector<Vector3> caps;
  std::vector<Plane3> cap_planes;
  /// Every vertex on or behind every face's plane (exact), closed or capped: for a light that the
  /// caps face away from, the solid casts the hull of its projected vertices.
  bool convex = false;
  /// Closed or capped, and the surface (with its caps) bounds a volume: no two of its faces (or
  /// caps) meet except along the edges and at the vertices they share, and the enclosed volume is
  /// positive (normals outward). Decided exactly (core/shells.cpp); convex solids bound theirs.
  /// Only then do back faces never occlude and is a convex solid cast as its hull (light/units.cpp):
  /// a real model's self-intersecting or inside-out "closed" building is taken as open.
  bool encloses = false;

  /// fn(k, a, b) for every directed edge a -> b (indices into `vertices`) of every ring of
  /// faces[k]: the outer rings first, then the holes'.
  template <class Fn>
  void for_each_edge(Fn&& fn) const {
    auto ring = [&](int k, const std::vector<int>& r) {
      for (std::size_t e = 0; e < r.size(); ++e) fn(k, r[e], r[(e + 1) % r.size()]);
    };
    for (std::size_t k = 0; k < loops.size(); ++k) ring(static_cast<int>(k), loops[k]);
    for (const auto& [k, r] : hole_loops) ring(k, r);
  }
};

struct Mesh {
  std::string name, source;
  Material material;
  /// Summaries of the mesh's solids (Scene::solids[first_solid, first_solid + solid_count)):
  /// closed = every solid closed (the mesh is watertight); capped / convex = the mesh is one
  /// solid, and it is capped / convex. The light pass reads the solids, not these.
  bool closed = false;
  bool capped = false;
  bool convex = false;
  int first_face = 0, face_count = 0;  ///< range in Scene::faces
  int first_face_id = 0, input_face_count = 0;  ///< range of input face ids
  int first_solid = 0, solid_count = 0;         ///< range in Scene::solids
  std::vector<Point3> vertices;  ///< exact, transformed
  /// The algebraic surface (Scene::surfaces) this mesh tessellates, or -1. The ray tracer traces
  /// the surface instead of these faces; outputs mark them (cell data `tessellated`).
  int surface = -1;
  std::string object_type;             ///< city models: CityObject type, else ""
  std::vector<std::string> parents;    ///< city models: parent CityObject ids
};

/// An algebraic surface Q(x, y, z) = Σ c_ijk x^i y^j z^k = 0 (the lecture's ray-tracing section),
/// in scene coordinates, of total degree 1..8. Read from scene files ("surfaces", io/scene_json.h):
/// a preset (sphere, cylinder, cone, torus, steiner) expanded into terms, or the terms themselves.
/// The ray tracer intersects the polynomial itself (trace/surfaces.h); every other stage sees its
/// tessellation (core/algebraic.h), a mesh marked by Mesh::surface. The solid is Q < 0 (the
/// gradient points outward).
struct AlgebraicSurface {
  struct Term {
    int i = 0, j = 0, k = 0;  ///< exponents of x, y, z
    double c = 0;             ///< coefficient
  };
  std::string name;
  std::string kind = "polynomial";  ///< "sphere", "cylinder", "cone", "torus", "steiner", "polynomial"
  std::vector<Term> terms;
  /// Where the surface is traced: the whole of it (None: only for bounded surfaces — sphere,
  /// torus, steiner — or then clipped to the scene's box), an axis-aligned box, or a sphere.
  enum class Bound { None, Box, Sphere };
  Bound bound = Bound::None;
  Vec3d box_lo{0, 0, 0}, box_hi{0, 0, 0};  ///< Bound::Box
  Vec3d centre{0, 0, 0};                   ///< Bound::Sphere
  double radius = 0;                       ///< Bound::Sphere
  Material material;
  int mesh = -1;      ///< its tessellation in Scene::meshes (-1: none)
  std::string where;  ///< "surfaces[2]" (messages)
  int degree() const {
    int d = 0;
    for (const auto& t : terms) d = std::max(d, t.i + t.j + t.k);
    return d;
  }
};

struct Light {
  enum class Type { Sun, Point };
  Type type = Type::Sun;
  std::string name;
  Vector3 direction{0, 0, 1};  ///< Sun: direction toward the sun (not unit), exact
  Point3 position{0, 0, 0};    ///< Point: position, exact
  double intensity = 1.0;      ///< IZ
  Vec3d color{1, 1, 1};
  bool is_sun() const { return type == Type::Sun; }
};

/// Sun with the given direction toward the sun. \throws InputError on zero or non-finite input.
Light sun_from_direction(const Vec3d& toward_sun, const std::string& name = "sun");
/// Sun at azimuth (degrees clockwise from north = +y, east = +x) and altitude (degrees above the
/// horizon z = 0). The direction is rounded to doubles once, then exact.
Light sun_from_angles(double azimuth_deg, double altitude_deg, const std::string& name = "sun");
/// Point light shining in all directions. \throws InputError on non-finite input.
Light point_light(const Vec3d& position, double intensity = 1.0, const std::string& name = "point");

/// A camera as specified (scene file, presets; doubles). view/camera.h builds the exact Camera
/// from it (make_camera): perspective or parallel.
struct CameraSpec {
  enum class Type { Perspective, Parallel };
  Type type = Type::Perspective;
  Vec3d eye{10, -10, 10}, target{0, 0, 0}, up{0, 0, 1};
  Vec3d direction{0, 0, -1};  ///< Parallel: viewing direction
  double fov_deg = 45;        ///< Perspective: vertical field of view
  Vec3d image_normal{0, 0, 0};  ///< Parallel: normal of the image plane; 0 = `direction`
                                ///< (orthographic); another normal makes an oblique projection
  double ortho_height = 0;    ///< Parallel: window height in scene units; 0 = fit to the scene
  int width = 800, height = 600;
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Face> faces;
  std::vector<Solid> solids;  ///< connected components of the meshes' faces (Solid)
  std::vector<Light> lights;
  std::optional<CameraSpec> camera;
  std::vector<Diagnostic> diagnostics;
  int input_faces = 0;        ///< input faces seen, across meshes
  int dropped_faces = 0;      ///< zero-area faces dropped
  int triangulated_faces = 0; ///< non-planar faces triangulated
  std::vector<std::string> semantics;  ///< semantic surface types named by Face::semantic
  /// Real coordinates = unit · scene coordinates + origin, exactly (city models read relative to
  /// an exact local origin, io/cityjson.h); written to the outputs so that results map back.
  /// 0 for plain meshes.
  Vec3d origin{0, 0, 0};
  /// The real length of one scene unit: 1, or a CityJSON transform's scale when the scene keeps
  /// its integer grid as coordinates (io/load.h LoadOptions::grid_units; every vertex is then a
  /// small integer, which the exact kernel's fast paths take). Writers that honour it give real
  /// lengths (×unit) and areas (×unit²); only callers whose every consumer does ask for it.
  double unit = 1.0;
  std::string crs;  ///< coordinate reference system as read ("" = unknown)
  /// Algebraic surfaces (the ray tracer's curved objects); each also tessellated as a mesh.
  std::vector<AlgebraicSurface> surfaces;
  /// Per-face materials (Face::material); meshes keep theirs in Mesh::material.
  std::vector<Material> materials;
  /// Shading settings of the scene file (shade/render.h reads them): It, and d0 of (d + d0).
  double ambient = 1.0;
  double d0 = 1.0;

  const Material& material_of(const Face& f) const {
    return f.material >= 0 ? materials[static_cast<std::size_t>(f.material)] : meshes[static_cast<std::size_t>(f.mesh_id)].material;
  }
};

/// Convert `raw` exactly, apply `xf`, and append it to `scene` (see the contract above).
/// \returns the new mesh id. \throws InputError naming raw.source and the element.
int add_mesh(Scene& scene, const RawMesh& raw, const Material& material = {},
             const Transform& xf = {});

/// Append an open mesh of exact planar polygons (counter-clockwise seen from the front; pieces
/// of faces, for instance). Zero-area polygons are dropped; each polygon is a solid of its own,
/// open (not analysed). \returns the new mesh id.
int add_exact_polygons(Scene& scene, const std::vector<std::vector<Point3>>& polygons,
                       const std::string& name, const Material& material = {});

/// The face's polygon as a 3D loop of doubles (for writers).
std::vector<Vec3d> to_doubles(const std::vector<Point3>& pts);

}  // namespace sciagraph
