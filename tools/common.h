// What the subcommands share: the input (a scene file or a mesh), the light options and the
// parsing of "X,Y,Z" arguments.
#pragma once

#include "sciagraph/io/scene_json.h"
#include "sciagraph/core/scene.h"

#include <CLI/CLI.hpp>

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

/// Any input (io/load.h load_input): a scene file, a mesh, a CityJSON or GeoJSON file.
io::SceneFile load_input(const std::string& path, const InputArgs& args = {});

/// --receivers SELECTOR (repeatable, comma-separated): core/select.h. Empty when none given.
/// \throws InputError on an unknown selector or one that matches no face.
std::vector<char> receiver_mask(const Scene& scene, const std::vector<std::string>& selectors);
void add_receiver_options(CLI::App* sub, std::vector<std::string>& selectors);

/// --sun, --sun-angles, --point (repeatable).
struct LightArgs {
  std::vector<std::string> suns, sun_angles, points;
};
void add_light_options(CLI::App* sub, LightArgs& args);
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

/// Create the output directory. \throws InputError naming it when that fails.
void make_output_dir(const std::string& dir);

/// --formats svg,png,vtp,json: which outputs a command writes (default all of them).
struct Formats {
  bool svg = true, png = true, vtp = true, json = true;
};
void add_formats_option(CLI::App* sub, std::string& formats);
/// Comma-separated names, any subset in any order, at least one. \throws InputError naming
/// --formats and the name that is not one of svg, png, vtp, json.
Formats parse_formats(const std::string& formats);

/// "a, b, c": the files written, for the summary line.
std::string joined(const std::vector<std::string>& items);

}  // namespace sciagraph::tools
