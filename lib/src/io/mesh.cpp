// io/mesh.cpp — read_mesh (see io/mesh.h): the dispatch by extension to the per-format readers
// (obj.cpp, off.cpp, ply.cpp, stl.cpp; io/mesh_readers.h) and the text helpers they share.
//
// What OpenMesh 9 does, checked in its headers and sources and measured here, and why the parsing
// is ours (each reader's file says what its format's OpenMesh reader does wrong):
//  * Its OBJ, ASCII OFF and ASCII STL readers parse coordinates as `float`, and its PLY reader
//    rounds `double` properties to float (measured: 0.30901699437494745 -> 0.30901700258255005).
//    The exact pipeline takes every input double as an exact rational, so a float-rounded 0.1
//    would be a different point (and city coordinates around 1e6 would move by up to 6 cm).
//  * Faces in file order: ImporterT::add_face adds a face it cannot add to the connectivity
//    (non-manifold, wrongly oriented) on duplicated vertices, so order is kept; but it silently
//    drops a face with an invalid index or a repeated vertex, and the OBJ and STL readers drop or
//    rewrite more. Any drop shifts every later face id.
// So OBJ, OFF (ASCII and binary), PLY (ASCII and binary) and STL (ASCII and binary) are parsed
// here: exact doubles, every face in file order as written (repeated vertices and degenerate
// triangles included: add_mesh removes repeats and drops zero-area faces with a Diagnostic,
// keeping face ids), line numbers for messages.
// Closedness is not decided here: add_mesh decides it for every mesh source (core/scene.cpp,
// analyse_topology, says why and what was measured). STL corners are merged by exact coordinate
// equality (a triangle soup has no shared vertices otherwise), so that its faces share edges.
#include "sciagraph/io/mesh.h"

#include "io/file_text.h"
#include "io/mesh_readers.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace sciagraph::io {

namespace meshr {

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

double parse_coord(std::string_view tok, const std::string& file, const std::string& el, const char* what) {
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

}  // namespace meshr

RawMesh read_mesh(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string ext = meshr::lower(p.extension().string());
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    throw InputError(path, "", "unknown mesh extension '" + p.extension().string() +
                                   "' (expected .obj, .off, .ply or .stl)");
  std::string text = read_file_text(path, "mesh file");
  if (text.empty()) throw InputError(path, "", "empty file");
  if ((ext == ".obj" || ext == ".off") && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    text.replace(0, 3, "   ");  // UTF-8 byte order mark: keep columns, drop the bytes
  RawMesh m;
  m.name = p.stem().string();
  m.source = path;
  if (ext == ".obj") meshr::read_obj(path, text, m);
  else if (ext == ".off") meshr::read_off(path, text, m);
  else if (ext == ".ply") meshr::read_ply(path, text, m);
  else meshr::read_stl(path, text, m);
  if (m.faces.empty()) throw InputError(path, "", "no faces");
  return m;
}

}  // namespace sciagraph::io
