// io/cityjson.cpp — CityJSON 1.0 / 1.1 / 2.0 (see io/cityjson.h and docs/cityjson.md).
//
// Every geometry of every CityObject is validated (structure, vertex indices, semantics), also
// those the LoD or type options leave out, so a file is accepted or rejected whatever the
// options; only the selected geometries become surfaces.
#include "sciagraph/io/cityjson.h"

#include "io/exact_frame.h"
#include "io/file_text.h"
#include "io/json_read.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace sciagraph::io {

namespace {

using jsonr::Access;
using jsonr::fmt;
using jsonr::index_path;
using jsonr::json;
using jsonr::key_path;
using jsonr::type_name;

constexpr double kTwo53 = 9007199254740992.0;

struct Lod {
  double value = -1;
  std::string text;
};

Lod read_lod(const Access& a, const json& g, const std::string& path) {
  const std::string p = key_path(path, "lod");
  const json& l = a.member(g, path, "lod", "every geometry but a GeometryInstance needs a LoD");
  Lod lod;
  if (l.is_number()) {
    lod.value = a.number(l, p);
    lod.text = l.is_number_float() ? fmt(lod.value) : l.dump();
  } else if (l.is_string()) {
    lod.text = l.get<std::string>();
    if (!jsonr::number_text(lod.text, lod.value)) a.fail(p, "LoD \"" + lod.text + "\" is not a number");
  } else {
    a.fail(p, std::string("expected a LoD (a string such as \"2.2\" or a number), got ") + type_name(l));
  }
  return lod;
}

struct GeomKind {
  bool surfaces = false;    // has boundary surfaces
  int levels = 0;           // array levels above the surfaces in "boundaries"
  CityGeometryType type = CityGeometryType::Solid;
};

GeomKind geometry_kind(const Access& a, const std::string& t, const std::string& path) {
  using T = CityGeometryType;
  if (t == "MultiSurface") return {true, 1, T::MultiSurface};
  if (t == "CompositeSurface") return {true, 1, T::CompositeSurface};
  if (t == "Solid") return {true, 2, T::Solid};
  if (t == "MultiSolid") return {true, 3, T::MultiSolid};
  if (t == "CompositeSolid") return {true, 3, T::CompositeSolid};
  if (t == "MultiPoint" || t == "MultiLineString" || t == "GeometryInstance") return {};
  a.fail(path, "unknown geometry type '" + t +
                   "' (expected MultiSurface, CompositeSurface, Solid, MultiSolid, CompositeSolid, "
                   "MultiPoint, MultiLineString or GeometryInstance)");
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// ---------------------------------------------------------------------------- the reader

class Reader {
 public:
  Reader(const std::string& origin, const CityReadOptions& opt) : a_{origin}, opt_(opt) {
    m_.source = origin;
    if (!opt.lod.empty() && !jsonr::number_text(opt.lod, want_lod_))
      throw InputError(origin, "option lod", "LoD \"" + opt.lod + "\" is not a number");
  }
  CityModel run(const json& root);

 private:
  void diag(const std::string& path, const std::string& what) { m_.diagnostics.push_back(a_.diagnostic(path, what)); }
  void read_header(const json& root);
  void read_transform(const json& root);
  void read_vertices(const json& vs);
  void set_origin_integer(const std::vector<std::array<long long, 3>>& iv);
  void set_origin_raw(const std::vector<Vec3d>& raw);
  void merge_duplicates();
  void read_objects(const json& cos);
  void check_links(const json& cos);
  void read_object(const json& o, int oi, const std::string& path);
  std::vector<bool> select_geometries(const json& geoms, int oi, const std::string& path,
                                      std::vector<Lod>& lods);
  void read_geometry(const json& g, int oi, int gi, const std::string& path, bool keep);
  std::vector<std::string> read_semantic_types(const json& g, const std::string& path);
  struct Walk {
    int object, geometry;
    GeomKind kind;
    bool keep;
    const std::vector<std::string>* semantic_types;
    std::string values_path;
  };
  void walk(const Walk& w, const json& node, const json* values, int level, std::vector<int>& at,
            const std::string& path, const std::string& vpath);
  void read_surface(const Walk& w, const json& surface, const json* value, const std::vector<int>& at,
                    const std::string& path, const std::string& vpath);
  bool clean_ring(std::vector<int>& ring, bool exterior, std::size_t holes, const std::string& path);
  void orient_shells(std::size_t first, bool solid);

  Access a_;
  const CityReadOptions& opt_;
  double want_lod_ = 0;
  CityModel m_;
  std::vector<int> canon_;  // canonical vertex of each file index
  std::unordered_map<std::string, int> ids_;
};

CityModel Reader::run(const json& root) {
  a_.object(root, "");
  read_header(root);
  const json& cos = a_.object(a_.member(root, "", "CityObjects", "a CityJSON file needs \"CityObjects\""),
                              "CityObjects");
  const json& vs = a_.member(root, "", "vertices", "a CityJSON file needs \"vertices\"");
  read_transform(root);
  read_vertices(vs);
  read_objects(cos);
  if (root.contains("appearance")) diag("appearance", "not read (materials and textures are ignored)");
  return std::move(m_);
}

void Reader::read_header(const json& root) {
  const json& t = a_.member(root, "", "type", "a CityJSON file has \"type\": \"CityJSON\"");
  const std::string type = a_.string(t, "type");
  if (type == "CityJSONFeature")
    a_.fail("type", "a CityJSONFeature (one line of a CityJSON Lines stream) is not supported: "
                    "read the stream's first line merged with its features");
  if (type != "CityJSON") a_.fail("type", "expected \"CityJSON\", got \"" + type + "\"");
  m_.version = a_.string(a_.member(root, "", "version", "a CityJSON file has a \"version\""), "version");
  const std::string& v = m_.version;
  const bool known = v == "1.0" || v == "1.1" || v == "2.0" || v.rfind("1.0.", 0) == 0 ||
                     v.rfind("1.1.", 0) == 0 || v.rfind("2.0.", 0) == 0;
  if (!known) a_.fail("version", "unsupported CityJSON version \"" + v + "\" (read: 1.0, 1.1, 2.0)");
  if (auto md = root.find("metadata"); md != root.end() && md->is_object()) {
    if (auto rs = md->find("referenceSystem"); rs != md->end()) {
      if (rs->is_string()) m_.crs = rs->get<std::string>();
      else diag("metadata.referenceSystem", std::string("not a string (") + type_name(*rs) + "): CRS not read");
    }
  }
}

void Reader::read_transform(const json& root) {
  auto it = root.find("transform");
  if (it == root.end()) {
    if (m_.version.rfind("1.0", 0) != 0)
      diag("transform", "missing (required since CityJSON 1.1): vertices read as raw coordinates");
    return;
  }
  a_.object(*it, "transform");
  m_.has_transform = true;
  for (const char* k : {"scale", "translate"}) {
    const std::string p = key_path("transform", k);
    const json& v = a_.array(a_.member(*it, "transform", k, "a transform has \"scale\" and \"translate\""), p);
    if (v.size() != 3) a_.fail(p, "expected 3 numbers, got " + std::to_string(v.size()));
    for (std::size_t i = 0; i < 3; ++i) {
      const double x = a_.number(v[i], index_path(p, i));
      if (std::strcmp(k, "scale") == 0) {
        if (x == 0) a_.fail(index_path(p, i), "zero scale factor");
        m_.scale[i] = x;
      } else {
        m_.translate[i] = x;
      }
    }
  }
}

// An integer coordinate (an integral float such as 1e3 too), |v| < 2^63.
long long integer_coordinate(const Access& a, const json& c, const std::string& p) {
  if (c.is_number_unsigned()) {
    if (c.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
      a.fail(p, "integer coordinate " + c.dump() + " out of range");
    return static_cast<long long>(c.get<unsigned long long>());
  }
  if (c.is_number_integer()) return c.get<long long>();
  const double x = a.number(c, p);
  if (x != std::floor(x))
    a.fail(p, "expected an integer (the file has a \"transform\": vertices are integers), got " + c.dump());
  if (!(std::fabs(x) < 9.2e18)) a.fail(p, "integer coordinate " + c.dump() + " out of range");
  return static_cast<long long>(x);
}

void Reader::read_vertices(const json& vs) {
  a_.array(vs, "vertices");
  std::vector<std::array<long long, 3>> iv;
  std::vector<Vec3d> raw;
  if (m_.has_transform) iv.reserve(vs.size());
  else raw.reserve(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const std::string p = index_path("vertices", i);
    const json& v = a_.array(vs[i], p);
    if (v.size() != 3) a_.fail(p, "expected 3 coordinates [x, y, z], got " + std::to_string(v.size()));
    if (m_.has_transform) {
      iv.push_back({});
      for (std::size_t k = 0; k < 3; ++k) iv.back()[k] = integer_coordinate(a_, v[k], index_path(p, k));
    } else {
      raw.push_back({});
      for (std::size_t k = 0; k < 3; ++k) raw.back()[k] = a_.number(v[k], index_path(p, k));
    }
  }
  if (m_.has_transform) set_origin_integer(iv);
  else set_origin_raw(raw);
  merge_duplicates();
}

// origin = the per-axis minimum; local = v − origin, exact while below 2^53.
void Reader::set_origin_integer(const std::vector<std::array<long long, 3>>& iv) {
  std::array<long long, 3> lo{0, 0, 0};
  if (!iv.empty()) lo = iv[0];
  for (const auto& v : iv)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]);
  for (int k = 0; k < 3; ++k) {
    if (!(std::fabs(static_cast<double>(lo[k])) < kTwo53))
      a_.fail("vertices", "integer coordinates beyond 2^53 are not exact as doubles");
    m_.origin[k] = static_cast<double>(lo[k]);
  }
  m_.vertices.resize(iv.size());
  for (std::size_t i = 0; i < iv.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const unsigned long long d = static_cast<unsigned long long>(iv[i][k]) - static_cast<unsigned long long>(lo[k]);
      if (d >= 9007199254740992ull)
        a_.fail(index_path("vertices", i), "coordinate range beyond 2^53: not exact as doubles");
      m_.vertices[i][k] = static_cast<double>(d);
    }
}

// origin = floor(min) per axis when the subtraction is exact for every vertex (checked).
void Reader::set_origin_raw(const std::vector<Vec3d>& raw) {
  static const char* axis[] = {"x", "y", "z"};
  m_.vertices = raw;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) c[i] = raw[i][k];
    const frame::AxisOrigin o = frame::choose_origin(c);
    if (o.rounded)
      diag("vertices", std::string("axis ") + axis[k] +
                           " kept at origin 0: raw - floor(min) would round for some vertex");
    m_.origin[k] = o.origin;
    for (auto& v : m_.vertices) v[k] = v[k] - o.origin + 0.0;  // exact (checked); -0 -> +0
  }
}

struct VecHash {
  std::size_t operator()(const Vec3d& v) const {
    std::size_t h = 0;
    for (double c : v) h = h * 1000003u ^ std::hash<double>()(c + 0.0);
    return h;
  }
};

void Reader::merge_duplicates() {
  std::unordered_map<Vec3d, int, VecHash> first;
  first.reserve(m_.vertices.size());
  canon_.resize(m_.vertices.size());
  std::string example;
  for (std::size_t i = 0; i < m_.vertices.size(); ++i) {
    auto [it, fresh] = first.emplace(m_.vertices[i], static_cast<int>(i));
    canon_[i] = it->second;
    if (!fresh) {
      if (m_.merged_vertices++ == 0)
        example = "vertices[" + std::to_string(i) + "] = vertices[" + std::to_string(it->second) + "]";
    }
  }
  if (m_.merged_vertices > 0)
    diag("vertices", plural(static_cast<std::size_t>(m_.merged_vertices), "vertex has", "vertices have") +
                         " the coordinates of an earlier vertex; rings use the earlier index (first: " +
                         example + ")");
}

// ---------------------------------------------------------------------------- objects

void Reader::read_objects(const json& cos) {
  m_.objects.reserve(cos.size());
  for (auto it = cos.begin(); it != cos.end(); ++it) {
    const std::string path = key_path("CityObjects", it.key(), true);
    const json& o = a_.object(it.value(), path);
    CityObjectInfo info;
    info.id = it.key();
    info.type = a_.string(a_.member(o, path, "type", "every CityObject has a \"type\""), key_path(path, "type"));
    info.selected = opt_.types.empty() ||
                    std::find(opt_.types.begin(), opt_.types.end(), info.type) != opt_.types.end();
    ids_.emplace(info.id, static_cast<int>(m_.objects.size()));
    m_.objects.push_back(std::move(info));
  }
  check_links(cos);
  int oi = 0;
  for (auto it = cos.begin(); it != cos.end(); ++it, ++oi)
    read_object(it.value(), oi, key_path("CityObjects", it.key(), true));
}

// "parents" and "children": arrays of ids of CityObjects in the file.
void Reader::check_links(const json& cos) {
  int oi = 0;
  for (auto it = cos.begin(); it != cos.end(); ++it, ++oi) {
    const std::string path = key_path("CityObjects", it.key(), true);
    for (const char* k : {"parents", "children"}) {
      auto l = it.value().find(k);
      if (l == it.value().end()) continue;
      const std::string p = key_path(path, k);
      a_.array(*l, p);
      auto& out = std::strcmp(k, "parents") == 0 ? m_.objects[oi].parents : m_.objects[oi].children;
      for (std::size_t i = 0; i < l->size(); ++i) {
        const std::string id = a_.string((*l)[i], index_path(p, i));
        if (!ids_.count(id))
          a_.fail(index_path(p, i), std::string(k[0] == 'p' ? "parent" : "child") + " \"" + id +
                                        "\" is not a CityObject of the file");
        out.push_back(id);
      }
    }
  }
}

void Reader::read_object(const json& o, int oi, const std::string& path) {
  CityObjectInfo& info = m_.objects[oi];
  info.first_surface = static_cast<int>(m_.surfaces.size());
  auto git = o.find("geometry");
  if (git == o.end()) return;
  const std::string gp = key_path(path, "geometry");
  const json& geoms = a_.array(*git, gp);
  info.geometries = static_cast<int>(geoms.size());
  std::vector<Lod> lods;
  const std::vector<bool> keep = select_geometries(geoms, oi, path, lods);
  for (std::size_t gi = 0; gi < geoms.size(); ++gi) {
    const bool k = keep[gi] && info.selected;
    if (k && info.lod_text.empty()) {
      info.lod = lods[gi].value;
      info.lod_text = lods[gi].text;
    }
    read_geometry(geoms[gi], oi, static_cast<int>(gi), index_path(gp, gi), k);
  }
  info.surface_count = static_cast<int>(m_.surfaces.size()) - info.first_surface;
}

// Which geometries have the LoD asked for (or the object's highest); others are only checked.
std::vector<bool> Reader::select_geometries(const json& geoms, int oi, const std::string& path,
                                            std::vector<Lod>& lods) {
  const std::string gp = key_path(path, "geometry");
  std::vector<bool> surf(geoms.size(), false), keep(geoms.size(), false);
  lods.assign(geoms.size(), Lod{});
  double best = -std::numeric_limits<double>::infinity();
  std::string present;
  for (std::size_t gi = 0; gi < geoms.size(); ++gi) {
    const std::string p = index_path(gp, gi);
    const json& g = a_.object(geoms[gi], p);
    const std::string t = a_.string(a_.member(g, p, "type", "every geometry has a \"type\""), key_path(p, "type"));
    const GeomKind kind = geometry_kind(a_, t, key_path(p, "type"));
    if (t == "GeometryInstance") continue;
    lods[gi] = read_lod(a_, g, p);
    if (!kind.surfaces) continue;
    surf[gi] = true;
    best = std::max(best, lods[gi].value);
    present += (present.empty() ? "" : ", ") + lods[gi].text;
  }
  const double want = opt_.lod.empty() ? best : want_lod_;
  bool any = false;
  for (std::size_t gi = 0; gi < geoms.size(); ++gi) {
    keep[gi] = surf[gi] && lods[gi].value == want;
    any = any || keep[gi];
  }
  if (!any && !present.empty() && m_.objects[oi].selected)
    diag(path, "no surface geometry with LoD " + opt_.lod + " (it has LoD " + present + ")");
  return keep;
}

// ---------------------------------------------------------------------------- geometry

std::vector<std::string> Reader::read_semantic_types(const json& g, const std::string& path) {
  std::vector<std::string> types;
  const std::string p = key_path(path, "semantics");
  const json& sem = a_.object(g["semantics"], p);
  const std::string sp = key_path(p, "surfaces");
  const json& ss = a_.array(a_.member(sem, p, "surfaces", "semantics need \"surfaces\" and \"values\""), sp);
  for (std::size_t i = 0; i < ss.size(); ++i) {
    const std::string ip = index_path(sp, i);
    const json& s = a_.object(ss[i], ip);
    types.push_back(a_.string(a_.member(s, ip, "type", "a semantic surface has a \"type\""), key_path(ip, "type")));
  }
  a_.member(sem, p, "values", "semantics need \"surfaces\" and \"values\"");
  return types;
}

void Reader::read_geometry(const json& g, int oi, int gi, const std::string& path, bool keep) {
  const std::string t = g["type"].get<std::string>();  // checked in select_geometries
  const GeomKind kind = geometry_kind(a_, t, key_path(path, "type"));
  if (!kind.surfaces) {
    if (m_.objects[oi].selected)
      diag(path, t == "GeometryInstance" ? "GeometryInstance skipped (geometry templates are not read)"
                                         : t + " skipped (no surfaces)");
    return;
  }
  const std::string bp = key_path(path, "boundaries");
  const json& b = a_.member(g, path, "boundaries", "a geometry has \"boundaries\"");
  std::vector<std::string> types;
  const json* values = nullptr;
  std::string vp;
  if (g.contains("semantics") && !g["semantics"].is_null()) {
    types = read_semantic_types(g, path);
    values = &g["semantics"]["values"];
    vp = key_path(key_path(path, "semantics"), "values");
  }
  Walk w{oi, gi, kind, keep, &types, vp};
  std::vector<int> at;
  const std::size_t first = m_.surfaces.size();
  walk(w, b, values, kind.levels, at, bp, vp);
  orient_shells(first, kind.levels >= 2);
}

// Is the surface set closed by its vertex indices: every directed ring edge used once and its
// reverse once (holes included)?
bool closed_by_indices(const std::vector<std::vector<int>*>& rings) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto* r : rings)
    for (std::size_t k = 0; k < r->size(); ++k) directed[{(*r)[k], (*r)[(k + 1) % r->size()]}]++;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    if (n != 1 || it == directed.end() || it->second != 1) return false;
  }
  return !directed.empty();
}

// The kept surfaces [first, end) of one geometry. A Solid, CompositeSolid or MultiSolid, shell by
// shell (`solid`): an exterior shell must enclose a positive volume (outward-facing, CityJSON's
// rule), an interior one (a void) a negative one. A MultiSurface or CompositeSurface that is
// closed by its vertex indices: a positive one. A shell or surface set the other way round has
// every ring reversed, with a diagnostic. The sign is exact (rationals), in real coordinates (the
// local volume times the sign of the scale product); a signed volume of zero is left alone.
void Reader::orient_shells(std::size_t first, bool solid) {
  const int negative_scales = (m_.scale[0] < 0) + (m_.scale[1] < 0) + (m_.scale[2] < 0);
  const int scale_sign = negative_scales % 2 ? -1 : 1;
  for (std::size_t s = first; s < m_.surfaces.size();) {
    std::size_t e = s;
    std::vector<std::vector<frame::V3>> rings;
    while (e < m_.surfaces.size() && m_.surfaces[e].solid == m_.surfaces[s].solid &&
           m_.surfaces[e].shell == m_.surfaces[s].shell) {
      for (const auto& r : m_.surfaces[e].rings) {
        rings.emplace_back();
        for (int v : r) rings.back().push_back(m_.vertices[v]);
      }
      ++e;
    }
    if (!solid) {
      std::vector<std::vector<int>*> idx;
      for (std::size_t k = s; k < e; ++k)
        for (auto& r : m_.surfaces[k].rings) idx.push_back(&r);
      if (!closed_by_indices(idx)) {
        s = e;
        continue;
      }
    }
    const int sign = frame::signed_volume_sign(rings) * scale_sign;
    const bool exterior = !solid || m_.surfaces[s].shell == 0;
    if ((exterior && sign < 0) || (!exterior && sign > 0)) {
      for (std::size_t k = s; k < e; ++k)
        for (auto& r : m_.surfaces[k].rings) std::reverse(r.begin(), r.end());
      const std::string& p = m_.surfaces[s].path;  // the shell's path: the surface's without its index
      diag(p.substr(0, p.rfind('[')),
           std::string(!solid    ? "closed surface set oriented inward (negative signed volume)"
                       : exterior ? "shell oriented inward (negative signed volume)"
                                  : "interior shell (a void) oriented outward (positive signed volume)") +
               ": its " + plural(e - s, "surface", "surfaces") + " reversed");
    }
    s = e;
  }
}

// Down the array levels above the surfaces; `values` (semantics) follows two levels shallower
// than the boundaries, i.e. one value per surface; null means "no semantics" below.
void Reader::walk(const Walk& w, const json& node, const json* values, int level, std::vector<int>& at,
                  const std::string& path, const std::string& vpath) {
  if (values && values->is_null()) values = nullptr;
  if (level == 0) {
    read_surface(w, node, values, at, path, vpath);
    return;
  }
  static const char* one[] = {"", "surface", "shell", "solid"};
  static const char* many[] = {"", "surfaces", "shells", "solids"};
  if (!node.is_array()) {
    const std::string inner = std::string("an array of ") + many[level];
    const std::string what = level == w.kind.levels ? inner : std::string("a ") + one[level + 1] + " (" + inner + ")";
    a_.fail(path, "expected " + what + ", got " + type_name(node));
  }
  if (values) {
    a_.array(*values, vpath);
    if (values->size() != node.size())
      a_.fail(vpath, "semantics values: " + plural(values->size(), "entry", "entries") + " for " +
                         plural(node.size(), one[level], many[level]));
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    at.push_back(static_cast<int>(i));
    walk(w, node[i], values ? &(*values)[i] : nullptr, level - 1, at, index_path(path, i),
         values ? index_path(vpath, i) : vpath);
    at.pop_back();
  }
}

void Reader::read_surface(const Walk& w, const json& surface, const json* value, const std::vector<int>& at,
                          const std::string& path, const std::string& vpath) {
  if (!surface.is_array())
    a_.fail(path, std::string("expected a surface (an array of rings), got ") + type_name(surface));
  if (surface.empty()) a_.fail(path, "a surface needs at least one ring (its exterior)");
  const long long nv = static_cast<long long>(canon_.size());
  std::vector<std::vector<int>> rings(surface.size());
  for (std::size_t r = 0; r < surface.size(); ++r) {
    const std::string rp = index_path(path, r);
    const json& ring = surface[r];
    if (!ring.is_array())
      a_.fail(rp, std::string("expected a ring (an array of vertex indices), got ") + type_name(ring));
    rings[r].reserve(ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const json& x = ring[k];
      const std::string xp = index_path(rp, k);
      if (!x.is_number_integer())
        a_.fail(xp, std::string("expected a vertex index (integer), got ") + type_name(x));
      const long long v = x.is_number_unsigned() ? static_cast<long long>(std::min<unsigned long long>(
                                                       x.get<unsigned long long>(), 1ull << 62))
                                                 : x.get<long long>();
      if (v < 0 || v >= nv)
        a_.fail(xp, "vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) +
                        " vertices, 0-based)");
      rings[r].push_back(static_cast<int>(v));
    }
  }
  std::string semantic;
  if (value) {
    if (!value->is_number_integer())
      a_.fail(vpath, std::string("expected a semantic surface index (integer) or null, got ") + type_name(*value));
    const long long s = value->get<long long>();
    if (s < 0 || s >= static_cast<long long>(w.semantic_types->size()))
      a_.fail(vpath, "semantic surface index " + std::to_string(s) + " out of range (semantics.surfaces has " +
                         plural(w.semantic_types->size(), "entry", "entries") + ")");
    semantic = (*w.semantic_types)[static_cast<std::size_t>(s)];
  }
  if (!w.keep) return;
  CitySurface cs;
  cs.object = w.object;
  cs.geometry = w.geometry;
  cs.type = w.kind.type;
  cs.index = at.back();
  if (w.kind.levels >= 2) cs.shell = at[at.size() - 2];
  if (w.kind.levels == 3) cs.solid = at[0];
  cs.semantic = std::move(semantic);
  cs.path = path;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const bool ext = r == 0;
    if (clean_ring(rings[r], ext, rings.size() - 1, index_path(path, r))) cs.rings.push_back(std::move(rings[r]));
    else if (ext) return;  // the surface is dropped with its holes
  }
  m_.surfaces.push_back(std::move(cs));
}

std::string index_list(const std::vector<int>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

// Canonical indices, repeated consecutive and closing vertices removed; false = drop the ring.
bool Reader::clean_ring(std::vector<int>& ring, bool exterior, std::size_t holes, const std::string& path) {
  const std::vector<int> in = ring;
  std::vector<int> out;
  out.reserve(in.size());
  for (int v : in) {
    const int c = canon_[v];
    if (out.empty() || out.back() != c) out.push_back(c);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  const std::string dropped =
      exterior ? ": surface dropped" + (holes ? " with its " + std::to_string(holes) + " holes" : std::string())
               : ": hole dropped";
  const char* which = exterior ? "exterior ring" : "hole";
  std::vector<int> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t distinct = std::unique(sorted.begin(), sorted.end()) - sorted.begin();
  if (distinct < 3) {
    diag(path, std::string(which) + " has fewer than 3 distinct vertices " + index_list(in) + dropped);
    return false;
  }
  std::vector<frame::V3> pts;
  pts.reserve(out.size());
  for (int v : out) pts.push_back(m_.vertices[v]);
  if (frame::zero_vector_area(pts)) {
    diag(path, std::string(which) + " has zero area (exactly)" + dropped);
    return false;
  }
  if (out.size() < in.size())
    diag(path, "repeated consecutive vertices removed (" + std::to_string(in.size()) + " -> " +
                   std::to_string(out.size()) + " vertices)");
  if (distinct < out.size())
    diag(path, "ring visits a vertex twice (kept; the exact scene rejects a self-touching face)");
  ring = std::move(out);
  return true;
}

}  // namespace

CityModel parse_cityjson(const std::string& text, const std::string& origin, const CityReadOptions& opt) {
  const json root = jsonr::parse(text, origin, "CityJSON file");
  Reader r(origin, opt);
  return r.run(root);
}

CityModel read_cityjson(const std::string& path, const CityReadOptions& opt) {
  return parse_cityjson(read_file_text(path, "file"), path, opt);
}

bool is_cityjson(const std::string& path) {
  return jsonr::name_ends_with(path, ".city.json") || jsonr::top_level_type(path) == "CityJSON";
}

FrameMap local_to_real(const CityModel& model, const Vec3d& offset) {
  FrameMap f;
  f.transform.A = {model.scale[0], 0, 0, 0, model.scale[1], 0, 0, 0, model.scale[2]};
  f.exact = frame::exact_translation(model.scale, model.origin, model.translate, offset, f.transform.t);
  return f;
}

Vec3d real_origin(const CityModel& model) {
  return frame::nearest_real(model.scale, model.origin, model.translate);
}

// ---------------------------------------------------------------------------- to meshes

namespace {

// Appends the surfaces [first, first + count) to `mesh`, re-indexing vertices through `local`.
void append_surfaces(const CityModel& m, int first, int count, RawMesh& mesh, std::unordered_map<int, int>& local) {
  const auto idx = [&](int v) {
    auto [it, fresh] = local.emplace(v, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(m.vertices[v]);
    return it->second;
  };
  for (int s = first; s < first + count; ++s) {
    const CitySurface& cs = m.surfaces[s];
    std::vector<int> outer;
    for (int v : cs.rings[0]) outer.push_back(idx(v));
    std::vector<std::vector<int>> holes;
    for (std::size_t r = 1; r < cs.rings.size(); ++r) {
      holes.emplace_back();
      for (int v : cs.rings[r]) holes.back().push_back(idx(v));
    }
    mesh.faces.push_back(std::move(outer));
    mesh.holes.push_back(std::move(holes));
    mesh.semantics.push_back(cs.semantic);
    mesh.face_paths.push_back(cs.path);
  }
}

}  // namespace

std::vector<RawMesh> to_meshes(const CityModel& model, const CityMeshOptions& opt) {
  std::vector<RawMesh> out;
  std::unordered_map<int, int> local;
  if (opt.one_mesh) {
    out.emplace_back();
    out[0].name = jsonr::stem_without(model.source, {".city.json", ".json"});
    out[0].source = model.source;
    append_surfaces(model, 0, static_cast<int>(model.surfaces.size()), out[0], local);
    return out;
  }
  for (const CityObjectInfo& o : model.objects) {
    if (o.surface_count == 0) continue;
    RawMesh mesh;
    mesh.name = o.id;
    mesh.source = model.source;
    mesh.object_type = o.type;
    mesh.parents = o.parents;
    local.clear();
    append_surfaces(model, o.first_surface, o.surface_count, mesh, local);
    out.push_back(std::move(mesh));
  }
  return out;
}

}  // namespace sciagraph::io
