// `sciagraph trace` — the lecture's ray tracer (trace/tracer.h): rays from the eye through the pixel
// centres, the binary tree of reflected and transmitted rays, shadow rays, with the raster back
// end's lighting models and textures; written as trace.png. --check compares the primary hits
// with the exact visible-face map (trace/crosscheck.h); --povray writes the same scene for POV-Ray.
#include "commands.h"
#include "common.h"

#include "sciagraph/core/error.h"
#include "sciagraph/shade/texture.h"
#include "sciagraph/trace/crosscheck.h"
#include "sciagraph/trace/povray.h"
#include "sciagraph/trace/tracer.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace sciagraph::tools {

namespace {

struct TraceCmdArgs {
  std::string input;
  InputArgs in;
  std::string out = "out";
  CameraArgs cam;
  RenderArgs encode;
  ShadingArgs shading;
  LightArgs lights;
  int samples = 1, depth = 5;
  double min_weight = 1e-3;
  std::string accel;
  bool check = false, povray = false, quiet = false;
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

int run(const TraceCmdArgs& a) {
  const auto t0 = Clock::now();
  const shade::RenderOptions enc = render_options(a.encode);
  if (a.samples < 1 || a.samples > 16) throw InputError("", "--samples", "must be 1..16, got " + std::to_string(a.samples));
  if (a.depth < 0 || a.depth > 64) throw InputError("", "--depth", "must be 0..64, got " + std::to_string(a.depth));
  if (!(a.min_weight >= 0 && a.min_weight <= 1)) throw InputError("", "--min-weight", "must be in [0, 1]");
  trace::TraceOptions to;
  to.samples = a.samples;
  to.max_depth = a.depth;
  to.min_weight = a.min_weight;
  to.accel = a.accel.empty() ? trace::default_accel() : trace::parse_accel(a.accel, "--accel");
  to.threads = enc.threads;
  to.textures = enc.textures;
  to.background = enc.background;
  io::SceneFile sf = load_input(a.input, a.in);
  Scene& scene = sf.scene;
  add_lights(scene, a.lights);
  apply_shading(scene, a.shading);
  to.attenuation = attenuation_of(sf);
  if (!a.quiet)
    for (const auto& d : scene.diagnostics) std::cerr << "note: " << d.where << ": " << d.what << "\n";
  if (!a.quiet && scene.lights.empty())
    std::cerr << "note: no light (--sun, --sun-angles, --point or lights in the scene file): ambient shading only\n";
  const Camera camera = make_camera(resolve_camera(a.cam, scene), &scene);
  make_output_dir(a.out);
  const std::unique_ptr<shade::Textures> tex = load_textures(scene, to.textures);
  if (!a.quiet && static_cast<long long>(camera.width) * camera.height * a.samples * a.samples > 4'000'000)
    std::cerr << "tracing " << camera.width << "x" << camera.height << " (" << a.samples << "x" << a.samples
              << " rays per pixel) ...\n";
  const trace::TraceResult res = trace::trace(scene, camera, to, tex.get());
  const trace::TraceStats& st = res.stats;
  const auto tw = Clock::now();
  std::vector<std::string> written;
  const std::string png = (std::filesystem::path(a.out) / "trace.png").string();
  write_linear_png(png, res.image, enc);
  written.push_back(png);
  if (a.povray) {
    const std::string pov = (std::filesystem::path(a.out) / "scene.pov").string();
    trace::write_povray(pov, scene, camera, to);
    written.push_back(pov);
  }
  const double t_write = since(tw);

  std::ostringstream check;
  bool disagree = false;
  if (a.check) {
    const auto tc = Clock::now();
    ViewOptions vo;
    vo.occlusion.jobs = 0;
    vo.light_through = true;  // the tracer's shadow rays pass glass (× kp): compare with the same rule
    const VisibleMap vm = compute_visibility(scene, camera, vo);
    const trace::CrossCheck cc = trace::cross_check(scene, camera, vm, res);
    disagree = !cc.agrees();
    check << "; check against the exact map: " << cc.compared << " pixel centres compared, "
          << cc.face_mismatches << " face and "
          << (cc.shadows_compared ? std::to_string(cc.lit_mismatches) + " shadow disagreements, "
                                  : std::string("no shadows compared (curved surfaces cast them), "))
          << cc.boundary << " boundary pixels (" << fmt("%.2f", 100 * cc.boundary_fraction) << " %, bound "
          << fmt("%.2f", 100 * cc.boundary_bound) << " %; " << cc.boundary_disagreements << " differ), "
          << cc.transparent << " transparent, " << cc.curved << " curved skipped (" << fmt("%.3g s", since(tc)) << ")";
  }
  std::ostringstream levels;
  for (std::size_t l = 0; l < st.rays_per_level.size(); ++l) {
    if (l > 0 && st.rays_per_level[l] == 0) break;
    levels << (l ? " " : "") << st.rays_per_level[l];
  }
  const double rays = static_cast<double>(st.rays() + st.shadow_rays);
  std::cout << "trace: " << scene.faces.size() << " faces, " << scene.surfaces.size() << " algebraic surfaces, "
            << camera.width << "x" << camera.height << " "
            << (camera.type == CameraSpec::Type::Perspective ? "perspective" : "parallel") << ", "
            << scene.lights.size() << " light(s), " << a.samples << "x" << a.samples << " rays per pixel, depth "
            << a.depth << ", min weight " << a.min_weight << ", " << trace::to_string(to.accel)
            << ": rays per level " << levels.str() << ", " << st.shadow_rays << " shadow rays, pruned "
            << st.pruned_depth << " at the depth limit and " << st.pruned_weight << " below the weight (max "
            << fmt("%.3g", st.max_pruned_weight) << " of a pixel), " << st.total_internal_reflections
            << " total internal reflections; build " << fmt("%.3g s", st.seconds_build) << ", trace "
            << fmt("%.3g s", st.seconds_trace) << " (" << fmt("%.3g", rays / std::max(st.seconds_trace, 1e-9) / 1e6)
            << " M rays/s, " << st.threads << " threads), writing " << fmt("%.3g s", t_write) << check.str()
            << ", total " << fmt("%.3g s", since(t0)) << "; wrote " << joined(written) << "\n";
  return disagree ? 1 : 0;
}

}  // namespace

std::function<int()> add_trace_command(CLI::App& app) {
  auto args = std::make_shared<TraceCmdArgs>();
  CLI::App* sub = app.add_subcommand("trace", "the ray tracer: reflected and transmitted rays, shadow rays, algebraic surfaces");
  sub->add_option("input", args->input,
                  "scene file (.json), mesh (.obj .off .ply .stl), CityJSON (.city.json) or GeoJSON (.geojson)")
      ->required();
  add_input_options(sub, args->in);
  sub->add_option("-o,--out", args->out, "output directory")->capture_default_str();
  add_camera_options(sub, args->cam);
  sub->add_option("--samples", args->samples, "n: n x n rays per pixel (1 = the pixel centre)")->capture_default_str();
  sub->add_option("--depth", args->depth, "levels of reflected / transmitted rays below the primary ray")
      ->capture_default_str();
  sub->add_option("--min-weight", args->min_weight, "branches of the ray tree weighing less are not cast")
      ->capture_default_str();
  sub->add_option("--accel", args->accel,
                  "embree (when built with it), bvh (own), spheres (bounding spheres only), none; default: embree "
                  "if available");
  add_encode_options(sub, args->encode);
  add_shading_options(sub, args->shading);
  add_light_options(sub, args->lights);
  sub->add_flag("--check", args->check,
                "compare the primary hits with the exact visible-face map (exit 1 if they disagree off the "
                "boundary pixels)");
  sub->add_flag("--povray", args->povray, "also write the scene for POV-Ray 3.7 (scene.pov)");
  sub->add_flag("-q,--quiet", args->quiet, "no progress or notes");
  return [args]() { return run(*args); };
}

}  // namespace sciagraph::tools
