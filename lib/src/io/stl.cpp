// io/stl.cpp — STL (ASCII and binary) into a RawMesh (see io/mesh_readers.h; format in
// docs/formats.md).
//
// Parsed here, not through OpenMesh 9: its ASCII STL reader parses coordinates as `float`, and
// its STL reader drops triangles with two equal corners (every later face id would shift; here
// they are kept, and add_mesh drops them with a Diagnostic). A triangle soup shares no vertices:
// corners with exactly equal coordinates are merged into one vertex, so that the faces share
// edges (add_mesh's topology, core/scene.h). Binary when the size is exactly 84 + 50·n for the
// header's count n (even if the header starts with "solid"), else ASCII when it starts so.
#include "io/mesh_readers.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>

namespace sciagraph::io::meshr {

namespace {

// The vertex id of a point, a new vertex of `m` the first time it is seen.
class VertexMerger {
 public:
  explicit VertexMerger(RawMesh& m) : m_(m) {}
  int operator()(const Vec3d& p) {
    auto it = index_.find(p);  // p is finite: operator< on doubles is a strict weak order
    if (it != index_.end()) return it->second;
    int id = static_cast<int>(m_.vertices.size());
    m_.vertices.push_back(p);
    index_.emplace(p, id);
    return id;
  }

 private:
  RawMesh& m_;
  std::map<Vec3d, int> index_;
};

std::uint32_t le_u32(const unsigned char* b) {
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

float le_float(const unsigned char* b) {
  const std::uint32_t u = le_u32(b);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// The triangle count of a binary header (bytes 80..83); the text has at least 84 bytes.
std::uint64_t binary_count(const std::string& text) {
  return le_u32(reinterpret_cast<const unsigned char*>(text.data()) + 80);
}

void read_stl_binary(const std::string& path, const std::string& text, RawMesh& m) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::uint64_t n = binary_count(text);
  VertexMerger merge(m);
  for (std::uint64_t t = 0; t < n; ++t) {
    const unsigned char* rec = b + 84 + 50 * t + 12;  // skip the normal
    std::vector<int> f;
    for (int c = 0; c < 3; ++c) {
      Vec3d p{};
      for (int k = 0; k < 3; ++k) p[k] = le_float(rec + 12 * c + 4 * k);
      for (double x : p)
        if (!std::isfinite(x))
          throw InputError(path, "facet " + std::to_string(t) + " vertex " + std::to_string(c),
                           "non-finite coordinate");
      f.push_back(merge(p));
    }
    m.faces.push_back(std::move(f));
  }
}

void read_stl_ascii(const std::string& path, const std::string& text, RawMesh& m) {
  VertexMerger merge(m);
  std::vector<int> face;
  int facet_line = 0;
  bool in_facet = false;
  for (const Line& ln : lines_of(text)) {
    auto t = split_ws(ln.text);
    if (t.empty()) continue;
    const std::string kw = lower(std::string(t[0]));
    const std::string el = line_el(ln.number);
    if (kw == "facet") {
      if (in_facet) throw InputError(path, el, "'facet' inside a facet (missing 'endfacet')");
      in_facet = true;
      facet_line = ln.number;
      face.clear();
    } else if (kw == "vertex") {
      if (!in_facet) throw InputError(path, el, "'vertex' outside a facet");
      if (t.size() != 4)
        throw InputError(path, el, "vertex has " + std::to_string(t.size() - 1) + " coordinates (3 needed)");
      Vec3d p{};
      for (int k = 0; k < 3; ++k) p[k] = parse_coord(t[1 + k], path, el, "coordinate");
      face.push_back(merge(p));
    } else if (kw == "endfacet") {
      if (!in_facet) throw InputError(path, el, "'endfacet' without 'facet'");
      if (face.size() < 3)
        throw InputError(path, line_el(facet_line), "facet has " + std::to_string(face.size()) +
                                                        " vertices (at least 3 needed)");
      m.faces.push_back(face);
      m.face_lines.push_back(facet_line);
      in_facet = false;
    }
    // solid, outer loop, endloop, endsolid: structure only.
  }
  if (in_facet) throw InputError(path, line_el(facet_line), "truncated file: facet not closed");
}

}  // namespace

void read_stl(const std::string& path, const std::string& text, RawMesh& m) {
  const std::size_t size = text.size();
  if (size >= 84 && 84 + 50 * binary_count(text) == size) return read_stl_binary(path, text, m);
  std::size_t i = 0;
  while (i < size && is_space(text[i])) ++i;
  if (lower(text.substr(i, 5)) == "solid") return read_stl_ascii(path, text, m);
  if (size >= 84) {
    const std::uint64_t n = binary_count(text);
    throw InputError(path, "header", "truncated or malformed binary STL: the header declares " +
                                         std::to_string(n) + " triangles (" + std::to_string(84 + 50 * n) +
                                         " bytes), the file has " + std::to_string(size) + " bytes");
  }
  throw InputError(path, "", "not an STL file (no 'solid' keyword, too short for binary STL)");
}

}  // namespace sciagraph::io::meshr
