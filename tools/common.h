// What the subcommands share: the input (a scene file or a mesh), the light options and the
// parsing of "X,Y,Z" arguments.
#pragma once

#include "sciagraph/io/scene_json.h"
#include "sciagraph/core/scene.h"
#include "sciagraph/outputs/parallel.h"
#include "sciagraph/outputs/pass_files.h"
#include "sciagraph/view/camera_overrides.h"
#include "sciagraph/shade/render.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sciagraph::tools {

/// Three comma-separated numbers. \throws InputError naming `opt` and the argument.
Vec3d parse_triple(const std::string& s, const std::string& opt);

/// --lod, --types (CityJSON), --height-attribute, --ground-attribute (GeoJSON): the options of
/// city inputs (io/load.h), also the defaults of a scene file's city entries.
struct InputArgs {
  std::string lod;
  std::vector<std::string> types;
  std::string height = "height", ground;
};
void add_input_options(CLI::App* sub, InputArgs& args);

/// The successful end of a command that holds a big exact scene and maps: flushes the streams and
/// exits with `code` without running destructors. Freeing the lazy exact numbers of a city (one
/// allocation per node) took 0.35-0.4 s of the whole command on the 3DBAG tile and on a 10,000-box
/// city (measured: the process's wall time minus the printed total). Returns `code` normally in
/// sanitized builds, whose leak check runs at exit.
int finish(int code);

/// Any input (io/load.h load_input): a scene file, a mesh, a CityJSON or GeoJSON file.
/// `grid_units`: io::LoadOptions::grid_units (a CityJSON file alone keeps its integer grid).
io::SceneFile load_input(const std::string& path, const InputArgs& args = {}, bool grid_units = false);

/// --receivers SELECTOR (repeatable, comma-separated): core/select.h. Empty when none given.
/// \throws InputError on an unknown selector or one that matches no face.
std::vector<char> receiver_mask(const Scene& scene, const std::vector<std::string>& selectors);
void add_receiver_options(CLI::App* sub, std::vector<std::string>& selectors);

/// --sun, --sun-angles, --point (repeatable).
struct LightArgs {
  std::vector<std::string> suns, sun_angles, points;
};
void add_light_options(CLI::App* sub, LightArgs& args);
/// A sun toward X,Y,Z as written: each decimal read exactly (0.4 is 2/5, not the double next
/// to it; what the exact pass computes with), the checks of sun_from_direction.
Light sun_from_text(const std::string& xyz, const std::string& name);
/// Appends the lights of the options to the scene: suns "sun0", "sun1", … (directions, then
/// angles), then point lights "point0", … (intensity 1).
void add_lights(Scene& scene, const LightArgs& args);

/// --ambient It, --d0 D: the shading settings; the scene file's "shading" (Scene::ambient,
/// Scene::d0) gives the defaults. A negative value = not given.
struct ShadingArgs {
  double ambient = -1, d0 = -1;
};
void add_shading_options(CLI::App* sub, ShadingArgs& args);
/// The options given override the scene's ambient / d0.
void apply_shading(Scene& scene, const ShadingArgs& args);

/// --jobs N: processes for the light pass's exact work (OcclusionOptions::jobs; 0 = every core).
void add_jobs_option(CLI::App* sub, int& jobs);

/// Create the output directory (outputs/parallel.h). \throws InputError naming it when that fails.
using outputs::make_output_dir;

/// --formats svg,png,vtp,json: which outputs a command writes (outputs/pass_files.h parse_formats).
using outputs::Formats;
using outputs::parse_formats;
void add_formats_option(CLI::App* sub, std::string& formats);

/// "a, b, c": the files written, for the summary line.
std::string joined(const std::vector<std::string>& items);

/// " (K algebraic surfaces as tessellations: F faces)" for the summary lines of shadows, view and
/// render when the scene has surfaces (their faces are counted among the scene's), else "".
std::string surfaces_note(const Scene& scene);

/// The camera options of `view`, `render`: --camera, --eye, --target, --up, --fov, --parallel,
/// --width, --height.
struct CameraArgs {
  std::string camera;  ///< preset name
  std::string eye, target, up, parallel;
  double fov = 0;
  int width = 0, height = 0;  ///< 0: not given
};
void add_camera_options(CLI::App* sub, CameraArgs& args);
/// --camera NAME (a preset fitted to the scene), else the scene file's camera, else the
/// "perspective" preset; then --eye/--target/--up/--fov/--parallel/--width/--height override it
/// (view/camera.h resolve_camera).
CameraSpec resolve_camera(const CameraArgs& a, const Scene& scene);
/// --eye/--target/--up/--fov/--parallel/--width/--height applied to camera `c`.
CameraSpec override_camera(const CameraArgs& a, CameraSpec c);
/// The camera options as view/camera_overrides.h's overrides (the triples parsed, named in errors).
CameraOverrides camera_overrides(const CameraArgs& a);

/// Progress of the view pass on stderr: the pass from the eye, then one light pass per light.
std::function<void(long long, long long)> view_progress(std::size_t lights);

/// The raster back end's options (shade/render.h) of `render` and of `view`'s PNG: --shading,
/// --antialias, --crease, --exposure, --tone-map, --white, --bits, --linear, --background,
/// --no-textures, --no-transparency, --light-through, --threads (It and d0: ShadingArgs, applied
/// to the scene). --no-transparency and --light-through are options of the view pass
/// (ViewOptions::transparency, light_through) as well.
struct RenderArgs {
  std::string shading = "phong", antialias = "analytic", tone_map = "clamp", background = "255,255,255";
  double crease = 30, exposure = 1, white = 4;
  int bits = 8, threads = 0;
  bool linear = false, no_textures = false, no_transparency = false, light_through = false;
};
void add_render_options(CLI::App* sub, RenderArgs& args);
/// The options of encoding a linear image and of its inputs, shared with `trace`: --exposure,
/// --tone-map, --white, --bits, --linear, --background, --no-textures, --threads.
void add_encode_options(CLI::App* sub, RenderArgs& args);
/// \throws InputError naming the option on a bad value.
shade::RenderOptions render_options(const RenderArgs& a);

/// The scene file's point-light attenuation and the renderer's PNG writers (outputs/pass_files.h).
using outputs::attenuation_of;
using outputs::load_textures;
using outputs::write_linear_png;
using outputs::write_render_png;

}  // namespace sciagraph::tools
