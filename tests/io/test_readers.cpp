// Tests of io/mesh.h and io/scene_json.h: suites mesh_io, scene_json; and bad_input, the
// catalogue data/bad/ through every reader (mesh files, scene files, CityJSON, GeoJSON, study
// files).
#include "sciagraph/io/cityjson.h"
#include "sciagraph/io/geojson.h"
#include "sciagraph/io/mesh.h"
#include "sciagraph/io/scene_json.h"
#include "sciagraph/study/series.h"
#include "sciagraph/study/standards.h"

#include "io/mesh_readers.h"  // read_mtl: .mtl files of data/bad/

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sciagraph;

namespace {

const std::string kData = SCIAGRAPH_DATA_DIR;

// A fresh directory under the system temp dir, removed at the end of the test.
struct TempDir {
  fs::path dir;
  TempDir() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("sciagraph_io_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
};

// The message of the InputError thrown by f, or "" (and a test failure) when none is thrown.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    BOOST_ERROR("expected InputError, got std::exception: " << e.what());
    return e.what();
  }
  BOOST_ERROR("expected InputError, nothing was thrown");
  return "";
}

#define CHECK_CONTAINS(msg, part)                                                          \
  do {                                                                                    \
    const std::string msg_ = (msg), part_ = (part);                                       \
    BOOST_CHECK_MESSAGE(msg_.find(part_) != std::string::npos,                            \
                        "message '" << msg_ << "' does not contain '" << part_ << "'");  \
  } while (0)

std::vector<int> face(std::initializer_list<int> l) { return std::vector<int>(l); }

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_f32(std::string& s, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}

// Binary STL of the unit tetrahedron (outward triangles).
std::string tetra_binary_stl() {
  const float tri[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0},
                           {0, 0, 0, 1, 0, 0, 0, 0, 1},
                           {0, 0, 0, 0, 0, 1, 0, 1, 0},
                           {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::string s(80, ' ');
  put_u32(s, 4);
  for (const auto& t : tri) {
    for (int k = 0; k < 3; ++k) put_f32(s, 0.f);  // normal, ignored
    for (float c : t) put_f32(s, c);
    s.push_back(0);
    s.push_back(0);
  }
  return s;
}

// Closedness as the scene decides it (add_mesh; readers leave RawMesh::closed false).
bool closed_in_scene(const RawMesh& m) {
  Scene s;
  add_mesh(s, m);
  return s.meshes.at(0).closed;
}

const char* kCubeFaces =
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";
const char* kCubeVerts =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";

}  // namespace

// ============================================================================================
BOOST_AUTO_TEST_SUITE(mesh_io)

BOOST_AUTO_TEST_CASE(obj_cube_counts_order_closed) {
  RawMesh m = io::read_mesh(kData + "/meshes/cube.obj");
  BOOST_CHECK(!m.closed);  // the reader does not decide closedness
  BOOST_CHECK_EQUAL(m.name, "cube");
  BOOST_CHECK_EQUAL(m.source, kData + "/meshes/cube.obj");
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 8u);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 6u);
  for (const auto& f : m.faces) BOOST_CHECK_EQUAL(f.size(), 4u);
  // File order, 0-based.
  BOOST_CHECK(m.faces[0] == face({0, 3, 2, 1}));
  BOOST_CHECK(m.faces[1] == face({4, 5, 6, 7}));
  BOOST_CHECK(m.faces[5] == face({1, 2, 6, 5}));
  BOOST_CHECK(m.vertices[6] == (Vec3d{1, 1, 1}));
  BOOST_CHECK(closed_in_scene(m));
  // Source lines of the faces (comments in between).
  BOOST_REQUIRE_EQUAL(m.face_lines.size(), 6u);
  BOOST_CHECK_EQUAL(m.face_lines[0], 11);
  BOOST_CHECK_EQUAL(m.face_lines[5], 21);
}

BOOST_AUTO_TEST_CASE(obj_open_and_inconsistent_cubes_are_not_closed) {
  TempDir t;
  // One face missing: boundary.
  std::string faces = kCubeFaces;
  std::string five = faces.substr(0, faces.rfind("f 2 3 7 6"));
  RawMesh open = io::read_mesh(t.write("open.obj", std::string(kCubeVerts) + five));
  BOOST_CHECK_EQUAL(open.faces.size(), 5u);
  BOOST_CHECK(!closed_in_scene(open));
  // One face flipped: no boundary once duplicated, but inconsistent orientation.
  std::string flipped = std::string(kCubeVerts) + "f 1 2 3 4\n" + faces.substr(faces.find('\n') + 1);
  RawMesh bad = io::read_mesh(t.write("flipped.obj", flipped));
  BOOST_CHECK_EQUAL(bad.faces.size(), 6u);
  BOOST_CHECK(bad.faces[0] == face({0, 1, 2, 3}));  // kept as in the file
  BOOST_CHECK(!closed_in_scene(bad));
}

BOOST_AUTO_TEST_CASE(obj_nonmanifold_faces_keep_file_order) {
  TempDir t;
  // Three triangles on one edge (1-2), which OpenMesh's importer would add on duplicated vertices:
  // the face list and the vertices must still be the file's.
  RawMesh m = io::read_mesh(t.write("fan.obj",
                                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                    "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 3 2 5 4\n"));
  BOOST_REQUIRE_EQUAL(m.faces.size(), 4u);
  BOOST_CHECK(m.faces[2] == face({0, 1, 4}));
  BOOST_CHECK(m.faces[3] == face({2, 1, 4, 3}));
  BOOST_CHECK_EQUAL(m.vertices.size(), 5u);  // no duplicated vertices leak into the RawMesh
  RawMesh fan = m;
  fan.faces.pop_back();  // non-planar, its projection not simple: add_mesh would reject it
  BOOST_CHECK(!closed_in_scene(fan));  // three faces on edge 1-2
}

BOOST_AUTO_TEST_CASE(obj_relative_indices_slashes_and_repeats) {
  TempDir t;
  RawMesh m = io::read_mesh(t.write(
      "rel.obj",
      "o thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nf -3 -2 -1\n"
      "v 0 1 0\nf 1/1/1 3//1 4/1\nf 1 2 2 3 # repeated vertex, kept as in the file\n"));
  BOOST_REQUIRE_EQUAL(m.faces.size(), 3u);
  BOOST_CHECK(m.faces[0] == face({0, 1, 2}));  // -1 is the latest vertex at that point
  BOOST_CHECK(m.faces[1] == face({0, 2, 3}));
  BOOST_CHECK(m.faces[2] == face({0, 1, 1, 2}));
  BOOST_CHECK((m.face_lines == std::vector<int>{7, 9, 10}));
}

BOOST_AUTO_TEST_CASE(obj_coordinates_are_exact_doubles) {
  TempDir t;
  RawMesh m = io::read_mesh(t.write("p.obj",
                                    "v 0.1 1234567.891 -3.3e-7\nv +2 -0 1e-320\nv 0.3 0.2 0.1 1 \n"
                                    "f 1 2 3\n"));
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 3u);
  BOOST_CHECK_EQUAL(m.vertices[0][0], 0.1);  // not float(0.1)
  BOOST_CHECK_EQUAL(m.vertices[0][1], 1234567.891);
  BOOST_CHECK_EQUAL(m.vertices[0][2], -3.3e-7);
  BOOST_CHECK_EQUAL(m.vertices[1][0], 2.0);
  BOOST_CHECK_EQUAL(m.vertices[1][2], 1e-320);  // subnormal, finite: accepted
  BOOST_CHECK_EQUAL(m.vertices[2][2], 0.1);
}

BOOST_AUTO_TEST_CASE(obj_uppercase_extension) {
  TempDir t;
  RawMesh m = io::read_mesh(t.write("CUBE.OBJ", std::string(kCubeVerts) + kCubeFaces));
  BOOST_CHECK_EQUAL(m.faces.size(), 6u);
  BOOST_CHECK_EQUAL(m.name, "CUBE");
  BOOST_CHECK(closed_in_scene(m));
}

BOOST_AUTO_TEST_CASE(obj_with_byte_order_mark_and_crlf) {
  TempDir t;
  RawMesh m = io::read_mesh(t.write("bom.obj", "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n"));
  BOOST_CHECK_EQUAL(m.vertices.size(), 3u);
  BOOST_CHECK_EQUAL(m.faces.size(), 1u);
}

BOOST_AUTO_TEST_CASE(off_quad_is_open) {
  RawMesh m = io::read_mesh(kData + "/meshes/quad.off");
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 4u);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 1u);
  BOOST_CHECK(m.faces[0] == face({0, 1, 2, 3}));
  BOOST_CHECK(m.vertices[2] == (Vec3d{1, 1, 0}));
  BOOST_CHECK(!closed_in_scene(m));
  BOOST_CHECK((m.face_lines == std::vector<int>{8}));
}

BOOST_AUTO_TEST_CASE(off_variants_counts_on_header_line_and_colours) {
  TempDir t;
  RawMesh m = io::read_mesh(t.write("c.off",
                                    "COFF 4 4 6 # counts on the header line\n"
                                    "0 0 0 255 0 0 255\n0 1 0 0 255 0 255\n1 0 0 0 0 255 255\n"
                                    "0 0 1 1 1 1 1\n\n"
                                    "3 0 1 2 0.5 0.5 0.5\n3 0 2 3\n3 0 3 1\n3 1 3 2\n"));
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 4u);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 4u);
  BOOST_CHECK(m.faces[3] == face({1, 3, 2}));
  BOOST_CHECK(m.vertices[3] == (Vec3d{0, 0, 1}));
  BOOST_CHECK(closed_in_scene(m));
}

BOOST_AUTO_TEST_CASE(off_binary_tetra) {
  TempDir t;
  std::string s = "OFF BINARY\n";
  auto be = [&](std::uint32_t u) {
    for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((u >> (8 * i)) & 0xff));
  };
  auto bef = [&](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    be(u);
  };
  be(4); be(4); be(6);
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.1f}};
  for (const auto& p : v) for (float c : p) bef(c);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (int i = 0; i < 4; ++i) {
    be(3);
    for (int k : f[i]) be(static_cast<std::uint32_t>(k));
    be(i == 0 ? 3 : 0);  // colour on the first face
    if (i == 0) { bef(1); bef(0); bef(0); }
  }
  RawMesh m = io::read_mesh(t.write("bin.off", s));
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 4u);
  BOOST_CHECK_EQUAL(m.vertices[3][2], double(0.1f));
  BOOST_REQUIRE_EQUAL(m.faces.size(), 4u);
  BOOST_CHECK(m.faces[3] == face({1, 2, 3}));
  BOOST_CHECK(closed_in_scene(m));
}

BOOST_AUTO_TEST_CASE(ply_pentagon_stays_a_pentagon) {
  RawMesh m = io::read_mesh(kData + "/meshes/pentagon.ply");
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 5u);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 1u);
  BOOST_CHECK(m.faces[0] == face({0, 1, 2, 3, 4}));
  BOOST_CHECK_EQUAL(m.vertices[0][0], 1.0);
  BOOST_CHECK_EQUAL(m.vertices[1][0], 0.30901699437494745);  // a double property stays a double
  BOOST_CHECK_EQUAL(m.vertices[3][1], -0.5877852522924731);
  BOOST_CHECK(!closed_in_scene(m));
}

BOOST_AUTO_TEST_CASE(ply_binary_cube_closed_in_order) {
  TempDir t;
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nelement face 6\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  const float v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                       {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  for (const auto& p : v)
    for (float c : p) put_f32(s, c);
  for (const auto& q : f) {
    s.push_back(4);
    for (int i : q) put_u32(s, static_cast<std::uint32_t>(i));
  }
  RawMesh m = io::read_mesh(t.write("cube.PLY", s));
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 8u);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 6u);
  for (int i = 0; i < 6; ++i)
    BOOST_CHECK(m.faces[i] == std::vector<int>(f[i], f[i] + 4));
  BOOST_CHECK(m.vertices[6] == (Vec3d{1, 1, 1}));
  BOOST_CHECK(closed_in_scene(m));
}

BOOST_AUTO_TEST_CASE(ply_face_with_repeated_vertex_is_not_dropped) {
  // OpenMesh's ImporterT drops a face with a repeated vertex; the reader must not (face ids).
  TempDir t;
  RawMesh m = io::read_mesh(t.write(
      "rep.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 3\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 1 2\n3 0 2 3\n"));
  BOOST_REQUIRE_EQUAL(m.faces.size(), 3u);
  BOOST_CHECK(m.faces[1] == face({0, 1, 1, 2}));
  BOOST_CHECK(m.faces[2] == face({0, 2, 3}));
}

BOOST_AUTO_TEST_CASE(ply_big_endian_doubles_and_extra_properties) {
  // Big-endian doubles, an extra per-vertex property before x, an extra element between vertex
  // and face, and uint indices with an int count.
  TempDir t;
  std::string s =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment crlf header\r\nelement vertex 3\r\n"
      "property uchar flag\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
      "element face 1\r\nproperty list int uint vertex_indices\r\nproperty float quality\r\n"
      "end_header\r\n";
  auto be = [&](std::uint64_t u, int n) {
    for (int i = n - 1; i >= 0; --i) s.push_back(static_cast<char>((u >> (8 * i)) & 0xff));
  };
  auto be_d = [&](double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, 8);
    be(u, 8);
  };
  const double v[3][3] = {{0.1, 0.2, 0.3}, {1e6 + 0.1, 0, 0}, {0, 1, -0.7}};
  for (const auto& p : v) {
    be(7, 1);
    for (double c : p) be_d(c);
  }
  be(0, 4);
  be(1, 4);  // the edge
  be(3, 4);
  be(2, 4);
  be(0, 4);
  be(1, 4);
  float q = 0.5f;
  std::uint32_t qu;
  std::memcpy(&qu, &q, 4);
  be(qu, 4);
  RawMesh m = io::read_mesh(t.write("be.ply", s));
  BOOST_REQUIRE_EQUAL(m.vertices.size(), 3u);
  BOOST_CHECK(m.vertices[0] == (Vec3d{0.1, 0.2, 0.3}));
  BOOST_CHECK_EQUAL(m.vertices[1][0], 1e6 + 0.1);
  BOOST_CHECK_EQUAL(m.vertices[2][2], -0.7);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 1u);
  BOOST_CHECK(m.faces[0] == face({2, 0, 1}));
  // Truncated by one byte.
  s.pop_back();
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("be_short.ply", s)); }),
                 "be_short.ply: face 0: truncated file");
}

BOOST_AUTO_TEST_CASE(ply_ascii_errors_name_vertex_and_line) {
  TempDir t;
  const std::string hdr =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("a.ply", hdr + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")); }),
                 "a.ply: vertex 1 (line 11): non-finite coordinate 'nan'");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("b.ply", hdr + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")); }),
                 "b.ply: face 0 (line 13): vertex index 3 out of range (3 vertices)");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("c.ply", hdr + "0 0 0\n1 0 0\n0 1 0\n")); }),
                 "c.ply: line 7: truncated file: the header declares 1 face elements, found 0");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("d.ply", hdr + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n")); }),
                 "d.ply: face 0 (line 13): face has 2 vertices (at least 3 needed)");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("e.ply", "ply\nformat ascii 1.0\nelement vertex 0\n")); }),
                 "e.ply: truncated PLY header (no end_header)");
}

BOOST_AUTO_TEST_CASE(stl_ascii_tetra_closed) {
  RawMesh m = io::read_mesh(kData + "/meshes/tetra.stl");
  BOOST_CHECK_EQUAL(m.vertices.size(), 4u);  // corners merged by exact coordinates
  BOOST_REQUIRE_EQUAL(m.faces.size(), 4u);
  for (const auto& f : m.faces) BOOST_CHECK_EQUAL(f.size(), 3u);
  // First facet: (0,0,0) (0,1,0) (1,0,0) -> new vertices 0, 1, 2.
  BOOST_CHECK(m.faces[0] == face({0, 1, 2}));
  BOOST_CHECK(m.vertices[1] == (Vec3d{0, 1, 0}));
  BOOST_CHECK(m.faces[3] == face({2, 1, 3}));
  BOOST_CHECK((m.face_lines == std::vector<int>{2, 9, 16, 23}));
  BOOST_CHECK(closed_in_scene(m));
}

BOOST_AUTO_TEST_CASE(stl_binary_tetra_closed_and_degenerate_kept) {
  TempDir t;
  RawMesh m = io::read_mesh(t.write("tetra_bin.stl", tetra_binary_stl()));
  BOOST_CHECK_EQUAL(m.vertices.size(), 4u);
  BOOST_REQUIRE_EQUAL(m.faces.size(), 4u);
  BOOST_CHECK(m.faces[1] == face({0, 2, 3}));
  BOOST_CHECK(closed_in_scene(m));
  // A binary STL whose header starts with "solid" is still binary (size matches).
  std::string s = tetra_binary_stl();
  s.replace(0, 5, "solid");
  BOOST_CHECK_EQUAL(io::read_mesh(t.write("solid_header.stl", s)).faces.size(), 4u);
  // A degenerate triangle (two equal corners) is kept: OpenMesh's STL reader would drop it.
  RawMesh d = io::read_mesh(t.write(
      "deg.stl",
      "solid d\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 0 0\nvertex 1 0 0\n"
      "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid d\n"));
  BOOST_REQUIRE_EQUAL(d.faces.size(), 2u);
  BOOST_CHECK(d.faces[0] == face({0, 0, 1}));
  BOOST_CHECK(!closed_in_scene(d));
}

BOOST_AUTO_TEST_CASE(errors_name_file_and_line) {
  TempDir t;
  const std::string p = t.write("e.obj", "v 0 0 0\nv 1 0 0\n\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  const std::string msg = input_error([&] { io::read_mesh(p); });
  BOOST_CHECK_EQUAL(msg, p + ": line 6: vertex index 4 out of range (3 vertices)");
  CHECK_CONTAINS(input_error([&] { io::read_mesh((t.dir / "missing.obj").string()); }),
                 "missing.obj: file not found");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("z.obj", "v 0 0 0\nf 0 1 1\n")); }),
                 "z.obj: line 2: vertex index 0 (OBJ indices start at 1)");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("n.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n")); }),
                 "n.off: line 4: vertex 1 has 2 coordinates (3 needed)");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("f.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n")); }),
                 "f.off: line 6: face declares 4 vertices but lists 3");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("s.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 x\n")); }),
                 "s.stl: line 4: malformed number 'x'");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("g.ply", "this is not a ply file\n")); }),
                 "g.ply: line 1: bad PLY header");
  CHECK_CONTAINS(input_error([&] { io::read_mesh(t.write("h.off", "OFF BINARY\nnot really binary\n")); }),
                 "h.off: header: truncated file: the header declares 1852797984 vertices");
}

BOOST_AUTO_TEST_SUITE_END()

// ============================================================================================
BOOST_AUTO_TEST_SUITE(scene_json)

namespace {
const char* kTri = R"("vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]])";

io::SceneFile parse(const std::string& text, const std::string& base = "") {
  return io::parse_scene(text, "test.json", base);
}
std::string parse_error(const std::string& text) {
  return input_error([&] { parse(text); });
}
// A scene with one inline triangle and `extra` as further top-level members.
std::string tri_scene(const std::string& mesh_extra = "", const std::string& extra = "") {
  return std::string("{\"meshes\": [{") + kTri + mesh_extra + "}]" + extra + "}";
}
bool has_vertex(const Face& f, const Point3& p) {
  return std::find(f.vertices.begin(), f.vertices.end(), p) != f.vertices.end();
}
}  // namespace

BOOST_AUTO_TEST_CASE(every_field_lands) {
  const std::string text = R"({
    // comments are allowed
    "version": 1,
    "comment": "all fields",
    "materials": {"brick": {"kt": 0.1, "kr": 0.6, "color": [0.7, 0.3, 0.2]}},
    "meshes": [
      {"name": "roof", "vertices": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "faces": [[0,1,2,3]],
       "material": {"name": "glass", "kt": 0.05, "kr": 0.1, "kz": 0.8, "m": 120, "kp": 0.9,
                    "refractive_index": 1.5, "color": [0.1, 0.2, 0.3], "two_sided": true}},
      {"vertices": [[0,0,1],[1,0,1],[0,1,1]], "faces": [[0,1,2]], "material": "brick",
       "closed": false}
    ],
    "lights": [
      {"type": "sun", "direction": [1, 2, 3], "name": "noon", "color": [1, 0.9, 0.8], "intensity": 0.5},
      {"type": "sun", "azimuth_deg": 180, "altitude_deg": 30},
      {"type": "point", "position": [5, 6, 7], "intensity": 2.5}
    ],
    "camera": {"type": "perspective", "eye": [10, -10, 5], "target": [1, 1, 0], "up": [0, 0, 1],
               "fov_deg": 60, "width": 640, "height": 480},
    "output": {"view": "oblique", "scale": 12.5, "width": 800}
  })";
  io::SceneFile sf = parse(text);
  const Scene& s = sf.scene;
  BOOST_REQUIRE_EQUAL(s.meshes.size(), 2u);
  const Material& g = s.meshes[0].material;
  BOOST_CHECK_EQUAL(s.meshes[0].name, "roof");
  BOOST_CHECK_EQUAL(g.name, "glass");
  BOOST_CHECK_EQUAL(g.kt, 0.05);
  BOOST_CHECK_EQUAL(g.kr, 0.1);
  BOOST_CHECK_EQUAL(g.kz, 0.8);
  BOOST_CHECK_EQUAL(g.m, 120);
  BOOST_CHECK_EQUAL(g.kp, 0.9);
  BOOST_CHECK_EQUAL(g.refractive_index, 1.5);
  BOOST_CHECK(g.color == (Vec3d{0.1, 0.2, 0.3}));
  BOOST_CHECK(g.two_sided);
  BOOST_CHECK_EQUAL(s.meshes[0].source, "test.json#meshes[0]");
  const Material& b = s.meshes[1].material;
  BOOST_CHECK_EQUAL(s.meshes[1].name, "mesh1");
  BOOST_CHECK_EQUAL(b.name, "brick");
  BOOST_CHECK_EQUAL(b.kt, 0.1);
  BOOST_CHECK_EQUAL(b.kr, 0.6);
  BOOST_CHECK_EQUAL(b.kz, Material{}.kz);  // defaults for what the material does not say
  BOOST_CHECK(b.color == (Vec3d{0.7, 0.3, 0.2}));
  BOOST_CHECK(!b.two_sided);
  BOOST_CHECK_EQUAL(s.faces.size(), 2u);

  BOOST_REQUIRE_EQUAL(s.lights.size(), 3u);
  BOOST_CHECK(s.lights[0].is_sun());
  BOOST_CHECK_EQUAL(s.lights[0].name, "noon");
  BOOST_CHECK(CGAL::cross_product(s.lights[0].direction, Vector3(1, 2, 3)) == CGAL::NULL_VECTOR);
  BOOST_CHECK(CGAL::is_positive(s.lights[0].direction * Vector3(1, 2, 3)));
  BOOST_CHECK(s.lights[0].color == (Vec3d{1, 0.9, 0.8}));
  BOOST_CHECK_EQUAL(s.lights[0].intensity, 0.5);
  BOOST_CHECK(s.lights[1].is_sun());
  BOOST_CHECK_EQUAL(s.lights[1].name, "sun1");
  // Azimuth 180 (south), altitude 30: toward the sun has y < 0, z > 0, x ~ 0.
  BOOST_CHECK(s.lights[1].direction.y() < 0);
  BOOST_CHECK(s.lights[1].direction.z() > 0);
  BOOST_CHECK(!s.lights[2].is_sun());
  BOOST_CHECK_EQUAL(s.lights[2].name, "point");
  BOOST_CHECK(s.lights[2].position == Point3(5, 6, 7));
  BOOST_CHECK_EQUAL(s.lights[2].intensity, 2.5);

  BOOST_REQUIRE(s.camera.has_value());
  BOOST_CHECK(s.camera->type == CameraSpec::Type::Perspective);
  BOOST_CHECK(s.camera->eye == (Vec3d{10, -10, 5}));
  BOOST_CHECK(s.camera->target == (Vec3d{1, 1, 0}));
  BOOST_CHECK_EQUAL(s.camera->fov_deg, 60);
  BOOST_CHECK_EQUAL(s.camera->width, 640);
  BOOST_CHECK_EQUAL(s.camera->height, 480);

  BOOST_CHECK_EQUAL(sf.output.view, "oblique");
  BOOST_CHECK_EQUAL(sf.output.scale, 12.5);
  BOOST_CHECK_EQUAL(sf.output.width, 800);
}

BOOST_AUTO_TEST_CASE(defaults_and_no_lights) {
  io::SceneFile sf = parse(tri_scene());
  BOOST_CHECK_EQUAL(sf.scene.meshes.size(), 1u);
  BOOST_CHECK(sf.scene.lights.empty());
  BOOST_CHECK(!sf.scene.camera.has_value());
  BOOST_CHECK_EQUAL(sf.output.view, "plan");
  BOOST_CHECK_EQUAL(sf.output.scale, 0);
  BOOST_CHECK_EQUAL(sf.output.width, 1000);
  BOOST_CHECK(!sf.scene.meshes[0].closed);
  BOOST_CHECK_EQUAL(sf.scene.meshes[0].material.name, "default");
}

BOOST_AUTO_TEST_CASE(parallel_camera_direction_from_eye_and_target) {
  io::SceneFile sf = parse(tri_scene("", R"(, "camera": {"type": "parallel", "eye": [0, -5, 5],
      "target": [0, 0, 0], "width": 300, "height": 200})"));
  BOOST_REQUIRE(sf.scene.camera.has_value());
  BOOST_CHECK(sf.scene.camera->type == CameraSpec::Type::Parallel);
  BOOST_CHECK(sf.scene.camera->direction == (Vec3d{0, 5, -5}));
  io::SceneFile sf2 = parse(tri_scene("", R"(, "camera": {"type": "parallel", "direction": [0, 0, -1], "up": [0, 1, 0]})"));
  BOOST_CHECK(sf2.scene.camera->direction == (Vec3d{0, 0, -1}));
}

BOOST_AUTO_TEST_CASE(transform_composition_on_a_vertex) {
  // x' = translate + Rz(90) * S * M * x with M a cyclic permutation:
  // (1,2,3) -M-> (2,3,1) -S(2,3,4)-> (4,9,4) -Rz90-> (-9,4,4) -T-> (1,24,34).
  const std::string text = R"({"meshes": [{"vertices": [[1,2,3],[2,2,3],[1,3,3]], "faces": [[0,1,2]],
      "transform": {"matrix": [0,1,0, 0,0,1, 1,0,0], "scale": [2,3,4], "rotate_z_deg": 90,
                    "translate": [10,20,30]}}]})";
  io::SceneFile sf = parse(text);
  BOOST_REQUIRE_EQUAL(sf.scene.faces.size(), 1u);
  const Face& f = sf.scene.faces[0];
  BOOST_CHECK(has_vertex(f, Point3(1, 24, 34)));
  // (2,2,3) -> (2,3,2) -> (4,9,8) -> (-9,4,8) -> (1,24,38)
  BOOST_CHECK(has_vertex(f, Point3(1, 24, 38)));
  // (1,3,3) -> (3,3,1) -> (6,9,4) -> (-9,6,4) -> (1,26,34)
  BOOST_CHECK(has_vertex(f, Point3(1, 26, 34)));
}

BOOST_AUTO_TEST_CASE(transform_uniform_scale_and_rotation_rounding) {
  io::SceneFile sf = parse(tri_scene(R"(, "transform": {"scale": 0.5, "rotate_z_deg": -270})"));
  // -270 degrees is a quarter turn: exact. (1,0,0) -> (0.5,0,0) -> (0,0.5,0).
  BOOST_CHECK(has_vertex(sf.scene.faces[0], Point3(0, FT(1) / 2, 0)));
  BOOST_CHECK(has_vertex(sf.scene.faces[0], Point3(-FT(1) / 2, 0, 0)));
  // 30 degrees: cos and sin rounded to doubles once.
  io::SceneFile r = parse(tri_scene(R"(, "transform": {"rotate_z_deg": 30})"));
  const double c = std::cos(30 * M_PI / 180), s = std::sin(30 * M_PI / 180);
  BOOST_CHECK(has_vertex(r.scene.faces[0], Point3(exact(c), exact(s), 0)));
}

BOOST_AUTO_TEST_CASE(mirroring_transform_keeps_front_side) {
  // Triangle counter-clockwise seen from +z; mirrored in x it would face -z unless reversed.
  io::SceneFile sf = parse(tri_scene(R"(, "transform": {"scale": [-1, 1, 1]})"));
  BOOST_REQUIRE_EQUAL(sf.scene.faces.size(), 1u);
  BOOST_CHECK(CGAL::is_positive(sf.scene.faces[0].normal.z()));
  BOOST_CHECK(has_vertex(sf.scene.faces[0], Point3(-1, 0, 0)));
}

BOOST_AUTO_TEST_CASE(mesh_file_relative_to_scene) {
  io::SceneFile sf = parse(R"({"meshes": [{"file": "cube.obj", "transform": {"translate": [0, 0, 5]}},
                                          {"file": "tetra.stl", "name": "t"}]})",
                           kData + "/meshes");
  BOOST_REQUIRE_EQUAL(sf.scene.meshes.size(), 2u);
  BOOST_CHECK_EQUAL(sf.scene.meshes[0].name, "cube");
  BOOST_CHECK(sf.scene.meshes[0].closed);
  BOOST_CHECK_EQUAL(sf.scene.meshes[0].input_face_count, 6);
  BOOST_CHECK_EQUAL(sf.scene.meshes[1].name, "t");
  BOOST_CHECK(sf.scene.meshes[1].closed);
  // The cube was moved up by 5.
  for (int i = 0; i < sf.scene.meshes[0].face_count; ++i)
    for (const auto& p : sf.scene.faces[sf.scene.meshes[0].first_face + i].vertices)
      BOOST_CHECK(p.z() >= 5 && p.z() <= 6);
  // read_scene resolves against the scene file's directory.
  TempDir t;
  fs::create_directories(t.dir / "m");
  t.write("m/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  io::SceneFile rs = io::read_scene(t.write("s.json", R"({"meshes": [{"file": "m/tri.obj"}]})"));
  BOOST_CHECK_EQUAL(rs.scene.meshes.at(0).name, "tri");
  BOOST_CHECK_EQUAL(rs.scene.faces.size(), 1u);
}

BOOST_AUTO_TEST_CASE(inline_closed_claim_is_verified) {
  const std::string tetra = R"("vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]],
                                "faces": [[0,2,1],[0,1,3],[0,3,2],[1,2,3]])";
  io::SceneFile ok = parse("{\"meshes\": [{" + tetra + ", \"closed\": true}]}");
  BOOST_CHECK(ok.scene.meshes.at(0).closed);
  CHECK_CONTAINS(parse_error(tri_scene(R"(, "closed": true)")), "meshes[0].closed: mesh is not closed");
  const std::string flipped = R"("vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]],
                                 "faces": [[0,1,2],[0,1,3],[0,3,2],[1,2,3]], "closed": true)";
  CHECK_CONTAINS(parse_error("{\"meshes\": [{" + flipped + "}]}"), "meshes[0].closed: mesh is not closed");
  // The claim is checked against the scene's verdict: a face that ends on a copy of its first
  // vertex (the same point) still closes the tetrahedron (OpenMesh's test, used before, said no).
  const std::string copy = R"("vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1],[0,0,0]],
                              "faces": [[0,2,1,4],[0,1,3],[0,3,2],[1,2,3]], "closed": true)";
  BOOST_CHECK(parse("{\"meshes\": [{" + copy + "}]}").scene.meshes.at(0).closed);
}

BOOST_AUTO_TEST_CASE(documented_example_parses) {
  // The complete example of docs/formats.md must stay valid.
  std::ifstream in(kData + "/../docs/formats.md");
  BOOST_REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto marker = doc.find("<!-- example-scene");
  BOOST_REQUIRE(marker != std::string::npos);
  const auto begin = doc.find("```json\n", marker);
  BOOST_REQUIRE(begin != std::string::npos);
  const auto end = doc.find("\n```", begin + 8);
  BOOST_REQUIRE(end != std::string::npos);
  io::SceneFile sf = io::parse_scene(doc.substr(begin + 8, end - begin - 8), "formats.md", kData);
  const Scene& s = sf.scene;
  BOOST_REQUIRE_EQUAL(s.meshes.size(), 4u);
  BOOST_CHECK_EQUAL(s.meshes[0].name, "block");
  BOOST_CHECK_EQUAL(s.meshes[0].material.name, "concrete");
  BOOST_CHECK(s.meshes[0].closed);
  BOOST_CHECK(s.meshes[2].material.two_sided);
  BOOST_CHECK_EQUAL(s.meshes[3].material.kp, 0.85);
  BOOST_REQUIRE_EQUAL(s.lights.size(), 3u);
  BOOST_CHECK_EQUAL(s.lights[2].name, "lamp");
  BOOST_CHECK_EQUAL(s.lights[2].intensity, 50);
  BOOST_REQUIRE(s.camera.has_value());
  BOOST_CHECK_EQUAL(s.camera->width, 1200);
  BOOST_CHECK_EQUAL(sf.output.view, "plan");
  // block: unit cube scaled (4,3,10), turned 90 degrees, moved by (10,0,0): x in [7,10], y in [0,4].
  for (int i = 0; i < s.meshes[0].face_count; ++i)
    for (const auto& p : s.faces[s.meshes[0].first_face + i].vertices) {
      BOOST_CHECK(p.x() >= 7 && p.x() <= 10);
      BOOST_CHECK(p.y() >= 0 && p.y() <= 4);
      BOOST_CHECK(p.z() >= 0 && p.z() <= 10);
    }
}

BOOST_AUTO_TEST_CASE(unknown_keys_name_the_json_path) {
  std::string m = parse_error(tri_scene(R"(, "material": {"kzz": 0.3})"));
  CHECK_CONTAINS(m, "test.json: meshes[0].material.kzz: unknown key");
  CHECK_CONTAINS(parse_error(tri_scene("", R"(, "lightz": [])")), "test.json: lightz: unknown key");
  CHECK_CONTAINS(parse_error(tri_scene(R"(, "transform": {"rotate_x_deg": 3})")),
                 "meshes[0].transform.rotate_x_deg: unknown key");
  CHECK_CONTAINS(parse_error(tri_scene("", R"(, "lights": [{"type": "point", "position": [0,0,1], "direction": [0,0,1]}])")),
                 "lights[0].direction: unknown key");
  CHECK_CONTAINS(parse_error(tri_scene("", R"(, "camera": {"fov": 40})")), "camera.fov: unknown key");
  CHECK_CONTAINS(parse_error(tri_scene("", R"(, "output": {"dpi": 96})")), "output.dpi: unknown key");
}

BOOST_AUTO_TEST_CASE(out_of_range_values) {
  struct Case {
    std::string mesh_extra, extra, expected;
  };
  const std::vector<Case> cases = {
      {R"(, "material": {"m": 250})", "", "meshes[0].material.m: value 250 out of range [1, 200]"},
      {R"(, "material": {"m": 0.5})", "", "meshes[0].material.m: value 0.5 out of range [1, 200]"},
      {R"(, "material": {"kt": -0.1})", "", "meshes[0].material.kt: value -0.1 out of range [0, 1]"},
      {R"(, "material": {"kr": 1.01})", "", "meshes[0].material.kr: value 1.01 out of range"},
      {R"(, "material": {"kp": 2})", "", "meshes[0].material.kp: value 2 out of range [0, 1]"},
      {R"(, "material": {"refractive_index": 0})", "", "meshes[0].material.refractive_index: value 0 out of range: must be > 0"},
      {R"(, "material": {"color": [0.5, 1.2, 0]})", "", "meshes[0].material.color[1]: value 1.2 out of range [0, 1]"},
      {R"(, "material": {"color": [0.5, 0.2]})", "", "meshes[0].material.color: expected a colour [r, g, b], got 2 values"},
      {R"(, "material": {"two_sided": 1})", "", "meshes[0].material.two_sided: expected true or false, got an integer"},
      {R"(, "material": "steel")", "", "meshes[0].material: unknown material 'steel'"},
      {R"(, "transform": {"scale": 0})", "", "meshes[0].transform.scale: zero scale factor"},
      {R"(, "transform": {"matrix": [1,0,0, 0,1,0, 0,0]})", "", "meshes[0].transform.matrix: expected 9 numbers"},
      {R"(, "transform": {"matrix": [1,0,0, 0,1,0, 1,1,0]})", "", "meshes[0].transform: singular transform"},
      {R"(, "closed": "yes")", "", "meshes[0].closed: expected true or false, got a string"},
      {"", R"(, "camera": {"fov_deg": 180})", "camera.fov_deg: value 180 out of range (0, 180)"},
      {"", R"(, "camera": {"fov_deg": 0})", "camera.fov_deg: value 0 out of range (0, 180)"},
      {"", R"(, "camera": {"width": 0})", "camera.width: value 0 out of range [1, 100000]"},
      {"", R"(, "camera": {"height": 10.5})", "camera.height: expected an integer, got 10.5"},
      {"", R"(, "camera": {"type": "fisheye"})", "camera.type: unknown camera type 'fisheye'"},
      {"", R"(, "camera": {"eye": [1,1,1], "target": [1,1,1]})", "camera: eye and target coincide"},
      {"", R"(, "camera": {"eye": [0,0,5], "target": [0,0,0], "up": [0,0,2]})", "camera.up: up is parallel to the view direction"},
      {"", R"(, "output": {"view": "top"})", "output.view: unknown view 'top'"},
      {"", R"(, "output": {"width": -5})", "output.width: value -5 out of range [1, 100000]"},
      {"", R"(, "output": {"scale": -1})", "output.scale: value -1 out of range: must be >= 0"},
      {"", R"(, "lights": [{"type": "sun", "direction": [0,0,1]}, {"type": "sun", "azimuth_deg": 10, "altitude_deg": 95}])",
       "lights[1].altitude_deg: value 95 out of range [-90, 90]"},
      {"", R"(, "lights": [{"type": "sun", "azimuth_deg": 10}])", "lights[0]: sun needs both \"azimuth_deg\" and \"altitude_deg\""},
      {"", R"(, "lights": [{"type": "sun", "direction": [0,0,1], "azimuth_deg": 1, "altitude_deg": 2}])", "lights[0]: give either"},
      {"", R"(, "lights": [{"type": "point", "position": [0,0,1], "intensity": -1}])", "lights[0].intensity: value -1 out of range: must be >= 0"},
      {"", R"(, "lights": [{"type": "point"}])", "lights[0]: point light without \"position\""},
      {"", R"(, "lights": [{"type": "laser"}])", "lights[0].type: unknown light type 'laser'"},
      {"", R"(, "lights": [{"direction": [0,0,1]}])", "lights[0]: light without \"type\""},
      {"", R"(, "lights": [{"type": "sun", "direction": [0,0,1], "color": [2,0,0]}])", "lights[0].color[0]: value 2 out of range [0, 1]"},
      {"", R"(, "lights": {"type": "sun"})", "lights: expected an array, got an object"},
      {"", R"(, "version": 2)", "version: value 2 out of range [1, 1]"},
  };
  for (const Case& c : cases) CHECK_CONTAINS(parse_error(tri_scene(c.mesh_extra, c.extra)), c.expected);
}

BOOST_AUTO_TEST_CASE(inline_mesh_errors) {
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,3]]}]})"),
                 "meshes[0].faces[0][2]: vertex index 3 out of range (3 vertices, 0-based)");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1]]}]})"),
                 "meshes[0].faces[0]: face has 2 vertices (at least 3 needed)");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1,0],[0,1,0]], "faces": [[0,1,2]]}]})"),
                 "meshes[0].vertices[1]: expected 3 numbers [x, y, z], got 2");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1,0,"a"],[0,1,0]], "faces": [[0,1,2]]}]})"),
                 "meshes[0].vertices[1][2]: expected a number, got a string");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1.5,2]]}]})"),
                 "meshes[0].faces[0][1]: expected a vertex index (integer), got a number");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]]}]})"),
                 "meshes[0]: inline mesh without \"faces\"");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"name": "x"}]})"),
                 "meshes[0]: mesh needs \"file\" or inline \"vertices\" and \"faces\"");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"file": "a.obj", "faces": [[0,1,2]]}]})"),
                 "meshes[0]: give either \"file\" or inline");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"vertices": [[0,0,0],[1e999,0,0],[0,1,0]], "faces": [[0,1,2]]}]})"),
                 "meshes[0].vertices[1][0]: not a finite number");
  CHECK_CONTAINS(parse_error(R"({"meshes": [{"file": "nope.obj"}]})"), "meshes[0].file: mesh file 'nope.obj' not found");
  CHECK_CONTAINS(parse_error(R"({"meshes": {}})"), "meshes: expected an array, got an object");
  CHECK_CONTAINS(parse_error(R"({"lights": []})"), "meshes: scene has no meshes");
  CHECK_CONTAINS(parse_error(R"([1, 2])"), "test.json: expected an object, got an array");
}

BOOST_AUTO_TEST_CASE(json_syntax_and_duplicates) {
  std::string m = parse_error("{\n  \"meshes\": [\n    {\"vertices\": [[0,0,0]],, }\n  ]\n}\n");
  CHECK_CONTAINS(m, "test.json: line 3, column");
  CHECK_CONTAINS(m, "invalid JSON");
  CHECK_CONTAINS(parse_error(""), "test.json: empty scene file");
  CHECK_CONTAINS(parse_error(R"({"meshes": [], "meshes": []})"), "test.json: meshes: duplicate key");
  CHECK_CONTAINS(parse_error(std::string("{\"meshes\": [{") + kTri + R"(}, {"vertices": [], "name": "a", "name": "b"}]})"),
                 "meshes[1].name: duplicate key");
  CHECK_CONTAINS(parse_error(R"({"lights": [{"type": "sun"}, [1, {"a": 1, "a": 2}]]})"),
                 "lights[1][1].a: duplicate key");
}

BOOST_AUTO_TEST_SUITE_END()

// ============================================================================================
// bad_input: every file under data/bad/ (or the files given after "--") must be rejected with
// an InputError whose message contains the one line of its sibling FILE.expected. The reader is
// chosen as a caller would (data/bad/README.md): a study file (*.study.json: read and expanded
// into its steps), CityJSON, GeoJSON, a scene (.json), a material library (.mtl), a mesh.
BOOST_AUTO_TEST_SUITE(bad_input)

namespace {
std::string trim(std::string s) {
  const char* ws = " \t\r\n";
  s.erase(0, s.find_first_not_of(ws));
  s.erase(s.find_last_not_of(ws) + 1);
  return s;
}

void check_bad_file(const std::string& path) {
  BOOST_TEST_CONTEXT("bad input " << path) {
    std::ifstream ex(path + ".expected");
    BOOST_REQUIRE_MESSAGE(ex.good(), "no " << path << ".expected");
    std::string expected;
    std::getline(ex, expected);
    expected = trim(expected);
    BOOST_REQUIRE_MESSAGE(!expected.empty(), path << ".expected is empty");
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    const std::string name = fs::path(path).filename().string();
    const bool is_study = name.size() > 11 && name.compare(name.size() - 11, 11, ".study.json") == 0;
    const bool city = !is_study && io::is_cityjson(path), geo = !is_study && io::is_geojson(path);
    BOOST_CHECK_MESSAGE(!(city && geo), path << " is recognised as both CityJSON and GeoJSON");
    std::string msg;
    bool thrown = false;
    try {
      if (is_study) {
        // As the commands load a study: read, its standards checked, expanded.
        const study::Study st = study::read_study(path);
        study::read_standards(st);
        study::expand_steps(st);
      }
      else if (city) io::read_cityjson(path);
      else if (geo) io::read_geojson(path);
      else if (ext == ".json") io::read_scene(path);
      else if (ext == ".mtl") io::meshr::read_mtl(path);
      else io::read_mesh(path);
    } catch (const InputError& e) {
      thrown = true;
      msg = e.what();
    } catch (const std::exception& e) {
      BOOST_ERROR("expected InputError, got std::exception: " << e.what());
      return;
    }
    BOOST_REQUIRE_MESSAGE(thrown, path << " was accepted; expected an InputError");
    BOOST_CHECK_MESSAGE(msg.find(expected) != std::string::npos,
                        "message '" << msg << "' does not contain '" << expected << "'");
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(files) {
  const auto& mts = boost::unit_test::framework::master_test_suite();
  std::vector<std::string> paths;
  for (int i = 1; i < mts.argc; ++i) paths.push_back(mts.argv[i]);
  if (paths.empty()) {
    for (const auto& e : fs::directory_iterator(kData + "/bad")) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name == "README.md") continue;
      if (e.path().extension() == ".expected") continue;
      paths.push_back(e.path().string());
    }
    std::sort(paths.begin(), paths.end());
    BOOST_CHECK_GE(paths.size(), 56u);  // 24 mesh and scene files, 26 CityJSON and GeoJSON ones, 6+ study files
  }
  for (const auto& p : paths) check_bad_file(p);
}

BOOST_AUTO_TEST_SUITE_END()

#include "sciagraph/view/camera.h"

BOOST_AUTO_TEST_SUITE(scene_json)

BOOST_AUTO_TEST_CASE(scene_file_cameras) {
  const std::string mesh = R"("meshes": [{"vertices": [[0,0,0],[1,0,0],[1,1,0]], "faces": [[0,1,2]]}])";
  const io::SceneFile sf = io::parse_scene(
      "{" + mesh + R"(, "camera": {"type": "parallel", "direction": [1, 1, -2], "up": [0, 1, 0],
          "image_normal": [0, 0, -1], "ortho_height": 12, "width": 640, "height": 480}})",
      "cam.json", ".");
  BOOST_REQUIRE(sf.scene.camera);
  BOOST_CHECK(sf.scene.camera->image_normal == (Vec3d{0, 0, -1}));
  BOOST_CHECK_EQUAL(sf.scene.camera->ortho_height, 12);
  const Camera cam = make_camera(*sf.scene.camera, &sf.scene);
  // An oblique plan projection keeps the plan at true shape: horizontal points map by x, y.
  BOOST_CHECK(cam.image(Point3(2, 3, 0)) - cam.image(Point3(0, 0, 0)) ==
              cam.image(Point3(2, 3, 5)) - cam.image(Point3(0, 0, 5)));
  try {
    io::parse_scene("{" + mesh + R"(, "camera": {"type": "perspective", "image_normal": [0, 0, -1]}})", "bad.json", ".");
    BOOST_ERROR("no error for image_normal on a perspective camera");
  } catch (const InputError& e) {
    BOOST_CHECK(std::string(e.what()).find("camera.image_normal") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()
