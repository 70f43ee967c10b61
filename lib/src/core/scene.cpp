#include "sciagraph/core/scene.h"

#include "sciagraph/core/convex_cells.h"
#include "core/solids.h"

#include <gmpxx.h>

#include <cmath>
#include <map>
#include <sstream>

namespace sciagraph {

namespace {

std::string where(const RawMesh& raw, int f) {
  std::ostringstream s;
  s << "face " << f;
  if (f < static_cast<int>(raw.face_lines.size()) && raw.face_lines[f] > 0)
    s << " (line " << raw.face_lines[f] << ")";
  return s.str();
}

// The exact Newell normal, summed on the exact coordinates (GMP rationals), with no lazy DAG: a
// lazy running sum over a 200,000-vertex face was a DAG whose exact evaluation overflowed the
// stack, and even summed pairwise the lazy nodes (and the interval conversion of each through
// MPFR) made newell 35 % of reading a one-mesh OBJ city of 10,000 boxes (perf).
Vector3 newell(const std::vector<Point3>& v) {
  const std::size_t n = v.size();
  mpq_class x, y, z;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = CGAL::exact(v[i]);
    const auto& b = CGAL::exact(v[(i + 1) % n]);
    x += (a.y() - b.y()) * (a.z() + b.z());
    y += (a.z() - b.z()) * (a.x() + b.x());
    z += (a.x() - b.x()) * (a.y() + b.y());
  }
  return Vector3(FT(x), FT(y), FT(z));
}

int dominant_axis(const Vector3& n) {
  int k = 0;
  FT best = CGAL::abs(n.x());
  for (int i = 1; i < 3; ++i) {
    FT c = CGAL::abs(n.cartesian(i));
    if (c > best) { best = c; k = i; }
  }
  return k;
}

// Chart axes (ua, ub) after dropping k, ordered so that the chart keeps the 3D orientation seen
// from the side n points to (counter-clockwise stays counter-clockwise).
void chart_axes(const Vector3& n, int k, int& ua, int& ub) {
  ua = (k + 1) % 3;
  ub = (k + 2) % 3;
  if (CGAL::is_negative(n.cartesian(k))) std::swap(ua, ub);
}

Point2 to_chart(const Point3& p, int ua, int ub) { return Point2(p.cartesian(ua), p.cartesian(ub)); }

// Exact ear clipping of a simple counter-clockwise polygon; returns index triples. O(n²) and
// more: beyond kEarClipMax vertices the constrained triangulation (core/convex_cells.h) is used
// instead (a face of 200,000 vertices took 56 s, nearly all here). Small faces keep ear clipping,
// so the triangles of the bundled and degenerate scenes stay as they were.
constexpr std::size_t kEarClipMax = 256;
bool ear_clip(const std::vector<Point2>& pts, std::vector<std::array<int, 3>>& tris) {
  std::vector<int> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::size_t guard = 0;
  while (idx.size() > 3) {
    bool found = false;
    const std::size_t n = idx.size();
    for (std::size_t i = 0; i < n && !found; ++i) {
      int a = idx[(i + n - 1) % n], b = idx[i], c = idx[(i + 1) % n];
      if (CGAL::orientation(pts[a], pts[b], pts[c]) != CGAL::LEFT_TURN) continue;
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        int q = idx[j];
        if (q == a || q == b || q == c) continue;
        if (CGAL::orientation(pts[a], pts[b], pts[q]) != CGAL::RIGHT_TURN &&
            CGAL::orientation(pts[b], pts[c], pts[q]) != CGAL::RIGHT_TURN &&
            CGAL::orientation(pts[c], pts[a], pts[q]) != CGAL::RIGHT_TURN)
          empty = false;
      }
      if (!empty) continue;
      tris.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<long>(i));
      found = true;
    }
    if (!found || ++guard > 100000) return false;
  }
  if (CGAL::orientation(pts[idx[0]], pts[idx[1]], pts[idx[2]]) == CGAL::LEFT_TURN)
    tris.push_back({idx[0], idx[1], idx[2]});
  return true;
}

void bbox_of(Face& f) {
  CGAL::Bbox_3 b = f.vertices.front().bbox();
  for (const auto& p : f.vertices) b += p.bbox();
  f.bbox = {b.xmin(), b.ymin(), b.zmin(), b.xmax(), b.ymax(), b.zmax()};
}

// Build a planar face from exact vertices; returns false when its area is zero.
bool make_face(Face& f) {
  f.normal = newell(f.vertices);
  if (f.normal == CGAL::NULL_VECTOR) return false;
  f.axis = dominant_axis(f.normal);
  chart_axes(f.normal, f.axis, f.ua, f.ub);
  f.plane = Plane3(f.vertices[0], f.normal);
  std::vector<Point2> c;
  c.reserve(f.vertices.size());
  for (const auto& p : f.vertices) c.push_back(to_chart(p, f.ua, f.ub));
  f.polygon = Polygon2(c.begin(), c.end());
  f.convex = f.polygon.is_convex();
  bbox_of(f);
  if (!f.convex && f.polygon.is_simple()) {
    if (c.size() <= kEarClipMax) ear_clip(c, f.triangles);
    else detail::triangulate_simple(c, f.triangles);
  }
  return true;
}

}  // namespace

bool Transform::is_identity() const {
  static const std::array<double, 9> I{1, 0, 0, 0, 1, 0, 0, 0, 1};
  return A == I && t == Vec3d{0, 0, 0};
}

FT Face::area_scale_sq() const {
  const FT nk = normal.cartesian(axis);
  return normal.squared_length() / (nk * nk);
}

Point3 Face::lift(const Point2& p) const {
  // plane: a x + b y + c z + d = 0; solve for the dropped axis.
  FT coef[3] = {plane.a(), plane.b(), plane.c()};
  FT x[3];
  x[ua] = p.x();
  x[ub] = p.y();
  x[axis] = -(coef[ua] * p.x() + coef[ub] * p.y() + plane.d()) / coef[axis];
  return Point3(x[0], x[1], x[2]);
}

Point2 Face::chart(const Point3& p) const { return to_chart(p, ua, ub); }

ExactArea Face::area() const { return ExactArea{sciagraph::area(polygon), area_scale_sq()}; }

namespace {

// \throws InputError on a non-finite transform or a mesh without faces.
void check_input(const RawMesh& raw, const Transform& xf) {
  for (double a : xf.A)
    if (!std::isfinite(a)) throw InputError(raw.source, "transform", "non-finite matrix entry");
  for (double a : xf.t)
    if (!std::isfinite(a)) throw InputError(raw.source, "transform", "non-finite translation");
  if (raw.faces.empty()) throw InputError(raw.source, "", "mesh has no faces");
}

// raw's vertices converted exactly and mapped by xf (the identity skips the arithmetic).
// \throws InputError naming the first non-finite vertex.
std::vector<Point3> exact_vertices(const RawMesh& raw, const Transform& xf) {
  const bool identity = xf.is_identity();
  FT A[9], t[3];
  for (int i = 0; i < 9; ++i) A[i] = FT(xf.A[i]);
  for (int i = 0; i < 3; ++i) t[i] = FT(xf.t[i]);
  std::vector<Point3> out;
  out.reserve(raw.vertices.size());
  for (std::size_t i = 0; i < raw.vertices.size(); ++i) {
    const Vec3d& v = raw.vertices[i];
    for (double c : v)
      if (!std::isfinite(c)) throw InputError(raw.source, "vertex " + std::to_string(i), "non-finite coordinate");
    if (identity) {
      out.emplace_back(v[0], v[1], v[2]);
      continue;
    }
    FT x[3];
    for (int r = 0; r < 3; ++r)
      x[r] = FT(CGAL::exact(A[3 * r] * FT(v[0]) + A[3 * r + 1] * FT(v[1]) + A[3 * r + 2] * FT(v[2]) + t[r]));
    out.emplace_back(x[0], x[1], x[2]);
  }
  return out;
}

// One input face being added: where it is (for errors and diagnostics) and whose it is.
struct InputFace {
  const RawMesh& raw;
  int index;        // in raw.faces
  int face_id;      // across the scene
  int mesh_id;
  std::string at;   // "source: face N (line L)", the diagnostics' `where`
  std::string where_in_source() const { return where(raw, index); }
};

// The face's vertex indices with repeated consecutive vertices (equal exact points, also last =
// first) removed. \throws InputError on an index out of range.
std::vector<int> distinct_corners(const InputFace& in, const std::vector<Point3>& vertices) {
  std::vector<int> ids;
  for (int v : in.raw.faces[in.index]) {
    if (v < 0 || v >= static_cast<int>(vertices.size()))
      throw InputError(in.raw.source, in.where_in_source(), "vertex index " + std::to_string(v) + " out of range");
    if (ids.empty() || vertices[ids.back()] != vertices[v]) ids.push_back(v);
  }
  while (ids.size() > 1 && vertices[ids.front()] == vertices[ids.back()]) ids.pop_back();
  return ids;
}

// A non-planar face f as exact triangles (ear clipping in its chart, the projection along the
// Newell normal's dominant axis), appended to `faces` with parts 0, 1, …; zero-area triangles
// are dropped with a Diagnostic. \throws InputError when the projection is not simple.
void triangulate_non_planar(const InputFace& in, const Face& f, Scene& scene, std::vector<Face>& faces) {
  std::vector<Point2> c;
  for (const auto& p : f.vertices) c.push_back(to_chart(p, f.ua, f.ub));
  std::vector<std::array<int, 3>> tris;
  Polygon2 proj(c.begin(), c.end());
  if (!proj.is_simple() || proj.orientation() != CGAL::COUNTERCLOCKWISE ||
      !(c.size() <= kEarClipMax ? ear_clip(c, tris) : detail::triangulate_simple(c, tris)))
    throw InputError(in.raw.source, in.where_in_source(),
                     "non-planar face whose projection is not simple (cannot triangulate)");
  scene.triangulated_faces++;
  scene.diagnostics.push_back({in.at, "non-planar face triangulated into " + std::to_string(tris.size()) + " triangles"});
  int part = 0;
  for (const auto& tri : tris) {
    Face t3;
    t3.face_id = in.face_id;
    t3.mesh_id = in.mesh_id;
    t3.part = part;
    for (int k : tri) {
      t3.vertices.push_back(f.vertices[k]);
      t3.vidx.push_back(f.vidx[k]);
    }
    if (!make_face(t3)) {
      scene.diagnostics.push_back({in.at, "zero-area triangle of a non-planar face dropped"});
      continue;
    }
    ++part;
    faces.push_back(std::move(t3));
  }
}

// One input face into `faces` (see scene.h): repeats removed, a zero-area face dropped and a
// non-planar one triangulated (each with a Diagnostic). \throws InputError on a bad index, a
// self-intersecting face or a non-planar face that cannot be triangulated.
void add_input_face(const InputFace& in, const std::vector<Point3>& vertices, Scene& scene,
                    std::vector<Face>& faces) {
  const std::vector<int> ids = distinct_corners(in, vertices);
  if (ids.size() < in.raw.faces[in.index].size()) scene.diagnostics.push_back({in.at, "repeated vertices removed"});
  if (ids.size() < 3) {
    scene.dropped_faces++;
    scene.diagnostics.push_back({in.at, "zero-area face dropped (fewer than 3 distinct vertices)"});
    return;
  }
  Face f;
  f.face_id = in.face_id;
  f.mesh_id = in.mesh_id;
  f.vidx = ids;
  for (int v : ids) f.vertices.push_back(vertices[v]);
  if (!make_face(f)) {
    scene.dropped_faces++;
    scene.diagnostics.push_back({in.at, "zero-area face dropped"});
    return;
  }
  bool planar = true;
  for (const auto& p : f.vertices)
    if (f.plane.oriented_side(p) != CGAL::ON_ORIENTED_BOUNDARY) { planar = false; break; }
  if (!planar) return triangulate_non_planar(in, f, scene, faces);
  if (!f.polygon.is_simple()) {
    if (!in.raw.lenient) throw InputError(in.raw.source, in.where_in_source(), "self-intersecting face");
    scene.dropped_faces++;
    scene.diagnostics.push_back({in.at, "self-intersecting face dropped"});
    return;
  }
  faces.push_back(std::move(f));
}

}  // namespace

int add_mesh(Scene& scene, const RawMesh& raw, const Material& material, const Transform& xf) {
  check_input(raw, xf);
  Mesh mesh;
  mesh.name = raw.name;
  mesh.source = raw.source;
  mesh.material = material;
  mesh.first_face = static_cast<int>(scene.faces.size());
  mesh.first_face_id = scene.input_faces;
  mesh.input_face_count = static_cast<int>(raw.faces.size());
  const int mesh_id = static_cast<int>(scene.meshes.size());
  mesh.vertices = exact_vertices(raw, xf);

  std::vector<Face> faces;
  for (std::size_t fi = 0; fi < raw.faces.size(); ++fi) {
    const int i = static_cast<int>(fi);
    add_input_face({raw, i, mesh.first_face_id + i, mesh_id, raw.source + ": " + where(raw, i)}, mesh.vertices,
                   scene, faces);
  }
  scene.input_faces += static_cast<int>(raw.faces.size());
  if (faces.empty()) throw InputError(raw.source, "", "mesh has no face with non-zero area");

  mesh.face_count = static_cast<int>(faces.size());
  detail::add_solids(scene, mesh, mesh_id, faces);
  for (auto& f : faces) scene.faces.push_back(std::move(f));
  scene.meshes.push_back(std::move(mesh));
  return mesh_id;
}

int add_exact_polygons(Scene& scene, const std::vector<std::vector<Point3>>& polygons,
                       const std::string& name, const Material& material) {
  Mesh mesh;
  mesh.name = name;
  mesh.source = name;
  mesh.material = material;
  mesh.first_face = static_cast<int>(scene.faces.size());
  mesh.first_face_id = scene.input_faces;
  mesh.input_face_count = static_cast<int>(polygons.size());
  const int mesh_id = static_cast<int>(scene.meshes.size());
  std::vector<Face> faces;
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    Face f;
    f.face_id = mesh.first_face_id + static_cast<int>(k);
    f.mesh_id = mesh_id;
    for (const auto& p : polygons[k]) {
      f.vidx.push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.push_back(p);
      f.vertices.push_back(p);
    }
    if (f.vertices.size() < 3 || !make_face(f)) continue;
    faces.push_back(std::move(f));
  }
  scene.input_faces += static_cast<int>(polygons.size());
  mesh.face_count = static_cast<int>(faces.size());
  detail::add_open_solids(scene, mesh, mesh_id, faces);
  for (auto& f : faces) scene.faces.push_back(std::move(f));
  scene.meshes.push_back(std::move(mesh));
  return mesh_id;
}

Vector3 detail::newell_normal(const std::vector<Point3>& loop) { return newell(loop); }

Light sun_from_direction(const Vec3d& d, const std::string& name) {
  for (double c : d)
    if (!std::isfinite(c)) throw InputError("", "light '" + name + "'", "non-finite sun direction");
  if (d[0] == 0 && d[1] == 0 && d[2] == 0)
    throw InputError("", "light '" + name + "'", "zero sun direction");
  Light l;
  l.type = Light::Type::Sun;
  l.name = name;
  l.direction = Vector3(d[0], d[1], d[2]);
  return l;
}

Light sun_from_angles(double az, double alt, const std::string& name) {
  if (!std::isfinite(az) || !std::isfinite(alt))
    throw InputError("", "light '" + name + "'", "non-finite azimuth or altitude");
  if (alt < -90 || alt > 90)
    throw InputError("", "light '" + name + "'", "altitude outside [-90, 90] degrees");
  const double d2r = M_PI / 180.0;
  const double ca = std::cos(alt * d2r);
  return sun_from_direction({std::sin(az * d2r) * ca, std::cos(az * d2r) * ca, std::sin(alt * d2r)}, name);
}

Light point_light(const Vec3d& p, double intensity, const std::string& name) {
  for (double c : p)
    if (!std::isfinite(c)) throw InputError("", "light '" + name + "'", "non-finite position");
  if (!std::isfinite(intensity) || intensity < 0)
    throw InputError("", "light '" + name + "'", "intensity must be finite and >= 0");
  Light l;
  l.type = Light::Type::Point;
  l.name = name;
  l.position = Point3(p[0], p[1], p[2]);
  l.intensity = intensity;
  return l;
}

std::vector<Vec3d> to_doubles(const std::vector<Point3>& pts) {
  std::vector<Vec3d> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  return out;
}

}  // namespace sciagraph
