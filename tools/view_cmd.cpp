// `sciagraph view` — the observer's pass on a scene file or a mesh: the exact visible-face map
// from a camera, its depth order, written as SVG, PNG, VTK and JSON (--formats: a subset; and the
// painter's picture).
#include "commands.h"
#include "common.h"

#include "sciagraph/view/camera.h"
#include "sciagraph/view/depth_order.h"
#include "sciagraph/core/error.h"
#include "sciagraph/outputs/pass_files.h"
#include "sciagraph/view/visibility.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sciagraph::tools {

namespace {

struct ViewArgs {
  std::string input;
  InputArgs in;
  std::vector<std::string> receivers;
  std::string out = "out";
  CameraArgs cam;
  RenderArgs render;
  LightArgs lights;
  ShadingArgs shading;
  int jobs = 0;  ///< 0: every core
  std::string formats;  ///< --formats, "" = all
  bool painter = false, hidden_edges = false, no_legend = false, serial = false, quiet = false;
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int run(const ViewArgs& a) {
  const auto t0 = Clock::now();
  const Formats formats = parse_formats(a.formats);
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

  const CameraSpec cam_in = resolve_camera(a.cam, scene);
  const Camera camera = make_camera(cam_in, &scene);

  ViewOptions opt;
  opt.occlusion.parallel = !a.serial;
  opt.occlusion.jobs = a.serial ? 1 : a.jobs;
  opt.occlusion.receivers = receiver_mask(scene, a.receivers);  // empty: every face
  opt.transparency = ropt.transparency;
  opt.light_through = a.render.light_through;
  if (!a.quiet && scene.faces.size() > 2000) opt.occlusion.progress = view_progress(scene.lights.size());
  const VisibleMap vm = compute_visibility(scene, camera, opt);
  const auto td = Clock::now();
  if (!a.quiet && scene.faces.size() > 2000) std::cerr << "depth order ...\n";
  const DepthOrder order = depth_order(scene, camera, vm.from_eye);
  const double t_depth = since(td);

  const auto tw = Clock::now();
  outputs::ViewFiles files;
  files.formats = formats;
  files.svg.title = std::filesystem::path(a.input).filename().string();
  files.svg.hidden_edges = a.hidden_edges;
  files.svg.legend = !a.no_legend;
  files.svg.ambient = scene.ambient;
  files.svg.d0 = scene.d0;
  files.render = ropt;
  files.painter = a.painter;
  files.jobs = a.serial ? 1 : a.jobs;
  const std::vector<std::string> wrote = outputs::write_view_files(a.out, scene, camera, vm, order, files);
  const double t_write = since(tw);

  const double total = since(t0);
  auto sec = [](double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g s", t);
    return std::string(buf);
  };
  std::cout << "view: " << scene.faces.size() << " faces" << surfaces_note(scene) << ", "
            << (camera.type == CameraSpec::Type::Perspective ? "perspective" : "parallel") << " camera "
            << camera.width << "x" << camera.height << ", " << scene.lights.size() << " light(s): "
            << vm.stats.visible_faces << " visible faces, " << vm.stats.regions << " regions; depth order "
            << order.pieces.size() << " pieces, " << order.edges.size() << " edges, " << order.cycles.size()
            << " cycle(s), " << order.splits << " split(s)" << (order.resolved ? "" : " (UNRESOLVED)")
            << "; view pass " << sec(vm.stats.seconds_view) << " (" << vm.from_eye.stats.jobs
            << (vm.from_eye.stats.jobs == 1 ? " process" : " processes") << "), lights " << sec(vm.stats.seconds_lights)
            << ", regions " << sec(vm.stats.seconds_regions) << ", depth order " << sec(t_depth) << ", writing "
            << sec(t_write) << ", total " << sec(total) << "; wrote " << joined(wrote) << "\n";
  return finish(0);
}

}  // namespace

std::function<int()> add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand("view", "exact visible-face map and depth order from a camera");
  sub->add_option("input", args->input,
                  "scene file (.json), mesh (.obj .off .ply .stl), CityJSON (.city.json) or GeoJSON (.geojson)")
      ->required();
  add_input_options(sub, args->in);
  add_receiver_options(sub, args->receivers);
  sub->add_option("-o,--out", args->out, "output directory")->capture_default_str();
  add_camera_options(sub, args->cam);
  add_render_options(sub, args->render);
  add_light_options(sub, args->lights);
  add_shading_options(sub, args->shading);
  add_formats_option(sub, args->formats);
  sub->add_flag("--painter", args->painter,
                "also painter.svg: the depth order's pieces drawn back to front (whatever --formats says)");
  sub->add_flag("--hidden-edges", args->hidden_edges, "draw hidden edges dashed");
  sub->add_flag("--no-legend", args->no_legend, "SVGs without the legend box");
  add_jobs_option(sub, args->jobs);
  sub->add_flag("--serial", args->serial, "one process, one thread (the same as --jobs 1)");
  sub->add_flag("-q,--quiet", args->quiet, "no progress or notes");
  return [args]() { return run(*args); };
}

}  // namespace sciagraph::tools
