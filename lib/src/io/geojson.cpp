// io/geojson.cpp — GeoJSON footprints to prisms (see io/geojson.h and docs/cityjson.md).
//
// Three passes: read and check every feature, cleaning and orienting its rings in the file's
// doubles (equality and exact area signs need no frame); choose the local origin from the kept
// footprints; build the prisms in the local frame.
#include "sciagraph/io/geojson.h"

#include "io/exact_frame.h"
#include "io/file_text.h"
#include "io/json_read.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sciagraph::io {

namespace {

using frame::V2;
using jsonr::Access;
using jsonr::fmt;
using jsonr::index_path;
using jsonr::json;
using jsonr::key_path;
using jsonr::type_name;

struct Ring {
  std::vector<V2> pts;  // cleaned, oriented (exterior counter-clockwise, holes clockwise)
  int file_index = 0;   // ring index in the file's polygon
};
struct Poly {
  int index = 0;           // polygon index in a MultiPolygon
  std::vector<Ring> rings;  // rings[0] exterior
};
struct Footprint {
  int feature = 0;
  std::vector<Poly> polys;
  double bottom = 0, top = 0;
  std::string coordinates;  // JSON path of the geometry's coordinates
  bool multi = false;       // a MultiPolygon

  // JSON path of ring r (file index) of polygon p.
  std::string ring_path(const Poly& p, int r) const {
    return index_path(multi ? index_path(coordinates, p.index) : coordinates, r);
  }
};

class GeoReader {
 public:
  GeoReader(const std::string& origin, const GeoReadOptions& opt) : a_{origin}, opt_(opt) {
    m_.source = origin;
    if (!(opt.margin >= 0) || !std::isfinite(opt.margin))
      throw InputError(origin, "option margin", "must be a finite number >= 0, got " + fmt(opt.margin));
  }
  GeoModel run(const json& root);

 private:
  void diag(const std::string& path, const std::string& what) { m_.diagnostics.push_back(a_.diagnostic(path, what)); }
  void read_crs(const json& root);
  void read_feature(const json& f, int fi, const std::string& path);
  bool read_level(const json& props, const std::string& name, const std::string& path, double& out);
  std::vector<Poly> read_geometry(const json& g, const std::string& path);
  bool read_polygon(const json& coords, const std::string& path, Poly& poly);
  std::vector<V2> read_ring(const json& ring, const std::string& path);
  bool clean_ring(std::vector<V2>& pts, bool exterior, const std::string& path);
  void choose_origin();
  void build();
  void add_prism(const Footprint& fp, RawMesh& mesh, std::vector<GeoFace>& faces);
  void add_ground(RawMesh& mesh, std::vector<GeoFace>& faces);

  Access a_;
  const GeoReadOptions& opt_;
  GeoModel m_;
  std::vector<Footprint> prints_;
  bool warned_z_ = false;
  int rounded_tops_ = 0;
};

GeoModel GeoReader::run(const json& root) {
  a_.object(root, "");
  const std::string type =
      a_.string(a_.member(root, "", "type", "a GeoJSON file has \"type\": \"FeatureCollection\""), "type");
  read_crs(root);
  if (type == "Feature") {
    read_feature(root, 0, "");
  } else if (type == "FeatureCollection") {
    const json& fs = a_.array(a_.member(root, "", "features", "a FeatureCollection has \"features\""), "features");
    for (std::size_t i = 0; i < fs.size(); ++i) read_feature(fs[i], static_cast<int>(i), index_path("features", i));
  } else {
    a_.fail("type", "expected \"FeatureCollection\" or \"Feature\", got \"" + type + "\"");
  }
  if (rounded_tops_ > 0)
    diag("", std::to_string(rounded_tops_) + (rounded_tops_ == 1 ? " feature" : " features") +
                 ": ground + height is not a double; the top is rounded to the nearest");
  choose_origin();
  build();
  return std::move(m_);
}

void GeoReader::read_crs(const json& root) {
  auto c = root.find("crs");
  if (c == root.end() || c->is_null()) return;
  const json* name = nullptr;
  if (c->is_object() && c->contains("properties") && (*c)["properties"].is_object() &&
      (*c)["properties"].contains("name"))
    name = &(*c)["properties"]["name"];
  m_.crs = name && name->is_string() ? name->get<std::string>() : c->dump();
}

// A height or ground level: a number or a numeric string. false (with a diagnostic) otherwise.
bool GeoReader::read_level(const json& props, const std::string& name, const std::string& path, double& out) {
  const std::string pp = key_path(path, "properties");
  if (!props.is_object() || !props.contains(name)) {
    diag(pp, "no \"" + name + "\" property: feature skipped");
    return false;
  }
  const json& v = props[name];
  const std::string vp = key_path(pp, name);
  if (v.is_number()) {
    out = a_.number(v, vp);
    return true;
  }
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (jsonr::number_text(s, out)) return true;
    diag(vp, "\"" + s + "\" is not a number: feature skipped");
    return false;
  }
  diag(vp, std::string("expected a number, got ") + type_name(v) + ": feature skipped");
  return false;
}

void GeoReader::read_feature(const json& f, int fi, const std::string& path) {
  a_.object(f, path);
  const std::string tp = key_path(path, "type");
  const std::string t = a_.string(a_.member(f, path, "type", "a feature has \"type\": \"Feature\""), tp);
  if (t != "Feature") a_.fail(tp, "expected \"Feature\", got \"" + t + "\"");
  GeoFeature gf;
  if (auto id = f.find("id"); id != f.end())
    gf.id = id->is_string() ? id->get<std::string>() : id->dump();
  const json props = f.contains("properties") ? f["properties"] : json();
  if (!props.is_null()) a_.object(props, key_path(path, "properties"));
  gf.properties = props.dump();
  const json& g = a_.member(f, path, "geometry", "a feature has \"geometry\" (possibly null)");
  const std::string gp = key_path(path, "geometry");
  if (!g.is_null()) {
    a_.object(g, gp);
    gf.geometry_type = a_.string(a_.member(g, gp, "type", "a geometry has a \"type\""), key_path(gp, "type"));
  }
  std::vector<Poly> polys = read_geometry(g, gp);  // checked even when the feature is skipped
  m_.features.push_back(gf);
  if (g.is_null() || (gf.geometry_type != "Polygon" && gf.geometry_type != "MultiPolygon")) {
    diag(gp, (g.is_null() ? std::string("null") : gf.geometry_type) + " geometry: feature skipped (not a polygon)");
    return;
  }
  double ground = 0, height = 0;
  if (!read_level(props, opt_.height, path, height)) return;
  if (!(height > 0)) {
    diag(key_path(key_path(path, "properties"), opt_.height), "height " + fmt(height) + " is not positive: feature skipped");
    return;
  }
  if (!opt_.ground.empty() && !read_level(props, opt_.ground, path, ground)) return;
  if (polys.empty()) {
    diag(gp, "no polygon left: feature skipped");
    return;
  }
  Footprint fp{fi, std::move(polys), ground, ground + height, key_path(gp, "coordinates"),
               gf.geometry_type == "MultiPolygon"};
  if (mpq_class(fp.top) != mpq_class(ground) + mpq_class(height)) ++rounded_tops_;
  GeoFeature& out = m_.features.back();
  out.extruded = true;
  out.ground = ground;
  out.height = height;
  out.polygons = static_cast<int>(fp.polys.size());
  for (const Poly& p : fp.polys) out.holes += static_cast<int>(p.rings.size()) - 1;
  prints_.push_back(std::move(fp));
}

std::vector<Poly> GeoReader::read_geometry(const json& g, const std::string& path) {
  std::vector<Poly> polys;
  if (g.is_null()) return polys;
  const std::string t = g["type"].get<std::string>();
  static const char* others[] = {"Point", "MultiPoint", "LineString", "MultiLineString", "GeometryCollection"};
  if (std::find(std::begin(others), std::end(others), t) != std::end(others)) return polys;
  if (t != "Polygon" && t != "MultiPolygon")
    a_.fail(key_path(path, "type"), "unknown geometry type '" + t +
                                        "' (GeoJSON has Point, MultiPoint, LineString, MultiLineString, "
                                        "Polygon, MultiPolygon, GeometryCollection)");
  const std::string cp = key_path(path, "coordinates");
  const json& c = a_.array(a_.member(g, path, "coordinates", "a " + t + " has \"coordinates\""), cp);
  if (t == "Polygon") {
    Poly p;
    if (read_polygon(c, cp, p)) polys.push_back(std::move(p));
    return polys;
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    Poly p;
    p.index = static_cast<int>(i);
    if (read_polygon(a_.array(c[i], index_path(cp, i)), index_path(cp, i), p)) polys.push_back(std::move(p));
  }
  return polys;
}

// false: the polygon is dropped (no rings, or its exterior is degenerate).
bool GeoReader::read_polygon(const json& coords, const std::string& path, Poly& poly) {
  std::vector<std::vector<V2>> rings;
  for (std::size_t r = 0; r < coords.size(); ++r) rings.push_back(read_ring(coords[r], index_path(path, r)));
  if (rings.empty()) {
    diag(path, "polygon without rings dropped");
    return false;
  }
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (!clean_ring(rings[r], r == 0, index_path(path, r))) {
      if (r == 0) return false;
      continue;
    }
    poly.rings.push_back({std::move(rings[r]), static_cast<int>(r)});
  }
  return true;
}

std::vector<V2> GeoReader::read_ring(const json& ring, const std::string& path) {
  a_.array(ring, path);
  std::vector<V2> pts;
  pts.reserve(ring.size());
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const std::string p = index_path(path, k);
    const json& pos = a_.array(ring[k], p);
    if (pos.size() < 2) a_.fail(p, "a position needs at least 2 numbers [x, y], got " + std::to_string(pos.size()));
    pts.push_back({a_.number(pos[0], index_path(p, 0)), a_.number(pos[1], index_path(p, 1))});
    for (std::size_t i = 2; i < pos.size(); ++i) a_.number(pos[i], index_path(p, i));
    if (pos.size() > 2 && !warned_z_) {
      warned_z_ = true;
      diag(p, "positions have a third coordinate: ignored (prisms stand on the ground level)");
    }
  }
  return pts;
}

bool GeoReader::clean_ring(std::vector<V2>& pts, bool exterior, const std::string& path) {
  const std::size_t given = pts.size();
  const char* which = exterior ? "exterior ring" : "hole";
  const std::string dropped = exterior ? ": polygon dropped" : ": hole dropped";
  std::size_t expected = given;
  if (given >= 2 && pts.front() == pts.back()) --expected;  // the closing position GeoJSON requires
  else if (given > 0) diag(path, "ring not closed (first and last positions differ): closed implicitly");
  std::vector<V2> out;
  for (const V2& p : pts)
    if (out.empty() || out.back() != p) out.push_back(p);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  std::vector<V2> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t distinct = std::unique(sorted.begin(), sorted.end()) - sorted.begin();
  if (distinct < 3) {
    diag(path, std::string(which) + " has fewer than 3 distinct positions" + dropped);
    return false;
  }
  const int sign = frame::area_sign(out);
  if (sign == 0) {
    diag(path, std::string(which) + " has zero area (exactly)" + dropped);
    return false;
  }
  if (out.size() < expected)
    diag(path, "repeated consecutive positions removed (" + std::to_string(expected) + " -> " +
                   std::to_string(out.size()) + " positions)");
  if (distinct < out.size()) diag(path, "ring visits a position twice (kept; the exact scene rejects a self-touching face)");
  if (sign != (exterior ? 1 : -1)) {
    std::reverse(out.begin(), out.end());
    ++m_.reversed_rings;
  }
  pts = std::move(out);
  return true;
}

void GeoReader::choose_origin() {
  std::vector<double> xs, ys;
  for (const Footprint& fp : prints_)
    for (const Poly& p : fp.polys)
      for (const Ring& r : p.rings)
        for (const V2& q : r.pts) {
          xs.push_back(q[0]);
          ys.push_back(q[1]);
        }
  if (!xs.empty()) {
    const auto [xl, xh] = std::minmax_element(xs.begin(), xs.end());
    const auto [yl, yh] = std::minmax_element(ys.begin(), ys.end());
    if (*xl >= -180 && *xh <= 180 && *yl >= -90 && *yh <= 90)
      diag("", "coordinates look like longitude/latitude (RFC 7946 WGS 84): heights are only "
               "meaningful in a projected CRS in the units of x and y — reproject first");
  }
  const frame::AxisOrigin ox = frame::choose_origin(xs), oy = frame::choose_origin(ys);
  if (ox.rounded) diag("", "axis x kept at origin 0: x - floor(min) would round for some position");
  if (oy.rounded) diag("", "axis y kept at origin 0: y - floor(min) would round for some position");
  m_.origin = {ox.origin, oy.origin, 0};
  for (Footprint& fp : prints_)
    for (Poly& p : fp.polys)
      for (Ring& r : p.rings)
        for (V2& q : r.pts) q = {q[0] - ox.origin + 0.0, q[1] - oy.origin + 0.0};  // exact (checked)
}

void GeoReader::add_prism(const Footprint& fp, RawMesh& mesh, std::vector<GeoFace>& faces) {
  const auto face = [&](std::vector<int> idx, std::vector<std::vector<int>> holes, const GeoFace& rec,
                        const char* semantic, const std::string& path) {
    mesh.faces.push_back(std::move(idx));
    mesh.holes.push_back(std::move(holes));
    mesh.semantics.push_back(semantic);
    mesh.face_paths.push_back(path);
    faces.push_back(rec);
  };
  for (const Poly& p : fp.polys) {
    std::vector<std::vector<int>> bottom(p.rings.size()), top(p.rings.size());
    for (std::size_t r = 0; r < p.rings.size(); ++r) {
      for (const V2& q : p.rings[r].pts) {
        bottom[r].push_back(static_cast<int>(mesh.vertices.size()));
        mesh.vertices.push_back({q[0], q[1], fp.bottom});
        top[r].push_back(static_cast<int>(mesh.vertices.size()));
        mesh.vertices.push_back({q[0], q[1], fp.top});
      }
    }
    std::vector<std::vector<int>> bottom_holes, top_holes;
    for (std::size_t r = 1; r < p.rings.size(); ++r) {
      bottom_holes.emplace_back(bottom[r].rbegin(), bottom[r].rend());
      top_holes.push_back(top[r]);
    }
    const std::string outer = fp.ring_path(p, p.rings[0].file_index);
    // Seen from below, the bottom runs the other way.
    face({bottom[0].rbegin(), bottom[0].rend()}, std::move(bottom_holes),
         {fp.feature, p.index, -1, -1, PrismPart::Bottom}, "GroundSurface", outer + " (bottom)");
    face(top[0], std::move(top_holes), {fp.feature, p.index, -1, -1, PrismPart::Top}, "RoofSurface",
         outer + " (top)");
    for (std::size_t r = 0; r < p.rings.size(); ++r) {
      const std::size_t n = bottom[r].size();
      const std::string ring = fp.ring_path(p, p.rings[r].file_index);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        face({bottom[r][i], bottom[r][j], top[r][j], top[r][i]}, {},
             {fp.feature, p.index, p.rings[r].file_index, static_cast<int>(i), PrismPart::Wall}, "WallSurface",
             ring + " (wall of edge " + std::to_string(i) + ")");
      }
    }
  }
}

void GeoReader::add_ground(RawMesh& mesh, std::vector<GeoFace>& faces) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0, z = x0;
  for (const Footprint& fp : prints_) {
    z = std::min(z, fp.bottom);
    for (const Poly& p : fp.polys)
      for (const V2& q : p.rings[0].pts) {
        x0 = std::min(x0, q[0]); x1 = std::max(x1, q[0]);
        y0 = std::min(y0, q[1]); y1 = std::max(y1, q[1]);
      }
  }
  x0 -= opt_.margin; y0 -= opt_.margin; x1 += opt_.margin; y1 += opt_.margin;
  const int v = static_cast<int>(mesh.vertices.size());
  for (const V2& c : {V2{x0, y0}, V2{x1, y0}, V2{x1, y1}, V2{x0, y1}}) mesh.vertices.push_back({c[0], c[1], z});
  mesh.faces.push_back({v, v + 1, v + 2, v + 3});  // counter-clockwise from above: normal up
  mesh.holes.emplace_back();
  mesh.semantics.emplace_back();
  mesh.face_paths.push_back("ground plane");
  faces.push_back({-1, 0, -1, -1, PrismPart::Ground});
}

void GeoReader::build() {
  const auto fresh = [&](const std::string& name, const char* type) {
    m_.meshes.emplace_back();
    m_.meshes.back().name = name;
    m_.meshes.back().source = m_.source;
    m_.meshes.back().object_type = type;
    m_.faces.emplace_back();
  };
  if (opt_.one_mesh && !prints_.empty()) fresh(jsonr::stem_without(m_.source, {".geojson", ".json"}), "");
  for (const Footprint& fp : prints_) {
    if (!opt_.one_mesh) {
      const GeoFeature& f = m_.features[fp.feature];
      fresh(f.id.empty() ? "feature" + std::to_string(fp.feature) : f.id, "Footprint");
    }
    add_prism(fp, m_.meshes.back(), m_.faces.back());
  }
  if (!opt_.ground_plane) return;
  if (prints_.empty()) {
    diag("", "no footprint extruded: no ground plane");
    return;
  }
  if (!opt_.one_mesh) fresh("ground", "Ground");
  add_ground(m_.meshes.back(), m_.faces.back());
}

}  // namespace

GeoModel parse_geojson(const std::string& text, const std::string& origin, const GeoReadOptions& opt) {
  const json root = jsonr::parse(text, origin, "GeoJSON file");
  GeoReader r(origin, opt);
  return r.run(root);
}

GeoModel read_geojson(const std::string& path, const GeoReadOptions& opt) {
  return parse_geojson(read_file_text(path, "file"), path, opt);
}

bool is_geojson(const std::string& path) {
  if (jsonr::name_ends_with(path, ".geojson")) return true;
  const std::string t = jsonr::top_level_type(path);
  return t == "FeatureCollection" || t == "Feature";
}

FrameMap local_to_real(const GeoModel& model, const Vec3d& offset) {
  FrameMap f;
  f.exact = frame::exact_translation({1, 1, 1}, model.origin, {0, 0, 0}, offset, f.transform.t);
  return f;
}

}  // namespace sciagraph::io
