#include "common.h"

#include "sciagraph/core/error.h"
#include "sciagraph/core/select.h"
#include "sciagraph/io/load.h"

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

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the output directory (" + ec.message() + ")");
}

void add_jobs_option(CLI::App* sub, int& jobs) {
  sub->add_option("-j,--jobs", jobs,
                  "processes for the light pass's exact work and for writing the outputs side by side "
                  "(0 = every core; small scenes use one for the pass)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

void add_input_options(CLI::App* sub, InputArgs& a) {
  sub->add_option("--lod", a.lod, "CityJSON: read geometries of this LoD (default: each object's highest)");
  sub->add_option("--types", a.types, "CityJSON: read only the geometry of these CityObject types (comma-separated)")
      ->delimiter(',');
  sub->add_option("--height-attribute", a.height, "GeoJSON: the feature property holding the height")
      ->capture_default_str();
  sub->add_option("--ground-attribute", a.ground, "GeoJSON: the feature property holding the ground level (default 0)");
}

io::SceneFile load_input(const std::string& path, const InputArgs& a) {
  io::LoadOptions opt;
  opt.lod = a.lod;
  opt.types = a.types;
  opt.height = a.height;
  opt.ground = a.ground;
  return io::load_input(path, opt);
}

void add_receiver_options(CLI::App* sub, std::vector<std::string>& selectors) {
  sub->add_option("--receivers", selectors,
                  "compute only these faces (repeatable, comma-separated): id:ID (a CityObject and its parts), "
                  "type:TYPE, semantic:NAME (e.g. RoofSurface), box:XMIN,YMIN,XMAX,YMAX (scene coordinates); "
                  "kinds combine with AND, the same kind with OR")
      ->allow_extra_args(false);
}

std::vector<char> receiver_mask(const Scene& scene, const std::vector<std::string>& selectors) {
  if (selectors.empty()) return {};
  std::vector<FaceSelector> sel;
  for (const auto& s : selectors)
    for (FaceSelector& f : parse_face_selectors(s, "--receivers")) sel.push_back(std::move(f));
  return select_faces(scene, sel, "--receivers");
}

void add_light_options(CLI::App* sub, LightArgs& a) {
  sub->add_option("--sun", a.suns, "direction toward the sun X,Y,Z (repeatable)");
  sub->add_option("--sun-angles", a.sun_angles, "sun azimuth,altitude in degrees (repeatable)");
  sub->add_option("--point", a.points, "point light position X,Y,Z (repeatable)");
}

void add_shading_options(CLI::App* sub, ShadingArgs& a) {
  sub->add_option("--ambient", a.ambient, "ambient intensity It (default: the scene file's shading.ambient, else 1)")
      ->check(CLI::Range(0.0, 1e300));
  sub->add_option("--d0", a.d0, "d0 of the point lights' d + d0 (default: the scene file's shading.d0, else 1)")
      ->check(CLI::Range(0.0, 1e300));
}

void apply_shading(Scene& scene, const ShadingArgs& a) {
  if (a.ambient >= 0) scene.ambient = a.ambient;
  if (a.d0 >= 0) scene.d0 = a.d0;
}

void add_formats_option(CLI::App* sub, std::string& formats) {
  sub->add_option("--formats", formats, "outputs to write, comma-separated: svg,png,vtp,json (default all)");
}

Formats parse_formats(const std::string& s) {
  if (s.empty()) return Formats{};
  Formats f{false, false, false, false};
  std::stringstream ss(s);
  std::string name;
  bool any = false;
  while (std::getline(ss, name, ',')) {
    if (name == "svg") f.svg = true;
    else if (name == "png") f.png = true;
    else if (name == "vtp") f.vtp = true;
    else if (name == "json") f.json = true;
    else throw InputError("", "--formats " + s, "unknown format '" + name + "' (expected svg, png, vtp, json)");
    any = true;
  }
  if (!any) throw InputError("", "--formats " + s, "no format named (expected svg, png, vtp, json)");
  return f;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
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
