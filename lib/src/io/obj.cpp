// io/obj.cpp — Wavefront OBJ into a RawMesh (see io/mesh_readers.h; format in docs/formats.md).
//
// Parsed here, not through OpenMesh 9 (checked in its sources and measured): its OBJ reader parses
// coordinates as `float` (a float-rounded 0.1 is another point for the exact pipeline, and city
// coordinates around 1e6 would move by up to 6 cm), and it removes repeated face vertices, which
// rewrites the face (add_mesh removes them itself, with a Diagnostic). Here: `v`, `vt` and
// `f`/`fo` records, 1-based and negative (relative) indices, `i/t/n` forms; `mtllib` (material
// libraries relative to the OBJ file, read by mtl.cpp) and `usemtl` (RawMesh::materials in order of
// first use, RawMesh::face_material; faces before any usemtl keep the mesh's material); every
// other record is ignored. A face whose corners all name a `vt` gets those texture coordinates
// (RawMesh::face_uv), exactly as written; a face with none, or only some, gets none.
#include "io/mesh_readers.h"

#include <cstdint>
#include <filesystem>
#include <map>

namespace sciagraph::io::meshr {

namespace {

// A face corner before the vertex count is known: its line and its 0-based indices.
struct Pending {
  int line;
  long long index;    // relative indices already made absolute
  long long uv = -1;  // its `vt`, -1 = none
};

// `v x y z [w | r g b [a]]`: the point; extra values must be numbers and w must be 1.
Vec3d obj_vertex(const std::vector<std::string_view>& toks, const std::string& path, const std::string& el) {
  if (toks.size() < 4)
    throw InputError(path, el, "vertex has " + std::to_string(toks.size() - 1) + " coordinates (3 needed)");
  Vec3d p{};
  for (int k = 0; k < 3; ++k) p[k] = parse_coord(toks[1 + k], path, el, "coordinate");
  for (std::size_t k = 4; k < toks.size(); ++k) {
    double x = parse_coord(toks[k], path, el, "vertex attribute");
    if (toks.size() == 5 && x != 1.0)
      throw InputError(path, el, "homogeneous vertex weight w = " + std::string(toks[k]) +
                                     " (only w = 1 is supported)");
  }
  return p;
}

// An OBJ index (vertex or texture coordinate; `what` names it): 1-based, or negative relative to
// the `defined` ones so far; 0-based, positive ones checked against the final count later.
long long obj_index(std::string_view tok, std::string_view corner, std::size_t defined, const char* what,
                    const std::string& path, const std::string& el) {
  long long v = 0;
  if (!parse_int(tok, v)) throw InputError(path, el, std::string("malformed ") + what + " index '" + std::string(corner) + "'");
  if (v == 0) throw InputError(path, el, std::string(what) + " index 0 (OBJ indices start at 1)");
  if (v > 0) return v - 1;
  const long long resolved = static_cast<long long>(defined) + v;
  if (resolved < 0)
    throw InputError(path, el, std::string("relative ") + what + " index " + std::to_string(v) + " out of range (" +
                                   std::to_string(defined) + (std::string(what) == "vertex" ? " vertices" : " texture coordinates") +
                                   " defined so far)");
  return resolved;
}

// `f i[/t[/n]] ...`: the corners, relative indices resolved against the vertices and texture
// coordinates defined so far.
std::vector<Pending> obj_face(const std::vector<std::string_view>& toks, int line, std::size_t defined,
                              std::size_t defined_uv, const std::string& path, const std::string& el) {
  std::vector<Pending> f;
  for (std::size_t k = 1; k < toks.size(); ++k) {
    std::string_view t = toks[k];
    auto slash = t.find('/');
    std::string_view vi = slash == std::string_view::npos ? t : t.substr(0, slash);
    Pending p{line, obj_index(vi, t, defined, "vertex", path, el)};
    if (slash != std::string_view::npos) {
      std::string_view ti = t.substr(slash + 1);
      ti = ti.substr(0, ti.find('/'));
      if (!ti.empty()) p.uv = obj_index(ti, t, defined_uv, "texture coordinate", path, el);
    }
    f.push_back(p);
  }
  if (f.size() < 3)
    throw InputError(path, el, "face has " + std::to_string(f.size()) + " vertices (at least 3 needed)");
  return f;
}

// `vt u [v [w]]`: (u, v), v = 0 when omitted, w ignored.
std::array<double, 2> obj_uv(const std::vector<std::string_view>& toks, const std::string& path, const std::string& el) {
  if (toks.size() < 2 || toks.size() > 4)
    throw InputError(path, el, "texture coordinate has " + std::to_string(toks.size() - 1) + " values (1 to 3: u [v [w]])");
  std::array<double, 2> uv{0, 0};
  for (std::size_t k = 1; k < toks.size(); ++k) {
    const double x = parse_coord(toks[k], path, el, "texture coordinate");
    if (k <= 2) uv[k - 1] = x;
  }
  return uv;
}

// The material libraries of an OBJ file and its usemtl statements, resolved once all are read.
struct ObjMaterials {
  std::map<std::string, std::pair<Material, std::string>> library;  // name -> (material, .mtl file)
  std::vector<std::string> files;
  std::vector<std::pair<std::string, int>> uses;  // usemtl name, line
  std::vector<int> face_use;                      // per face: index in `uses`, -1 = none yet

  void mtllib(const std::vector<std::string_view>& toks, const std::string& path, const std::string& el) {
    if (toks.size() < 2) throw InputError(path, el, "mtllib without a file name");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    for (std::size_t k = 1; k < toks.size(); ++k) {
      std::filesystem::path p(std::string(toks[k]));
      if (p.is_relative()) p = dir / p;
      p = p.lexically_normal();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec))
        throw InputError(path, el, "material library '" + p.string() + "' not found");
      for (Material& m : read_mtl(p.string())) {
        if (auto it = library.find(m.name); it != library.end())
          throw InputError(path, el, "material '" + m.name + "' of " + p.string() + " is also defined in " +
                                         it->second.second);
        std::string name = m.name;
        library.emplace(std::move(name), std::make_pair(std::move(m), p.string()));
      }
      files.push_back(p.string());
    }
  }

  // RawMesh::materials (in order of first use) and face_material; \throws on an unknown name.
  void resolve(const std::string& path, RawMesh& m) const {
    if (uses.empty()) return;
    std::map<std::string, int> index;
    std::vector<int> use_index(uses.size(), -1);
    for (std::size_t u = 0; u < uses.size(); ++u) {
      const auto& [name, line] = uses[u];
      auto it = library.find(name);
      if (it == library.end()) {
        std::string libs;
        for (const auto& f : files) libs += (libs.empty() ? "" : ", ") + f;
        throw InputError(path, line_el(line), "unknown material '" + name + "' (" +
                                                  (files.empty() ? std::string("no mtllib in the file")
                                                                 : "not in the material libraries: " + libs) + ")");
      }
      auto [slot, added] = index.emplace(name, static_cast<int>(m.materials.size()));
      if (added) m.materials.push_back(it->second.first);
      use_index[u] = slot->second;
    }
    m.face_material.clear();
    for (const int u : face_use) m.face_material.push_back(u < 0 ? -1 : use_index[static_cast<std::size_t>(u)]);
  }
};

}  // namespace

void read_obj(const std::string& path, const std::string& text, RawMesh& m) {
  std::vector<std::vector<Pending>> faces;
  std::vector<std::array<double, 2>> uvs;
  ObjMaterials mats;
  for (const Line& ln : lines_of(text)) {
    std::string_view body = ln.text;
    auto toks = split_ws(body);
    if (toks.empty() || toks[0][0] == '#') continue;
    const std::string_view kw = toks[0];
    const std::string el = line_el(ln.number);
    if (kw == "v") {
      m.vertices.push_back(obj_vertex(split_ws(strip_comment(body)), path, el));
    } else if (kw == "vt") {
      uvs.push_back(obj_uv(split_ws(strip_comment(body)), path, el));
    } else if (kw == "f" || kw == "fo") {
      faces.push_back(obj_face(split_ws(strip_comment(body)), ln.number, m.vertices.size(), uvs.size(), path, el));
      m.face_lines.push_back(ln.number);
      mats.face_use.push_back(mats.uses.empty() ? -1 : static_cast<int>(mats.uses.size()) - 1);
    } else if (kw == "mtllib") {
      mats.mtllib(split_ws(strip_comment(body)), path, el);
    } else if (kw == "usemtl") {
      const auto t = split_ws(strip_comment(body));
      if (t.size() < 2) throw InputError(path, el, "usemtl without a material name");
      std::string name(t[1]);
      for (std::size_t k = 2; k < t.size(); ++k) name += " " + std::string(t[k]);
      mats.uses.push_back({name, ln.number});
    }
    // Everything else (vn, vp, g, o, s, l, p, ...) carries nothing we use.
  }
  // Positive indices may name vertices (texture coordinates) defined later in the file: checked
  // once all are read.
  const long long nv = static_cast<long long>(m.vertices.size()), nt = static_cast<long long>(uvs.size());
  m.faces.reserve(faces.size());
  bool any_uv = false;
  for (const auto& f : faces) {
    std::vector<int> idx;
    std::vector<std::array<double, 2>> uv;
    idx.reserve(f.size());
    for (const Pending& p : f) {
      if (p.index >= nv || p.index > INT32_MAX)
        throw InputError(path, line_el(p.line), "vertex index " + std::to_string(p.index + 1) +
                                                    " out of range (" + std::to_string(nv) + " vertices)");
      if (p.uv >= nt)
        throw InputError(path, line_el(p.line), "texture coordinate index " + std::to_string(p.uv + 1) +
                                                    " out of range (" + std::to_string(nt) + " texture coordinates)");
      idx.push_back(static_cast<int>(p.index));
      if (p.uv >= 0) uv.push_back(uvs[static_cast<std::size_t>(p.uv)]);
    }
    if (uv.size() != idx.size()) uv.clear();  // some corners without vt: none
    any_uv = any_uv || !uv.empty();
    m.faces.push_back(std::move(idx));
    m.face_uv.push_back(std::move(uv));
  }
  if (!any_uv) m.face_uv.clear();
  mats.resolve(path, m);
}

}  // namespace sciagraph::io::meshr
