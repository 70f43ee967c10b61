// io/mesh_readers.h — private to io/ (not installed): the per-format readers behind read_mesh
// (io/mesh.h) and the text helpers they share.
//
// Each reader parses the whole file `text` (for OBJ and OFF a UTF-8 byte order mark already
// blanked) into `m`: the vertices as the file's doubles, every face in file order as written, and
// for text formats the source line of each face (`m.face_lines`). The first bad record throws
// InputError(path, element, reason), the element a line ("line 12"), a record ("vertex 3 (line
// 14)", "facet 2 vertex 1") or "header". A reader does not check that the mesh has faces
// (read_mesh does) and does not decide closedness (add_mesh does, core/scene.h). Doubles only:
// nothing here is exact.
#pragma once

#include "sciagraph/io/mesh.h"

#include <string>
#include <string_view>
#include <vector>

namespace sciagraph::io::meshr {

/// Per-format readers, one file each (obj.cpp, off.cpp, ply.cpp, stl.cpp).
void read_obj(const std::string& path, const std::string& text, RawMesh& m);
void read_off(const std::string& path, const std::string& text, RawMesh& m);
void read_ply(const std::string& path, const std::string& text, RawMesh& m);
void read_stl(const std::string& path, const std::string& text, RawMesh& m);

/// A Wavefront material library (mtl.cpp): its materials in file order, Material::name = the
/// newmtl name, texture files resolved against the .mtl file's directory (checked to exist,
/// stored absolute). The mapping onto the lecture's coefficients is in mtl.cpp and
/// docs/formats.md. \throws InputError(path, "line N", …) on a malformed statement, a colour
/// value outside [0, 1], a material defined twice, a missing texture file; read_mtl also
/// (path, "", …) when the file cannot be read.
std::vector<Material> read_mtl(const std::string& path);
std::vector<Material> parse_mtl(const std::string& path, const std::string& text);

// ------------------------------------------------------------------ shared text helpers (mesh.cpp)

/// "line N", the element of a message.
std::string line_el(int line);
/// ASCII lower case.
std::string lower(std::string s);
/// Space, tab, CR, LF, FF or VT.
bool is_space(char c);
/// The whitespace-separated tokens of `s` (views into it).
std::vector<std::string_view> split_ws(std::string_view s);
/// `s` up to its first '#'.
std::string_view strip_comment(std::string_view s);

/// A decimal number, locale-independent, correctly rounded (std::from_chars), an optional '+'
/// in front; the whole token must be consumed. \throws InputError(file, el, …) on a malformed
/// token ("malformed number 'x' (what)") or a NaN, an infinity or an overflow ("non-finite what
/// 'x'"); an underflow is the finite tiny value.
double parse_coord(std::string_view tok, const std::string& file, const std::string& el, const char* what);
/// A decimal integer (optional '+'), the whole token; false when it is not one.
bool parse_int(std::string_view tok, long long& v);

/// A line of a text, numbered from 1, without its '\n' and a trailing '\r'.
struct Line {
  int number;
  std::string_view text;
};
/// The lines of `s` (views into it).
std::vector<Line> lines_of(const std::string& s);

}  // namespace sciagraph::io::meshr
