#include "common.h"

#include "sciagraph/core/error.h"
#include "sciagraph/io/cityjson.h"
#include "sciagraph/io/geojson.h"
#include "sciagraph/io/mesh.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

namespace sciagraph::tools {

Vec3d parse_triple(const std::string& s, const std::string& opt) {
  Vec3d v{};
  std::stringstream ss(s);
  std::string item;
  int k = 0;
  while (std::getline(ss, item, ',')) {
    if (k >= 3) throw InputError("", opt + " " + s, "expected three comma-separated numbers");
    try {
      std::size_t used = 0;
      v[k] = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("", opt + " " + s, "'" + item + "' is not a number");
    }
    ++k;
  }
  if (k != 3) throw InputError("", opt + " " + s, "expected three comma-separated numbers");
  return v;
}

bool is_mesh_file(const std::string& p) {
  std::string ext = std::filesystem::path(p).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl";
}

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the output directory (" + ec.message() + ")");
}

void add_jobs_option(CLI::App* sub, int& jobs) {
  sub->add_option("-j,--jobs", jobs,
                  "processes for the light pass's exact work (0 = every core; small scenes use one)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

namespace {

// A CityJSON model as a scene: one mesh per CityObject with surfaces, in metres relative to the
// model's real origin (real = scene + origin, exactly: io/cityjson.h, local_to_real).
void add_city_model(const std::string& path, Scene& scene) {
  const io::CityModel model = io::read_cityjson(path);
  const io::FrameMap frame = io::local_to_real(model, io::real_origin(model));
  const io::CityMeshes cm = io::to_meshes(model);
  for (RawMesh raw : cm.meshes) {
    raw.lenient = true;  // real data: a self-intersecting ring is dropped and reported
    add_mesh(scene, raw, Material{}, frame.transform);
  }
  scene.diagnostics.insert(scene.diagnostics.begin(), model.diagnostics.begin(), model.diagnostics.end());
}

// GeoJSON footprints extruded to prisms on a ground plane, relative to the model's origin.
void add_footprints(const std::string& path, Scene& scene) {
  io::GeoReadOptions opt;
  opt.ground_plane = true;
  const io::GeoModel model = io::read_geojson(path, opt);
  for (RawMesh raw : model.meshes) {
    raw.lenient = true;
    add_mesh(scene, raw);
  }
  scene.diagnostics.insert(scene.diagnostics.begin(), model.diagnostics.begin(), model.diagnostics.end());
}

}  // namespace

io::SceneFile load_input(const std::string& path) {
  io::SceneFile sf;
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (is_mesh_file(path)) {
    RawMesh raw = io::read_mesh(path);
    add_mesh(sf.scene, raw);
  } else if (io::is_cityjson(path)) {
    add_city_model(path, sf.scene);
  } else if (io::is_geojson(path)) {
    add_footprints(path, sf.scene);
  } else if (ext == ".json") {
    sf = io::read_scene(path);
  } else {
    throw InputError(path, "", "unknown input extension '" + ext +
                                   "' (a scene .json, CityJSON .city.json, GeoJSON .geojson, or a mesh .obj .off .ply .stl)");
  }
  return sf;
}

void add_light_options(CLI::App* sub, LightArgs& a) {
  sub->add_option("--sun", a.suns, "direction toward the sun X,Y,Z (repeatable)");
  sub->add_option("--sun-angles", a.sun_angles, "sun azimuth,altitude in degrees (repeatable)");
  sub->add_option("--point", a.points, "point light position X,Y,Z (repeatable)");
}

void add_lights(Scene& scene, const LightArgs& a) {
  int n = 0;
  for (const auto& s : a.suns)
    scene.lights.push_back(sun_from_direction(parse_triple(s, "--sun"), "sun" + std::to_string(n++)));
  for (const auto& s : a.sun_angles) {
    if (std::count(s.begin(), s.end(), ',') != 1)
      throw InputError("", "--sun-angles " + s, "expected two comma-separated numbers: azimuth,altitude in degrees");
    Vec3d v = parse_triple(s + ",0", "--sun-angles " + s + " (azimuth,altitude)");
    scene.lights.push_back(sun_from_angles(v[0], v[1], "sun" + std::to_string(n++)));
  }
  n = 0;
  for (const auto& s : a.points)
    scene.lights.push_back(point_light(parse_triple(s, "--point"), 1.0, "point" + std::to_string(n++)));
}

}  // namespace sciagraph::tools
