#include "sciagraph/core/scene.h"

#include "sciagraph/core/convex_cells.h"
#include "sciagraph/core/polygons.h"
#include "core/dyadic.h"
#include "core/solids.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <type_traits>
#include <stdexcept>

namespace sciagraph {

namespace {

std::string where(const RawMesh& raw, int f) {
  if (f < static_cast<int>(raw.face_paths.size()) && !raw.face_paths[f].empty()) return raw.face_paths[f];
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
//
// Read vertices are doubles (core/dyadic.h): then the same exact sum is taken in 128-bit integers
// (each axis's coordinates below 2^60 after one power-of-two scale: differences and sums below
// 2^61, products below 2^122, up to 32 terms below 2^127). Measured (perf, reading a one-mesh OBJ
// city of 10,000 boxes): the rationals' sums were half of reading.
constexpr std::size_t kNewellIntegerMax = 32;

// The loop's coordinates as integers c[axis][i], coordinate = c · 2^e[axis]; false when one is not
// known to be a double or they spread too wide.
bool integer_coordinates(const std::vector<Point3>& v, std::vector<long long> (&c)[3], long (&e)[3]) {
  const std::size_t n = v.size();
  std::vector<double> d(n);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < n; ++i)
      if (!detail::known_double(CGAL::approx(v[i]).cartesian(a), d[i])) return false;
    if (!detail::common_exponent(d, e[a])) return false;
    c[a].resize(n);
    for (std::size_t i = 0; i < n; ++i) c[a][i] = detail::scaled_integer(d[i], e[a]);
  }
  return true;
}

Vector3 newell(const std::vector<Point3>& v) {
  const std::size_t n = v.size();
  if (n <= kNewellIntegerMax) {
    std::vector<long long> c[3];
    long e[3];
    if (integer_coordinates(v, c, e)) {
      __int128 s[3] = {0, 0, 0};
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, d = (a + 2) % 3;
          s[a] += static_cast<__int128>(c[b][i] - c[b][j]) * static_cast<__int128>(c[d][i] + c[d][j]);
        }
      }
      return Vector3(FT(detail::to_rational(s[0], e[1] + e[2])), FT(detail::to_rational(s[1], e[2] + e[0])),
                     FT(detail::to_rational(s[2], e[0] + e[1])));
    }
  }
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

static_assert(std::is_nothrow_move_constructible_v<Face>, "a Face moves without copying (MovablePolygon2)");

// A vertex read as doubles (known_double: its interval is one double, which is its exact value)
// gives a chart point built from the two doubles, one node; otherwise a point of the two lazy
// coordinates (three nodes and a DAG below them). Measured (perf, reading a one-mesh OBJ city of
// 10,000 boxes): the lazy form was 10 % of reading.
Point2 to_chart(const Point3& p, int ua, int ub) {
  const auto& a = CGAL::approx(p);
  double u, v;
  if (detail::known_double(a.cartesian(ua), u) && detail::known_double(a.cartesian(ub), v)) return Point2(u, v);
  return Point2(p.cartesian(ua), p.cartesian(ub));
}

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

std::vector<Point2> chart_ring(const std::vector<Point3>& ring, int ua, int ub) {
  std::vector<Point2> c;
  c.reserve(ring.size());
  for (const auto& p : ring) c.push_back(to_chart(p, ua, ub));
  return c;
}

// Build a planar face from exact vertices (the outer ring; holes are attached later by
// attach_holes); returns false when its area is zero.
bool make_face(Face& f) {
  f.normal = newell(f.vertices);
  if (f.normal == CGAL::NULL_VECTOR) return false;
  f.axis = dominant_axis(f.normal);
  chart_axes(f.normal, f.axis, f.ua, f.ub);
  f.plane = Plane3(f.vertices[0], f.normal);
  const std::vector<Point2> c = chart_ring(f.vertices, f.ua, f.ub);
  f.polygon = Polygon2(c.begin(), c.end());
  f.convex = f.polygon.is_convex();
  bbox_of(f);
  if (!f.convex && f.polygon.is_simple()) {
    if (c.size() <= kEarClipMax) ear_clip(c, f.triangles);
    else detail::triangulate_simple(c, f.triangles);
  }
  return true;
}

// The rings of face f in its chart: the outer polygon, then the hole polygons.
std::vector<std::vector<Point2>> chart_rings(const Face& f) {
  std::vector<std::vector<Point2>> rings{std::vector<Point2>(f.polygon.vertices_begin(), f.polygon.vertices_end())};
  for (const auto& h : f.hole_polygons) rings.emplace_back(h.vertices_begin(), h.vertices_end());
  return rings;
}

}  // namespace

bool Transform::is_identity() const {
  static const std::array<double, 9> I{1, 0, 0, 0, 1, 0, 0, 0, 1};
  return A == I && t == Vec3d{0, 0, 0};
}

// An exact leaf from the normal's exact coordinates, not a lazy DAG: the light pass asks every
// face for it once per light (Face::area).
FT Face::area_scale_sq() const {
  const auto& n = CGAL::exact(normal);
  const auto& nk = n.cartesian(axis);
  if (n.cartesian((axis + 1) % 3) == 0 && n.cartesian((axis + 2) % 3) == 0) return ft_one();
  return FT((n.x() * n.x() + n.y() * n.y() + n.z() * n.z()) / (nk * nk));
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

ExactArea Face::area() const {
  if (hole_polygons.empty()) return ExactArea{area_leaf(polygon), area_scale_sq()};
  return ExactArea{area_leaf({region()}), area_scale_sq()};
}

const Point3& Face::corner(int k) const {
  std::size_t i = static_cast<std::size_t>(k);
  if (i < vertices.size()) return vertices[i];
  i -= vertices.size();
  for (const auto& h : holes) {
    if (i < h.size()) return h[i];
    i -= h.size();
  }
  throw std::out_of_range("Face::corner: index " + std::to_string(k));
}

const Point2& Face::chart_corner(int k) const {
  std::size_t i = static_cast<std::size_t>(k);
  if (i < polygon.size()) return polygon[static_cast<int>(i)];
  i -= polygon.size();
  for (const auto& h : hole_polygons) {
    if (i < h.size()) return h[static_cast<int>(i)];
    i -= h.size();
  }
  throw std::out_of_range("Face::chart_corner: index " + std::to_string(k));
}

bool Face::contains(const Point2& q) const {
  if (polygon.bounded_side(q) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (const auto& h : hole_polygons)
    if (h.bounded_side(q) == CGAL::ON_BOUNDED_SIDE) return false;
  return true;
}

PolygonWithHoles2 Face::region() const {
  return PolygonWithHoles2(polygon, hole_polygons.begin(), hole_polygons.end());
}

namespace {

// \throws InputError on a non-finite transform or a mesh without faces.
void check_input(const RawMesh& raw, const Transform& xf) {
  for (double a : xf.A)
    if (!std::isfinite(a)) throw InputError(raw.source, "transform", "non-finite matrix entry");
  for (double a : xf.t)
    if (!std::isfinite(a)) throw InputError(raw.source, "transform", "non-finite translation");
  if (raw.faces.empty()) throw InputError(raw.source, "", "mesh has no faces");
  for (std::size_t f = 0; f < raw.face_uv.size() && f < raw.faces.size(); ++f) {
    if (raw.face_uv[f].empty()) continue;
    if (raw.face_uv[f].size() != raw.faces[f].size())
      throw InputError(raw.source, where(raw, static_cast<int>(f)),
                       std::to_string(raw.face_uv[f].size()) + " texture coordinates for " +
                           std::to_string(raw.faces[f].size()) + " corners");
    for (const auto& uv : raw.face_uv[f])
      if (!std::isfinite(uv[0]) || !std::isfinite(uv[1]))
        throw InputError(raw.source, where(raw, static_cast<int>(f)), "non-finite texture coordinate");
  }
  for (std::size_t f = 0; f < raw.face_material.size() && f < raw.faces.size(); ++f)
    if (raw.face_material[f] < -1 || raw.face_material[f] >= static_cast<int>(raw.materials.size()))
      throw InputError(raw.source, where(raw, static_cast<int>(f)),
                       "material index " + std::to_string(raw.face_material[f]) + " out of range");
}

// Per-face materials and texture coordinates of the kept faces (pieces of a triangulated or split
// face keep their input face's): a corner's UV is that of the input corner with the same vertex
// index; a face whose corners are not all found gets none.
void attach_materials_and_uv(const RawMesh& raw, int first_face_id, int material_base, std::vector<Face>& faces) {
  for (auto& f : faces) {
    const std::size_t k = static_cast<std::size_t>(f.face_id - first_face_id);
    if (k < raw.face_material.size() && raw.face_material[k] >= 0) f.material = material_base + raw.face_material[k];
    if (k >= raw.face_uv.size() || raw.face_uv[k].empty() || f.vidx.size() != f.vertices.size()) continue;
    const auto& corners = raw.faces[k];
    std::vector<std::array<double, 2>> uv;
    for (const int vi : f.vidx) {
      const auto it = std::find(corners.begin(), corners.end(), vi);
      if (it == corners.end()) break;
      uv.push_back(raw.face_uv[k][static_cast<std::size_t>(it - corners.begin())]);
    }
    if (uv.size() == f.vertices.size()) f.uv = std::move(uv);
  }
}

// An exact coordinate as a leaf: the double itself when the value is one (then it is a "known
// double", dyadic.h, for the integer fast paths of reading and the pass), else the rational.
FT coordinate_leaf(const mpq_class& q) {
  const double d = q.get_d();
  if (std::isfinite(d) && mpq_class(d) == q) return FT(d);
  return FT(q);
}

// a + b when that sum is a double (TwoSum's error is zero), the usual case of a city model
// moved to an origin near it (Sterbenz: close values subtract exactly); else the rational sum.
FT exact_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  if (std::isfinite(s) && (a - (s - bb)) + (b - bb) == 0) return FT(s);
  return coordinate_leaf(mpq_class(a) + mpq_class(b));
}

// raw's vertices converted exactly and mapped by xf (the identity skips the arithmetic), each
// coordinate computed in rationals directly and kept as a leaf (not a lazy DAG of products and
// sums: perf, reading the 3DBAG tile, whose coordinates are moved to an origin, the DAGs'
// evaluation was 10 % of reading and every later use of a coordinate went through the rational
// path). \throws InputError naming the first non-finite vertex.
std::vector<Point3> exact_vertices(const RawMesh& raw, const Transform& xf) {
  const bool identity = xf.is_identity();
  const bool translation = xf.A == Transform{}.A;
  mpq_class A[9], t[3], sum, term;
  for (int i = 0; i < 9; ++i) A[i] = xf.A[i];
  for (int i = 0; i < 3; ++i) t[i] = xf.t[i];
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
    for (int r = 0; r < 3; ++r) {
      if (translation) {
        x[r] = exact_sum(v[r], xf.t[r]);
        continue;
      }
      sum = t[r];
      for (int c = 0; c < 3; ++c)
        if (xf.A[3 * r + c] != 0) {
          term = v[c];
          sum += A[3 * r + c] * term;
        }
      x[r] = coordinate_leaf(sum);
    }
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

// A ring's vertex indices with repeated consecutive vertices (equal exact points, also last =
// first) removed. \throws InputError on an index out of range.
std::vector<int> distinct_ring(const InputFace& in, const std::vector<int>& ring, const std::vector<Point3>& vertices) {
  std::vector<int> ids;
  for (int v : ring) {
    if (v < 0 || v >= static_cast<int>(vertices.size()))
      throw InputError(in.raw.source, in.where_in_source(), "vertex index " + std::to_string(v) + " out of range");
    if (ids.empty() || vertices[ids.back()] != vertices[v]) ids.push_back(v);
  }
  while (ids.size() > 1 && vertices[ids.front()] == vertices[ids.back()]) ids.pop_back();
  return ids;
}

// The corners' vertex indices (index space of Face::triangles): vidx, then the holes' hole_vidx.
std::vector<int> corner_vidx(const Face& f) {
  std::vector<int> out = f.vidx;
  for (const auto& h : f.hole_vidx) out.insert(out.end(), h.begin(), h.end());
  return out;
}

// The input face's holes (RawMesh::holes) into f.holes / f.hole_vidx, repeats removed; a hole
// with fewer than 3 distinct vertices is dropped with a Diagnostic.
void read_holes(const InputFace& in, const std::vector<Point3>& vertices, Face& f, Scene& scene) {
  if (static_cast<std::size_t>(in.index) >= in.raw.holes.size()) return;
  const auto& rings = in.raw.holes[static_cast<std::size_t>(in.index)];
  for (std::size_t h = 0; h < rings.size(); ++h) {
    const std::vector<int> ids = distinct_ring(in, rings[h], vertices);
    if (ids.size() < rings[h].size()) scene.diagnostics.push_back({in.at, "hole " + std::to_string(h) + ": repeated vertices removed"});
    if (ids.size() < 3) {
      scene.diagnostics.push_back({in.at, "hole " + std::to_string(h) + ": fewer than 3 distinct vertices, dropped"});
      continue;
    }
    f.hole_vidx.push_back(ids);
    f.holes.emplace_back();
    for (int v : ids) f.holes.back().push_back(vertices[v]);
  }
}

// The holes in f's chart (Face::hole_polygons), each made clockwise: a hole with zero area is
// dropped, one oriented like the exterior reversed (each with a Diagnostic).
void chart_holes(const InputFace& in, Face& f, Scene& scene) {
  std::vector<std::vector<Point3>> holes;
  std::vector<std::vector<int>> hole_vidx;
  f.hole_polygons.clear();
  for (std::size_t h = 0; h < f.holes.size(); ++h) {
    std::vector<Point2> c = chart_ring(f.holes[h], f.ua, f.ub);
    const FT a = area(Polygon2(c.begin(), c.end()));
    if (CGAL::is_zero(a)) {
      scene.diagnostics.push_back({in.at, "hole " + std::to_string(h) + ": zero area, dropped"});
      continue;
    }
    holes.push_back(f.holes[h]);
    hole_vidx.push_back(f.hole_vidx[h]);
    if (CGAL::is_positive(a)) {
      scene.diagnostics.push_back({in.at, "hole " + std::to_string(h) + ": oriented like the exterior, reversed"});
      std::reverse(c.begin(), c.end());
      std::reverse(holes.back().begin(), holes.back().end());
      std::reverse(hole_vidx.back().begin(), hole_vidx.back().end());
    }
    f.hole_polygons.emplace_back(c.begin(), c.end());
  }
  f.holes = std::move(holes);
  f.hole_vidx = std::move(hole_vidx);
}

// A face piece from exact 3D corners that are vertices of the mesh (indices `ids`).
bool make_part(const InputFace& in, const std::vector<int>& ids, const std::vector<Point3>& vertices, int part, Face& t3) {
  t3.face_id = in.face_id;
  t3.mesh_id = in.mesh_id;
  t3.part = part;
  for (int k : ids) {
    t3.vertices.push_back(vertices[k]);
    t3.vidx.push_back(k);
  }
  return make_face(t3);
}

// A non-planar face f (holes included) as exact triangles (in its chart, the projection along
// the Newell normal's dominant axis: ear clipping, or the constrained triangulation when it has
// holes or many vertices), appended to `faces` with parts 0, 1, …; zero-area triangles are
// dropped with a Diagnostic. \throws InputError when the projection is not simple (a lenient
// mesh drops the face with a Diagnostic instead).
void triangulate_non_planar(const InputFace& in, Face& f, const std::vector<Point3>& vertices, Scene& scene,
                            std::vector<Face>& faces) {
  chart_holes(in, f, scene);
  const std::vector<std::vector<Point2>> rings = chart_rings(f);
  const std::vector<Point2>& c = rings.front();
  std::vector<std::array<int, 3>> tris;
  const bool ok = f.polygon.is_simple() && f.polygon.orientation() == CGAL::COUNTERCLOCKWISE &&
                  (f.has_holes() ? detail::triangulate_with_holes(rings, tris)
                                 : c.size() <= kEarClipMax ? ear_clip(c, tris) : detail::triangulate_simple(c, tris));
  if (!ok) {
    const std::string why = f.has_holes() ? "non-planar face whose projection (with its holes) is not a valid polygon"
                                          : "non-planar face whose projection is not simple";
    if (!in.raw.lenient) throw InputError(in.raw.source, in.where_in_source(), why + " (cannot triangulate)");
    scene.dropped_faces++;
    scene.diagnostics.push_back({in.at, why + ": dropped"});
    return;
  }
  scene.triangulated_faces++;
  scene.diagnostics.push_back({in.at, std::string("non-planar face") + (f.has_holes() ? " with holes" : "") +
                                          " triangulated into " + std::to_string(tris.size()) + " triangles"});
  const std::vector<int> corners = corner_vidx(f);
  int part = 0;
  for (const auto& tri : tris) {
    Face t3;
    if (!make_part(in, {corners[tri[0]], corners[tri[1]], corners[tri[2]]}, vertices, part, t3)) {
      scene.diagnostics.push_back({in.at, "zero-area triangle of a non-planar face dropped"});
      continue;
    }
    ++part;
    faces.push_back(std::move(t3));
  }
}

// Exact chart polygons as face parts of input face `in` (each lifted onto f's plane; corners
// that are not vertices of the mesh yet, such as crossing points, are appended to `vertices`).
// A polygon with holes that is valid stays one part with holes; otherwise its triangles.
class PartWriter {
 public:
  PartWriter(const InputFace& in, const Face& f, std::vector<Point3>& vertices) : in_(in), f_(f), vertices_(vertices) {
    const std::vector<int> corners = corner_vidx(f);
    for (std::size_t k = 0; k < corners.size(); ++k) index_[f.chart_corner(static_cast<int>(k))] = corners[k];
  }
  void add(const PolygonWithHoles2& piece, std::vector<Face>& faces) {
    Face part;
    if (!make_part(in_, ids(piece.outer_boundary()), vertices_, part_, part)) return;
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) {
      part.hole_vidx.push_back(ids(*h));
      part.holes.emplace_back();
      for (int v : part.hole_vidx.back()) part.holes.back().push_back(vertices_[v]);
      part.hole_polygons.push_back(*h);
    }
    if (part.has_holes()) {
      part.convex = false;
      part.triangles.clear();
      if (!part.polygon.is_simple() || !detail::triangulate_with_holes(chart_rings(part), part.triangles)) {
        std::vector<Polygon2> cells;
        detail::hole_free_cells(piece, cells);
        for (const auto& c : cells) add(PolygonWithHoles2(c), faces);
        return;
      }
    } else if (!part.polygon.is_simple()) {  // weakly simple Boolean output: its triangles
      for (const auto& c : detail::even_odd_triangles({std::vector<Point2>(part.polygon.vertices_begin(), part.polygon.vertices_end())}))
        add(PolygonWithHoles2(c), faces);
      return;
    }
    ++part_;
    faces.push_back(std::move(part));
  }
  int parts() const { return part_; }

 private:
  std::vector<int> ids(const Polygon2& ring) {
    std::vector<int> out;
    for (const auto& p : ring.container()) {
      auto it = index_.find(p);
      if (it == index_.end()) {
        it = index_.emplace(p, static_cast<int>(vertices_.size())).first;
        vertices_.push_back(f_.lift(p));
      }
      out.push_back(it->second);
    }
    return out;
  }
  const InputFace& in_;
  const Face& f_;
  std::vector<Point3>& vertices_;
  std::map<Point2, int> index_;
  int part_ = 0;
};

// The loops of a ring that visits a point more than once, split at the repeated points (each
// loop visits every point once). Chart points, positions into `c`.
std::vector<std::vector<int>> split_at_repeats(const std::vector<Point2>& c) {
  std::vector<std::vector<int>> loops;
  std::vector<int> stack;
  std::map<Point2, std::size_t> at;  // point -> position in stack
  for (int k = 0; k < static_cast<int>(c.size()); ++k) {
    auto it = at.find(c[k]);
    if (it != at.end()) {  // close the loop from the earlier visit to here
      const std::size_t from = it->second;
      loops.emplace_back(stack.begin() + static_cast<long>(from), stack.end());
      for (std::size_t i = from + 1; i < stack.size(); ++i) at.erase(c[stack[i]]);
      stack.resize(from + 1);
      continue;
    }
    at[c[k]] = stack.size();
    stack.push_back(k);
  }
  loops.push_back(stack);
  return loops;
}

// A planar face whose rings are no valid polygon with holes (a self-touching or self-crossing
// exterior, holes outside it or overlapping): the exterior split at repeated points into loops,
// the region (∪ counter-clockwise loops − ∪ clockwise loops − ∪ holes) as face parts, exactly.
// A loop that crosses itself: an InputError, or for a lenient mesh the even-odd region of all
// rings. Returns the parts added; each case has a Diagnostic.
void add_region_parts(const InputFace& in, const Face& f, std::vector<Point3>& vertices, Scene& scene,
                      std::vector<Face>& faces) {
  const std::vector<Point2> c(f.polygon.vertices_begin(), f.polygon.vertices_end());
  Region outer, inner;
  bool crossing = false;
  for (const auto& loop : split_at_repeats(c)) {
    if (loop.size() < 3) continue;
    std::vector<Point2> pts;
    for (int k : loop) pts.push_back(c[k]);
    Polygon2 p(pts.begin(), pts.end());
    if (!p.is_simple()) { crossing = true; break; }
    const FT a = area(p);
    if (CGAL::is_zero(a)) continue;
    if (CGAL::is_negative(a)) p.reverse_orientation();
    (CGAL::is_positive(a) ? outer : inner).emplace_back(std::move(p));
  }
  std::string what;
  Region region;
  if (crossing) {
    if (!in.raw.lenient) throw InputError(in.raw.source, in.where_in_source(), "self-intersecting face");
    std::vector<std::vector<Point2>> loops = chart_rings(f);
    for (const auto& t : detail::even_odd_triangles(loops)) region.emplace_back(t);
    what = "self-intersecting face: taken as its even-odd region";
  } else {
    for (const auto& h : f.hole_polygons) {
      Polygon2 p = h;
      p.reverse_orientation();
      inner.emplace_back(std::move(p));
    }
    region = outer.size() == 1 ? Region{outer.front()} : union_region(outer);
    if (!inner.empty()) region = difference(region, union_region(inner));
    what = f.polygon.is_simple() ? "holes not inside the exterior or overlapping: face taken as the exterior minus the holes"
                                 : "self-touching face split at its repeated vertices";
  }
  PartWriter parts(in, f, vertices);
  for (const auto& piece : region) parts.add(piece, faces);
  scene.diagnostics.push_back({in.at, what + " (" + std::to_string(parts.parts()) + " parts)"});
  if (parts.parts() == 0) scene.dropped_faces++;
}

// One input face into `faces` (see scene.h): repeats removed, a zero-area face dropped and a
// non-planar one triangulated (each with a Diagnostic), holes attached. \throws InputError on a
// bad index, a self-intersecting face or a non-planar face that cannot be triangulated.
void add_input_face(const InputFace& in, std::vector<Point3>& vertices, Scene& scene, std::vector<Face>& faces) {
  const std::vector<int> ids = distinct_ring(in, in.raw.faces[in.index], vertices);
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
  read_holes(in, vertices, f, scene);
  bool planar = true;
  for (const auto& p : f.vertices)
    if (f.plane.oriented_side(p) != CGAL::ON_ORIENTED_BOUNDARY) { planar = false; break; }
  for (const auto& h : f.holes)
    for (const auto& p : h)
      if (planar && f.plane.oriented_side(p) != CGAL::ON_ORIENTED_BOUNDARY) planar = false;
  if (!planar) return triangulate_non_planar(in, f, vertices, scene, faces);
  chart_holes(in, f, scene);
  if (f.polygon.is_simple()) {
    if (!f.has_holes()) return faces.push_back(std::move(f));
    std::vector<std::array<int, 3>> tris;
    if (detail::triangulate_with_holes(chart_rings(f), tris)) {
      f.convex = false;
      f.triangles = std::move(tris);
      return faces.push_back(std::move(f));
    }
  }
  add_region_parts(in, f, vertices, scene, faces);
}

// ---------------------------------------------------------------------------- orientation

// Face f turned over: every ring reversed, the plane, chart and triangles rebuilt (exact).
void reverse_face(Face& f) {
  std::reverse(f.vertices.begin(), f.vertices.end());
  std::reverse(f.vidx.begin(), f.vidx.end());
  std::reverse(f.uv.begin(), f.uv.end());
  for (auto& h : f.holes) std::reverse(h.begin(), h.end());
  for (auto& h : f.hole_vidx) std::reverse(h.begin(), h.end());
  f.triangles.clear();
  make_face(f);
  f.hole_polygons.clear();
  for (const auto& h : f.holes) {
    const std::vector<Point2> c = chart_ring(h, f.ua, f.ub);
    f.hole_polygons.emplace_back(c.begin(), c.end());
  }
  if (f.has_holes()) {
    f.convex = false;
    detail::triangulate_with_holes(chart_rings(f), f.triangles);
  }
}

// Six times the exact signed volume enclosed by faces (outward = positive): Σ p·N over every
// ring (N its Newell vector; holes, clockwise, subtract).
FT signed_volume6(const std::vector<Face>& faces, const std::vector<int>& which) {
  std::vector<FT> terms;
  for (int i : which) {
    const Face& f = faces[static_cast<std::size_t>(i)];
    terms.push_back(f.normal * (f.vertices[0] - CGAL::ORIGIN));
    for (const auto& h : f.holes) terms.push_back(newell(h) * (h[0] - CGAL::ORIGIN));
  }
  return pairwise_sum(std::move(terms));
}

// Real models carry faces given the wrong way round. Whole shells given inside out (the PLATEAU
// solids) are reversed by the CityJSON reader, which knows exterior shells from voids; here,
// faces that share an edge with exactly one other face must run along it in opposite directions:
// a connected set of faces is oriented consistently (the orientation of the larger part kept),
// and when it closes (every edge shared by exactly two faces) and had faces both ways round, it
// is turned outward by the sign of its enclosed volume.
// Done for city models only (RawMesh::lenient: buildings are solids seen from outside); a mesh
// file's orientation is the user's (an inside-out box is a room lit from within) and is kept,
// unchecked. Two-sided materials are left alone. Exact: the volume is summed on
// exact numbers.
void orient_faces(const RawMesh& raw, const Material& material, std::vector<Face>& faces, Scene& scene) {
  if (!raw.lenient || material.two_sided || faces.size() < 2) return;
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edges;  // (a<b) -> (face, runs a->b)
  for (std::size_t i = 0; i < faces.size(); ++i) {
    auto loop = [&](const std::vector<int>& r) {
      for (std::size_t k = 0; k < r.size(); ++k) {
        const int a = r[k], b = r[(k + 1) % r.size()];
        edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(i), a < b});
      }
    };
    loop(faces[i].vidx);
    for (const auto& h : faces[i].hole_vidx) loop(h);
  }
  std::vector<std::vector<std::pair<int, bool>>> adj(faces.size());  // (neighbour, must differ in flip)
  auto corners = [&](int i) {
    std::vector<int> c = corner_vidx(faces[static_cast<std::size_t>(i)]);
    std::sort(c.begin(), c.end());
    return c;
  };
  for (const auto& [e, users] : edges)
    // A face listed twice (the same corners) is a duplicate, not a neighbour to orient by.
    if (users.size() == 2 && users[0].first != users[1].first && corners(users[0].first) != corners(users[1].first)) {
      const bool same_direction = users[0].second == users[1].second;
      adj[static_cast<std::size_t>(users[0].first)].push_back({users[1].first, same_direction});
      adj[static_cast<std::size_t>(users[1].first)].push_back({users[0].first, same_direction});
    }
  std::vector<int> flip(faces.size(), -1);
  int reversed = 0, inside_out = 0;
  for (std::size_t s = 0; s < faces.size(); ++s) {
    if (flip[s] >= 0) continue;
    std::vector<int> part{static_cast<int>(s)};
    flip[s] = 0;
    bool consistent = true;
    for (std::size_t q = 0; q < part.size(); ++q)
      for (const auto& [n, differ] : adj[static_cast<std::size_t>(part[q])]) {
        const int want = flip[static_cast<std::size_t>(part[q])] ^ static_cast<int>(differ);
        if (flip[static_cast<std::size_t>(n)] < 0) {
          flip[static_cast<std::size_t>(n)] = want;
          part.push_back(n);
        } else if (flip[static_cast<std::size_t>(n)] != want) {
          consistent = false;  // not orientable (a Möbius-like soup): leave this part as given
        }
      }
    if (!consistent || part.size() < 2) {
      for (int i : part) flip[static_cast<std::size_t>(i)] = 0;
      continue;
    }
    int ones = 0;
    for (int i : part) ones += flip[static_cast<std::size_t>(i)];
    bool invert = 2 * ones > static_cast<int>(part.size());  // keep the larger part's orientation
    bool closed = true;
    for (int i : part) {
      auto check = [&](const std::vector<int>& r) {
        for (std::size_t k = 0; k < r.size() && closed; ++k) {
          const int a = r[k], b = r[(k + 1) % r.size()];
          closed = edges[{std::min(a, b), std::max(a, b)}].size() == 2;
        }
      };
      check(faces[static_cast<std::size_t>(i)].vidx);
      for (const auto& h : faces[static_cast<std::size_t>(i)].hole_vidx) check(h);
    }
    if (closed && ones > 0) {
      // Faces both ways round in a closed part: orient as the flips say, then outward by the
      // volume's sign. (A consistent closed part is left as given: the CityJSON reader orients
      // whole shells, voids inward, io/cityjson.h.)
      std::vector<int> as_is, turned;
      for (int i : part) (flip[static_cast<std::size_t>(i)] ? turned : as_is).push_back(i);
      const FT v = signed_volume6(faces, as_is) - signed_volume6(faces, turned);
      invert = CGAL::is_negative(v);
      if (invert) inside_out++;
    }
    for (int i : part) {
      const bool turn = (flip[static_cast<std::size_t>(i)] != 0) != invert;
      if (!turn) continue;
      reverse_face(faces[static_cast<std::size_t>(i)]);
      ++reversed;
    }
  }
  if (reversed == 0) return;
  std::string what = std::to_string(reversed) + " of " + std::to_string(faces.size()) + " faces reversed";
  what += inside_out ? " (" + std::to_string(inside_out) + " closed part" + (inside_out > 1 ? "s" : "") +
                           " inside out: negative volume)"
                     : " (oriented like their neighbours)";
  scene.diagnostics.push_back({raw.source + ": mesh '" + raw.name + "'", what});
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
  faces.reserve(raw.faces.size());
  for (std::size_t fi = 0; fi < raw.faces.size(); ++fi) {
    const int i = static_cast<int>(fi);
    add_input_face({raw, i, mesh.first_face_id + i, mesh_id, raw.source + ": " + where(raw, i)}, mesh.vertices,
                   scene, faces);
  }
  scene.input_faces += static_cast<int>(raw.faces.size());
  if (faces.empty()) throw InputError(raw.source, "", "mesh has no face with non-zero area");

  // City attributes: the object's type and parents; each face (every piece of a triangulated
  // one too) keeps its input face's semantic, interned in Scene::semantics.
  mesh.object_type = raw.object_type;
  mesh.parents = raw.parents;
  for (auto& f : faces) {
    const std::size_t k = static_cast<std::size_t>(f.face_id - mesh.first_face_id);
    if (k >= raw.semantics.size() || raw.semantics[k].empty()) continue;
    auto it = std::find(scene.semantics.begin(), scene.semantics.end(), raw.semantics[k]);
    f.semantic = static_cast<int>(it - scene.semantics.begin());
    if (it == scene.semantics.end()) scene.semantics.push_back(raw.semantics[k]);
  }
  const int material_base = static_cast<int>(scene.materials.size());
  scene.materials.insert(scene.materials.end(), raw.materials.begin(), raw.materials.end());
  attach_materials_and_uv(raw, mesh.first_face_id, material_base, faces);
  mesh.face_count = static_cast<int>(faces.size());
  orient_faces(raw, material, faces, scene);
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
int detail::dominant_axis_of(const Vector3& n) { return dominant_axis(n); }
FT detail::enclosed_volume6(const std::vector<Face>& faces, const std::vector<int>& which) {
  return signed_volume6(faces, which);
}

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
