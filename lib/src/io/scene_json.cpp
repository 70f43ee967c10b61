// io/scene_json.cpp — the scene file (see io/scene_json.h and docs/formats.md).
//
// Strict by design: every key of every object is known, every value has its type and range
// checked, and the first violation throws InputError(file, JSON path, reason), the path written
// like "meshes[2].material.kz". Duplicate keys (which nlohmann-json would silently resolve to
// the last one) are errors too. Comments (// and /* */) are allowed in the text.
#include "sciagraph/io/scene_json.h"

#include "sciagraph/core/algebraic.h"
#include "sciagraph/io/cityjson.h"
#include "sciagraph/io/geojson.h"
#include "sciagraph/io/load.h"
#include "sciagraph/io/mesh.h"

#include "io/file_text.h"
#include "io/json_read.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>

namespace sciagraph::io {

namespace {

namespace fs = std::filesystem;
// Members sorted by key (not jsonr::json, in file order): the checks visit keys in that order, so
// which of several errors is reported stays as it was.
using json = nlohmann::json;

using jsonr::fmt;
using jsonr::index_path;
using jsonr::type_name;

// Scene-file paths are dotted whatever the key: "meshes[2].material.kz", "materials.red brick".
std::string key_path(const std::string& parent, const std::string& key) { return jsonr::dotted_path(parent, key); }

// The checks, all throwing InputError(origin, path, reason).
class Checker {
 public:
  explicit Checker(std::string origin) : origin_(std::move(origin)) {}
  const std::string& origin() const { return origin_; }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(origin_, path, what);
  }

  void keys(const json& obj, const std::string& path,
            std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(key_path(path, it.key()), "unknown key (allowed here: " + list + ")");
      }
    }
  }

  const json& object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, std::string("expected an object, got ") + type_name(v));
    return v;
  }
  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, std::string("expected an array, got ") + type_name(v));
    return v;
  }
  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, std::string("expected a string, got ") + type_name(v));
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, std::string("expected true or false, got ") + type_name(v));
    return v.get<bool>();
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, std::string("expected a number, got ") + type_name(v));
    double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "not a finite number (outside the double range)");
    return x;
  }
  // lo <= x <= hi (closed), or open at an end when asked.
  double number_in(const json& v, const std::string& path, double lo, double hi,
                   bool lo_open = false, bool hi_open = false) const {
    double x = number(v, path);
    bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok)
      fail(path, "value " + fmt(x) + " out of range " + (lo_open ? "(" : "[") + fmt(lo) + ", " +
                     fmt(hi) + (hi_open ? ")" : "]"));
    return x;
  }
  double positive(const json& v, const std::string& path) const {
    double x = number(v, path);
    if (!(x > 0)) fail(path, "value " + fmt(x) + " out of range: must be > 0");
    return x;
  }
  double non_negative(const json& v, const std::string& path) const {
    double x = number(v, path);
    if (!(x >= 0)) fail(path, "value " + fmt(x) + " out of range: must be >= 0");
    return x;
  }
  // An integer (an integral float such as 8e2 is accepted) in [lo, hi].
  long long integer(const json& v, const std::string& path, long long lo, long long hi) const {
    long long n = 0;
    if (v.is_number_integer()) {
      if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
        fail(path, "value " + v.dump() + " out of range [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
      n = v.get<long long>();
    } else if (v.is_number_float()) {
      double x = v.get<double>();
      if (!std::isfinite(x) || x != std::floor(x)) fail(path, "expected an integer, got " + v.dump());
      if (x < double(lo) || x > double(hi))
        fail(path, "value " + v.dump() + " out of range [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
      n = static_cast<long long>(x);
    } else {
      fail(path, std::string("expected an integer, got ") + type_name(v));
    }
    if (n < lo || n > hi)
      fail(path, "value " + std::to_string(n) + " out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
    return n;
  }
  Vec3d vec3(const json& v, const std::string& path) const {
    array(v, path);
    if (v.size() != 3) fail(path, "expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
    Vec3d r{};
    for (std::size_t k = 0; k < 3; ++k) r[k] = number(v[k], index_path(path, k));
    return r;
  }
  Vec3d nonzero_vec3(const json& v, const std::string& path) const {
    Vec3d r = vec3(v, path);
    if (r[0] == 0 && r[1] == 0 && r[2] == 0) fail(path, "zero vector");
    return r;
  }
  Vec3d color(const json& v, const std::string& path) const {
    array(v, path);
    if (v.size() != 3) fail(path, "expected a colour [r, g, b], got " + std::to_string(v.size()) + " values");
    Vec3d r{};
    for (std::size_t k = 0; k < 3; ++k) r[k] = number_in(v[k], index_path(path, k), 0, 1);
    return r;
  }

 private:
  std::string origin_;
};

bool parallel(const Vec3d& a, const Vec3d& b) {
  // Exact: the cross product of the (exact) inputs is zero.
  const FT ax = exact(a[0]), ay = exact(a[1]), az = exact(a[2]);
  const FT bx = exact(b[0]), by = exact(b[1]), bz = exact(b[2]);
  return ay * bz - az * by == 0 && az * bx - ax * bz == 0 && ax * by - ay * bx == 0;
}

// ------------------------------------------------------------------------------ materials

// A file named by the scene, relative to the scene file's directory, normalized (and made
// absolute when asked). \throws InputError at `path` when it does not exist or is not a regular file.
std::string existing_file(const Checker& c, const std::string& file, const std::string& path,
                          const std::string& base_dir, const char* what, bool absolute = true) {
  if (file.empty()) c.fail(path, "empty file name");
  fs::path p(file);
  if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
  std::error_code ec;
  if (absolute) p = fs::absolute(p, ec);
  p = p.lexically_normal();
  if (!fs::exists(p, ec)) c.fail(path, std::string(what) + " '" + p.string() + "' not found");
  if (!fs::is_regular_file(p, ec)) c.fail(path, std::string(what) + " '" + p.string() + "' is not a regular file");
  return p.string();
}

// One of `names`, else "unknown <what> 'x' (expected a, b or c)".
std::string one_of(const Checker& c, const json& v, const std::string& path, const char* what,
                   std::initializer_list<const char*> names) {
  const std::string s = c.string(v, path);
  std::string list;
  std::size_t i = 0;
  for (const char* n : names) {
    if (s == n) return s;
    list += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + "\"" + n + "\"";
    ++i;
  }
  c.fail(path, "unknown " + std::string(what) + " '" + s + "' (expected " + list + ")");
}

// [a, b] of finite numbers.
std::array<double, 2> pair2(const Checker& c, const json& v, const std::string& path, const char* form) {
  c.array(v, path);
  if (v.size() != 2) c.fail(path, std::string("expected 2 numbers ") + form + ", got " + std::to_string(v.size()));
  return {c.number(v[0], index_path(path, 0)), c.number(v[1], index_path(path, 1))};
}

bool solid_texture(const std::string& source) { return source == "wood" || source == "marble" || source == "noise"; }

// A texture of a material (TextureSpec, core/scene.h); `where` = its JSON path.
TextureSpec parse_texture(const Checker& c, const json& j, const std::string& path, const std::string& base_dir) {
  c.object(j, path);
  c.keys(j, path, {"comment", "target", "source", "mapping", "scale", "offset", "axis_origin", "color_a", "color_b",
                   "strength"});
  TextureSpec t;
  t.where = path;
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  if (!j.contains("source"))
    c.fail(path, "texture without \"source\" (an image file, or checker, bricks, wood, marble, noise)");
  {
    const std::string p = key_path(path, "source");
    const std::string s = c.string(j["source"], p);
    static const char* procedural[] = {"checker", "bricks", "wood", "marble", "noise"};
    if (std::find(std::begin(procedural), std::end(procedural), s) != std::end(procedural)) t.source = s;
    else t.source = existing_file(c, s, p, base_dir, "texture file");
  }
  if (j.contains("target"))
    t.target = one_of(c, j["target"], key_path(path, "target"), "texture target", {"color", "kr", "kz", "kp", "opacity", "bump"});
  if (j.contains("mapping")) {
    const std::string p = key_path(path, "mapping");
    t.mapping = one_of(c, j["mapping"], p, "mapping", {"uv", "planar", "box", "cylindrical", "spherical", "solid"});
    if (t.mapping == "solid" && !solid_texture(t.source))
      c.fail(p, "the solid mapping is for the 3D textures (wood, marble, noise)");
    if (t.mapping != "solid" && solid_texture(t.source))
      c.fail(p, "'" + t.source + "' is a 3D solid texture: its mapping is \"solid\" (the default)");
  } else if (solid_texture(t.source)) {
    t.mapping = "solid";
  }
  if (j.contains("scale")) {
    const std::string p = key_path(path, "scale");
    const json& v = j["scale"];
    if (v.is_number()) {
      const double s = c.number(v, p);
      t.scale = {s, s};
    } else if (v.is_array()) {
      t.scale = pair2(c, v, p, "[su, sv]");
    } else {
      c.fail(p, std::string("expected a number or [su, sv], got ") + type_name(v));
    }
    for (std::size_t k = 0; k < 2; ++k)
      if (t.scale[k] == 0) c.fail(v.is_array() ? index_path(p, k) : p, "zero texture scale");
  }
  if (j.contains("offset")) t.offset = pair2(c, j["offset"], key_path(path, "offset"), "[ou, ov]");
  if (j.contains("axis_origin")) t.axis_origin = c.vec3(j["axis_origin"], key_path(path, "axis_origin"));
  if (j.contains("color_a")) t.color_a = c.color(j["color_a"], key_path(path, "color_a"));
  if (j.contains("color_b")) t.color_b = c.color(j["color_b"], key_path(path, "color_b"));
  if (j.contains("strength")) t.strength = c.number(j["strength"], key_path(path, "strength"));
  return t;
}

// A material object over `m` (the defaults, or the named material it refines); texture files
// relative to `base_dir`.
Material parse_material(const Checker& c, const json& j, const std::string& path, Material m,
                        const std::string& base_dir) {
  c.object(j, path);
  c.keys(j, path, {"comment", "name", "kt", "kr", "kz", "m", "kp", "refractive_index", "mirror", "color",
                   "two_sided", "specular", "k_psi", "roughness", "specular_color", "textures"});
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = key_path(path, it.key());
    const json& v = it.value();
    const std::string& k = it.key();
    if (k == "comment") c.string(v, p);
    else if (k == "name") m.name = c.string(v, p);
    else if (k == "kt") m.kt = c.number_in(v, p, 0, 1);
    else if (k == "kr") m.kr = c.number_in(v, p, 0, 1);
    else if (k == "kz") m.kz = c.number_in(v, p, 0, 1);
    else if (k == "kp") m.kp = c.number_in(v, p, 0, 1);
    else if (k == "mirror") m.mirror = c.number_in(v, p, 0, 1);
    else if (k == "m") m.m = c.number_in(v, p, 1, 200);
    else if (k == "refractive_index") m.refractive_index = c.positive(v, p);
    else if (k == "color") m.color = c.color(v, p);
    else if (k == "two_sided") m.two_sided = c.boolean(v, p);
    else if (k == "specular")
      m.specular = one_of(c, v, p, "specular model", {"phong", "torrance-sparrow"}) == "phong"
                       ? Material::Specular::Phong
                       : Material::Specular::TorranceSparrow;
    else if (k == "k_psi") {
      const std::string s = one_of(c, v, p, "k_psi", {"constant", "fresnel", "schlick"});
      m.k_psi = s == "constant" ? Material::KPsi::Constant
                : s == "fresnel" ? Material::KPsi::Fresnel
                                 : Material::KPsi::Schlick;
    } else if (k == "roughness") m.roughness = c.number_in(v, p, 0, 1, /*lo_open=*/true);
    else if (k == "specular_color") m.specular_color = c.color(v, p);
    else if (k == "textures") {
      c.array(v, p);
      m.textures.clear();
      for (std::size_t i = 0; i < v.size(); ++i) m.textures.push_back(parse_texture(c, v[i], index_path(p, i), base_dir));
    }
  }
  return m;
}

// A mesh's `material`: an object, or the name of an entry of "materials".
Material material_ref(const Checker& c, const json& mj, const std::string& p, const std::map<std::string, Material>& materials,
                      const std::string& base_dir) {
  if (mj.is_string()) {
    auto it = materials.find(mj.get<std::string>());
    if (it == materials.end()) c.fail(p, "unknown material '" + mj.get<std::string>() + "' (not in \"materials\")");
    return it->second;
  }
  if (mj.is_object()) return parse_material(c, mj, p, Material{}, base_dir);
  c.fail(p, std::string("expected a material object or the name of one in \"materials\", got ") + type_name(mj));
}

// A mesh's `face_materials`, one entry per face: a material (object or name) or null (the
// mesh's). Parsed before the mesh is read; `apply` checks the count and fills the RawMesh.
struct FaceMaterials {
  std::string path;
  std::vector<int> index;           // per entry: into `materials`, -1 = null
  std::vector<Material> materials;  // distinct: a name once, each object once
  void apply(const Checker& c, RawMesh& raw) const {
    if (index.size() != raw.faces.size())
      c.fail(path, std::to_string(index.size()) + " entries for " + std::to_string(raw.faces.size()) + " faces");
    const int base = static_cast<int>(raw.materials.size());
    raw.materials.insert(raw.materials.end(), materials.begin(), materials.end());
    raw.face_material.resize(raw.faces.size(), -1);
    for (std::size_t f = 0; f < index.size(); ++f)
      if (index[f] >= 0) raw.face_material[f] = base + index[f];
  }
};

FaceMaterials parse_face_materials(const Checker& c, const json& j, const std::string& path,
                                   const std::map<std::string, Material>& materials, const std::string& base_dir) {
  FaceMaterials fm;
  fm.path = path;
  c.array(j, path);
  std::map<std::string, int> named;
  for (std::size_t f = 0; f < j.size(); ++f) {
    const json& e = j[f];
    if (e.is_null()) {
      fm.index.push_back(-1);
      continue;
    }
    if (e.is_string()) {
      auto it = named.find(e.get<std::string>());
      if (it != named.end()) {
        fm.index.push_back(it->second);
        continue;
      }
      named[e.get<std::string>()] = static_cast<int>(fm.materials.size());
    } else if (!e.is_object()) {
      c.fail(index_path(path, f),
             std::string("expected a material object, the name of one in \"materials\" or null, got ") + type_name(e));
    }
    fm.index.push_back(static_cast<int>(fm.materials.size()));
    fm.materials.push_back(material_ref(c, e, index_path(path, f), materials, base_dir));
  }
  return fm;
}

// ------------------------------------------------------------------------------ transform

// x -> translate + Rz · S · M · x, composed exactly, then each entry rounded once to a double.
// Returns the determinant's sign (exact) through `det_sign`.
Transform parse_transform(const Checker& c, const json& j, const std::string& path, int& det_sign) {
  c.object(j, path);
  c.keys(j, path, {"comment", "translate", "scale", "rotate_z_deg", "matrix"});
  std::array<FT, 9> M = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<FT, 3> S = {1, 1, 1};
  FT cz = 1, sz = 0;
  Transform xf;
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  if (j.contains("matrix")) {
    const std::string p = key_path(path, "matrix");
    const json& a = c.array(j["matrix"], p);
    if (a.size() != 9)
      c.fail(p, "expected 9 numbers (row-major 3x3), got " + std::to_string(a.size()));
    for (std::size_t k = 0; k < 9; ++k) M[k] = exact(c.number(a[k], index_path(p, k)));
  }
  if (j.contains("scale")) {
    const std::string p = key_path(path, "scale");
    const json& s = j["scale"];
    if (s.is_array()) {
      Vec3d v = c.vec3(s, p);
      for (int k = 0; k < 3; ++k) {
        if (v[k] == 0) c.fail(index_path(p, k), "zero scale factor");
        S[k] = exact(v[k]);
      }
    } else if (s.is_number()) {
      double v = c.number(s, p);
      if (v == 0) c.fail(p, "zero scale factor");
      S = {exact(v), exact(v), exact(v)};
    } else {
      c.fail(p, std::string("expected a number or [sx, sy, sz], got ") + type_name(s));
    }
  }
  if (j.contains("rotate_z_deg")) {
    const std::string p = key_path(path, "rotate_z_deg");
    double a = c.number(j["rotate_z_deg"], p);
    double r = std::fmod(a, 360.0);
    if (r < 0) r += 360.0;
    // Quarter turns are exact; any other angle is rounded to doubles once (cos, sin).
    if (r == 0) { cz = 1; sz = 0; }
    else if (r == 90) { cz = 0; sz = 1; }
    else if (r == 180) { cz = -1; sz = 0; }
    else if (r == 270) { cz = 0; sz = -1; }
    else {
      const double rad = a * M_PI / 180.0;
      cz = exact(std::cos(rad));
      sz = exact(std::sin(rad));
    }
  }
  if (j.contains("translate")) xf.t = c.vec3(j["translate"], key_path(path, "translate"));

  const std::array<FT, 9> R = {cz, -sz, 0, sz, cz, 0, 0, 0, 1};
  // RS = R · diag(S); A = RS · M.
  std::array<FT, 9> A;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) {
      FT sum = 0;
      for (int k = 0; k < 3; ++k) sum += R[3 * r + k] * S[k] * M[3 * k + col];
      A[3 * r + col] = sum;
    }
  for (int k = 0; k < 9; ++k) {
    xf.A[k] = to_double(A[k]);
    if (!std::isfinite(xf.A[k])) c.fail(path, "composed matrix overflows the double range");
  }
  // Determinant of the matrix actually applied (the rounded one), exactly.
  std::array<FT, 9> D;
  for (int k = 0; k < 9; ++k) D[k] = exact(xf.A[k]);
  const FT det = D[0] * (D[4] * D[8] - D[5] * D[7]) - D[1] * (D[3] * D[8] - D[5] * D[6]) +
                 D[2] * (D[3] * D[7] - D[4] * D[6]);
  if (det == 0) c.fail(path, "singular transform (determinant 0): it would flatten the mesh");
  det_sign = det > 0 ? 1 : -1;
  return xf;
}

// --------------------------------------------------------------------------------- meshes

RawMesh parse_inline_mesh(const Checker& c, const json& j, const std::string& path) {
  RawMesh raw;
  raw.source = c.origin() + "#" + path;
  const std::string vp = key_path(path, "vertices"), fp = key_path(path, "faces");
  if (!j.contains("faces")) c.fail(path, "inline mesh without \"faces\"");
  const json& vs = c.array(j["vertices"], vp);
  const json& fs = c.array(j["faces"], fp);
  if (vs.empty()) c.fail(vp, "no vertices");
  if (fs.empty()) c.fail(fp, "no faces");
  raw.vertices.reserve(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) raw.vertices.push_back(c.vec3(vs[i], index_path(vp, i)));
  const long long nv = static_cast<long long>(raw.vertices.size());
  raw.faces.reserve(fs.size());
  for (std::size_t f = 0; f < fs.size(); ++f) {
    const std::string p = index_path(fp, f);
    const json& face = c.array(fs[f], p);
    if (face.size() < 3)
      c.fail(p, "face has " + std::to_string(face.size()) + " vertices (at least 3 needed)");
    std::vector<int> idx;
    idx.reserve(face.size());
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::string ip = index_path(p, k);
      if (!face[k].is_number_integer())
        c.fail(ip, std::string("expected a vertex index (integer), got ") + type_name(face[k]));
      long long v = face[k].is_number_unsigned() ? static_cast<long long>(std::min<unsigned long long>(
                                                       face[k].get<unsigned long long>(), 1ull << 62))
                                                 : face[k].get<long long>();
      if (v < 0 || v >= nv)
        c.fail(ip, "vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) +
                       " vertices, 0-based)");
      idx.push_back(static_cast<int>(v));
    }
    raw.faces.push_back(std::move(idx));
  }
  if (j.contains("uv")) {
    // One [u, v] per vertex (parallel to "vertices"): each face corner takes its vertex's.
    const std::string up = key_path(path, "uv");
    const json& us = c.array(j["uv"], up);
    if (us.size() != vs.size())
      c.fail(up, std::to_string(us.size()) + " texture coordinates for " + std::to_string(vs.size()) +
                     " vertices (one [u, v] per vertex)");
    std::vector<std::array<double, 2>> uv;
    uv.reserve(us.size());
    for (std::size_t i = 0; i < us.size(); ++i) uv.push_back(pair2(c, us[i], index_path(up, i), "[u, v]"));
    raw.face_uv.resize(raw.faces.size());
    for (std::size_t f = 0; f < raw.faces.size(); ++f)
      for (const int v : raw.faces[f]) raw.face_uv[f].push_back(uv[static_cast<std::size_t>(v)]);
  }
  return raw;
}

// The keys of a city file's entry (CityJSON: lod, types; GeoJSON: the others) over `defaults`.
// \throws InputError on such a key in another entry, or one for the other city format.
LoadOptions parse_city_options(const Checker& c, const json& j, const std::string& path, const std::string& file_kind,
                               LoadOptions o) {
  static const char* cityjson_keys[] = {"lod", "types"};
  static const char* geojson_keys[] = {"height", "ground", "ground_plane", "margin"};
  const auto check = [&](const char* const* keys, std::size_t n, const char* kind) {
    for (std::size_t k = 0; k < n; ++k)
      if (j.contains(keys[k]) && file_kind != kind)
        c.fail(key_path(path, keys[k]), std::string("only for a ") + kind + " file" +
                                            (file_kind.empty() ? "" : " (this entry names a " + file_kind + " file)"));
  };
  check(cityjson_keys, 2, "CityJSON");
  check(geojson_keys, 4, "GeoJSON");
  if (j.contains("lod")) {
    const std::string p = key_path(path, "lod");
    const json& v = j["lod"];
    if (v.is_string()) o.lod = v.get<std::string>();
    else if (v.is_number()) o.lod = jsonr::fmt(c.number(v, p));
    else c.fail(p, std::string("expected a LoD (a string such as \"2.2\" or a number), got ") + type_name(v));
  }
  if (j.contains("types")) {
    const std::string p = key_path(path, "types");
    const json& a = c.array(j["types"], p);
    o.types.clear();
    for (std::size_t k = 0; k < a.size(); ++k) o.types.push_back(c.string(a[k], index_path(p, k)));
  }
  if (j.contains("height")) o.height = c.string(j["height"], key_path(path, "height"));
  if (j.contains("ground")) o.ground = c.string(j["ground"], key_path(path, "ground"));
  if (j.contains("ground_plane")) o.ground_plane = c.boolean(j["ground_plane"], key_path(path, "ground_plane"));
  if (j.contains("margin")) o.margin = c.non_negative(j["margin"], key_path(path, "margin"));
  return o;
}

void parse_mesh(const Checker& c, const json& j, const std::string& path, const std::string& base_dir,
                const std::map<std::string, Material>& materials, std::size_t index, Scene& scene,
                const LoadOptions& city_defaults) {
  c.object(j, path);
  c.keys(j, path, {"comment", "name", "file", "vertices", "faces", "uv", "closed", "transform", "material",
                   "face_materials", "lod", "types", "height", "ground", "ground_plane", "margin"});
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  const bool has_file = j.contains("file"), has_inline = j.contains("vertices") || j.contains("faces");
  if (has_file && has_inline)
    c.fail(path, "give either \"file\" or inline \"vertices\" and \"faces\", not both");
  if (!has_file && !has_inline) c.fail(path, "mesh needs \"file\" or inline \"vertices\" and \"faces\"");
  if (has_file && j.contains("closed"))
    c.fail(key_path(path, "closed"), "only for inline meshes (a mesh file's closedness is computed)");
  if (has_inline && !j.contains("vertices")) c.fail(path, "inline mesh without \"vertices\"");
  if (has_file && j.contains("uv"))
    c.fail(key_path(path, "uv"), "only for inline meshes (a mesh file gives its own: OBJ vt)");

  // Material and transform first: their errors do not depend on reading a file.
  Material mat;
  if (j.contains("material")) mat = material_ref(c, j["material"], key_path(path, "material"), materials, base_dir);
  std::optional<FaceMaterials> face_materials;
  if (j.contains("face_materials"))
    face_materials = parse_face_materials(c, j["face_materials"], key_path(path, "face_materials"), materials, base_dir);
  Transform xf;
  int det_sign = 1;
  if (j.contains("transform")) xf = parse_transform(c, j["transform"], key_path(path, "transform"), det_sign);

  RawMesh raw;
  if (has_file) {
    const std::string p = key_path(path, "file");
    const std::string file = c.string(j["file"], p);
    const fs::path mp = existing_file(c, file, p, base_dir, "mesh file", /*absolute=*/false);
    const std::string kind = is_cityjson(mp.string()) ? "CityJSON" : is_geojson(mp.string()) ? "GeoJSON" : "";
    const LoadOptions co = parse_city_options(c, j, path, kind, city_defaults);
    if (!kind.empty()) {
      // A city model: one mesh per object, named by its id; its errors name the city file.
      if (j.contains("name"))
        c.fail(key_path(path, "name"), "not for a " + kind + " file (its meshes are named by their object ids)");
      if (face_materials)
        c.fail(face_materials->path, "not for a " + kind + " file (give its objects one \"material\")");
      add_city_file(scene, mp.string(), co, mat, xf);
      return;
    }
    raw = read_mesh(mp.string());  // its errors name the mesh file and line
  } else {
    parse_city_options(c, j, path, "", city_defaults);  // city keys are errors here
    raw = parse_inline_mesh(c, j, path);
    raw.name = "mesh" + std::to_string(index);
  }
  const bool claimed_closed = j.contains("closed") && c.boolean(j["closed"], key_path(path, "closed"));
  if (j.contains("name")) raw.name = c.string(j["name"], key_path(path, "name"));
  if (face_materials) face_materials->apply(c, raw);
  if (det_sign < 0) {
    // A mirroring transform would turn every face inside out; reversing the vertex order keeps
    // the fronts where they were (a mirrored solid keeps outward normals). Face ids unchanged;
    // each corner keeps its texture coordinates.
    for (auto& f : raw.faces) std::reverse(f.begin(), f.end());
    for (auto& uv : raw.face_uv) std::reverse(uv.begin(), uv.end());
  }
  const int id = add_mesh(scene, raw, mat, xf);
  // A claim is checked against add_mesh's verdict, the one the light pass uses (core/scene.cpp).
  if (claimed_closed && !scene.meshes[id].closed)
    c.fail(key_path(path, "closed"),
           "mesh is not closed (a boundary edge, an edge of more than two faces, or inconsistently "
           "oriented faces, once zero-area faces are dropped)");
}

// ------------------------------------------------------------------------------- surfaces

// The keys of each surface type (besides name, type, bound, material, tessellation, comment).
struct SurfaceType {
  const char* type;
  std::initializer_list<const char*> keys;
};
const SurfaceType surface_types[] = {
    {"sphere", {"centre", "radius"}},
    {"cylinder", {"centre", "axis", "radius"}},
    {"cone", {"apex", "axis", "half_angle_deg"}},
    {"torus", {"centre", "axis", "major_radius", "minor_radius"}},
    {"steiner", {"centre", "scale"}},
    {"polynomial", {"terms"}},
};

// A user polynomial: [[i, j, k, c], …], exponents >= 0, total degree of each term <= 8 and of
// the polynomial >= 1, c finite; equal monomials merged, zero coefficients dropped.
std::vector<AlgebraicSurface::Term> parse_terms(const Checker& c, const json& j, const std::string& path) {
  c.array(j, path);
  if (j.empty()) c.fail(path, "no terms");
  std::map<std::array<int, 3>, double> merged;
  for (std::size_t n = 0; n < j.size(); ++n) {
    const std::string p = index_path(path, n);
    const json& t = c.array(j[n], p);
    if (t.size() != 4) c.fail(p, "expected a term [i, j, k, c] (exponents of x, y, z and the coefficient), got " +
                                     std::to_string(t.size()) + " values");
    std::array<int, 3> e{};
    for (std::size_t k = 0; k < 3; ++k) e[k] = static_cast<int>(c.integer(t[k], index_path(p, k), 0, 8));
    if (e[0] + e[1] + e[2] > 8)
      c.fail(p, "term of degree " + std::to_string(e[0] + e[1] + e[2]) + " (at most 8)");
    merged[e] += c.number(t[3], index_path(p, 3));
  }
  std::vector<AlgebraicSurface::Term> terms;
  int degree = 0;
  for (const auto& [e, coef] : merged)
    if (coef != 0) {
      terms.push_back({e[0], e[1], e[2], coef});
      degree = std::max(degree, e[0] + e[1] + e[2]);
    }
  if (degree < 1) c.fail(path, "the polynomial is constant (degree 0, no surface)");
  return terms;
}

// "bound": {"box": [[x, y, z], [x, y, z]]} or {"sphere": {"centre": [x, y, z], "radius": r}}.
void parse_bound(const Checker& c, const json& j, const std::string& path, AlgebraicSurface& s) {
  c.object(j, path);
  c.keys(j, path, {"comment", "box", "sphere"});
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  const bool box = j.contains("box"), sphere = j.contains("sphere");
  if (box == sphere) c.fail(path, "give one of \"box\" and \"sphere\"");
  if (box) {
    const std::string p = key_path(path, "box");
    const json& b = c.array(j["box"], p);
    if (b.size() != 2) c.fail(p, "expected [[xmin, ymin, zmin], [xmax, ymax, zmax]], got " + std::to_string(b.size()) + " values");
    s.bound = AlgebraicSurface::Bound::Box;
    s.box_lo = c.vec3(b[0], index_path(p, 0));
    s.box_hi = c.vec3(b[1], index_path(p, 1));
    for (std::size_t k = 0; k < 3; ++k)
      if (!(s.box_lo[k] < s.box_hi[k]))
        c.fail(index_path(index_path(p, 1), k), "the box's maximum " + fmt(s.box_hi[k]) + " is not above its minimum " +
                                                   fmt(s.box_lo[k]));
  } else {
    const std::string p = key_path(path, "sphere");
    const json& sj = c.object(j["sphere"], p);
    c.keys(sj, p, {"comment", "centre", "radius"});
    if (sj.contains("comment")) c.string(sj["comment"], key_path(p, "comment"));
    if (!sj.contains("centre") || !sj.contains("radius")) c.fail(p, "a bounding sphere needs \"centre\" and \"radius\"");
    s.bound = AlgebraicSurface::Bound::Sphere;
    s.centre = c.vec3(sj["centre"], key_path(p, "centre"));
    s.radius = c.positive(sj["radius"], key_path(p, "radius"));
  }
}

// One entry of "surfaces": its polynomial, bound and material (the tessellation is made by
// add_surfaces, once the meshes are read).
struct ParsedSurface {
  AlgebraicSurface surface;
  int tessellation = 48;
};

ParsedSurface parse_surface(const Checker& c, const json& j, const std::string& path, std::size_t index,
                            const std::map<std::string, Material>& materials, const std::string& base_dir) {
  c.object(j, path);
  if (!j.contains("type"))
    c.fail(path, "surface without \"type\" (sphere, cylinder, cone, torus, steiner or polynomial)");
  const std::string type = one_of(c, j["type"], key_path(path, "type"), "surface type",
                                  {"sphere", "cylinder", "cone", "torus", "steiner", "polynomial"});
  const SurfaceType* st = nullptr;
  for (const auto& t : surface_types)
    if (type == t.type) st = &t;
  // Keys: the common ones, the type's own; another type's key names the types it belongs to.
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    static const char* common[] = {"comment", "name", "type", "bound", "material", "tessellation"};
    if (std::find_if(std::begin(common), std::end(common), [&](const char* a) { return k == a; }) != std::end(common)) continue;
    if (std::find_if(st->keys.begin(), st->keys.end(), [&](const char* a) { return k == a; }) != st->keys.end()) continue;
    std::string owners;
    for (const auto& t : surface_types)
      if (std::find_if(t.keys.begin(), t.keys.end(), [&](const char* a) { return k == a; }) != t.keys.end())
        owners += std::string(owners.empty() ? "" : ", ") + t.type;
    std::string allowed = "comment, name, type, bound, material, tessellation";
    for (const char* a : st->keys) allowed += std::string(", ") + a;
    if (owners.empty()) c.fail(key_path(path, k), "unknown key (allowed for a " + type + ": " + allowed + ")");
    c.fail(key_path(path, k), "not a key of a " + type + " (only of: " + owners + ")");
  }
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  ParsedSurface out;
  AlgebraicSurface& s = out.surface;
  s.kind = type;
  s.where = path;
  s.name = j.contains("name") ? c.string(j["name"], key_path(path, "name")) : "surface" + std::to_string(index);
  auto need = [&](const char* k) -> const json& {
    if (!j.contains(k)) c.fail(path, "a " + type + " needs \"" + k + "\"");
    return j[k];
  };
  auto vec_or = [&](const char* k, const Vec3d& d) { return j.contains(k) ? c.vec3(j[k], key_path(path, k)) : d; };
  auto axis = [&]() { return j.contains("axis") ? c.nonzero_vec3(j["axis"], key_path(path, "axis")) : Vec3d{0, 0, 1}; };
  try {
    if (type == "sphere") {
      const Vec3d ctr = vec_or("centre", {0, 0, 0});
      s.terms = sphere_terms(ctr, c.positive(need("radius"), key_path(path, "radius")));
    } else if (type == "cylinder") {
      const Vec3d ctr = vec_or("centre", {0, 0, 0});
      const Vec3d a = axis();
      s.terms = cylinder_terms(ctr, a, c.positive(need("radius"), key_path(path, "radius")));
    } else if (type == "cone") {
      const Vec3d apex = vec_or("apex", {0, 0, 0});
      const Vec3d a = axis();
      s.terms = cone_terms(apex, a, c.number_in(need("half_angle_deg"), key_path(path, "half_angle_deg"), 0, 90, true, true));
    } else if (type == "torus") {
      const Vec3d ctr = vec_or("centre", {0, 0, 0});
      const Vec3d a = axis();
      const double R = c.positive(need("major_radius"), key_path(path, "major_radius"));
      const double r = c.positive(need("minor_radius"), key_path(path, "minor_radius"));
      if (!(r < R))
        c.fail(key_path(path, "minor_radius"), "value " + fmt(r) + " must be less than major_radius " + fmt(R) +
                                                   " (a ring torus: R > r)");
      s.terms = torus_terms(ctr, a, R, r);
    } else if (type == "steiner") {
      const Vec3d ctr = vec_or("centre", {0, 0, 0});
      const double sc = j.contains("scale") ? c.positive(j["scale"], key_path(path, "scale")) : 1.0;
      s.terms = steiner_terms(ctr, sc);
    } else {
      s.terms = parse_terms(c, need("terms"), key_path(path, "terms"));
    }
  } catch (const InputError& e) {
    if (e.file() == c.origin()) throw;
    c.fail(path, e.what());  // a preset's own check (core/algebraic.cpp), anchored here
  }
  if (j.contains("bound")) parse_bound(c, j["bound"], key_path(path, "bound"), s);
  if (j.contains("material")) s.material = material_ref(c, j["material"], key_path(path, "material"), materials, base_dir);
  if (j.contains("tessellation"))
    out.tessellation = static_cast<int>(c.integer(j["tessellation"], key_path(path, "tessellation"), 4, 512));
  return out;
}

// The box of the scene's meshes (unbounded surfaces without a "bound" are clipped to it).
std::optional<std::array<double, 6>> meshes_box(const Scene& scene) {
  if (scene.faces.empty()) return std::nullopt;
  std::array<double, 6> b{HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Face& f : scene.faces)
    for (int k = 0; k < 3; ++k) {
      b[k] = std::min(b[k], f.bbox[k]);
      b[3 + k] = std::max(b[3 + k], f.bbox[3 + k]);
    }
  return b;
}

// Each surface gets its Bound (presets: their box, unless the file gave one; the unbounded ones:
// the scene's box) and its tessellation, a mesh named after it (Mesh::surface, AlgebraicSurface::mesh).
void add_surfaces(const Checker& c, std::vector<ParsedSurface> parsed, Scene& scene) {
  const auto scene_box = meshes_box(scene);
  for (auto& ps : parsed) {
    AlgebraicSurface& s = ps.surface;
    const bool bounded_preset = s.kind == "sphere" || s.kind == "torus" || s.kind == "steiner";
    if (s.bound == AlgebraicSurface::Bound::None) {
      std::array<double, 6> b{};
      if (bounded_preset) {
        b = surface_box(s, b);
      } else {
        if (!scene_box)
          c.fail(s.where, "an unbounded " + s.kind + " needs a \"bound\" (the scene has no meshes whose box would clip it)");
        b = *scene_box;
        for (int k = 0; k < 3; ++k)
          if (!(b[k] < b[3 + k]))
            c.fail(s.where, "an unbounded " + s.kind + " needs a \"bound\": the scene's box (of its meshes) is flat along " +
                                std::string(1, "xyz"[k]));
      }
      s.bound = AlgebraicSurface::Bound::Box;
      s.box_lo = {b[0], b[1], b[2]};
      s.box_hi = {b[3], b[4], b[5]};
    }
    RawMesh raw;
    try {
      raw = tessellate(s, surface_box(s, {}), ps.tessellation);
    } catch (const InputError& e) {
      c.fail(s.where, e.what());
    }
    raw.name = s.name;
    raw.source = c.origin() + "#" + s.where;
    const int id = add_mesh(scene, raw, s.material);
    scene.meshes[static_cast<std::size_t>(id)].surface = static_cast<int>(scene.surfaces.size());
    s.mesh = id;
    scene.surfaces.push_back(std::move(s));
  }
}

// --------------------------------------------------------------------------------- lights

Light parse_light(const Checker& c, const json& j, const std::string& path, std::size_t index) {
  c.object(j, path);
  if (!j.contains("type")) c.fail(path, "light without \"type\" (\"sun\" or \"point\")");
  const std::string type = c.string(j["type"], key_path(path, "type"));
  std::string name = j.contains("name") ? c.string(j["name"], key_path(path, "name"))
                                        : type + std::to_string(index);
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  Light light;
  try {
    if (type == "sun") {
      c.keys(j, path, {"comment", "type", "name", "direction", "azimuth_deg", "altitude_deg",
                       "intensity", "color"});
      const bool dir = j.contains("direction");
      const bool az = j.contains("azimuth_deg"), alt = j.contains("altitude_deg");
      if (dir && (az || alt))
        c.fail(path, "give either \"direction\" or \"azimuth_deg\" and \"altitude_deg\", not both");
      if (dir) {
        const std::string p = key_path(path, "direction");
        Vec3d d = c.vec3(j["direction"], p);
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) c.fail(p, "zero sun direction");
        light = sun_from_direction(d, name);
      } else if (az && alt) {
        double a = c.number(j["azimuth_deg"], key_path(path, "azimuth_deg"));
        double h = c.number_in(j["altitude_deg"], key_path(path, "altitude_deg"), -90, 90);
        light = sun_from_angles(a, h, name);
      } else if (az || alt) {
        c.fail(path, std::string("sun needs both \"azimuth_deg\" and \"altitude_deg\" (missing \"") +
                         (az ? "altitude_deg" : "azimuth_deg") + "\")");
      } else {
        c.fail(path, "sun needs \"direction\" or \"azimuth_deg\" and \"altitude_deg\"");
      }
    } else if (type == "point") {
      c.keys(j, path, {"comment", "type", "name", "position", "intensity", "color"});
      if (!j.contains("position")) c.fail(path, "point light without \"position\"");
      Vec3d pos = c.vec3(j["position"], key_path(path, "position"));
      double intensity =
          j.contains("intensity") ? c.non_negative(j["intensity"], key_path(path, "intensity")) : 1.0;
      light = point_light(pos, intensity, name);
    } else {
      c.fail(key_path(path, "type"), "unknown light type '" + type + "' (expected \"sun\" or \"point\")");
    }
  } catch (const InputError& e) {
    if (e.file() == c.origin()) throw;
    // An error from scene.cpp's constructors: re-anchor it at the JSON path.
    c.fail(path, e.what());
  }
  if (light.is_sun() && j.contains("intensity"))
    light.intensity = c.non_negative(j["intensity"], key_path(path, "intensity"));
  if (j.contains("color")) light.color = c.color(j["color"], key_path(path, "color"));
  light.name = name;
  return light;
}

// --------------------------------------------------------------------------------- camera

CameraSpec parse_camera(const Checker& c, const json& j, const std::string& path) {
  c.object(j, path);
  c.keys(j, path, {"comment", "type", "eye", "target", "up", "fov_deg", "width", "height", "direction",
                   "image_normal", "ortho_height"});
  CameraSpec cam;
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  if (j.contains("type")) {
    const std::string p = key_path(path, "type");
    const std::string t = c.string(j["type"], p);
    if (t == "perspective") cam.type = CameraSpec::Type::Perspective;
    else if (t == "parallel") cam.type = CameraSpec::Type::Parallel;
    else c.fail(p, "unknown camera type '" + t + "' (expected \"perspective\" or \"parallel\")");
  }
  if (j.contains("eye")) cam.eye = c.vec3(j["eye"], key_path(path, "eye"));
  if (j.contains("target")) cam.target = c.vec3(j["target"], key_path(path, "target"));
  if (j.contains("up")) cam.up = c.nonzero_vec3(j["up"], key_path(path, "up"));
  if (j.contains("fov_deg")) cam.fov_deg = c.number_in(j["fov_deg"], key_path(path, "fov_deg"), 0, 180, true, true);
  if (j.contains("width")) cam.width = static_cast<int>(c.integer(j["width"], key_path(path, "width"), 1, 100000));
  if (j.contains("height")) cam.height = static_cast<int>(c.integer(j["height"], key_path(path, "height"), 1, 100000));
  const Vec3d view{cam.target[0] - cam.eye[0], cam.target[1] - cam.eye[1], cam.target[2] - cam.eye[2]};
  if (cam.type == CameraSpec::Type::Perspective) {
    if (j.contains("direction"))
      c.fail(key_path(path, "direction"), "only for a parallel camera (a perspective camera looks from eye to target)");
    if (cam.eye == cam.target) c.fail(path, "eye and target coincide");
    if (parallel(view, cam.up)) c.fail(key_path(path, "up"), "up is parallel to the view direction");
  } else {
    if (j.contains("direction")) {
      cam.direction = c.nonzero_vec3(j["direction"], key_path(path, "direction"));
    } else if (j.contains("eye") || j.contains("target")) {
      if (cam.eye == cam.target) c.fail(path, "parallel camera: eye and target coincide and no direction given");
      cam.direction = view;
    }
    if (j.contains("image_normal")) {
      const std::string p = key_path(path, "image_normal");
      cam.image_normal = c.nonzero_vec3(j["image_normal"], p);
      const Vec3d& n = cam.image_normal;
      const Vec3d& d = cam.direction;
      if (!(n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0))
        c.fail(p, "must point along the viewing direction (image_normal · direction > 0)");
    }
    if (j.contains("ortho_height"))
      cam.ortho_height = c.number_in(j["ortho_height"], key_path(path, "ortho_height"), 0, 1e12, true, false);
    if (parallel(cam.direction, cam.up)) c.fail(key_path(path, "up"), "up is parallel to the view direction");
  }
  if (cam.type == CameraSpec::Type::Perspective)
    for (const char* k : {"image_normal", "ortho_height"})
      if (j.contains(k)) c.fail(key_path(path, k), "only for a parallel camera");
  return cam;
}

SceneOutput parse_output(const Checker& c, const json& j, const std::string& path) {
  c.object(j, path);
  c.keys(j, path, {"comment", "view", "scale", "width"});
  SceneOutput out;
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  if (j.contains("view")) {
    const std::string p = key_path(path, "view");
    out.view = c.string(j["view"], p);
    static const char* views[] = {"plan", "front", "back", "left", "right", "oblique"};
    if (std::find(std::begin(views), std::end(views), out.view) == std::end(views))
      c.fail(p, "unknown view '" + out.view + "' (expected plan, front, back, left, right or oblique)");
  }
  if (j.contains("scale")) out.scale = c.non_negative(j["scale"], key_path(path, "scale"));
  if (j.contains("width")) out.width = static_cast<int>(c.integer(j["width"], key_path(path, "width"), 1, 100000));
  return out;
}

// The scene's shading settings: It and d0 into the Scene, the attenuation law into SceneShading.
SceneShading parse_shading(const Checker& c, const json& j, const std::string& path, Scene& scene) {
  c.object(j, path);
  c.keys(j, path, {"comment", "ambient", "d0", "attenuation"});
  SceneShading sh;
  if (j.contains("comment")) c.string(j["comment"], key_path(path, "comment"));
  if (j.contains("ambient")) scene.ambient = c.non_negative(j["ambient"], key_path(path, "ambient"));
  if (j.contains("d0")) scene.d0 = c.non_negative(j["d0"], key_path(path, "d0"));
  if (j.contains("attenuation"))
    sh.attenuation = one_of(c, j["attenuation"], key_path(path, "attenuation"), "attenuation", {"linear", "inverse-square"});
  return sh;
}

}  // namespace

SceneFile parse_scene(const std::string& text, const std::string& origin, const std::string& base_dir) {
  return parse_scene(text, origin, base_dir, LoadOptions{});
}

SceneFile parse_scene(const std::string& text, const std::string& origin, const std::string& base_dir,
                      const LoadOptions& city_defaults) {
  const Checker c(origin);
  // Comments are allowed; duplicate keys are errors (nlohmann-json would keep the last one).
  const json root = jsonr::parse<json>(text, origin, "scene file", {/*comments=*/true, /*dotted=*/true});
  c.object(root, "");
  c.keys(root, "", {"comment", "version", "materials", "meshes", "surfaces", "lights", "camera", "output", "shading"});
  SceneFile out;
  if (root.contains("comment")) c.string(root["comment"], "comment");
  if (root.contains("version")) c.integer(root["version"], "version", 1, 1);

  std::map<std::string, Material> materials;
  if (root.contains("materials")) {
    const json& ms = c.object(root["materials"], "materials");
    for (auto it = ms.begin(); it != ms.end(); ++it) {
      Material base;
      base.name = it.key();
      materials[it.key()] = parse_material(c, it.value(), key_path("materials", it.key()), base, base_dir);
    }
  }

  // Lights, camera and output before the meshes: cheap checks first, then the exact conversion.
  if (root.contains("lights")) {
    const json& ls = c.array(root["lights"], "lights");
    std::size_t suns = 0, points = 0;
    for (const auto& l : ls)
      if (l.is_object() && l.contains("type") && l["type"].is_string())
        (l["type"] == "sun" ? suns : points) += 1;
    for (std::size_t i = 0; i < ls.size(); ++i) {
      Light light = parse_light(c, ls[i], index_path("lights", i), i);
      // Default names: "sun"/"point" when the scene has one of that type, else "sun<i>" etc.
      if (!ls[i].contains("name") && (light.is_sun() ? suns : points) == 1)
        light.name = light.is_sun() ? "sun" : "point";
      out.scene.lights.push_back(light);
    }
  }
  if (root.contains("camera")) out.scene.camera = parse_camera(c, root["camera"], "camera");
  if (root.contains("output")) out.output = parse_output(c, root["output"], "output");
  if (root.contains("shading")) out.shading = parse_shading(c, root["shading"], "shading", out.scene);

  // Surfaces are parsed before the meshes are read (their errors do not depend on files) and
  // tessellated after (the unbounded ones are clipped to the meshes' box).
  std::vector<ParsedSurface> surfaces;
  if (root.contains("surfaces")) {
    const json& ss = c.array(root["surfaces"], "surfaces");
    for (std::size_t i = 0; i < ss.size(); ++i)
      surfaces.push_back(parse_surface(c, ss[i], index_path("surfaces", i), i, materials, base_dir));
  }
  if (!root.contains("meshes") && surfaces.empty()) c.fail("meshes", "scene has no meshes (\"meshes\" is missing)");
  if (root.contains("meshes")) {
    const json& ms = c.array(root["meshes"], "meshes");
    if (ms.empty() && surfaces.empty()) c.fail("meshes", "scene has no meshes (\"meshes\" is empty)");
    for (std::size_t i = 0; i < ms.size(); ++i)
      parse_mesh(c, ms[i], index_path("meshes", i), base_dir, materials, i, out.scene, city_defaults);
  }
  add_surfaces(c, std::move(surfaces), out.scene);
  return out;
}

SceneFile read_scene(const std::string& path) { return read_scene(path, LoadOptions{}); }

SceneFile read_scene(const std::string& path, const LoadOptions& city_defaults) {
  const std::string text = read_file_text(path, "scene file");
  return parse_scene(text, path, fs::path(path).parent_path().string(), city_defaults);
}

}  // namespace sciagraph::io
