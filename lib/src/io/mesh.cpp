// io/mesh.cpp — OBJ, OFF, PLY and STL into a RawMesh (see io/mesh.h).
//
// What OpenMesh 9 does, checked in its headers and sources, and why the reader is split:
//  * Its OBJ, OFF (ASCII) and ASCII STL readers parse coordinates as `float`. The exact pipeline
//    takes every input double as an exact rational, so a float-rounded 0.1 would be a different
//    point (and city coordinates around 1e6 would move by up to 6 cm). OBJ and ASCII OFF are
//    therefore parsed here, completely: the "pre-scan" that gives line numbers is the parser.
//  * Faces in file order: ImporterT::add_face adds a face it cannot add to the connectivity
//    (non-manifold, wrongly oriented) on duplicated vertices, so order is kept; but it silently
//    drops a face with an invalid index or with a repeated vertex, the OBJ reader removes repeated
//    face vertices, and the STL reader drops triangles with two equal corners. Any drop shifts
//    every later face id. So:
//      - PLY and binary OFF go through OpenMesh's readers with a recording importer that keeps
//        every vertex (as a double; a float input converts exactly) and every face exactly as the
//        reader hands it over, before ImporterT can drop it; counts are checked against the header;
//      - STL (ASCII and binary) is read here: ASCII coordinates as doubles, binary as the float32
//        the format stores; corners are merged by exact coordinate equality (the triangle soup
//        needs that for closedness) and no triangle is dropped (add_mesh drops zero-area faces
//        with a Diagnostic, keeping the face ids).
//  * Closedness is OpenMesh's: the RawMesh's faces are added to a PolyMesh in order; the mesh is
//    closed iff every face was accepted (no face would need duplicated vertices, which also means
//    consistently oriented and manifold) and no halfedge is on the boundary.
#include "sciagraph/io/mesh.h"

// OpenMesh's property containers default-construct VectorT (uninitialised by design); GCC 12
// warns inside OpenMesh's templates. Not ours to fix.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

// MeshIO.hh must come before the mesh kernel header (it registers the readers).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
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

// ------------------------------------------------------------------- OpenMesh (PLY, OFF binary)

// Records vertices and faces exactly as OpenMesh's reader delivers them, before ImporterT can
// drop a face (invalid index, repeated vertex) or append duplicated vertices.
class RecordingImporter : public OpenMesh::IO::ImporterT<OMesh> {
 public:
  using Base = OpenMesh::IO::ImporterT<OMesh>;
  explicit RecordingImporter(OMesh& mesh) : Base(mesh) {}

  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    vertices.push_back({double(p[0]), double(p[1]), double(p[2])});
    return Base::add_vertex(p);
  }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    vertices.push_back({p[0], p[1], p[2]});
    return Base::add_vertex(p);
  }
  OpenMesh::VertexHandle add_vertex() override {
    vertices.push_back({0, 0, 0});
    return Base::add_vertex();
  }
  void set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.is_valid() && static_cast<std::size_t>(vh.idx()) < vertices.size())
      vertices[vh.idx()] = {double(p[0]), double(p[1]), double(p[2])};
    Base::set_point(vh, p);
  }
  OpenMesh::FaceHandle add_face(const VHandles& idx) override {
    std::vector<int> f;
    f.reserve(idx.size());
    for (const auto& h : idx) f.push_back(h.idx());
    faces.push_back(std::move(f));
    return Base::add_face(idx);
  }

  std::vector<Vec3d> vertices;
  std::vector<std::vector<int>> faces;
};

// "element vertex N" / "element face N" from a PLY header (ASCII up to end_header, also in
// binary files). Returns false when the header is not recognisable.
bool ply_header_counts(const std::string& text, long long& nv, long long& nf) {
  nv = nf = -1;
  auto end = text.find("end_header");
  if (text.compare(0, 3, "ply") != 0 || end == std::string::npos) return false;
  std::istringstream in(text.substr(0, end));
  std::string line;
  while (std::getline(in, line)) {
    auto t = split_ws(line);
    if (t.size() == 3 && t[0] == "element") {
      long long n = 0;
      if (!parse_int(t[2], n)) return false;
      if (t[1] == "vertex") nv = n;
      if (t[1] == "face") nf = n;
    }
  }
  return true;
}

void read_openmesh(const std::string& path, const std::string& text, const std::string& ext,
                   RawMesh& m) {
  OMesh mesh;
  RecordingImporter imp(mesh);
  OpenMesh::IO::Options opt;  // no attributes requested: geometry and connectivity only
  bool ok = false;
  try {
    ok = OpenMesh::IO::IOManager().read(path, imp, opt);
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("OpenMesh failed to read the file: ") + e.what());
  }
  if (!ok)
    throw InputError(path, "", "OpenMesh could not read the file (malformed or unsupported " +
                                   ext + ")");
  long long nv = -1, nf = -1;
  if (ext == "ply") {
    if (!ply_header_counts(text, nv, nf)) throw InputError(path, "line 1", "bad PLY header");
    if (nv >= 0 && nv != static_cast<long long>(imp.vertices.size()))
      throw InputError(path, "header", "truncated or malformed PLY: the header declares " +
                                           std::to_string(nv) + " vertices, " +
                                           std::to_string(imp.vertices.size()) + " were read");
    if (nf >= 0 && nf != static_cast<long long>(imp.faces.size()))
      throw InputError(path, "header", "truncated or malformed PLY: the header declares " +
                                           std::to_string(nf) + " faces, " +
                                           std::to_string(imp.faces.size()) + " were read");
  }
  m.vertices = std::move(imp.vertices);
  m.faces = std::move(imp.faces);
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (double c : m.vertices[i])
      if (!std::isfinite(c))
        throw InputError(path, "vertex " + std::to_string(i), "non-finite coordinate");
  const long long n = static_cast<long long>(m.vertices.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& face = m.faces[f];
    if (face.size() < 3)
      throw InputError(path, "face " + std::to_string(f),
                       "face has " + std::to_string(face.size()) + " vertices (at least 3 needed)");
    for (int v : face)
      if (v < 0 || v >= n)
        throw InputError(path, "face " + std::to_string(f),
                         "vertex index " + std::to_string(v) + " out of range (" +
                             std::to_string(n) + " vertices)");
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
    m.face_lines.clear();
    read_openmesh(path, text, "off", m);
    return;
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
bool is_closed(const RawMesh& raw) {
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

RawMesh read_mesh(const std::string& path) {
  const fs::path p(path);
  const std::string ext = lower(p.extension().string());
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    throw InputError(path, "", "unknown mesh extension '" + p.extension().string() +
                                   "' (expected .obj, .off, .ply or .stl)");
  const std::string text = read_file(path);
  QuietOpenMesh quiet;
  RawMesh m;
  m.name = p.stem().string();
  m.source = path;
  if (ext == ".obj") read_obj(path, text, m);
  else if (ext == ".off") read_off(path, text, m);
  else if (ext == ".ply") read_openmesh(path, text, "ply", m);
  else read_stl(path, text, m);
  if (m.faces.empty()) throw InputError(path, "", "no faces");
  m.closed = is_closed(m);
  return m;
}

}  // namespace sciagraph::io
