// `sciagraph render` — the raster back end: the exact visible-face map of a camera shaded with the
// lecture's lighting models, shading methods, transparency and textures (shade/render.h), written
// as render.png.
#include "commands.h"
#include "common.h"

#include "sciagraph/core/error.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sciagraph::tools {

namespace {

struct RenderCmdArgs {
  std::string input;
  InputArgs in;
  std::string out = "out";
  CameraArgs cam;
  RenderArgs render;
  ShadingArgs shading;
  LightArgs lights;
  int jobs = 0;
  bool quiet = false;
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string sec(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", t);
  return buf;
}

int run(const RenderCmdArgs& a) {
  const auto t0 = Clock::now();
  shade::RenderOptions ropt = render_options(a.render);
  io::SceneFile sf = load_input(a.input, a.in);
  Scene& scene = sf.scene;
  add_lights(scene, a.lights);
  apply_shading(scene, a.shading);
  ropt.attenuation = attenuation_of(sf);
  if (!a.quiet)
    for (const auto& d : scene.diagnostics) std::cerr << "note: " << d.where << ": " << d.what << "\n";
  if (!a.quiet && scene.lights.empty())
    std::cerr << "note: no light (--sun, --sun-angles, --point or lights in the scene file): ambient shading only\n";
  const Camera camera = make_camera(resolve_camera(a.cam, scene), &scene);
  ViewOptions vo;
  vo.occlusion.jobs = a.jobs;
  vo.transparency = ropt.transparency;
  vo.light_through = a.render.light_through;
  if (!a.quiet && scene.faces.size() > 2000) vo.occlusion.progress = view_progress(scene.lights.size());
  const auto tv = Clock::now();
  const VisibleMap vm = compute_visibility(scene, camera, vo);
  const double t_view = since(tv);
  make_output_dir(a.out);
  const std::string path = (std::filesystem::path(a.out) / "render.png").string();
  if (!a.quiet && static_cast<long long>(camera.width) * camera.height > 4'000'000)
    std::cerr << "shading " << camera.width << "x" << camera.height << " ...\n";
  const auto tr = Clock::now();
  const shade::RenderStats st = write_render_png(path, scene, camera, vm, ropt);
  const double t_render = since(tr);
  const char* aa = ropt.antialias == shade::Antialias::Analytic ? "analytic coverage"
                   : ropt.antialias == shade::Antialias::None   ? "pixel centres"
                                                                 : "supersampled";
  std::cout << "render: " << scene.faces.size() << " faces" << surfaces_note(scene) << ", " << camera.width << "x" << camera.height << " "
            << (camera.type == CameraSpec::Type::Perspective ? "perspective" : "parallel") << ", "
            << scene.lights.size() << " light(s), " << shade::to_string(ropt.shading) << ", " << aa
            << (ropt.antialias == shade::Antialias::Supersample ? " " + std::to_string(ropt.samples) + "x" +
                                                                      std::to_string(ropt.samples)
                                                                : std::string())
            << ", " << ropt.bits << "-bit " << (ropt.srgb ? "sRGB" : "linear") << ": " << vm.stats.regions
            << " regions, " << st.shaded << " shadings (" << st.flat_regions << " constant regions), "
            << st.texture_lookups << " texture lookups, " << st.composited << " composited; view pass "
            << sec(t_view) << ", shading " << sec(st.seconds_total) << " (the map to pixels " << sec(st.seconds_prepare) << ", "
            << st.threads << " threads), writing "
            << sec(t_render - st.seconds_total) << ", total " << sec(since(t0)) << "; wrote " << path << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderCmdArgs>();
  CLI::App* sub = app.add_subcommand("render", "the exact visible-face map shaded: lighting models, shading, textures");
  sub->add_option("input", args->input,
                  "scene file (.json), mesh (.obj .off .ply .stl), CityJSON (.city.json) or GeoJSON (.geojson)")
      ->required();
  add_input_options(sub, args->in);
  sub->add_option("-o,--out", args->out, "output directory")->capture_default_str();
  add_camera_options(sub, args->cam);
  add_render_options(sub, args->render);
  add_shading_options(sub, args->shading);
  add_light_options(sub, args->lights);
  add_jobs_option(sub, args->jobs);
  sub->add_flag("-q,--quiet", args->quiet, "no progress or notes");
  return [args]() { return run(*args); };
}

}  // namespace sciagraph::tools
