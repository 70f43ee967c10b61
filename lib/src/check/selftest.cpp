// The degenerate-scene suite and the near-degenerate stress families (see selftest.h).
//
// Variants are built on the JSON of each case file (a "transform" added to every mesh, meshes and
// faces reversed, faces replaced by their triangles) and read back through io::parse_scene, so
// they exercise the reader as well; lights are then moved exactly in the Scene. Each variant
// keeps, for every raw face it contains, where that face came from in the base case, so that
// per-face answers can be compared across reorderings and splits.
#include "sciagraph/check/selftest.h"
#include "sciagraph/check/invariants.h"

#include "sciagraph/core/generate.h"

#include "sciagraph/io/scene_json.h"
#include "sciagraph/core/polygons.h"
#include "sciagraph/light/occlusion.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <tuple>

#ifndef SCIAGRAPH_DEFAULT_DATA_DIR
#define SCIAGRAPH_DEFAULT_DATA_DIR "data"
#endif

namespace sciagraph {

namespace fs = std::filesystem;
using json = nlohmann::json;


std::string default_data_dir() { return SCIAGRAPH_DEFAULT_DATA_DIR; }

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


// Failure sink shared by the suite and the stress families.
struct Sink {
  int failed = 0;
  long long points = 0, on_boundary = 0, disagreements = 0;
  std::vector<std::string> messages;
  void fail(const std::string& m) {
    ++failed;
    if (messages.size() < 8) messages.push_back(m);
  }
  void disagree(const std::string& m) {
    ++disagreements;
    if (messages.size() < 8) messages.push_back(m);
  }
};

// The map invariants (check/invariants.h) into a sink: K points per face, K/2 per piece.
void check_map(const Scene& scene, const OcclusionMap& map, const Light& light, int K, std::mt19937& rng,
               const std::string& where, Sink& sink) {
  MapCheck mc;
  mc.on_failure = [&](const std::string& m) { sink.fail(m); };
  mc.on_disagreement = [&](const std::string& m) { sink.disagree(m); };
  check_map(scene, map, light, MapCheckOptions{K, std::max(1, K / 2), true}, rng, where, mc);
  sink.points += mc.points;
  sink.on_boundary += mc.on_boundary;
}

// The same map from the light pass's other code paths: generic per-face casts instead of convex
// hulls, generic Polygon_set_2 instead of the convex-receiver shortcuts, early stop on cover, the
// exact overlap test without its interval pre-test. The
// answers must be identical (states, exact areas, regions as sets), so a bug shows which path.
void check_paths(const Scene& scene, const OcclusionMap& map, int light, const std::string& where, Sink& sink) {
  struct Alt {
    const char* name;
    OcclusionOptions opt;
  };
  std::vector<Alt> alts(4);
  alts[0].name = "convex_hulls=false";
  alts[0].opt.convex_hulls = false;
  alts[1].name = "fast_booleans=false";
  alts[1].opt.fast_booleans = false;
  alts[2].name = "early_cover=true";
  alts[2].opt.early_cover = true;
  alts[3].name = "interval_overlaps=false";
  alts[3].opt.interval_overlaps = false;
  for (const Alt& alt : alts) {
    const OcclusionMap other = compute_shadows(scene, light, alt.opt);
    for (std::size_t i = 0; i < scene.faces.size(); ++i) {
      const FaceOcclusion& a = map.faces[i];
      const FaceOcclusion& b = other.faces.at(i);
      const std::string at = where + " [" + alt.name + "]: face " + std::to_string(i);
      if (a.state != b.state) {
        sink.fail(at + ": state " + to_string(b.state) + ", default path " + to_string(a.state));
        continue;
      }
      if (a.hidden_area.planar != b.hidden_area.planar) {
        sink.fail(at + ": shadow area " + rational_string(b.hidden_area.planar) + ", default path " +
                  rational_string(a.hidden_area.planar));
        continue;
      }
      if (!a.hidden.empty() && !is_whole_face(a.hidden, scene.faces[i].polygon) &&
          !CGAL::is_zero(symmetric_difference_area(a.hidden, b.hidden)))
        sink.fail(at + ": the same shadow area but a different region");
    }
  }
}

// ------------------------------------------------------------------------------- variants

struct Variant {
  enum class Kind { AsGiven, Transform, Reverse, Split };
  std::string name;
  Kind kind = Kind::AsGiven;
  std::array<double, 9> A{1, 0, 0, 0, 1, 0, 0, 0, 1};  // exactly representable entries
  std::array<double, 3> t{0, 0, 0};
  FT factor = 1;  // area² factor of the similarity
};

std::vector<Variant> all_variants() {
  std::vector<Variant> v;
  v.push_back({"as given"});
  const int triples[3][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}};
  for (int axis = 0; axis < 2; ++axis)
    for (const auto& tr : triples) {
      const double a = tr[0], b = tr[1], c = tr[2];
      Variant x;
      x.name = std::string(axis == 0 ? "rot-z " : "rot-x ") + std::to_string(tr[0]) + "-" + std::to_string(tr[1]) +
               "-" + std::to_string(tr[2]);
      x.kind = Variant::Kind::Transform;
      if (axis == 0) x.A = {a, -b, 0, b, a, 0, 0, 0, c};
      else x.A = {c, 0, 0, 0, a, -b, 0, b, a};
      const FT cc = FT(tr[2]) * FT(tr[2]);
      x.factor = cc * cc;
      v.push_back(x);
    }
  for (int k : {-20, 20}) {
    Variant x;
    x.name = "scale 2^" + std::to_string(k);
    x.kind = Variant::Kind::Transform;
    const double s = std::ldexp(1.0, k);
    x.A = {s, 0, 0, 0, s, 0, 0, 0, s};
    const FT s2 = FT(s) * FT(s);
    x.factor = s2 * s2;
    v.push_back(x);
  }
  {
    Variant x;
    x.name = "scale 3";
    x.kind = Variant::Kind::Transform;
    x.A = {3, 0, 0, 0, 3, 0, 0, 0, 3};
    x.factor = 81;
    v.push_back(x);
  }
  for (double o : {1e6, 1e7}) {
    Variant x;
    x.name = o == 1e6 ? "offset 1e6" : "offset 1e7";
    x.kind = Variant::Kind::Transform;
    x.t = {o, -o, o};
    v.push_back(x);
  }
  v.push_back({"reverse", Variant::Kind::Reverse});
  v.push_back({"split", Variant::Kind::Split});
  return v;
}

// Where a raw face of a variant came from: a base face directly (split), or a base (mesh, raw
// face) whose parts match by index.
struct RawOrigin {
  int mesh = -1, raw = -1, base_face = -1;
};

struct Built {
  std::string text;
  std::vector<std::vector<RawOrigin>> origin;  // [mesh][raw face]
};

int raw_face_count(const json& mesh) { return mesh.contains("faces") ? static_cast<int>(mesh["faces"].size()) : -1; }

Built build_variant(const json& root, const Variant& v, const Scene* base) {
  json j = root;
  Built out;
  json& meshes = j["meshes"];
  const int M = static_cast<int>(meshes.size());
  out.origin.resize(M);
  auto identity_origin = [&](int m, int from, int n) {
    out.origin[m].resize(std::max(0, n));
    for (int r = 0; r < n; ++r) out.origin[m][r] = {from, r, -1};
  };
  switch (v.kind) {
    case Variant::Kind::AsGiven:
    case Variant::Kind::Transform:
      for (int m = 0; m < M; ++m) {
        if (v.kind == Variant::Kind::Transform) {
          if (meshes[m].contains("transform"))
            throw InputError("", "meshes[" + std::to_string(m) + "].transform",
                             "case files must not carry transforms (the variants add theirs)");
          meshes[m]["transform"] = {{"matrix", v.A}, {"translate", v.t}};
        }
        identity_origin(m, m, raw_face_count(meshes[m]));
      }
      break;
    case Variant::Kind::Reverse: {
      std::reverse(meshes.begin(), meshes.end());
      for (int m = 0; m < M; ++m) {
        const int from = M - 1 - m;
        const int n = raw_face_count(meshes[m]);
        out.origin[m].resize(std::max(0, n));
        if (n > 0) {
          std::reverse(meshes[m]["faces"].begin(), meshes[m]["faces"].end());
          for (int r = 0; r < n; ++r) out.origin[m][r] = {from, n - 1 - r, -1};
        }
      }
      break;
    }
    case Variant::Kind::Split:
      for (int m = 0; m < M; ++m) {
        const int n = raw_face_count(meshes[m]);
        if (n < 0 || !base || m >= static_cast<int>(base->meshes.size())) {
          identity_origin(m, m, n);
          continue;
        }
        const Mesh& bm = base->meshes[m];
        json faces = json::array();
        const json& old = meshes[m]["faces"];
        for (int r = 0; r < n; ++r) {
          bool any = false;
          for (int b = bm.first_face; b < bm.first_face + bm.face_count; ++b) {
            const Face& f = base->faces[b];
            if (f.face_id != bm.first_face_id + r) continue;
            any = true;
            std::vector<std::array<int, 3>> tris = f.triangles;
            if (tris.empty())
              for (int k = 1; k + 1 < static_cast<int>(f.vidx.size()); ++k) tris.push_back({0, k, k + 1});
            std::vector<int> corners = f.vidx;  // Face::triangles index the corners: holes too
            for (const auto& h : f.hole_vidx) corners.insert(corners.end(), h.begin(), h.end());
            for (const auto& t : tris) {
              faces.push_back({corners[t[0]], corners[t[1]], corners[t[2]]});
              out.origin[m].push_back({-1, -1, b});
            }
          }
          if (!any) {  // a dropped face stays as it was (and is dropped again)
            faces.push_back(old[r]);
            out.origin[m].push_back({m, r, -1});
          }
        }
        meshes[m]["faces"] = faces;
        // A closed claim may not survive the split (two coincident faces triangulated along
        // different diagonals); add_mesh finds the topology from the index lists anyway.
        meshes[m].erase("closed");
      }
      break;
  }
  out.text = j.dump(1);
  return out;
}

void move_lights(Scene& s, const Variant& v) {
  if (v.kind != Variant::Kind::Transform) return;
  FT A[9], t[3];
  for (int i = 0; i < 9; ++i) A[i] = FT(v.A[i]);
  for (int i = 0; i < 3; ++i) t[i] = FT(v.t[i]);
  for (Light& l : s.lights) {
    if (l.is_sun()) {
      const Vector3& d = l.direction;
      FT x[3];
      for (int r = 0; r < 3; ++r) x[r] = A[3 * r] * d.x() + A[3 * r + 1] * d.y() + A[3 * r + 2] * d.z();
      l.direction = Vector3(x[0], x[1], x[2]);
    } else {
      const Point3& p = l.position;
      FT x[3];
      for (int r = 0; r < 3; ++r) x[r] = A[3 * r] * p.x() + A[3 * r + 1] * p.y() + A[3 * r + 2] * p.z() + t[r];
      l.position = Point3(x[0], x[1], x[2]);
    }
  }
}

// Per light, per base face: what the base case answered.
struct BaseAnswer {
  std::vector<std::vector<FaceState>> state;     // [light][face]
  std::vector<std::vector<FT>> lit, shadow;      // planar areas
};

// Compare a variant's answers with the base case's, face by face (similarities only).
void compare_with_base(const Scene& base, const BaseAnswer& ba, const Scene& s, const std::vector<OcclusionMap>& maps,
                       const Built& built, const Variant& v, Sink& sink) {
  std::map<std::tuple<int, int, int>, int> key;  // (mesh, raw face, part) -> base face
  for (std::size_t b = 0; b < base.faces.size(); ++b) {
    const Face& f = base.faces[b];
    key[{f.mesh_id, f.face_id - base.meshes[f.mesh_id].first_face_id, f.part}] = static_cast<int>(b);
  }
  std::vector<int> to_base(s.faces.size(), -1);
  for (std::size_t k = 0; k < s.faces.size(); ++k) {
    const Face& f = s.faces[k];
    const int raw = f.face_id - s.meshes[f.mesh_id].first_face_id;
    if (f.mesh_id >= static_cast<int>(built.origin.size()) || raw >= static_cast<int>(built.origin[f.mesh_id].size())) {
      sink.fail(v.name + ": face " + std::to_string(k) + " has no origin");
      continue;
    }
    const RawOrigin& o = built.origin[f.mesh_id][raw];
    if (o.base_face >= 0) {
      to_base[k] = o.base_face;
    } else {
      auto it = key.find({o.mesh, o.raw, f.part});
      if (it == key.end()) {
        sink.fail(v.name + ": face " + std::to_string(k) + " (id " + std::to_string(f.face_id) +
                  ") matches no face of the base case");
        continue;
      }
      to_base[k] = it->second;
    }
  }
  std::vector<int> count(base.faces.size(), 0);
  for (int b : to_base)
    if (b >= 0) ++count[b];
  for (std::size_t b = 0; b < base.faces.size(); ++b)
    if (count[b] == 0) sink.fail(v.name + ": base face " + std::to_string(b) + " is missing");
  if (v.kind != Variant::Kind::Split)
    for (std::size_t b = 0; b < base.faces.size(); ++b)
      if (count[b] > 1) sink.fail(v.name + ": base face " + std::to_string(b) + " matched twice");

  for (std::size_t l = 0; l < maps.size(); ++l) {
    std::vector<FT> lit(base.faces.size(), FT(0)), shadow(base.faces.size(), FT(0));
    std::vector<FT> scale(base.faces.size(), FT(0));
    std::vector<char> scale_ok(base.faces.size(), 1);
    for (std::size_t k = 0; k < s.faces.size(); ++k) {
      const int b = to_base[k];
      if (b < 0) continue;
      const FaceOcclusion& fs = maps[l].faces[k];
      const std::string at = v.name + ": light " + std::to_string(l) + ": face " + std::to_string(k) +
                             " (base face " + std::to_string(b) + ")";
      if (fs.state != ba.state[l][b])
        sink.fail(at + ": state " + to_string(fs.state) + ", base " + to_string(ba.state[l][b]));
      lit[b] += fs.exposed_area.planar;
      shadow[b] += fs.hidden_area.planar;
      const FT sc = s.faces[k].area_scale_sq();
      if (CGAL::is_zero(scale[b])) scale[b] = sc;
      else if (scale[b] != sc) scale_ok[b] = 0;
    }
    for (std::size_t b = 0; b < base.faces.size(); ++b) {
      if (count[b] == 0) continue;
      const std::string at = v.name + ": light " + std::to_string(l) + ": base face " + std::to_string(b);
      if (!scale_ok[b]) {
        sink.fail(at + ": its pieces lie in different planes");
        continue;
      }
      const FT bs = base.faces[b].area_scale_sq();
      const FT want_sh = ba.shadow[l][b] * ba.shadow[l][b] * bs * v.factor;
      const FT want_lit = ba.lit[l][b] * ba.lit[l][b] * bs * v.factor;
      if (shadow[b] * shadow[b] * scale[b] != want_sh)
        sink.fail(at + ": shadow area² " + rational_string(shadow[b] * shadow[b] * scale[b]) + " != base × factor " +
                  rational_string(want_sh));
      if (lit[b] * lit[b] * scale[b] != want_lit)
        sink.fail(at + ": lit area² " + rational_string(lit[b] * lit[b] * scale[b]) + " != base × factor " +
                  rational_string(want_lit));
    }
  }
}

// NAME.expected.json: exact answers of the base case.
void check_expected(const json& ex, const Scene& s, const std::vector<OcclusionMap>& maps, Sink& sink) {
  if (ex.contains("dropped_faces") && ex["dropped_faces"].get<int>() != s.dropped_faces)
    sink.fail("expected " + std::to_string(ex["dropped_faces"].get<int>()) + " dropped faces, got " +
              std::to_string(s.dropped_faces));
  if (ex.contains("triangulated_faces") && ex["triangulated_faces"].get<int>() != s.triangulated_faces)
    sink.fail("expected " + std::to_string(ex["triangulated_faces"].get<int>()) + " triangulated faces, got " +
              std::to_string(s.triangulated_faces));
  if (!ex.contains("lights")) return;
  for (const auto& le : ex["lights"]) {
    const int li = le.at("light").get<int>();
    if (li < 0 || li >= static_cast<int>(maps.size())) {
      sink.fail("expected answers for light " + std::to_string(li) + ", which the scene does not have");
      continue;
    }
    for (const auto& fe : le.at("faces")) {
      const int id = fe.at("face_id").get<int>();
      const int part = fe.contains("part") ? fe["part"].get<int>() : 0;
      const std::string at = "expected: light " + std::to_string(li) + ": face id " + std::to_string(id) +
                             (part ? "." + std::to_string(part) : std::string());
      auto it = std::find_if(s.faces.begin(), s.faces.end(),
                             [&](const Face& f) { return f.face_id == id && f.part == part; });
      if (it == s.faces.end()) {
        sink.fail(at + ": no such face");
        continue;
      }
      const FaceOcclusion& fs = maps[li].faces[static_cast<std::size_t>(it - s.faces.begin())];
      if (fe.contains("state") && fe["state"].get<std::string>() != to_string(fs.state))
        sink.fail(at + ": state " + to_string(fs.state) + ", expected " + fe["state"].get<std::string>());
      if (fe.contains("shadow_area") && fe["shadow_area"].get<std::string>() != fs.hidden_area.exact_string())
        sink.fail(at + ": shadow area " + fs.hidden_area.exact_string() + ", expected " +
                  fe["shadow_area"].get<std::string>());
      if (fe.contains("lit_area") && fe["lit_area"].get<std::string>() != fs.exposed_area.exact_string())
        sink.fail(at + ": lit area " + fs.exposed_area.exact_string() + ", expected " + fe["lit_area"].get<std::string>());
    }
  }
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void copy_sink(const Sink& k, SelftestVariantResult& r) {
  r.points += k.points;
  r.on_boundary += k.on_boundary;
  r.disagreements += k.disagreements;
  r.failed_invariants += k.failed;
  for (const auto& m : k.messages)
    if (r.failures.size() < 8) r.failures.push_back(m);
}

// A case file read: the scene JSON, its expected answers (if any) and the error it expects.
struct CaseInput {
  json root, expected;
  bool have_expected = false;
  std::string expect_error;
};

// Reads the case; false (with the exception in a result row) when the case is unreadable.
bool read_case(const fs::path& file, SelftestCaseResult& cr, CaseInput& in) {
  SelftestVariantResult setup;
  setup.variant = "as given";
  try {
    in.root = json::parse(read_text(file), nullptr, true, /*ignore_comments=*/true);
    if (in.root.contains("comment") && in.root["comment"].is_string()) cr.comment = in.root["comment"];
    const fs::path ex = file.parent_path() / (cr.name + ".expected.json");
    if (fs::exists(ex)) {
      in.expected = json::parse(read_text(ex));
      in.have_expected = true;
      if (in.expected.contains("error")) in.expect_error = in.expected["error"].get<std::string>();
    }
    if (!in.root.contains("meshes") || !in.root["meshes"].is_array()) throw InputError(cr.file, "meshes", "no mesh array");
  } catch (const std::exception& e) {
    setup.exception = e.what();
    cr.variants.push_back(setup);
    return false;
  }
  return true;
}

// A case that expects an InputError: the variant's scene must raise one with that text.
void check_expected_error(const Built& built, const std::string& origin, const std::string& base_dir,
                          const std::string& expect_error, const Variant& v, SelftestVariantResult& r, Sink& sink) {
  try {
    io::parse_scene(built.text, origin, base_dir);
    sink.fail(v.name + ": no InputError, expected one containing '" + expect_error + "'");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    r.expected_error = msg;
    if (msg.find(expect_error) == std::string::npos)
      sink.fail(v.name + ": InputError '" + msg + "' does not contain '" + expect_error + "'");
  }
}

// The base variant's answer, kept for comparing the transformed variants with it.
void keep_base_answer(const std::vector<OcclusionMap>& maps, BaseAnswer& ba) {
  ba.state.resize(maps.size());
  ba.lit.resize(maps.size());
  ba.shadow.resize(maps.size());
  for (std::size_t l = 0; l < maps.size(); ++l)
    for (const auto& fs : maps[l].faces) {
      ba.state[l].push_back(fs.state);
      ba.lit[l].push_back(fs.exposed_area.planar);
      ba.shadow[l].push_back(fs.hidden_area.planar);
    }
}

// One variant of a case with a scene: every light's map checked (invariants, oracle, other code
// paths), then the expected answers (base variant) or the comparison with the base.
void run_variant(const Built& built, const std::string& origin, const std::string& base_dir, const Variant& v,
                 const CaseInput& in, const SelftestOptions& opt, SelftestCaseResult& cr,
                 std::unique_ptr<Scene>& base, BaseAnswer& ba, SelftestVariantResult& r, Sink& sink) {
  io::SceneFile sf = io::parse_scene(built.text, origin, base_dir);
  Scene& s = sf.scene;
  move_lights(s, v);
  r.faces = static_cast<int>(s.faces.size());
  r.lights = static_cast<int>(s.lights.size());
  if (s.lights.empty()) sink.fail(v.name + ": the case has no light");
  std::mt19937 rng(opt.seed);
  std::vector<OcclusionMap> maps;
  for (std::size_t l = 0; l < s.lights.size(); ++l) {
    maps.push_back(compute_shadows(s, static_cast<int>(l)));
    check_map(s, maps.back(), s.lights[l], opt.points_per_face, rng, v.name + ": light " + std::to_string(l), sink);
    if (opt.paths) check_paths(s, maps.back(), static_cast<int>(l), v.name + ": light " + std::to_string(l), sink);
  }
  if (v.kind == Variant::Kind::AsGiven) {
    cr.faces = r.faces;
    cr.lights = r.lights;
    if (in.have_expected) check_expected(in.expected, s, maps, sink);
    keep_base_answer(maps, ba);
    base = std::make_unique<Scene>(std::move(s));
  } else {
    if (s.dropped_faces != base->dropped_faces)
      sink.fail(v.name + ": " + std::to_string(s.dropped_faces) + " dropped faces, base " +
                std::to_string(base->dropped_faces));
    compare_with_base(*base, ba, s, maps, built, v, sink);
  }
}

SelftestCaseResult run_case(const fs::path& file, const SelftestOptions& opt) {
  SelftestCaseResult cr;
  cr.name = file.stem().string();
  cr.file = file.string();
  CaseInput in;
  if (!read_case(file, cr, in)) return cr;
  const std::string base_dir = file.parent_path().string();
  std::unique_ptr<Scene> base;
  BaseAnswer ba;
  for (const Variant& v : all_variants()) {
    if (v.kind != Variant::Kind::AsGiven && !opt.variants.empty() &&
        std::find(opt.variants.begin(), opt.variants.end(), v.name) == opt.variants.end())
      continue;
    if (v.kind != Variant::Kind::AsGiven && !base && in.expect_error.empty()) break;  // nothing to compare with
    SelftestVariantResult r;
    r.variant = v.name;
    const auto t0 = Clock::now();
    Sink sink;
    try {
      const Built built = build_variant(in.root, v, base.get());
      const std::string origin = cr.name + ".json[" + v.name + "]";
      if (!in.expect_error.empty()) check_expected_error(built, origin, base_dir, in.expect_error, v, r, sink);
      else run_variant(built, origin, base_dir, v, in, opt, cr, base, ba, r, sink);
    } catch (const std::exception& e) {
      r.exception = e.what();
    }
    copy_sink(sink, r);
    r.seconds = since(t0);
    cr.variants.push_back(std::move(r));
  }
  return cr;
}

std::string fmt_time(double s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << s << "s";
  return o.str();
}

}  // namespace

std::vector<std::string> selftest_variant_names() {
  std::vector<std::string> n;
  for (const auto& v : all_variants()) n.push_back(v.name);
  return n;
}

bool SelftestCaseResult::passed() const {
  if (variants.empty()) return false;
  for (const auto& v : variants)
    if (!v.passed()) return false;
  return true;
}

int SelftestReport::passed() const {
  return static_cast<int>(std::count_if(cases.begin(), cases.end(), [](const auto& c) { return c.passed(); }));
}
int SelftestReport::failed() const { return static_cast<int>(cases.size()) - passed(); }

void SelftestReport::print_table(std::ostream& os) const {
  os << std::left << std::setw(28) << "case" << std::right << std::setw(9) << "variants" << std::setw(7) << "faces"
     << std::setw(7) << "lights" << std::setw(9) << "points" << std::setw(7) << "on-bd" << std::setw(9) << "disagree"
     << std::setw(8) << "failed" << std::setw(8) << "except" << std::setw(9) << "time" << "  result\n";
  for (const auto& c : cases) {
    long long pts = 0, bd = 0, dis = 0;
    int failed_inv = 0, exc = 0, ok = 0;
    double t = 0;
    for (const auto& v : c.variants) {
      pts += v.points;
      bd += v.on_boundary;
      dis += v.disagreements;
      failed_inv += v.failed_invariants;
      exc += !v.exception.empty();
      ok += v.passed();
      t += v.seconds;
    }
    const bool err_case = !c.variants.empty() && !c.variants.front().expected_error.empty();
    std::ostringstream var;
    var << ok << "/" << c.variants.size();
    os << std::left << std::setw(28) << c.name << std::right << std::setw(9) << var.str() << std::setw(7)
       << (err_case ? std::string("-") : std::to_string(c.faces)) << std::setw(7)
       << (err_case ? std::string("-") : std::to_string(c.lights)) << std::setw(9) << pts << std::setw(7) << bd
       << std::setw(9) << dis << std::setw(8) << failed_inv << std::setw(8) << exc << std::setw(9) << fmt_time(t)
       << "  " << (c.passed() ? (err_case ? "ok (InputError)" : "ok") : "FAIL") << "\n";
  }
  os << "selftest: " << passed() << " passed, " << failed() << " failed\n";
}

void SelftestReport::print_failures(std::ostream& os) const {
  for (const auto& c : cases)
    for (const auto& v : c.variants) {
      if (v.passed()) continue;
      os << c.name << " [" << v.variant << "]:";
      if (!v.exception.empty()) os << " exception: " << v.exception;
      os << "\n";
      for (const auto& m : v.failures) os << "  " << m << "\n";
      const long long more = v.failed_invariants + v.disagreements - static_cast<long long>(v.failures.size());
      if (more > 0) os << "  (" << more << " more)\n";
    }
}

namespace {

std::vector<fs::path> case_files(const SelftestOptions& opt) {
  const fs::path dir = opt.data_dir.empty() ? fs::path(default_data_dir()) / "degenerate" : fs::path(opt.data_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "", "not a directory of selftest cases");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() != ".json" || (n.size() > 14 && n.substr(n.size() - 14) == ".expected.json")) continue;
    if (!opt.cases.empty() &&
        std::find(opt.cases.begin(), opt.cases.end(), e.path().stem().string()) == opt.cases.end())
      continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string(), "", "no selftest case file (NAME.json) found");
  return files;
}

}  // namespace

SelftestReport run_selftest(const SelftestOptions& opt) {
  const auto t0 = Clock::now();
  SelftestReport rep;
  for (const auto& f : case_files(opt)) {
    if (opt.progress) opt.progress(f.stem().string());
    rep.cases.push_back(run_case(f, opt));
  }
  rep.seconds = since(t0);
  return rep;
}

int for_each_selftest_scene(const SelftestOptions& opt, const SelftestSceneVisitor& visit) {
  int visited = 0;
  for (const auto& f : case_files(opt)) {
    const std::string name = f.stem().string();
    if (opt.progress) opt.progress(name);
    const json root = json::parse(read_text(f), nullptr, true, /*ignore_comments=*/true);
    if (fs::exists(f.parent_path() / (name + ".expected.json")) &&
        json::parse(read_text(f.parent_path() / (name + ".expected.json"))).contains("error"))
      continue;  // a case that must raise an InputError has no scene
    std::unique_ptr<Scene> base;
    for (const Variant& v : all_variants()) {
      if (v.kind != Variant::Kind::AsGiven && !opt.variants.empty() &&
          std::find(opt.variants.begin(), opt.variants.end(), v.name) == opt.variants.end())
        continue;
      const Built built = build_variant(root, v, base.get());
      io::SceneFile sf = io::parse_scene(built.text, name + ".json[" + v.name + "]", f.parent_path().string());
      move_lights(sf.scene, v);
      visit(name, v.name, sf.scene);
      ++visited;
      if (v.kind == Variant::Kind::AsGiven) base = std::make_unique<Scene>(std::move(sf.scene));
    }
  }
  return visited;
}

// -------------------------------------------------------------------------------- stress

namespace {

RawMesh raw_polys(const std::string& name, const std::vector<std::vector<Vec3d>>& faces) {
  return make_polygons(faces, name);
}

RawMesh raw_quad(const std::string& name, double x0, double y0, double x1, double y1, double z, bool down = false) {
  std::vector<Vec3d> q{{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  if (down) std::reverse(q.begin(), q.end());
  return raw_polys(name, {q});
}

struct Expect {
  int face;            // scene face index
  std::string label;   // e.g. "ground shadow"
  FT shadow;           // exact planar shadow area (axis-aligned faces: the 3D area)
  bool main = false;   // printed in the table
};

struct Family {
  std::string name;
  std::function<void(double eps, const FT& e, Scene& s, std::vector<Expect>& ex)> build;
};

// Families where a projected vertex or shadow edge approaches an edge (sun casts).
void edge_families(std::vector<Family>& f) {
  // A vertex approaching an edge in projection. Sun (1,0,4): height h moves by (-h/4, 0). A square
  // [0,4]² at z = 1 and a triangle at z = 2 with apex (2, ∓ε): on the ground the apex approaches
  // the square's edge y = 0 from outside (gap) or crosses it (the tip overlaps).
  for (int sign : {-1, 1}) {
    f.push_back({sign < 0 ? "vertex->edge (gap)" : "vertex->edge (cross)",
                 [sign](double eps, const FT& e, Scene& s, std::vector<Expect>& ex) {
                   add_mesh(s, raw_quad("ground", -8, -8, 8, 8, 0));
                   add_mesh(s, raw_quad("a", 0, 0, 4, 4, 1));
                   add_mesh(s, raw_polys("b", {{{0, -2, 2}, {4, -2, 2}, {2, sign * eps, 2}}}));
                   s.lights.push_back(sun_from_direction({1, 0, 4}));
                   if (sign < 0) {
                     ex.push_back({0, "ground shadow", 20 - 2 * e, true});
                     ex.push_back({1, "a shadow", 0});
                   } else {
                     const FT tip = 2 * e * e / (2 + e);
                     ex.push_back({0, "ground shadow", 20 + 2 * e - tip, true});
                     ex.push_back({1, "a shadow", tip});
                   }
                 }});
  }
  // A shadow edge approaching a face edge. Sun (0,1,4): height h moves by (0, -h/4). Receivers
  // R = [0,4]×[0,4] and G = [-4,0]×[0,4] share the edge x = 0; a caster [∓ε, 2]×[1,3] at z = 2.
  for (int sign : {-1, 1}) {
    f.push_back({sign < 0 ? "shadow edge->face edge (out)" : "shadow edge->face edge (in)",
                 [sign](double eps, const FT& e, Scene& s, std::vector<Expect>& ex) {
                   add_mesh(s, raw_quad("r", 0, 0, 4, 4, 0));
                   add_mesh(s, raw_quad("g", -4, 0, 0, 4, 0));
                   add_mesh(s, raw_quad("c", sign * eps, 1, 2, 3, 2));
                   s.lights.push_back(sun_from_direction({0, 1, 4}));
                   if (sign < 0) {
                     ex.push_back({1, "g shadow", 2 * e, true});
                     ex.push_back({0, "r shadow", 4});
                   } else {
                     ex.push_back({0, "r shadow", 4 - 2 * e, true});
                     ex.push_back({1, "g shadow", 0});
                   }
                 }});
  }
}

// Families where the light approaches a face's plane (sun and point light).
void light_plane_families(std::vector<Family>& f) {
  // The sun approaching a wall's plane. Wall y = 0, x ∈ [0,4], z ∈ [0,2], facing -y; an overhang
  // [1,3]×[-1,0] at z = 3; sun (0, ∓ε, 1). In front (-ε): the wall is lit, the overhang shadows
  // [1,3]×[0,2] of it (3ε <= 1); on the ground the wall casts [0,4]×[0,2ε], the overhang
  // [1,3]×[3ε-1, 3ε], overlapping in 4ε: 2 + 4ε. Behind (+ε): the wall is attached; its cast
  // [0,4]×[-2ε,0] and the overhang's [1,3]×[-1-3ε,-3ε] are disjoint: 2 + 8ε.
  for (int sign : {-1, 1}) {
    f.push_back({sign < 0 ? "sun->face plane (front)" : "sun->face plane (behind)",
                 [sign](double eps, const FT& e, Scene& s, std::vector<Expect>& ex) {
                   add_mesh(s, raw_quad("ground", -8, -8, 8, 8, 0));
                   add_mesh(s, raw_polys("wall", {{{0, 0, 0}, {4, 0, 0}, {4, 0, 2}, {0, 0, 2}}}));
                   add_mesh(s, raw_quad("overhang", 1, -1, 3, 0, 3));
                   s.lights.push_back(sun_from_direction({0, sign * eps, 1}));
                   if (sign < 0) {
                     ex.push_back({0, "ground shadow", 2 + 4 * e, true});
                     ex.push_back({1, "wall shadow", 4});
                   } else {
                     ex.push_back({0, "ground shadow", 2 + 8 * e, true});
                     ex.push_back({1, "wall shadow", 8});
                   }
                   ex.push_back({2, "overhang shadow", 0});
                 }});
  }
  // A point light approaching the ground's plane: light (0,0,ε); a ramp z = x - 1, x ∈ [1,2],
  // |y| <= 1/2, resting on the ground along x = 1. A ground point (x,y) with x >= 1 sees the light
  // through the ramp iff |y| <= (x+ε)/(2(1+ε)): the shadow is a wedge, clipped at x = 8:
  // ∫_1^8 (x+ε)/(1+ε) dx = 7(9+2ε)/(2(1+ε)).
  f.push_back({"point light->face plane (ramp)", [](double eps, const FT& e, Scene& s, std::vector<Expect>& ex) {
                 add_mesh(s, raw_quad("ground", -8, -8, 8, 8, 0));
                 add_mesh(s, raw_polys("ramp", {{{1, -0.5, 0}, {2, -0.5, 1}, {2, 0.5, 1}, {1, 0.5, 0}}}));
                 s.lights.push_back(point_light({0, 0, eps}));
                 ex.push_back({0, "ground shadow", 7 * (9 + 2 * e) / (2 * (1 + e)), true});
               }});
  // A point light approaching a wall's plane: wall x = 0 facing +x, y ∈ [-4,4], z ∈ [0,4]; a
  // shelf [0,1]×[-1,1] at z = 3 facing down; light (ε, 0, 2). A wall point (y,z) is shadowed iff
  // z >= 3 and |y| <= z - 2, for every ε < 1: a trapezoid of area 3.
  f.push_back({"point light->face plane (shelf)", [](double eps, const FT& e, Scene& s, std::vector<Expect>& ex) {
                 add_mesh(s, raw_polys("wall", {{{0, -4, 0}, {0, 4, 0}, {0, 4, 4}, {0, -4, 4}}}));
                 add_mesh(s, raw_quad("shelf", 0, -1, 1, 1, 3, true));
                 s.lights.push_back(point_light({eps, 0, 2}));
                 ex.push_back({0, "wall shadow", 3, true});
                 ex.push_back({1, "shelf shadow", 0});
               }});
}

std::vector<Family> families() {
  std::vector<Family> f;
  edge_families(f);
  light_plane_families(f);
  return f;
}

}  // namespace

int StressReport::passed() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.ok(); }));
}
int StressReport::failed() const { return static_cast<int>(rows.size()) - passed(); }

void StressReport::print_table(std::ostream& os) const {
  os << std::left << std::setw(32) << "family" << std::right << std::setw(8) << "eps" << "  " << std::left
     << std::setw(16) << "quantity" << std::right << std::setw(24) << "exact area" << std::setw(24) << "expected"
     << std::setw(8) << "checks" << std::setw(8) << "points" << std::setw(9) << "disagree" << "  result\n";
  for (const auto& r : rows) {
    std::ostringstream e, a, x, c;
    e << std::setprecision(0) << std::scientific << r.eps;
    a << std::setprecision(17) << r.area;
    x << std::setprecision(17) << r.expected;
    c << (r.checks - r.failed_checks) << "/" << r.checks;
    os << std::left << std::setw(32) << r.family << std::right << std::setw(8) << e.str() << "  " << std::left
       << std::setw(16) << r.quantity << std::right << std::setw(24) << a.str() << std::setw(24) << x.str()
       << std::setw(8) << c.str() << std::setw(8) << r.points << std::setw(9) << r.disagreements << "  "
       << (r.ok() ? "ok" : "FAIL") << "\n";
    if (!r.exception.empty()) os << "    exception: " << r.exception << "\n";
    for (const auto& m : r.failures) os << "    " << m << "\n";
  }
  os << "stress: " << passed() << " passed, " << failed() << " failed\n";
}

namespace {
std::vector<double> stress_eps(const StressOptions& opt) {
  std::vector<double> eps = opt.eps;
  if (eps.empty())
    for (int k = 3; k <= 15; ++k) eps.push_back(std::pow(10.0, -k));
  return eps;
}
}  // namespace

int for_each_stress_scene(const StressOptions& opt, const StressSceneVisitor& visit) {
  int visited = 0;
  for (const Family& fam : families())
    for (double ep : stress_eps(opt)) {
      Scene s;
      std::vector<Expect> ex;
      fam.build(ep, exact(ep), s, ex);
      visit(fam.name, ep, s);
      ++visited;
    }
  return visited;
}

StressReport run_stress(const StressOptions& opt) {
  const auto t0 = Clock::now();
  const std::vector<double> eps = stress_eps(opt);
  StressReport rep;
  for (const Family& fam : families()) {
    for (double ep : eps) {
      StressRow row;
      row.family = fam.name;
      row.eps = ep;
      const auto t1 = Clock::now();
      Sink sink;
      try {
        Scene s;
        std::vector<Expect> ex;
        const FT e = exact(ep);
        fam.build(ep, e, s, ex);
        std::mt19937 rng(opt.seed);
        const OcclusionMap map = compute_shadows(s, 0);
        check_map(s, map, s.lights[0], opt.points_per_face, rng, fam.name, sink);
        for (const Expect& x : ex) {
          ++row.checks;
          const FaceOcclusion& fs = map.faces.at(static_cast<std::size_t>(x.face));
          const bool unit = s.faces[x.face].area_scale_sq() == 1;
          if (x.main) {
            row.quantity = x.label;
            row.area = nearest_double(fs.hidden_area.planar);
            row.expected = nearest_double(x.shadow);
          }
          if (!unit || fs.hidden_area.planar != x.shadow) {
            ++row.failed_checks;
            if (row.failures.size() < 8)
              row.failures.push_back(x.label + " = " + rational_string(fs.hidden_area.planar) + ", expected " +
                                     rational_string(x.shadow));
          }
        }
      } catch (const std::exception& e) {
        row.exception = e.what();
      }
      row.points = sink.points;
      row.disagreements = sink.disagreements;
      row.failed_invariants = sink.failed;
      for (const auto& m : sink.messages)
        if (row.failures.size() < 8) row.failures.push_back(m);
      row.seconds = since(t1);
      rep.rows.push_back(std::move(row));
    }
  }
  rep.seconds = since(t0);
  return rep;
}

}  // namespace sciagraph
