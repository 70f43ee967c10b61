// io/obj.cpp — Wavefront OBJ into a RawMesh (see io/mesh_readers.h; format in docs/formats.md).
//
// Parsed here, not through OpenMesh 9 (checked in its sources and measured): its OBJ reader parses
// coordinates as `float` (a float-rounded 0.1 is another point for the exact pipeline, and city
// coordinates around 1e6 would move by up to 6 cm), and it removes repeated face vertices, which
// rewrites the face (add_mesh removes them itself, with a Diagnostic). Here: `v` and `f`/`fo`
// records, 1-based and negative (relative) indices, `i/t/n` forms; every other record is ignored.
#include "io/mesh_readers.h"

#include <cstdint>

namespace sciagraph::io::meshr {

namespace {

// A face corner before the vertex count is known: its line and its 0-based index.
struct Pending {
  int line;
  long long index;  // relative indices already made absolute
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

// `f i[/t[/n]] ...`: the corners, relative indices resolved against the `defined` vertices so far.
std::vector<Pending> obj_face(const std::vector<std::string_view>& toks, int line, std::size_t defined,
                              const std::string& path, const std::string& el) {
  std::vector<Pending> f;
  for (std::size_t k = 1; k < toks.size(); ++k) {
    std::string_view t = toks[k];
    auto slash = t.find('/');
    std::string_view vi = slash == std::string_view::npos ? t : t.substr(0, slash);
    long long v = 0;
    if (!parse_int(vi, v)) throw InputError(path, el, "malformed vertex index '" + std::string(t) + "'");
    if (v == 0) throw InputError(path, el, "vertex index 0 (OBJ indices start at 1)");
    long long resolved;
    if (v < 0) {
      resolved = static_cast<long long>(defined) + v;
      if (resolved < 0)
        throw InputError(path, el, "relative vertex index " + std::to_string(v) + " out of range (" +
                                       std::to_string(defined) + " vertices defined so far)");
    } else {
      resolved = v - 1;  // checked against the final vertex count in read_obj
    }
    f.push_back({line, resolved});
  }
  if (f.size() < 3)
    throw InputError(path, el, "face has " + std::to_string(f.size()) + " vertices (at least 3 needed)");
  return f;
}

}  // namespace

void read_obj(const std::string& path, const std::string& text, RawMesh& m) {
  std::vector<std::vector<Pending>> faces;
  for (const Line& ln : lines_of(text)) {
    std::string_view body = ln.text;
    auto toks = split_ws(body);
    if (toks.empty() || toks[0][0] == '#') continue;
    const std::string_view kw = toks[0];
    const std::string el = line_el(ln.number);
    if (kw == "v") {
      m.vertices.push_back(obj_vertex(split_ws(strip_comment(body)), path, el));
    } else if (kw == "f" || kw == "fo") {
      faces.push_back(obj_face(split_ws(strip_comment(body)), ln.number, m.vertices.size(), path, el));
      m.face_lines.push_back(ln.number);
    }
    // Everything else (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, ...) carries nothing we use.
  }
  // Positive indices may name vertices defined later in the file: checked once all are read.
  const long long nv = static_cast<long long>(m.vertices.size());
  m.faces.reserve(faces.size());
  for (const auto& f : faces) {
    std::vector<int> idx;
    idx.reserve(f.size());
    for (const Pending& p : f) {
      if (p.index >= nv || p.index > INT32_MAX)
        throw InputError(path, line_el(p.line), "vertex index " + std::to_string(p.index + 1) +
                                                    " out of range (" + std::to_string(nv) + " vertices)");
      idx.push_back(static_cast<int>(p.index));
    }
    m.faces.push_back(std::move(idx));
  }
}

}  // namespace sciagraph::io::meshr
