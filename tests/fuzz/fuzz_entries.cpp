// fuzz_entries.cpp — see fuzz_entries.h. Shared by the fuzz targets and the test executable.
#include "fuzz_entries.h"
#include "sciagraph/check/invariants.h"

#include "sciagraph/core/generate.h"
#include "sciagraph/io/mesh.h"
#include "sciagraph/io/scene_json.h"
#include "sciagraph/core/polygons.h"
#include "sciagraph/core/scene.h"
#include "sciagraph/check/selftest.h"
#include "sciagraph/light/occlusion.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include <unistd.h>

namespace sciagraph::fuzz {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void violation(const std::string& what) { throw FuzzViolation(what); }

// A scratch file for the mesh readers, in memory when /dev/shm exists; removed on scope exit.
struct ScratchFile {
  fs::path path;
  explicit ScratchFile(const std::string& ext) {
    static unsigned counter = 0;
    std::error_code ec;
    const fs::path dir = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    path = dir / ("sciagraph_fuzz_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ext);
  }
  ~ScratchFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

// ------------------------------------------------------------------------ light-pass input

// Bytes in order; past the end every byte reads as 0, so every input decodes.
struct ByteReader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t next() { return at < size ? data[at++] : 0; }
};

// Multiples of 1/2 in [-4, 4]: a small grid, so shared vertices, collinear edges, coplanar faces
// and lights in face planes are frequent.
double grid(std::uint8_t b) { return (static_cast<int>(b % 17) - 8) / 2.0; }

struct LightPassInput {
  std::vector<RawMesh> meshes;
  std::vector<bool> two_sided;
  double offset = 0;        // every mesh and a point light translated by (offset, -offset, offset)
  bool point = false;
  Vec3d light{0, 0, 1};     // sun direction or point position (before the offset)
  OcclusionOptions fast;       // options of the first map (the second is generic)
};

// Layout: flags; the light (3 bytes); a box (6 bytes) if flags bit 5; a mesh count (0..3); per
// mesh: a byte (bit 0 two-sided, vertex count 3 + (b>>1)%6, face count 1 + (b>>4)%6), its
// vertices (3 bytes each), its faces (a byte: 3 + b%3 corners, then one byte per corner index).
// Flags: bit 0 point light, 1 large offset, 2 no convex hulls, 3 generic Booleans, 4 early cover,
// 5 a box, 6 the box open, 7 the exact overlap test without its interval pre-test.
LightPassInput decode(const std::uint8_t* data, std::size_t size) {
  ByteReader r{data, size};
  LightPassInput in;
  const std::uint8_t flags = r.next();
  in.point = flags & 1;
  in.fast.parallel = false;
  in.fast.convex_hulls = !(flags & 4);
  in.fast.fast_booleans = !(flags & 8);
  in.fast.early_cover = flags & 16;
  in.fast.interval_overlaps = !(flags & 128);
  if (flags & 2) in.offset = 1048576.5;  // 2^20 + 1/2: large coordinates, still exact
  for (double& c : in.light) {
    const std::uint8_t b = r.next();
    c = in.point ? grid(b) : static_cast<double>(static_cast<int>(b % 9) - 4);
  }
  if (flags & 32) {
    double lo[3], ext[3];
    for (double& c : lo) c = grid(r.next());
    for (double& e : ext) e = (1 + r.next() % 8) / 2.0;
    in.meshes.push_back(make_box(lo[0], lo[1], lo[2], lo[0] + ext[0], lo[1] + ext[1], lo[2] + ext[2],
                                 !(flags & 64), "box"));
    in.two_sided.push_back(false);
  }
  const int mesh_count = r.next() % 4;
  for (int m = 0; m < mesh_count; ++m) {
    const std::uint8_t mb = r.next();
    RawMesh raw;
    raw.name = "mesh" + std::to_string(m);
    raw.source = "fuzz";
    const int nv = 3 + (mb >> 1) % 6, nf = 1 + (mb >> 4) % 6;
    for (int v = 0; v < nv; ++v) {
      Vec3d p;
      for (double& c : p) c = grid(r.next());
      raw.vertices.push_back(p);
    }
    for (int f = 0; f < nf; ++f) {
      const int corners = 3 + r.next() % 3;
      std::vector<int> face;
      for (int k = 0; k < corners; ++k) face.push_back(r.next() % nv);
      raw.faces.push_back(face);
    }
    in.meshes.push_back(raw);
    in.two_sided.push_back(mb & 1);
  }
  return in;
}

// The exact invariants of one map (check/invariants.h): 4 oracle points per face, no limit on
// boundary samples (random scenes put many points on boundaries); any failure throws.
void check_map(const Scene& scene, const OcclusionMap& map, const Light& light, const char* which) {
  std::mt19937 rng(1);
  MapCheck mc;
  mc.on_failure = [](const std::string& m) { violation(m); };
  mc.on_disagreement = [](const std::string& m) { violation(m); };
  sciagraph::check_map(scene, map, light, MapCheckOptions{4, 0, false}, rng, std::string(which) + " map", mc);
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------------------------- entries

int fuzz_mesh_one(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const exts[] = {".obj", ".off", ".ply", ".stl"};
  ScratchFile file(exts[data[0] % 4]);
  {
    std::ofstream out(file.path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!out) violation("cannot write the scratch file " + file.path.string());
  }
  try {
    const RawMesh raw = io::read_mesh(file.path.string());
    Scene scene;
    add_mesh(scene, raw);
    for (std::size_t i = 0; i < scene.faces.size(); ++i) {
      const Face& f = scene.faces[i];
      for (const Point3& p : f.vertices)
        if (!f.plane.has_on(p)) violation("face " + std::to_string(i) + ": a vertex off the face's plane");
      if (!CGAL::is_positive(f.polygon.area())) violation("face " + std::to_string(i) + ": chart area not positive");
    }
  } catch (const InputError&) {
  }
  return 0;
}

int fuzz_scene_one(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    io::parse_scene(text, "fuzz.json", default_data_dir() + "/scenes");
  } catch (const InputError&) {
  }
  return 0;
}

int fuzz_light_pass_one(const std::uint8_t* data, std::size_t size) {
  const LightPassInput in = decode(data, size);
  if (in.meshes.empty()) return 0;
  Scene scene;
  try {
    Transform xf;
    xf.t = {in.offset, -in.offset, in.offset};
    for (std::size_t m = 0; m < in.meshes.size(); ++m) {
      Material mat;
      mat.two_sided = in.two_sided[m];
      add_mesh(scene, in.meshes[m], mat, xf);
    }
    scene.lights.push_back(in.point ? point_light({in.light[0] + in.offset, in.light[1] - in.offset,
                                                   in.light[2] + in.offset})
                                    : sun_from_direction(in.light));
  } catch (const InputError&) {
    return 0;  // a self-intersecting face, only zero-area faces, a zero sun direction
  }
  const Light& light = scene.lights[0];
  const OcclusionMap fast = compute_shadows(scene, 0, in.fast);
  check_map(scene, fast, light, "fast");
  OcclusionOptions generic;
  generic.parallel = false;
  generic.convex_hulls = false;
  generic.fast_booleans = false;
  generic.interval_overlaps = false;
  const OcclusionMap slow = compute_shadows(scene, 0, generic);
  check_map(scene, slow, light, "generic");
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const FaceOcclusion &a = fast.faces[i], &b = slow.faces[i];
    if (a.state != b.state || !(a.exposed_area == b.exposed_area) || !(a.hidden_area == b.hidden_area))
      violation("face " + std::to_string(i) + ": fast map (" + to_string(a.state) + ", shadow " +
                a.hidden_area.exact_string() + ") != generic map (" + to_string(b.state) + ", shadow " +
                b.hidden_area.exact_string() + ")");
  }
  return 0;
}

std::string describe_light_pass_input(const std::uint8_t* data, std::size_t size) {
  const LightPassInput in = decode(data, size);
  std::ostringstream os;
  os << "{\n  \"version\": 1,\n  \"comment\": \"fuzz_light_pass input; options convex_hulls="
     << in.fast.convex_hulls << " fast_booleans=" << in.fast.fast_booleans
     << " early_cover=" << in.fast.early_cover << " interval_overlaps=" << in.fast.interval_overlaps << "\",\n  \"meshes\": [";
  for (std::size_t m = 0; m < in.meshes.size(); ++m) {
    const RawMesh& raw = in.meshes[m];
    os << (m ? "," : "") << "\n    {\"name\": \"" << raw.name << "\",\n     \"vertices\": [";
    for (std::size_t v = 0; v < raw.vertices.size(); ++v)
      os << (v ? ", " : "") << "[" << num(raw.vertices[v][0]) << ", " << num(raw.vertices[v][1]) << ", "
         << num(raw.vertices[v][2]) << "]";
    os << "],\n     \"faces\": [";
    for (std::size_t f = 0; f < raw.faces.size(); ++f) {
      os << (f ? ", " : "") << "[";
      for (std::size_t k = 0; k < raw.faces[f].size(); ++k) os << (k ? ", " : "") << raw.faces[f][k];
      os << "]";
    }
    os << "]";
    if (in.offset != 0)
      os << ",\n     \"transform\": {\"translate\": [" << num(in.offset) << ", " << num(-in.offset) << ", "
         << num(in.offset) << "]}";
    if (in.two_sided[m]) os << ",\n     \"material\": {\"two_sided\": true}";
    os << "}";
  }
  os << "\n  ],\n  \"lights\": [";
  if (in.point)
    os << "{\"type\": \"point\", \"position\": [" << num(in.light[0] + in.offset) << ", "
       << num(in.light[1] - in.offset) << ", " << num(in.light[2] + in.offset) << "]}";
  else
    os << "{\"type\": \"sun\", \"direction\": [" << num(in.light[0]) << ", " << num(in.light[1]) << ", "
       << num(in.light[2]) << "]}";
  os << "]\n}\n";
  return os.str();
}

int run_or_abort(int (*entry)(const std::uint8_t*, std::size_t), const std::uint8_t* data, std::size_t size) {
  try {
    return entry(data, size);
  } catch (const FuzzViolation& e) {
    std::fprintf(stderr, "sciagraph fuzz: exact invariant violated: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sciagraph fuzz: unexpected exception: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "sciagraph fuzz: unexpected exception of unknown type\n");
  }
  std::abort();
}

}  // namespace sciagraph::fuzz
