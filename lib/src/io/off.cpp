// io/off.cpp — Geomview OFF (ASCII and binary) into a RawMesh (see io/mesh_readers.h; format in
// docs/formats.md).
//
// Parsed here, not through OpenMesh 9 (checked in its sources and measured): its ASCII OFF reader
// parses coordinates as `float`, and its binary OFF reader threw std::bad_alloc on a malformed
// file (it reserves whatever the counts say). Here: the headers OFF, COFF, NOFF, CNOFF and STOFF,
// the counts on the header line or the next record, one vertex or face per record (extra values
// are colours, normals or texture coordinates: numbers, ignored); `OFF BINARY`.
#include "io/mesh_readers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sciagraph::io::meshr {

namespace {

// [ST][C][N][4][n]OFF: true when `t` is an OFF keyword; `unsupported` for 4OFF / nOFF.
bool off_keyword(std::string_view t, bool& unsupported) {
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

// Binary OFF (Geomview): after the "OFF BINARY" line (body at byte `pos`), big-endian int32
// counts (vertices, faces, edges), float32 x y z per vertex, then per face int32 n, n int32
// indices, int32 colour count and that many float32.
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

// The ASCII body's position: `next` is the record after the counts.
struct OffCounts {
  long long vertices = 0, faces = 0;
  int line = 0;          // the line of the counts, for truncation messages
  std::size_t next = 0;  // index of the first vertex record
};

// The counts after the keyword record recs[0]: on the same line, or on the next record.
OffCounts off_counts(const std::string& path, const std::vector<Line>& recs,
                     const std::vector<std::string_view>& head) {
  std::vector<std::string_view> counts(head.begin() + 1, head.end());
  OffCounts c;
  c.line = recs[0].number;
  c.next = 1;
  if (counts.empty()) {
    if (c.next >= recs.size())
      throw InputError(path, line_el(recs[0].number), "truncated file: no vertex/face counts");
    counts = split_ws(recs[c.next].text);
    c.line = recs[c.next].number;
    ++c.next;
  }
  const std::string el = line_el(c.line);
  if (counts.size() < 2) throw InputError(path, el, "bad OFF counts (expected: vertices faces edges)");
  long long ne = 0;
  if (!parse_int(counts[0], c.vertices) || c.vertices < 0)
    throw InputError(path, el, "malformed vertex count '" + std::string(counts[0]) + "'");
  if (!parse_int(counts[1], c.faces) || c.faces < 0)
    throw InputError(path, el, "malformed face count '" + std::string(counts[1]) + "'");
  if (counts.size() > 2 && !parse_int(counts[2], ne))
    throw InputError(path, el, "malformed edge count '" + std::string(counts[2]) + "'");
  if (c.vertices > INT32_MAX || c.faces > INT32_MAX) throw InputError(path, el, "counts too large");
  return c;
}

// The record recs[r], the i-th of the `declared` `what` ("vertices", "faces") the counts announce.
// \throws InputError at the counts' line when the file ends before it.
const Line& off_record(const std::string& path, const std::vector<Line>& recs, std::size_t r, const OffCounts& c,
                       long long declared, long long i, const char* what) {
  if (r >= recs.size())
    throw InputError(path, line_el(c.line), "truncated file: the header declares " + std::to_string(declared) +
                                                " " + what + ", found " + std::to_string(i));
  return recs[r];
}

// The c.vertices vertex records from recs[r]; advances r.
void off_vertices(const std::string& path, const std::vector<Line>& recs, const OffCounts& c,
                  std::size_t& r, RawMesh& m) {
  m.vertices.reserve(static_cast<std::size_t>(std::min<long long>(c.vertices, 1 << 24)));
  for (long long i = 0; i < c.vertices; ++i, ++r) {
    const Line& rec = off_record(path, recs, r, c, c.vertices, i, "vertices");
    auto t = split_ws(rec.text);
    const std::string el = line_el(rec.number);
    if (t.size() < 3)
      throw InputError(path, el, "vertex " + std::to_string(i) + " has " + std::to_string(t.size()) +
                                     " coordinates (3 needed)");
    Vec3d p{};
    for (int k = 0; k < 3; ++k) p[k] = parse_coord(t[k], path, el, "coordinate");
    for (std::size_t k = 3; k < t.size(); ++k) parse_coord(t[k], path, el, "vertex attribute");
    m.vertices.push_back(p);
  }
}

// The c.faces face records from recs[r]: `n i1 … in [colour]`; advances r.
void off_faces(const std::string& path, const std::vector<Line>& recs, const OffCounts& c,
               std::size_t& r, RawMesh& m) {
  for (long long i = 0; i < c.faces; ++i, ++r) {
    const Line& rec = off_record(path, recs, r, c, c.faces, i, "faces");
    auto t = split_ws(rec.text);
    const std::string el = line_el(rec.number);
    long long n = 0;
    if (!parse_int(t[0], n))
      throw InputError(path, el, "malformed vertex count '" + std::string(t[0]) + "' of face " + std::to_string(i));
    if (n < 3) throw InputError(path, el, "face has " + std::to_string(n) + " vertices (at least 3 needed)");
    if (static_cast<long long>(t.size()) - 1 < n)
      throw InputError(path, el, "face declares " + std::to_string(n) + " vertices but lists " +
                                     std::to_string(t.size() - 1));
    std::vector<int> f;
    f.reserve(static_cast<std::size_t>(n));
    for (long long k = 1; k <= n; ++k) {
      long long v = 0;
      if (!parse_int(t[k], v)) throw InputError(path, el, "malformed vertex index '" + std::string(t[k]) + "'");
      if (v < 0 || v >= c.vertices)
        throw InputError(path, el, "vertex index " + std::to_string(v) + " out of range (" +
                                       std::to_string(c.vertices) + " vertices)");
      f.push_back(static_cast<int>(v));
    }
    // Anything after the indices is a colour: numbers.
    for (std::size_t k = static_cast<std::size_t>(n) + 1; k < t.size(); ++k)
      parse_coord(t[k], path, el, "face colour");
    m.faces.push_back(std::move(f));
    m.face_lines.push_back(rec.number);
  }
}

}  // namespace

void read_off(const std::string& path, const std::string& text, RawMesh& m) {
  // Records: non-empty lines after comment removal.
  std::vector<Line> recs;
  for (const Line& ln : lines_of(text)) {
    std::string_view b = strip_comment(ln.text);
    if (!split_ws(b).empty()) recs.push_back({ln.number, b});
  }
  if (recs.empty()) throw InputError(path, "", "no OFF header (file has only comments or blanks)");
  const auto head = split_ws(recs[0].text);
  const std::string el = line_el(recs[0].number);
  bool unsupported = false;
  if (!off_keyword(head[0], unsupported))
    throw InputError(path, el, "bad OFF header '" + std::string(head[0]) + "' (expected OFF, COFF, NOFF, CNOFF or STOFF)");
  if (unsupported) throw InputError(path, el, "unsupported OFF variant '" + std::string(head[0]) + "' (only 3D OFF)");
  if (head.size() > 1 && head[1] == "BINARY") {
    const std::size_t nl = text.find('\n', static_cast<std::size_t>(recs[0].text.data() - text.data()));
    if (nl == std::string::npos) throw InputError(path, el, "truncated file: no binary data");
    return read_off_binary(path, text, nl + 1, m);
  }
  const OffCounts c = off_counts(path, recs, head);
  std::size_t r = c.next;
  off_vertices(path, recs, c, r, m);
  off_faces(path, recs, c, r, m);
}

}  // namespace sciagraph::io::meshr
