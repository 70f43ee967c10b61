// io/ply.cpp — Stanford PLY (ASCII, binary little- and big-endian) into a RawMesh (see
// io/mesh_readers.h; format in docs/formats.md).
//
// Parsed here, not through OpenMesh 9: its PLY reader rounds `double` properties to float
// (measured: 0.30901699437494745 came back as 0.30901700258255005), and its importer silently
// drops a face with a repeated vertex or an invalid index (every later face id would shift). Here:
// the "vertex" element's x, y, z (any scalar type; a double stays a double) and the "face"
// element's vertex_indices (or vertex_index) list; every other element and property is skipped
// by its declared size.
#include "io/mesh_readers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace sciagraph::io::meshr {

namespace {

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool ply_type(std::string_view t, PlyType& out) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::I8},    {"int8", PlyType::I8},     {"uchar", PlyType::U8},
      {"uint8", PlyType::U8},   {"short", PlyType::I16},   {"int16", PlyType::I16},
      {"ushort", PlyType::U16}, {"uint16", PlyType::U16},  {"int", PlyType::I32},
      {"int32", PlyType::I32},  {"uint", PlyType::U32},    {"uint32", PlyType::U32},
      {"float", PlyType::F32},  {"float32", PlyType::F32}, {"double", PlyType::F64},
      {"float64", PlyType::F64}};
  for (const auto& n : names)
    if (t == n.first) { out = n.second; return true; }
  return false;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 0;
}

bool ply_is_float(PlyType t) { return t == PlyType::F32 || t == PlyType::F64; }

// A vertex index as written (a double: ASCII values and binary ones of any type), for messages.
std::string fmt_index(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count_type = PlyType::U8, type = PlyType::F32;
};
struct PlyElement {
  std::string name;
  long long count = 0;
  int line = 0;
  std::vector<PlyProperty> props;
};

enum class PlyFormat { Ascii, Le, Be };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // byte offset of the body
  int body_line = 0;     // its first line (ASCII)
};

// Where the mesh is in the elements: the vertex and face elements, the positions of x, y, z
// among the vertex properties and of the index list among the face properties.
struct PlyLayout {
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  int xyz[3] = {-1, -1, -1};
  int face_list = -1;
};

// Binary cursor over the body.
class PlyBinary {
 public:
  PlyBinary(const std::string& text, std::size_t pos, bool big_endian)
      : s_(text), pos_(pos), big_(big_endian) {}
  bool read(PlyType t, double& out) {
    const std::size_t n = ply_size(t);
    if (pos_ + n > s_.size()) return false;
    unsigned char b[8];
    for (std::size_t i = 0; i < n; ++i)
      b[i] = static_cast<unsigned char>(s_[pos_ + (big_ ? n - 1 - i : i)]);  // to little endian
    pos_ += n;
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i) u |= std::uint64_t(b[i]) << (8 * i);
    switch (t) {
      case PlyType::I8: out = static_cast<std::int8_t>(u); break;
      case PlyType::U8: out = static_cast<std::uint8_t>(u); break;
      case PlyType::I16: out = static_cast<std::int16_t>(u); break;
      case PlyType::U16: out = static_cast<std::uint16_t>(u); break;
      case PlyType::I32: out = static_cast<std::int32_t>(u); break;
      case PlyType::U32: out = static_cast<std::uint32_t>(u); break;
      case PlyType::F32: {
        std::uint32_t v = static_cast<std::uint32_t>(u);
        float f;
        std::memcpy(&f, &v, 4);
        out = f;
        break;
      }
      case PlyType::F64: {
        double d;
        std::memcpy(&d, &u, 8);
        out = d;
        break;
      }
    }
    return true;
  }

 private:
  const std::string& s_;
  std::size_t pos_;
  bool big_;
};

// `property TYPE NAME` or `property list COUNT_TYPE TYPE NAME` (tokens t, t[0] == "property").
PlyProperty ply_property(const std::vector<std::string_view>& t, const std::string& path, const std::string& el) {
  PlyProperty p;
  if (t.size() == 5 && t[1] == "list") {
    p.list = true;
    if (!ply_type(t[2], p.count_type) || !ply_type(t[3], p.type) || ply_is_float(p.count_type))
      throw InputError(path, el, "bad PLY list property types");
    p.name = std::string(t[4]);
  } else if (t.size() == 3) {
    if (!ply_type(t[1], p.type)) throw InputError(path, el, "unknown PLY property type '" + std::string(t[1]) + "'");
    p.name = std::string(t[2]);
  } else {
    throw InputError(path, el, "bad PLY property line");
  }
  return p;
}

// The header, from "ply" to "end_header": format, elements with their properties, the body.
PlyHeader ply_header(const std::string& path, const std::string& text, const std::vector<Line>& lines) {
  if (lines.empty() || split_ws(lines[0].text).size() != 1 || split_ws(lines[0].text)[0] != "ply")
    throw InputError(path, "line 1", "bad PLY header (the first line must be 'ply')");
  PlyHeader h;
  bool have_format = false, ended = false;
  for (std::size_t i = 1; i < lines.size() && !ended; ++i) {
    const Line& ln = lines[i];
    const std::string el = line_el(ln.number);
    auto t = split_ws(ln.text);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      h.body = static_cast<std::size_t>(ln.text.data() - text.data()) + ln.text.size();
      if (h.body < text.size() && text[h.body] == '\r') ++h.body;
      if (h.body < text.size() && text[h.body] == '\n') ++h.body;
      h.body_line = ln.number + 1;
      ended = true;
    } else if (t[0] == "format") {
      if (t.size() != 3) throw InputError(path, el, "bad PLY format line");
      if (t[1] == "ascii") h.format = PlyFormat::Ascii;
      else if (t[1] == "binary_little_endian") h.format = PlyFormat::Le;
      else if (t[1] == "binary_big_endian") h.format = PlyFormat::Be;
      else throw InputError(path, el, "unknown PLY format '" + std::string(t[1]) + "'");
      have_format = true;
    } else if (t[0] == "element") {
      long long n = 0;
      if (t.size() != 3 || !parse_int(t[2], n) || n < 0)
        throw InputError(path, el, "bad PLY element line (expected: element NAME COUNT)");
      h.elements.push_back({std::string(t[1]), n, ln.number, {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) throw InputError(path, el, "PLY property before any element");
      h.elements.back().props.push_back(ply_property(t, path, el));
    } else {
      throw InputError(path, el, "unknown PLY header keyword '" + std::string(t[0]) + "'");
    }
  }
  if (!ended) throw InputError(path, "", "truncated PLY header (no end_header)");
  if (!have_format) throw InputError(path, "", "PLY header without a format line");
  return h;
}

// The vertex and face elements and where x, y, z and the index list are; \throws when missing.
PlyLayout ply_layout(const std::string& path, const PlyHeader& h) {
  PlyLayout l;
  for (const auto& e : h.elements) {
    if (e.name == "vertex") {
      l.vertex = &e;
      for (std::size_t k = 0; k < e.props.size(); ++k)
        for (int c = 0; c < 3; ++c)
          if (!e.props[k].list && e.props[k].name == std::string(1, "xyz"[c])) l.xyz[c] = static_cast<int>(k);
    } else if (e.name == "face") {
      l.face = &e;
      for (std::size_t k = 0; k < e.props.size(); ++k)
        if (e.props[k].list && (e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index"))
          l.face_list = static_cast<int>(k);
    }
  }
  if (!l.vertex) throw InputError(path, "header", "PLY without a 'vertex' element");
  for (int c = 0; c < 3; ++c)
    if (l.xyz[c] < 0)
      throw InputError(path, line_el(l.vertex->line),
                       std::string("PLY vertex element without property '") + "xyz"[c] + "'");
  if (!l.face) throw InputError(path, "", "no faces");
  if (l.face_list < 0)
    throw InputError(path, line_el(l.face->line), "PLY face element without a 'vertex_indices' list");
  if (ply_is_float(l.face->props[l.face_list].type))
    throw InputError(path, line_el(l.face->line), "PLY vertex_indices with a floating-point type");
  return l;
}

// Appends the face with vertex indices `idx` (as read) of a mesh with `nv` vertices.
void ply_face(const std::vector<double>& idx, long long nv, const std::string& path, const std::string& el,
              RawMesh& m) {
  if (idx.size() < 3)
    throw InputError(path, el, "face has " + std::to_string(idx.size()) + " vertices (at least 3 needed)");
  std::vector<int> face;
  face.reserve(idx.size());
  for (double v : idx) {
    if (v < 0 || v >= double(nv))
      throw InputError(path, el, "vertex index " + fmt_index(v) + " out of range (" + std::to_string(nv) + " vertices)");
    face.push_back(static_cast<int>(v));
  }
  m.faces.push_back(std::move(face));
}

// ASCII body: one element instance per non-empty line, in header order.
void ply_ascii_body(const std::string& path, const std::vector<Line>& lines, const PlyHeader& h,
                    const PlyLayout& l, RawMesh& m) {
  std::size_t li = 0;
  while (li < lines.size() && lines[li].number < h.body_line) ++li;
  for (const auto& e : h.elements) {
    for (long long i = 0; i < e.count; ++i) {
      while (li < lines.size() && split_ws(lines[li].text).empty()) ++li;
      if (li >= lines.size())
        throw InputError(path, line_el(e.line), "truncated file: the header declares " + std::to_string(e.count) +
                                                    " " + e.name + " elements, found " + std::to_string(i));
      const Line& ln = lines[li++];
      auto t = split_ws(ln.text);
      const std::string el = e.name + " " + std::to_string(i) + " (line " + std::to_string(ln.number) + ")";
      std::size_t k = 0;
      auto next = [&](const char* what) {
        if (k >= t.size()) throw InputError(path, el, "too few values for the properties of the header");
        return parse_coord(t[k++], path, el, what);
      };
      Vec3d p{};
      std::vector<double> idx;
      for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
        if (!e.props[pi].list) {
          double v = next(&e == l.vertex ? "coordinate" : "property value");
          if (&e == l.vertex)
            for (int c = 0; c < 3; ++c)
              if (l.xyz[c] == static_cast<int>(pi)) p[c] = v;
          continue;
        }
        double n = next("list count");
        if (n < 0 || n != std::floor(n)) throw InputError(path, el, "bad list count");
        for (long long j = 0; j < static_cast<long long>(n); ++j) {
          double v = next("list value");
          if (&e == l.face && l.face_list == static_cast<int>(pi)) {
            if (v != std::floor(v)) throw InputError(path, el, "non-integer vertex index");
            idx.push_back(v);
          }
        }
      }
      if (&e == l.vertex) m.vertices.push_back(p);
      if (&e == l.face) {
        ply_face(idx, l.vertex->count, path, el, m);
        m.face_lines.push_back(ln.number);
      }
    }
  }
}

// Binary body: the properties of each element instance back to back, in the header's types.
void ply_binary_body(const std::string& path, const std::string& text, const PlyHeader& h,
                     const PlyLayout& l, RawMesh& m) {
  PlyBinary in(text, h.body, h.format == PlyFormat::Be);
  for (const auto& e : h.elements) {
    for (long long i = 0; i < e.count; ++i) {
      const std::string el = e.name + " " + std::to_string(i);
      auto read = [&](PlyType t, double& v) {
        if (!in.read(t, v))
          throw InputError(path, el, "truncated file: the header declares " + std::to_string(e.count) + " " +
                                         e.name + " elements, the data ends in element " + std::to_string(i));
      };
      Vec3d p{};
      std::vector<double> idx;
      for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
        const PlyProperty& pr = e.props[pi];
        double v = 0;
        if (!pr.list) {
          read(pr.type, v);
          if (&e == l.vertex)
            for (int c = 0; c < 3; ++c)
              if (l.xyz[c] == static_cast<int>(pi)) {
                if (!std::isfinite(v)) throw InputError(path, el, "non-finite coordinate");
                p[c] = v;
              }
          continue;
        }
        double n = 0;
        read(pr.count_type, n);
        if (n < 0) throw InputError(path, el, "negative list count");
        for (long long j = 0; j < static_cast<long long>(n); ++j) {
          read(pr.type, v);
          if (&e == l.face && l.face_list == static_cast<int>(pi)) idx.push_back(v);
        }
      }
      if (&e == l.vertex) m.vertices.push_back(p);
      if (&e == l.face) ply_face(idx, l.vertex->count, path, el, m);
    }
  }
}

}  // namespace

void read_ply(const std::string& path, const std::string& text, RawMesh& m) {
  const std::vector<Line> lines = lines_of(text);
  const PlyHeader h = ply_header(path, text, lines);
  const PlyLayout l = ply_layout(path, h);
  m.vertices.reserve(static_cast<std::size_t>(std::min<long long>(l.vertex->count, 1 << 24)));
  if (h.format == PlyFormat::Ascii) ply_ascii_body(path, lines, h, l, m);
  else ply_binary_body(path, text, h, l, m);
}

}  // namespace sciagraph::io::meshr
