// io/load.cpp — any input as a scene (see io/load.h).
#include "sciagraph/io/load.h"

#include "sciagraph/core/error.h"
#include "sciagraph/io/cityjson.h"
#include "sciagraph/io/geojson.h"
#include "sciagraph/io/mesh.h"

#include "io/exact_frame.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <memory>

namespace sciagraph::io {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Does the scene already hold a city model (then its origin is fixed)? City meshes always have a
// type: CityJSON requires one per object, GeoJSON meshes are "Footprint" or "Ground".
bool has_city_mesh(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return !m.object_type.empty(); });
}

// The model's meshes, the frame from local to scene coordinates and what the reader reported.
struct CityInput {
  std::vector<RawMesh> meshes;
  std::string crs;
  Vec3d origin{0, 0, 0};  // the offset that makes the frame's translation exact (the model's real origin)
  std::vector<Diagnostic> diagnostics;
  std::function<FrameMap(const Vec3d&)> frame;  // local -> real − offset
  // CityJSON with one scale on every axis: local + grid_shift = the file's integers, and
  // real = grid_unit · (local + grid_shift) + grid_origin exactly (LoadOptions::grid_units).
  bool grid = false;
  double grid_unit = 1;
  Vec3d grid_shift{0, 0, 0}, grid_origin{0, 0, 0};
};

CityInput read_city(const std::string& path, const LoadOptions& opt) {
  CityInput in;
  CityReadOptions co;
  co.lod = opt.lod;
  co.types = opt.types;
  auto model = std::make_shared<CityModel>(read_cityjson(path, co));
  in.meshes = to_meshes(*model);
  in.crs = model->crs;
  in.origin = real_origin(*model);
  in.diagnostics = model->diagnostics;
  if (in.meshes.empty()) {
    std::string why = "the file has no surface geometry";
    if (!opt.lod.empty()) why = "no CityObject has a surface geometry with LoD " + opt.lod + " (option lod)";
    else if (!opt.types.empty()) why = "no CityObject of the types asked has surface geometry (option types)";
    throw InputError(path, "", "no surface to add to the scene: " + why);
  }
  model->vertices.clear();  // the meshes have their own copies
  model->surfaces.clear();
  in.frame = [model](const Vec3d& offset) { return local_to_real(*model, offset); };
  const auto& sc = model->scale;
  in.grid = model->has_transform && sc[0] == sc[1] && sc[1] == sc[2] && sc[0] > 0;
  in.grid_unit = sc[0];
  in.grid_shift = model->origin;
  in.grid_origin = model->translate;
  return in;
}

CityInput read_footprints(const std::string& path, const LoadOptions& opt) {
  CityInput in;
  GeoReadOptions go;
  go.height = opt.height;
  go.ground = opt.ground;
  go.ground_plane = opt.ground_plane;
  go.margin = opt.margin;
  GeoModel model = read_geojson(path, go);
  if (model.meshes.empty())
    throw InputError(path, "", "no surface to add to the scene: no feature was extruded (height property \"" +
                                   opt.height + "\"; see the diagnostics of the reader)");
  in.meshes = std::move(model.meshes);
  in.crs = model.crs;
  in.origin = model.origin;
  in.diagnostics = std::move(model.diagnostics);
  const Vec3d origin = model.origin;
  in.frame = [origin](const Vec3d& offset) {
    GeoModel m;
    m.origin = origin;
    return local_to_real(m, offset);
  };
  return in;
}

}  // namespace

bool is_mesh_file(const std::string& p) {
  const std::string ext = lower_extension(p);
  return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl";
}

InputKind input_kind(const std::string& path) {
  if (is_mesh_file(path)) return InputKind::Mesh;
  if (is_cityjson(path)) return InputKind::CityJSON;
  if (is_geojson(path)) return InputKind::GeoJSON;
  const std::string ext = lower_extension(path);
  if (ext == ".json") return InputKind::Scene;
  throw InputError(path, "", "unknown input extension '" + ext +
                                 "' (a scene .json, CityJSON .city.json, GeoJSON .geojson, or a mesh .obj .off .ply .stl)");
}

int add_city_file(Scene& scene, const std::string& path, const LoadOptions& opt, const Material& material,
                  const Transform& xf) {
  const bool city = is_cityjson(path);
  CityInput in = city ? read_city(path, opt) : read_footprints(path, opt);
  const std::size_t first_diag = scene.diagnostics.size();

  std::vector<Diagnostic> notes = in.diagnostics;
  Transform t;  // local -> scene coordinates
  bool mirror = false;
  if (opt.grid_units && in.grid && scene.meshes.empty() && xf.is_identity()) {
    // Alone in the scene with one scale on every axis: the file's integer grid as coordinates.
    t.t = in.grid_shift;  // local + shift = the file's integers (exact: integers below 2^53)
    scene.origin = in.grid_origin;
    scene.unit = in.grid_unit;
    scene.crs = in.crs;
  } else {
    // The origin: this model's own, or the scene's when a city model is there already.
    const bool first = !has_city_mesh(scene);
    const Vec3d offset = first ? in.origin : scene.origin;
    const FrameMap frame = in.frame(offset);
    if (!frame.exact)
      notes.push_back({path, std::string(first ? "the translation to the model's real origin"
                                               : "the translation to the scene's origin (set by an earlier city model)") +
                                 " is not a double: rounded to the nearest"});
    if (first) {
      scene.origin = offset;
      scene.crs = in.crs;
    } else if (in.crs != scene.crs) {
      notes.push_back({path, "CRS \"" + in.crs + "\" differs from the scene's \"" + scene.crs +
                                 "\" (coordinates are combined as they are)"});
    }

    // The frame, then xf, as one affine map.
    t = frame.transform;
    if (!xf.is_identity()) {
      const Vec3d scale{frame.transform.A[0], frame.transform.A[4], frame.transform.A[8]};
      if (!frame::compose_affine(xf.A, xf.t, scale, frame.transform.t, t.A, t.t))
        notes.push_back({path, "transform composed with the model's frame: entries rounded to the nearest doubles"});
      mirror = frame::determinant_sign(xf.A) < 0;
    }
  }

  for (RawMesh& raw : in.meshes) {
    raw.lenient = true;  // real data: a self-intersecting ring is dropped and reported
    if (mirror) {
      for (auto& f : raw.faces) std::reverse(f.begin(), f.end());
      for (auto& hs : raw.holes)
        for (auto& h : hs) std::reverse(h.begin(), h.end());
    }
    add_mesh(scene, raw, material, t);
  }
  scene.diagnostics.insert(scene.diagnostics.begin() + static_cast<long>(first_diag), notes.begin(), notes.end());
  return static_cast<int>(in.meshes.size());
}

SceneFile load_input(const std::string& path, const LoadOptions& opt) {
  SceneFile sf;
  switch (input_kind(path)) {
    case InputKind::Mesh: add_mesh(sf.scene, read_mesh(path)); break;
    case InputKind::CityJSON:
    case InputKind::GeoJSON: add_city_file(sf.scene, path, opt); break;
    case InputKind::Scene: {
      LoadOptions entries = opt;
      entries.grid_units = false;  // a scene file's lights, cameras and meshes are in real units
      sf = read_scene(path, entries);
      break;
    }
  }
  return sf;
}

}  // namespace sciagraph::io
