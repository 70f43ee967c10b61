#include "common.h"
#include "commands.h"

#include <cstdio>
#include <cstdlib>

#include "sciagraph/core/error.h"
#include "sciagraph/core/select.h"
#include "sciagraph/io/load.h"
#include "sciagraph/study/standards.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/camera_overrides.h"

#include <cmath>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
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

Light sun_from_text(const std::string& s, const std::string& name) {
  Light l = sun_from_direction(parse_triple(s, "--sun"), name);  // checks: three finite numbers, not all zero
  std::stringstream ss(s);
  std::string item;
  FT c[3];
  for (int k = 0; k < 3 && std::getline(ss, item, ','); ++k)
    if (!study::rational_of_decimal(item, c[k])) return l;
  if (CGAL::is_zero(c[0]) && CGAL::is_zero(c[1]) && CGAL::is_zero(c[2])) return l;
  l.direction = Vector3(c[0], c[1], c[2]);
  return l;
}

void add_jobs_option(CLI::App* sub, int& jobs) {
  sub->add_option("-j,--jobs", jobs,
                  "processes for the light pass's exact work and for writing the outputs side by side "
                  "(0 = every core for the pass, small scenes use one, and one process for the outputs)")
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

io::SceneFile load_input(const std::string& path, const InputArgs& a, bool grid_units) {
  io::LoadOptions opt;
  opt.grid_units = grid_units;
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
  sub->add_option("--sun", a.suns, "direction toward the sun X,Y,Z, decimals read exactly (repeatable)");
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

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string surfaces_note(const Scene& scene) {
  if (scene.surfaces.empty()) return "";
  long long faces = 0;
  for (const Mesh& m : scene.meshes)
    if (m.surface >= 0) faces += m.face_count;
  const std::size_t k = scene.surfaces.size();
  return " (" + std::to_string(k) + " algebraic surface" + (k == 1 ? "" : "s") + " as tessellations: " +
         std::to_string(faces) + " faces)";
}

void add_lights(Scene& scene, const LightArgs& a) {
  int n = 0;
  for (const auto& s : a.suns)
    scene.lights.push_back(sun_from_text(s, "sun" + std::to_string(n++)));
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

void add_camera_options(CLI::App* sub, CameraArgs& a) {
  sub->add_option("--camera", a.camera,
                  "preset camera fitted to the scene: plan front back left right isometric oblique perspective "
                  "(default: the scene file's camera, else perspective)");
  sub->add_option("--eye", a.eye, "perspective: eye X,Y,Z");
  sub->add_option("--target", a.target, "perspective: point looked at X,Y,Z");
  sub->add_option("--up", a.up, "up vector X,Y,Z");
  sub->add_option("--fov", a.fov, "perspective: vertical field of view, degrees")->check(CLI::Range(1e-6, 179.999999));
  sub->add_option("--parallel", a.parallel, "parallel camera along direction X,Y,Z (fitted to the scene)");
  sub->add_option("--width", a.width, "image width, pixels")->check(CLI::Range(1, 100000));
  sub->add_option("--height", a.height, "image height, pixels")->check(CLI::Range(1, 100000));
}

CameraSpec resolve_camera(const CameraArgs& a, const Scene& scene) {
return sciagraph::resolve_camera(a.camera, camera_overrides(a), scene);
}

CameraOverrides camera_overrides(const CameraArgs& a) {
  CameraOverrides o;
  if (!a.eye.empty()) o.eye = parse_triple(a.eye, "--eye");
  if (!a.target.empty()) o.target = parse_triple(a.target, "--target");
  if (!a.up.empty()) o.up = parse_triple(a.up, "--up");
  if (!a.parallel.empty()) o.parallel = parse_triple(a.parallel, "--parallel");
  o.fov_deg = a.fov;
  o.width = a.width;
  o.height = a.height;
  return o;
}

CameraSpec override_camera(const CameraArgs& a, CameraSpec c) {
  return apply_camera_overrides(c, camera_overrides(a));
}

std::function<void(long long, long long)> view_progress(std::size_t nl) {
  auto pass = std::make_shared<int>(0);
  return [pass, nl](long long done, long long total) {
    if (*pass == 0)
      std::cerr << "\rview pass: " << done << "/" << total << " faces" << std::flush;
    else
      std::cerr << "\rlight " << *pass << "/" << nl << " (visible faces): " << done << "/" << total << std::flush;
    if (done == total) {
      std::cerr << "\n";
      ++*pass;
    }
  };
}

void add_encode_options(CLI::App* sub, RenderArgs& a) {
  sub->add_option("--exposure", a.exposure, "linear scale before the tone map")->capture_default_str();
  sub->add_option("--tone-map", a.tone_map, "clamp or reinhard")->capture_default_str();
  sub->add_option("--white", a.white, "Reinhard: the linear value shown as white")->capture_default_str();
  sub->add_option("--bits", a.bits, "PNG bits per channel: 8 or 16")->capture_default_str();
  sub->add_flag("--linear", a.linear, "write linear values (no sRGB transfer function)");
  sub->add_option("--background", a.background, "background colour R,G,B (sRGB bytes)")->capture_default_str();
  sub->add_flag("--no-textures", a.no_textures, "ignore the materials' textures");
  sub->add_option("--threads", a.threads, "shading threads (0 = every core)")->capture_default_str();
}

void add_render_options(CLI::App* sub, RenderArgs& a) {
  sub->add_option("--shading", a.shading, "PNG shading: flat, gouraud or phong")->capture_default_str();
  sub->add_option("--antialias", a.antialias,
                  "PNG antialiasing: analytic (exact pixel coverage of the regions), none (pixel centres), ss2..ss16 "
                  "(n x n samples)")
      ->capture_default_str();
  sub->add_option("--crease", a.crease, "Gouraud/Phong: edges sharper than this (degrees) stay sharp")
      ->capture_default_str();
  add_encode_options(sub, a);
  sub->add_flag("--no-transparency", a.no_transparency, "transparent faces (kp > 0) hide what is behind them");
  sub->add_flag("--light-through", a.light_through,
                "light passes through transparent faces, attenuated by kp (lighter shadows of glass; one light "
                "pass per pane)");
}

shade::RenderOptions render_options(const RenderArgs& a) {
  shade::RenderOptions o;
  o.shading = shade::parse_shading(a.shading, "--shading");
  o.antialias = shade::parse_antialias(a.antialias, o.samples, "--antialias");
  o.tone_map = shade::parse_tone_map(a.tone_map, "--tone-map");
  o.crease_deg = a.crease;
  o.exposure = a.exposure;
  o.white = a.white;
  o.bits = a.bits;
  o.srgb = !a.linear;
  o.textures = !a.no_textures;
  o.transparency = !a.no_transparency;
  o.threads = a.threads;
  const Vec3d bg = parse_triple(a.background, "--background");
  for (int c = 0; c < 3; ++c) {
    if (!(bg[c] >= 0 && bg[c] <= 255)) throw InputError("", "--background " + a.background, "components must be in [0, 255]");
    o.background[c] = static_cast<std::uint8_t>(std::lround(bg[c]));
  }
  if (!(o.exposure > 0)) throw InputError("", "--exposure", "must be > 0");
  if (o.bits != 8 && o.bits != 16) throw InputError("", "--bits", "must be 8 or 16");
  if (!(o.crease_deg >= 0 && o.crease_deg <= 180)) throw InputError("", "--crease", "must be in [0, 180] degrees");
  return o;
}

int run_command_line(CLI::App& app, int argc, char** argv,
                     const std::vector<std::pair<const char*, std::function<int()>>>& commands) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
  } catch (const InputError& e) {
    std::cerr << "sciagraph: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sciagraph: internal error: " << e.what() << "\n";
    return 3;
  }
  return 1;
}

int finish(int code) {
#if defined(__SANITIZE_ADDRESS__)
  return code;
#else
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
#endif
}

}  // namespace sciagraph::tools
