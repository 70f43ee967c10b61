// `sciagraph show` — 3D pictures through VTK (show/show.h, docs/show.md): a scene (the exact light
// pass, or the view pass, run here) or a result .vtp coloured by lit / shadow, sun hours or
// visibility, with the sun and north marks; a .pvd as one PNG per step, --turntable N frames
// around the scene, --interactive a window. Debian's VTK renders through X only: without a display
// the command runs itself again under `xvfb-run -a`.
#include "commands.h"
#include "common.h"

#include "sciagraph/core/error.h"
#include "sciagraph/light/occlusion.h"
#ifdef SCIAGRAPH_SHOW_HERE
#include "sciagraph/show/show.h"
#endif
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace sciagraph::tools {

namespace {

namespace fs = std::filesystem;

struct ShowArgs {
  std::string input, out = "show.png", color = "auto", size, title;
  InputArgs in;
  LightArgs lights;
  CameraArgs cam;
  int light = 0, turntable = 0, jobs = 0;
  bool interactive = false, no_sun = false, no_north = false, no_colorbar = false, quiet = false;
  std::vector<std::string> argv;  ///< the whole command line, to run it again under xvfb-run
};

#ifndef SCIAGRAPH_SHOW_HERE
// The pictures need VTK's rendering modules: OpenGL, X, FreeType and, through InteractionStyle,
// MPI — 40 shared libraries whose loading cost every other command about 25 ms at start
// (docs/benchmarks.md, session 16). They are linked into sciagraph-show, next to this program,
// which this command becomes (exec, the same arguments) once they have parsed.
int run(const ShowArgs& a) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path helper = self.parent_path() / "sciagraph-show";
  if (ec || ::access(helper.c_str(), X_OK) != 0)
    throw InputError("", helper.string(), "cannot find sciagraph-show next to sciagraph (it draws the pictures; build or install both)");
  std::vector<std::string> args = a.argv;
  args[0] = helper.string();
  std::vector<char*> c;
  for (std::string& x : args) c.push_back(x.data());
  c.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  ::execv(helper.c_str(), c.data());
  throw InputError("", helper.string(), std::string("cannot run it: ") + std::strerror(errno));
}
#else
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// "WxH" into the camera arguments. \throws InputError naming --size.
void parse_size(const std::string& s, CameraArgs& cam) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || x != 'x' || !in.eof() || w < 1 || h < 1 || w > 16384 || h > 16384)
    throw InputError("", "--size " + s, "expected WxH, e.g. 800x600 (1 to 16384 pixels each)");
  cam.width = w;
  cam.height = h;
}

/// `dir/name` if `name` is an executable on PATH, else "".
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string p = (fs::path(dir.empty() ? "." : dir) / name).string();
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

/// Returns when an X display is there; else replaces this process by `xvfb-run -a` running the
/// same command (its exit code is the command's), or throws when that cannot be.
void ensure_display(const ShowArgs& a) {
  const char* d = std::getenv("DISPLAY");
  if (d && *d) return;
  if (a.interactive) throw InputError("", "--interactive", "no X display (DISPLAY is not set)");
  if (std::getenv("SCIAGRAPH_SHOW_XVFB"))
    throw InputError("", "xvfb-run", "started the command without a display (DISPLAY is not set)");
  const std::string xvfb = on_path("xvfb-run");
  if (xvfb.empty())
    throw InputError("", "DISPLAY", "no X display and no xvfb-run to start one (Debian: apt-get install xvfb xauth)");
  std::error_code ec;
  const std::string self = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw InputError("", "/proc/self/exe", "cannot find this program to run it under xvfb-run");
  // 24-bit screen: the colours are compared byte for byte (xvfb-run's default is 24 bits too,
  // but a site's XVFBARGS may say otherwise). -a searches upward from -n for a free display; all
  // starting at its default 99, commands started at the same moment (ctest -j) raced for one
  // display and lost to another's server (VTK: "bad X server connection"): start from the pid.
  std::vector<std::string> args{xvfb, "-a", "-n", std::to_string(100 + ::getpid() % 20000), "-s",
                                "-screen 0 1280x1024x24", self};
  args.insert(args.end(), a.argv.begin() + 1, a.argv.end());
  std::vector<char*> c;
  for (std::string& s : args) c.push_back(s.data());
  c.push_back(nullptr);
  ::setenv("SCIAGRAPH_SHOW_XVFB", "1", 1);
  ::execv(xvfb.c_str(), c.data());
  throw InputError("", xvfb, "cannot run it");
}

/// out.png → out_0007.png (frame 7 of a sequence).
std::string frame_path(const std::string& out, int k) {
  const fs::path p(out);
  char num[16];
  std::snprintf(num, sizeof num, "_%04d", k);
  return (p.parent_path() / (p.stem().string() + num + p.extension().string())).string();
}

const char* color_name(show::ColorBy c, const show::Model& m) {
  if (c == show::ColorBy::Auto) c = m.has_array("sun_hours") ? show::ColorBy::SunHours
                                    : m.has_array("visible_area") ? show::ColorBy::Visibility
                                                                  : show::ColorBy::Lit;
  return c == show::ColorBy::SunHours ? "sun hours" : c == show::ColorBy::Visibility ? "visibility" : "lit/shadow";
}

/// A scene run through the light pass (or the view pass for --color visibility).
show::Model model_of_scene(const ShowArgs& a, show::ColorBy color, CameraSpec& cam) {
  io::SceneFile sf = load_input(a.input, a.in);
  Scene& scene = sf.scene;
  add_lights(scene, a.lights);
  if (!a.quiet)
    for (const auto& d : scene.diagnostics) std::cerr << "note: " << d.where << ": " << d.what << "\n";
  if (color == show::ColorBy::SunHours)
    throw InputError(a.input, "--color sun-hours", "a scene has no sun hours: run sciagraph sunstudy and show its sun_hours.vtp");
  const bool sized = a.cam.width > 0 || a.cam.height > 0;
  cam = resolve_camera(a.cam, scene);
  if (!sized && !(a.cam.camera.empty() && scene.camera)) cam.width = 800, cam.height = 600;
  if (scene.lights.empty() && color != show::ColorBy::Visibility)
    throw InputError(a.input, "lights", "no light: give --sun X,Y,Z, --sun-angles AZ,ALT or --point X,Y,Z, or lights in the scene file");
  if (a.light >= static_cast<int>(scene.lights.size()) && !scene.lights.empty())
    throw InputError(a.input, "--light " + std::to_string(a.light),
                     "the scene has " + std::to_string(scene.lights.size()) + " light(s), numbered from 0");
  if (color == show::ColorBy::Visibility) {
    ViewOptions opt;
    opt.occlusion.jobs = a.jobs;
    return show::model_of_view(scene, compute_visibility(scene, make_camera(cam, &scene), opt));
  }
  OcclusionOptions opt;
  opt.jobs = a.jobs;
  std::vector<OcclusionMap> maps;
  for (std::size_t l = 0; l < scene.lights.size(); ++l) maps.push_back(compute_shadows(scene, static_cast<int>(l), opt));
  return show::model_of_shadows(scene, maps);
}

/// A camera for a model read from a file: --camera's preset (default perspective) fitted to its bounds.
CameraSpec camera_of_model(const ShowArgs& a, const show::Model& m) {
  const bool sized = a.cam.width > 0 || a.cam.height > 0;
  CameraSpec c = show::preset_camera(a.cam.camera.empty() ? "perspective" : a.cam.camera, m, 800, 600);
  c = override_camera(a.cam, c);
  if (!sized) c.width = 800, c.height = 600;
  return c;
}

int run(ShowArgs a) {
  const auto t0 = std::chrono::steady_clock::now();
  // Cheap checks first: a bad option fails before any display is started.
  const show::ColorBy color = show::parse_color(a.color, "--color");
  if (!a.size.empty()) parse_size(a.size, a.cam);
  if (a.turntable < 0 || a.turntable > 3600) throw InputError("", "--turntable " + std::to_string(a.turntable), "must be 0 … 3600 frames");
  if (a.light < 0) throw InputError("", "--light " + std::to_string(a.light), "must be >= 0");
  if (!fs::exists(a.input)) throw InputError(a.input, "", "cannot read (no such file)");
  if (ends_with(a.input, ".study.json"))
    throw InputError(a.input, "", "a study file: run sciagraph sunstudy on it, then show its sun_hours.vtp (or, with --formats pvd, sun_hours_steps.pvd)");
  const bool pvd = ends_with(a.input, ".pvd"), vtp = ends_with(a.input, ".vtp");
  if (pvd && a.turntable > 0) throw InputError("", "--turntable", "not with a .pvd (its steps are the sequence)");
  if (pvd && a.interactive) throw InputError("", "--interactive", "not with a .pvd (show one of its steps' .vtp)");
  ensure_display(a);
  if (!a.interactive && !fs::path(a.out).parent_path().empty()) make_output_dir(fs::path(a.out).parent_path().string());

  show::ShowOptions opt;
  opt.color = color;
  opt.light = a.light;
  opt.sun = !a.no_sun;
  opt.north = !a.no_north;
  opt.colorbar = !a.no_colorbar;
  opt.title = a.title;
  std::vector<std::string> wrote;
  std::string what;
  const auto frame_done = [&](int k, int n) {
    if (!a.quiet && n > 1) std::cerr << "\rshow: frame " << k + 1 << "/" << n << std::flush << (k + 1 == n ? "\n" : "");
  };

  if (pvd) {
    const auto steps = show::read_pvd(a.input);
    const int n = static_cast<int>(steps.size());
    for (int k = 0; k < n; ++k) {
      const show::Model m = show::read_model(steps[static_cast<std::size_t>(k)].second);
      if (k == 0) opt.camera = camera_of_model(a, m);  // one camera for the whole day
      const auto names = m.light_names();
      if (a.title.empty()) {
        char t[64];
        std::snprintf(t, sizeof t, "t = %.2f h", steps[static_cast<std::size_t>(k)].first);
        opt.title = names.empty() ? std::string(t) : names[0];
      }
      const std::string p = frame_path(a.out, k);
      show::write_png(p, show::render(m, opt));
      wrote.push_back(p);
      frame_done(k, n);
      if (k == 0) what = std::to_string(n) + " steps, colour " + color_name(color, m);
    }
  } else {
    CameraSpec cam;
    const show::Model m = vtp ? show::read_model(a.input) : model_of_scene(a, color, cam);
    opt.camera = vtp ? camera_of_model(a, m) : cam;
    show::check_options(m, opt);
    what = std::to_string(m.cells()) + " cells, colour " + color_name(color, m);
    if (a.interactive) {
      show::interact(m, opt);
      std::cout << "show: " << a.input << " (" << what << "), window closed\n";
      return 0;
    }
    const int n = a.turntable > 0 ? a.turntable : 1;
    for (int k = 0; k < n; ++k) {
      opt.turn_deg = 360.0 * k / n;
      const std::string p = a.turntable > 0 ? frame_path(a.out, k) : a.out;
      show::write_png(p, show::render(m, opt));
      wrote.push_back(p);
      frame_done(k, n);
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "show: " << a.input << " (" << what << "), "
            << (opt.camera.type == CameraSpec::Type::Perspective ? "perspective" : "parallel") << " camera "
            << opt.camera.width << "x" << opt.camera.height << ", " << secs << " s; wrote "
            << (wrote.size() > 2 ? wrote.front() + " … " + wrote.back() + " (" + std::to_string(wrote.size()) + " frames)"
                                 : joined(wrote))
            << "\n";
  return 0;
}

#endif  // SCIAGRAPH_SHOW_HERE

}  // namespace

std::function<int()> add_show_command(CLI::App& app, int argc, char** argv) {
  auto args = std::make_shared<ShowArgs>();
  args->argv.assign(argv, argv + argc);
  CLI::App* sub = app.add_subcommand("show", "3D picture (VTK): lit/shadow, sun hours or visibility, as PNG");
  sub->add_option("input", args->input,
                  "scene (.json), mesh, CityJSON, GeoJSON, a result .vtp (shadows, view, sun_hours, a step) or a .pvd")
      ->required();
  add_input_options(sub, args->in);
  add_light_options(sub, args->lights);
  sub->add_option("-o,--out", args->out, "PNG to write (sequences: NAME_0000.png, …)")->capture_default_str();
  sub->add_option("--color", args->color, "auto, lit (light --light K), sun-hours or visibility")->capture_default_str();
  sub->add_option("--light", args->light, "which light's lit/shadow state to show (0-based)")->capture_default_str();
  sub->add_option("--size", args->size, "image size WxH (default 800x600, or the scene file's camera)");
  add_camera_options(sub, args->cam);
  sub->add_option("--turntable", args->turntable, "N frames around the scene (a PNG sequence)");
  sub->add_option("--title", args->title, "caption at the top left");
  sub->add_flag("--interactive", args->interactive, "open a window (needs a display)");
  sub->add_flag("--no-sun", args->no_sun, "no sun arrow / sun path");
  sub->add_flag("--no-north", args->no_north, "no north arrow");
  sub->add_flag("--no-colorbar", args->no_colorbar, "no colour bar (sun hours)");
  add_jobs_option(sub, args->jobs);
  sub->add_flag("-q,--quiet", args->quiet, "no progress or notes");
  return [args]() { return run(*args); };
}

}  // namespace sciagraph::tools
