// io/mesh.cpp — OBJ, OFF, PLY and STL into a RawMesh (see io/mesh.h).
//
// What OpenMesh 9 does, checked in its headers and sources and measured here, and why most
// parsing is ours:
//  * Its OBJ, ASCII OFF and ASCII STL readers parse coordinates as `float`, and its PLY reader
//    rounds `double` properties to float (measured: 0.30901699437494745 -> 0.30901700258255005).
//    The exact pipeline takes every input double as an exact rational, so a float-rounded 0.1
//    would be a different point (and city coordinates around 1e6 would move by up to 6 cm).
//  * Faces in file order: ImporterT::add_face adds a face it cannot add to the connectivity
//    (non-manifold, wrongly oriented) on duplicated vertices, so order is kept; but it silently
//    drops a face with an invalid index or a repeated vertex, the OBJ reader removes repeated
//    face vertices, and the STL reader drops triangles with two equal corners. Any drop shifts
//    every later face id.
// So OBJ, ASCII OFF, PLY (ASCII and binary) and STL (ASCII and binary) are parsed here: exact
// doubles, every face in file order as written (repeated vertices and degenerate triangles
// included: add_mesh removes repeats and drops zero-area faces with a Diagnostic, keeping face
// ids), line numbers for messages. Binary OFF is parsed here too (OpenMesh's reader threw
// std::bad_alloc on a malformed file).
// Closedness is OpenMesh's: the faces are added to a PolyMesh in order; the mesh is closed iff
// every face is accepted (none would need duplicated vertices: manifold and consistently
// oriented) and no halfedge is on the boundary. STL corners are merged by exact coordinate
// equality first (a triangle soup has no shared vertices otherwise).
#include "sciagraph/io/mesh.h"

// OpenMesh's property containers default-construct VectorT (uninitialised by design); GCC 12
// warns inside OpenMesh's templates. Not ours to fix.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <system_error>

namespace sciagraph::io {

namespace {

namespace fs = std::filesystem;

struct DoubleTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// OpenMesh reports through omerr()/omlog(); keep them quiet while we read (we throw our own
// errors), and restore the previous state afterwards.
class QuietOpenMesh {
 public:
  QuietOpenMesh()
      : err_(::omerr().is_enabled()), log_(::omlog().is_enabled()),
        out_(::omout().is_enabled()) {
    ::omerr().disable();
    ::omlog().disable();
    ::omout().disable();
  }
  ~QuietOpenMesh() {
    if (err_) ::omerr().enable();
    if (log_) ::omlog().enable();
    if (out_) ::omout().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool err_, log_, out_;
};

std::string line_el(int line) { return "line " + std::to_string(line); }

std::string fmt_index(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string_view strip_comment(std::string_view s) {
  auto h = s.find('#');
  return h == std::string_view::npos ? s : s.substr(0, h);
}

// A decimal number, locale-independent, correctly rounded (std::from_chars). The whole token
// must be consumed. NaN, infinities and overflow are errors.
double parse_coord(std::string_view tok, const std::string& file, const std::string& el,
                   const char* what) {
  std::string_view t = tok;
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  double v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars reports overflow and underflow alike; underflow is a finite (tiny) value.
    const std::string s(t);
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    if (!std::isfinite(v))
      throw InputError(file, el, std::string("non-finite ") + what + " '" + std::string(tok) +
                                     "' (outside the double range)");
    return v;
  }
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty())
    throw InputError(file, el, std::string("malformed number '") + std::string(tok) + "' (" + what + ")");
  if (!std::isfinite(v))
    throw InputError(file, el, std::string("non-finite ") + what + " '" + std::string(tok) + "'");
  return v;
}

bool parse_int(std::string_view tok, long long& v) {
  std::string_view t = tok;
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "file not found");
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  std::string s = ss.str();
  if (s.empty()) throw InputError(path, "", "empty file");
  return s;
}

// Lines of a text, with 1-based numbers. A trailing '\r' is removed.
struct Line {
  int number;
  std::string_view text;
};
std::vector<Line> lines_of(const std::string& s) {
  std::vector<Line> out;
  std::size_t i = 0;
  int n = 0;
  while (i < s.size()) {
    std::size_t j = s.find('\n', i);
    if (j == std::string::npos) j = s.size();
    std::string_view l(s.data() + i, j - i);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    out.push_back({++n, l});
    i = j + 1;
  }
  return out;
}

// ---------------------------------------------------------------------------------------- OBJ

void read_obj(const std::string& path, const std::string& text, RawMesh& m) {
  struct Pending {
    int line;
    long long index;  // 0-based, resolved (relative indices already made absolute)
  };
  std::vector<std::vector<Pending>> faces;
  for (const Line& ln : lines_of(text)) {
    std::string_view body = ln.text;
    auto toks = split_ws(body);
    if (toks.empty() || toks[0][0] == '#') continue;
    const std::string_view kw = toks[0];
    const std::string el = line_el(ln.number);
    if (kw == "v") {
      toks = split_ws(strip_comment(body));
      if (toks.size() < 4)
        throw InputError(path, el, "vertex has " + std::to_string(toks.size() - 1) +
                                       " coordinates (3 needed)");
      Vec3d p{};
      for (int k = 0; k < 3; ++k) p[k] = parse_coord(toks[1 + k], path, el, "coordinate");
      // Optional w (homogeneous) or colour r g b [a]: must be numbers; w must be 1.
      for (std::size_t k = 4; k < toks.size(); ++k) {
        double x = parse_coord(toks[k], path, el, "vertex attribute");
        if (toks.size() == 5 && x != 1.0)
          throw InputError(path, el, "homogeneous vertex weight w = " + std::string(toks[k]) +
                                         " (only w = 1 is supported)");
      }
      m.vertices.push_back(p);
    } else if (kw == "f" || kw == "fo") {
      toks = split_ws(strip_comment(body));
      std::vector<Pending> f;
      for (std::size_t k = 1; k < toks.size(); ++k) {
        std::string_view t = toks[k];
        auto slash = t.find('/');
        std::string_view vi = slash == std::string_view::npos ? t : t.substr(0, slash);
        long long v = 0;
        if (!parse_int(vi, v))
          throw InputError(path, el, "malformed vertex index '" + std::string(t) + "'");
        if (v == 0) throw InputError(path, el, "vertex index 0 (OBJ indices start at 1)");
        long long resolved;
        if (v < 0) {
          resolved = static_cast<long long>(m.vertices.size()) + v;
          if (resolved < 0)
            throw InputError(path, el, "relative vertex index " + std::to_string(v) +
                                           " out of range (" + std::to_string(m.vertices.size()) +
                                           " vertices defined so far)");
        } else {
          resolved = v - 1;  // checked against the final vertex count below
        }
        f.push_back({ln.number, resolved});
      }
      if (f.size() < 3)
        throw InputError(path, el, "face has " + std::to_string(f.size()) +
                                       " vertices (at least 3 needed)");
      faces.push_back(std::move(f));
      m.face_lines.push_back(ln.number);
    }
    // Everything else (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, ...) carries nothing we use.
  }
  const long long nv = static_cast<long long>(m.vertices.size());
  m.faces.reserve(faces.size());
  for (const auto& f : faces) {
    std::vector<int> idx;
    idx.reserve(f.size());
    for (const Pending& p : f) {
      if (p.index >= nv || p.index > INT32_MAX)
        throw InputError(path, line_el(p.line), "vertex index " + std::to_string(p.index + 1) +
                                                    " out of range (" + std::to_string(nv) +
                                                    " vertices)");
      idx.push_back(static_cast<int>(p.index));
    }
    m.faces.push_back(std::move(idx));
  }
}

// ---------------------------------------------------------------------------------------- PLY
//
// Parsed here: OpenMesh 9's PLY reader rounds `double` properties to float (measured: 0.30901699437494745
// came back as 0.30901700258255005). ASCII, binary_little_endian and binary_big_endian; the
// "vertex" element's x, y, z (any scalar type) and the "face" element's vertex_indices (or
// vertex_index) list; every other element and property is skipped by its declared size.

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

void read_ply(const std::string& path, const std::string& text, RawMesh& m) {
  // Header.
  std::vector<Line> lines = lines_of(text);
  if (lines.empty() || split_ws(lines[0].text).size() != 1 || split_ws(lines[0].text)[0] != "ply")
    throw InputError(path, "line 1", "bad PLY header (the first line must be 'ply')");
  enum class Format { Ascii, Le, Be } format = Format::Ascii;
  bool have_format = false;
  std::vector<PlyElement> elements;
  std::size_t body = std::string::npos;  // byte offset of the body
  int body_line = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Line& ln = lines[i];
    const std::string el = line_el(ln.number);
    auto t = split_ws(ln.text);
    if (t.empty()) continue;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      body = static_cast<std::size_t>(ln.text.data() - text.data()) + ln.text.size();
      if (body < text.size() && text[body] == '\r') ++body;
      if (body < text.size() && text[body] == '\n') ++body;
      body_line = ln.number + 1;
      break;
    }
    if (t[0] == "format") {
      if (t.size() != 3) throw InputError(path, el, "bad PLY format line");
      if (t[1] == "ascii") format = Format::Ascii;
      else if (t[1] == "binary_little_endian") format = Format::Le;
      else if (t[1] == "binary_big_endian") format = Format::Be;
      else throw InputError(path, el, "unknown PLY format '" + std::string(t[1]) + "'");
      have_format = true;
    } else if (t[0] == "element") {
      long long n = 0;
      if (t.size() != 3 || !parse_int(t[2], n) || n < 0)
        throw InputError(path, el, "bad PLY element line (expected: element NAME COUNT)");
      elements.push_back({std::string(t[1]), n, ln.number, {}});
    } else if (t[0] == "property") {
      if (elements.empty()) throw InputError(path, el, "PLY property before any element");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        if (!ply_type(t[2], p.count_type) || !ply_type(t[3], p.type) || ply_is_float(p.count_type))
          throw InputError(path, el, "bad PLY list property types");
        p.name = std::string(t[4]);
      } else if (t.size() == 3) {
        if (!ply_type(t[1], p.type))
          throw InputError(path, el, "unknown PLY property type '" + std::string(t[1]) + "'");
        p.name = std::string(t[2]);
      } else {
        throw InputError(path, el, "bad PLY property line");
      }
      elements.back().props.push_back(p);
    } else {
      throw InputError(path, el, "unknown PLY header keyword '" + std::string(t[0]) + "'");
    }
  }
  if (body == std::string::npos) throw InputError(path, "", "truncated PLY header (no end_header)");
  if (!have_format) throw InputError(path, "", "PLY header without a format line");

  const PlyElement* vertex_el = nullptr;
  const PlyElement* face_el = nullptr;
  int xyz[3] = {-1, -1, -1}, face_list = -1;
  for (const auto& e : elements) {
    if (e.name == "vertex") {
      vertex_el = &e;
      for (std::size_t k = 0; k < e.props.size(); ++k)
        for (int c = 0; c < 3; ++c)
          if (!e.props[k].list && e.props[k].name == std::string(1, "xyz"[c])) xyz[c] = static_cast<int>(k);
    } else if (e.name == "face") {
      face_el = &e;
      for (std::size_t k = 0; k < e.props.size(); ++k)
        if (e.props[k].list && (e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index"))
          face_list = static_cast<int>(k);
    }
  }
  if (!vertex_el) throw InputError(path, "header", "PLY without a 'vertex' element");
  for (int c = 0; c < 3; ++c)
    if (xyz[c] < 0)
      throw InputError(path, line_el(vertex_el->line),
                       std::string("PLY vertex element without property '") + "xyz"[c] + "'");
  if (!face_el) throw InputError(path, "", "no faces");
  if (face_list < 0)
    throw InputError(path, line_el(face_el->line), "PLY face element without a 'vertex_indices' list");
  if (ply_is_float(face_el->props[face_list].type))
    throw InputError(path, line_el(face_el->line), "PLY vertex_indices with a floating-point type");

  const long long nv = vertex_el->count;
  m.vertices.reserve(static_cast<std::size_t>(std::min<long long>(nv, 1 << 24)));
  auto add_face = [&](std::vector<double>& idx, long long f, const std::string& el) {
    if (idx.size() < 3)
      throw InputError(path, el, "face has " + std::to_string(idx.size()) + " vertices (at least 3 needed)");
    std::vector<int> face;
    face.reserve(idx.size());
    for (double v : idx) {
      if (v < 0 || v >= double(nv))
        throw InputError(path, el, "vertex index " + fmt_index(v) + " out of range (" +
                                       std::to_string(nv) + " vertices)");
      face.push_back(static_cast<int>(v));
    }
    m.faces.push_back(std::move(face));
  };

  if (format == Format::Ascii) {
    // One element instance per non-empty line, in header order.
    std::size_t li = 0;
    while (li < lines.size() && lines[li].number < body_line) ++li;
    for (const auto& e : elements) {
      for (long long i = 0; i < e.count; ++i) {
        while (li < lines.size() && split_ws(lines[li].text).empty()) ++li;
        if (li >= lines.size())
          throw InputError(path, line_el(e.line), "truncated file: the header declares " +
                                                      std::to_string(e.count) + " " + e.name +
                                                      " elements, found " + std::to_string(i));
        const Line& ln = lines[li++];
        auto t = split_ws(ln.text);
        const std::string el = e.name + " " + std::to_string(i) + " (line " + std::to_string(ln.number) + ")";
        std::size_t k = 0;
        Vec3d p{};
        std::vector<double> idx;
        for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
          const PlyProperty& pr = e.props[pi];
          auto next = [&](const char* what) {
            if (k >= t.size())
              throw InputError(path, el, "too few values for the properties of the header");
            return parse_coord(t[k++], path, el, what);
          };
          if (!pr.list) {
            double v = next(&e == vertex_el ? "coordinate" : "property value");
            if (&e == vertex_el)
              for (int c = 0; c < 3; ++c)
                if (xyz[c] == static_cast<int>(pi)) p[c] = v;
          } else {
            double n = next("list count");
            if (n < 0 || n != std::floor(n)) throw InputError(path, el, "bad list count");
            for (long long j = 0; j < static_cast<long long>(n); ++j) {
              double v = next("list value");
              if (&e == face_el && face_list == static_cast<int>(pi)) {
                if (v != std::floor(v)) throw InputError(path, el, "non-integer vertex index");
                idx.push_back(v);
              }
            }
          }
        }
        if (&e == vertex_el) m.vertices.push_back(p);
        if (&e == face_el) {
          add_face(idx, i, el);
          m.face_lines.push_back(ln.number);
        }
      }
    }
  } else {
    PlyBinary in(text, body, format == Format::Be);
    for (const auto& e : elements) {
      for (long long i = 0; i < e.count; ++i) {
        const std::string el = e.name + " " + std::to_string(i);
        auto fail_truncated = [&] {
          throw InputError(path, el, "truncated file: the header declares " + std::to_string(e.count) +
                                         " " + e.name + " elements, the data ends in element " +
                                         std::to_string(i));
        };
        Vec3d p{};
        std::vector<double> idx;
        for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
          const PlyProperty& pr = e.props[pi];
          double v = 0;
          if (!pr.list) {
            if (!in.read(pr.type, v)) fail_truncated();
            if (&e == vertex_el)
              for (int c = 0; c < 3; ++c)
                if (xyz[c] == static_cast<int>(pi)) {
                  if (!std::isfinite(v)) throw InputError(path, el, "non-finite coordinate");
                  p[c] = v;
                }
          } else {
            double n = 0;
            if (!in.read(pr.count_type, n)) fail_truncated();
            if (n < 0) throw InputError(path, el, "negative list count");
            for (long long j = 0; j < static_cast<long long>(n); ++j) {
              if (!in.read(pr.type, v)) fail_truncated();
              if (&e == face_el && face_list == static_cast<int>(pi)) idx.push_back(v);
            }
          }
        }
        if (&e == vertex_el) m.vertices.push_back(p);
        if (&e == face_el) add_face(idx, i, el);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------- OFF

bool off_keyword(std::string_view t, bool& unsupported) {
  // [ST][C][N][4][n]OFF
  unsupported = false;
  if (t.size() < 3 || t.substr(t.size() - 3) != "OFF") return false;
  std::string_view pre = t.substr(0, t.size() - 3);
  std::size_t i = 0;
  if (pre.compare(i, 2, "ST") == 0) i += 2;
  if (i < pre.size() && pre[i] == 'C') ++i;
  if (i < pre.size() && pre[i] == 'N') ++i;
  if (i < pre.size() && pre[i] == '4') { unsupported = true; ++i; }
  if (i < pre.size() && pre[i] == 'n') { unsupported = true; ++i; }
  return i == pre.size();
}

// Binary OFF (Geomview): after the "OFF BINARY" line, big-endian int32 counts (vertices, faces,
// edges), float32 x y z per vertex, then per face int32 n, n int32 indices, int32 colour count
// and that many float32. OpenMesh's reader was not used: on a malformed file it threw
// std::bad_alloc (it reserves whatever the counts say).
void read_off_binary(const std::string& path, const std::string& text, std::size_t pos, RawMesh& m) {
  auto u32 = [&](const std::string& el, const std::string& what) {
    if (pos + 4 > text.size()) throw InputError(path, el, "truncated file: missing " + what);
    const auto* b = reinterpret_cast<const unsigned char*>(text.data() + pos);
    pos += 4;
    return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]);
  };
  auto i32 = [&](const std::string& el, const std::string& what) {
    return static_cast<std::int32_t>(u32(el, what));
  };
  const std::int32_t nv = i32("header", "vertex count"), nf = i32("header", "face count");
  i32("header", "edge count");
  if (nv < 0 || nf < 0) throw InputError(path, "header", "negative vertex or face count");
  if (static_cast<std::uint64_t>(nv) * 12 > text.size() - std::min(pos, text.size()))
    throw InputError(path, "header", "truncated file: the header declares " + std::to_string(nv) +
                                         " vertices, the file is too short for them");
  m.vertices.reserve(static_cast<std::size_t>(nv));
  for (std::int32_t i = 0; i < nv; ++i) {
    const std::string el = "vertex " + std::to_string(i);
    Vec3d p{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t u = u32(el, "coordinates");
      float f;
      std::memcpy(&f, &u, 4);
      if (!std::isfinite(f)) throw InputError(path, el, "non-finite coordinate");
      p[k] = f;
    }
    m.vertices.push_back(p);
  }
  for (std::int32_t i = 0; i < nf; ++i) {
    const std::string el = "face " + std::to_string(i);
    const std::int32_t n = i32(el, "vertex count");
    if (n < 3) throw InputError(path, el, "face has " + std::to_string(n) + " vertices (at least 3 needed)");
    if (static_cast<std::uint64_t>(n) * 4 > text.size() - std::min(pos, text.size()))
      throw InputError(path, el, "truncated file: face declares " + std::to_string(n) + " vertices");
    std::vector<int> f;
    f.reserve(static_cast<std::size_t>(n));
    for (std::int32_t k = 0; k < n; ++k) {
      const std::int32_t v = i32(el, "vertex indices");
      if (v < 0 || v >= nv)
        throw InputError(path, el, "vertex index " + std::to_string(v) + " out of range (" +
                                       std::to_string(nv) + " vertices)");
      f.push_back(v);
    }
    const std::int32_t nc = i32(el, "colour count");
    if (nc < 0 || nc > 4) throw InputError(path, el, "bad colour count " + std::to_string(nc));
    for (std::int32_t k = 0; k < nc; ++k) u32(el, "colour");
    m.faces.push_back(std::move(f));
  }
}

void read_off(const std::string& path, const std::string& text, RawMesh& m) {
  // Records: non-empty lines after comment removal.
  std::vector<Line> recs;
  for (const Line& ln : lines_of(text)) {
    std::string_view b = strip_comment(ln.text);
    if (!split_ws(b).empty()) recs.push_back({ln.number, b});
  }
  if (recs.empty()) throw InputError(path, "", "no OFF header (file has only comments or blanks)");
  std::size_t r = 0;
  auto head = split_ws(recs[0].text);
  bool unsupported = false;
  if (!off_keyword(head[0], unsupported))
    throw InputError(path, line_el(recs[0].number),
                     "bad OFF header '" + std::string(head[0]) +
                         "' (expected OFF, COFF, NOFF, CNOFF or STOFF)");
  if (unsupported)
    throw InputError(path, line_el(recs[0].number),
                     "unsupported OFF variant '" + std::string(head[0]) + "' (only 3D OFF)");
  std::size_t h = 1;
  if (head.size() > 1 && head[1] == "BINARY") {
    const std::size_t nl = text.find('\n', static_cast<std::size_t>(recs[0].text.data() - text.data()));
    if (nl == std::string::npos) throw InputError(path, line_el(recs[0].number), "truncated file: no binary data");
    return read_off_binary(path, text, nl + 1, m);
  }
  // The counts may follow the keyword on the same line, or be on the next record.
  std::vector<std::string_view> counts(head.begin() + h, head.end());
  int count_line = recs[0].number;
  ++r;
  if (counts.empty()) {
    if (r >= recs.size())
      throw InputError(path, line_el(recs[0].number), "truncated file: no vertex/face counts");
    counts = split_ws(recs[r].text);
    count_line = recs[r].number;
    ++r;
  }
  if (counts.size() < 2)
    throw InputError(path, line_el(count_line), "bad OFF counts (expected: vertices faces edges)");
  long long nv = 0, nf = 0, ne = 0;
  if (!parse_int(counts[0], nv) || nv < 0)
    throw InputError(path, line_el(count_line), "malformed vertex count '" + std::string(counts[0]) + "'");
  if (!parse_int(counts[1], nf) || nf < 0)
    throw InputError(path, line_el(count_line), "malformed face count '" + std::string(counts[1]) + "'");
  if (counts.size() > 2 && !parse_int(counts[2], ne))
    throw InputError(path, line_el(count_line), "malformed edge count '" + std::string(counts[2]) + "'");
  if (nv > INT32_MAX || nf > INT32_MAX)
    throw InputError(path, line_el(count_line), "counts too large");

  m.vertices.reserve(static_cast<std::size_t>(std::min<long long>(nv, 1 << 24)));
  for (long long i = 0; i < nv; ++i, ++r) {
    if (r >= recs.size())
      throw InputError(path, line_el(count_line),
                       "truncated file: the header declares " + std::to_string(nv) +
                           " vertices, found " + std::to_string(i));
    auto t = split_ws(recs[r].text);
    const std::string el = line_el(recs[r].number);
    if (t.size() < 3)
      throw InputError(path, el, "vertex " + std::to_string(i) + " has " + std::to_string(t.size()) +
                                     " coordinates (3 needed)");
    Vec3d p{};
    for (int k = 0; k < 3; ++k) p[k] = parse_coord(t[k], path, el, "coordinate");
    for (std::size_t k = 3; k < t.size(); ++k) parse_coord(t[k], path, el, "vertex attribute");
    m.vertices.push_back(p);
  }
  for (long long i = 0; i < nf; ++i, ++r) {
    if (r >= recs.size())
      throw InputError(path, line_el(count_line),
                       "truncated file: the header declares " + std::to_string(nf) +
                           " faces, found " + std::to_string(i));
    auto t = split_ws(recs[r].text);
    const std::string el = line_el(recs[r].number);
    long long n = 0;
    if (!parse_int(t[0], n))
      throw InputError(path, el, "malformed vertex count '" + std::string(t[0]) + "' of face " +
                                     std::to_string(i));
    if (n < 3)
      throw InputError(path, el, "face has " + std::to_string(n) + " vertices (at least 3 needed)");
    if (static_cast<long long>(t.size()) - 1 < n)
      throw InputError(path, el, "face declares " + std::to_string(n) + " vertices but lists " +
                                     std::to_string(t.size() - 1));
    std::vector<int> f;
    f.reserve(static_cast<std::size_t>(n));
    for (long long k = 1; k <= n; ++k) {
      long long v = 0;
      if (!parse_int(t[k], v))
        throw InputError(path, el, "malformed vertex index '" + std::string(t[k]) + "'");
      if (v < 0 || v >= nv)
        throw InputError(path, el, "vertex index " + std::to_string(v) + " out of range (" +
                                       std::to_string(nv) + " vertices)");
      f.push_back(static_cast<int>(v));
    }
    // Anything after the indices is a colour: numbers.
    for (std::size_t k = static_cast<std::size_t>(n) + 1; k < t.size(); ++k)
      parse_coord(t[k], path, el, "face colour");
    m.faces.push_back(std::move(f));
    m.face_lines.push_back(recs[r].number);
  }
}

// ---------------------------------------------------------------------------------------- STL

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

float le_float(const unsigned char* b) {
  std::uint32_t u = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                    std::uint32_t(b[3]) << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

void read_stl_binary(const std::string& path, const std::string& text, RawMesh& m) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::uint32_t n = std::uint32_t(b[80]) | std::uint32_t(b[81]) << 8 |
                          std::uint32_t(b[82]) << 16 | std::uint32_t(b[83]) << 24;
  VertexMerger merge(m);
  for (std::uint32_t t = 0; t < n; ++t) {
    const unsigned char* rec = b + 84 + 50 * std::size_t(t) + 12;  // skip the normal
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
        throw InputError(path, el, "vertex has " + std::to_string(t.size() - 1) +
                                       " coordinates (3 needed)");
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

void read_stl(const std::string& path, const std::string& text, RawMesh& m) {
  const std::size_t size = text.size();
  if (size >= 84) {
    const auto* b = reinterpret_cast<const unsigned char*>(text.data());
    const std::uint64_t n = std::uint32_t(b[80]) | std::uint32_t(b[81]) << 8 |
                            std::uint32_t(b[82]) << 16 | std::uint32_t(b[83]) << 24;
    if (84 + 50 * n == size) return read_stl_binary(path, text, m);
  }
  std::size_t i = 0;
  while (i < size && is_space(text[i])) ++i;
  if (lower(text.substr(i, 5)) == "solid") return read_stl_ascii(path, text, m);
  if (size >= 84) {
    const auto* b = reinterpret_cast<const unsigned char*>(text.data());
    const std::uint64_t n = std::uint32_t(b[80]) | std::uint32_t(b[81]) << 8 |
                            std::uint32_t(b[82]) << 16 | std::uint32_t(b[83]) << 24;
    throw InputError(path, "header", "truncated or malformed binary STL: the header declares " +
                                         std::to_string(n) + " triangles (" +
                                         std::to_string(84 + 50 * n) + " bytes), the file has " +
                                         std::to_string(size) + " bytes");
  }
  throw InputError(path, "", "not an STL file (no 'solid' keyword, too short for binary STL)");
}

// ------------------------------------------------------------------------------- closedness

// Add the faces to an OpenMesh PolyMesh in order. Closed iff OpenMesh accepts every face (so
// none would be added on duplicated vertices: manifold and consistently oriented) and no halfedge
// is on the boundary. A face with a repeated vertex (after removing consecutive repeats, which
// add_mesh removes too) cannot be added: not closed.
bool closed_topology(const RawMesh& raw) {
  if (raw.faces.empty()) return false;
  OMesh mesh;
  std::vector<OpenMesh::VertexHandle> vh(raw.vertices.size());
  for (std::size_t i = 0; i < raw.vertices.size(); ++i)
    vh[i] = mesh.add_vertex(OMesh::Point(raw.vertices[i][0], raw.vertices[i][1], raw.vertices[i][2]));
  std::vector<OpenMesh::VertexHandle> f;
  for (const auto& face : raw.faces) {
    f.clear();
    for (int v : face)
      if (f.empty() || vh[v] != f.back()) f.push_back(vh[v]);
    while (f.size() > 1 && f.front() == f.back()) f.pop_back();
    if (f.size() < 3) return false;
    std::vector<OpenMesh::VertexHandle> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
    if (!mesh.add_face(f).is_valid()) return false;
  }
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) return false;
  return true;
}

}  // namespace

namespace detail {
// Also used by scene_json.cpp to verify an inline mesh declared "closed": true.
bool is_closed(const RawMesh& raw) {
  QuietOpenMesh quiet;
  return closed_topology(raw);
}
}  // namespace detail

RawMesh read_mesh(const std::string& path) {
  const fs::path p(path);
  const std::string ext = lower(p.extension().string());
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    throw InputError(path, "", "unknown mesh extension '" + p.extension().string() +
                                   "' (expected .obj, .off, .ply or .stl)");
  std::string text = read_file(path);
  if ((ext == ".obj" || ext == ".off") && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    text.replace(0, 3, "   ");  // UTF-8 byte order mark: keep columns, drop the bytes
  RawMesh m;
  m.name = p.stem().string();
  m.source = path;
  if (ext == ".obj") read_obj(path, text, m);
  else if (ext == ".off") read_off(path, text, m);
  else if (ext == ".ply") read_ply(path, text, m);
  else read_stl(path, text, m);
  if (m.faces.empty()) throw InputError(path, "", "no faces");
  m.closed = detail::is_closed(m);
  return m;
}

}  // namespace sciagraph::io
