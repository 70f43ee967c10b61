// `sciagraph shadows` — the light pass on a scene file or a mesh, written as SVG, PNG, VTK and JSON
// (--formats: a subset) by outputs/pass_files.h.
#include "commands.h"
#include "common.h"

#include "sciagraph/core/select.h"
#include "sciagraph/io/scene_json.h"
#include "sciagraph/outputs/pass_files.h"
#include "sciagraph/light/occlusion.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sciagraph::tools {

namespace {

struct ShadowsArgs {
  std::string input;
  InputArgs in;
  LightArgs lights;
  ShadingArgs shading;
  std::vector<std::string> receivers;
  std::string out = "out";
  std::string view;
  double scale = 0;
  int png_width = 0;  ///< 0: the SVG's width and scale
  int jobs = 0;  ///< 0: every core
  std::string formats;  ///< --formats, "" = all
  bool serial = false, quiet = false;
};

int run(const ShadowsArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const Formats formats = parse_formats(a.formats);
  // A CityJSON file alone keeps its integer grid as the scene's coordinates (io/load.h
  // grid_units: every exact step on small integers) unless an option gives positions in scene
  // coordinates: a point light, a receivers box. The outputs are in real units either way.
  bool positions = !a.lights.points.empty();
  for (const auto& s : a.receivers)
    for (const FaceSelector& f : parse_face_selectors(s, "--receivers")) positions |= f.kind == FaceSelector::Kind::Box;
  io::SceneFile sf = load_input(a.input, a.in, !positions);
  const double reading = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Scene& scene = sf.scene;
  add_lights(scene, a.lights);
  apply_shading(scene, a.shading);
  if (scene.lights.empty())
    throw InputError(a.input, "lights", "no light: give --sun X,Y,Z, --sun-angles AZ,ALT or --point X,Y,Z, or lights in the scene file");
  for (const auto& d : scene.diagnostics)
    if (!a.quiet) std::cerr << "note: " << d.where << ": " << d.what << "\n";

  OcclusionOptions opt;
  opt.parallel = !a.serial;
  opt.jobs = a.serial ? 1 : a.jobs;
  opt.receivers = receiver_mask(scene, a.receivers);  // empty: every face
  std::vector<OcclusionMap> maps;
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    if (!a.quiet && scene.faces.size() > 2000) {
      opt.progress = [&, l](long long done, long long total) {
        std::cerr << "\rlight " << l + 1 << "/" << scene.lights.size() << ": " << done << "/" << total
                  << " receivers" << std::flush;
        if (done == total) std::cerr << "\n";
      };
    }
    maps.push_back(compute_shadows(scene, static_cast<int>(l), opt));
  }

  const auto tw = std::chrono::steady_clock::now();
  outputs::ShadowFiles files;
  files.formats = formats;
  files.svg = outputs::shadow_svg_options(sf, a.view, a.scale, std::filesystem::path(a.input).filename().string());
  files.png_width = a.png_width;
  files.jobs = a.serial ? 1 : a.jobs;
  const std::vector<std::string> wrote = outputs::write_shadow_files(a.out, scene, maps, files);
  const double writing = std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count();

  long long pairs = 0, shadowed = 0;
  double light_pass = 0;
  int jobs = 1;
  const long long chosen =
      opt.receivers.empty() ? static_cast<long long>(scene.faces.size())
                            : static_cast<long long>(std::count(opt.receivers.begin(), opt.receivers.end(), 1));
  for (const auto& m : maps) {
    jobs = std::max(jobs, m.stats.jobs);
    pairs += m.stats.exact_pairs;
    light_pass += m.stats.seconds_total;
    for (const auto& f : m.faces) shadowed += !f.hidden.empty();
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "shadows: " << scene.faces.size() << " faces" << surfaces_note(scene)
            << (opt.receivers.empty() ? std::string() : " (" + std::to_string(chosen) + " receivers chosen)") << ", "
            << scene.lights.size() << " light(s), " << pairs << " occluding pairs, " << shadowed
            << " face-light pairs with shadow; reading " << reading << " s, light pass " << light_pass << " s (" << jobs
            << (jobs == 1 ? " process" : " processes") << "), writing " << writing << " s, total " << total
            << " s; wrote " << joined(wrote)
            << "\n";
  return finish(0);
}

}  // namespace

std::function<int()> add_shadows_command(CLI::App& app) {
  auto args = std::make_shared<ShadowsArgs>();
  CLI::App* sub = app.add_subcommand("shadows", "exact shadow polygons of every face, per light");
  sub->add_option("input", args->input,
                  "scene file (.json), mesh (.obj .off .ply .stl), CityJSON (.city.json) or GeoJSON (.geojson)")
      ->required();
  add_input_options(sub, args->in);
  add_light_options(sub, args->lights);
  add_shading_options(sub, args->shading);
  add_receiver_options(sub, args->receivers);
  sub->add_option("-o,--out", args->out, "output directory")->capture_default_str();
  sub->add_option("--view", args->view, "SVG view: plan front back left right oblique");
  sub->add_option("--scale", args->scale, "SVG pixels per unit of length of the input (0 = fit)");
  sub->add_option("--png-width", args->png_width,
                  "PNG width in pixels, drawing fitted (default: the SVG's width and scale)")
      ->check(CLI::Range(1, 1 << 16));
  add_jobs_option(sub, args->jobs);
  add_formats_option(sub, args->formats);
  sub->add_flag("--serial", args->serial, "one process, one thread (the same as --jobs 1)");
  sub->add_flag("-q,--quiet", args->quiet, "no progress or notes");
  return [args]() { return run(*args); };
}

}  // namespace sciagraph::tools
