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

/// .obj .off .ply .stl (case-insensitive).
bool is_mesh_file(const std::string& path);

/// A scene file (.json), or a mesh file as a one-mesh scene with default options.
io::SceneFile load_input(const std::string& path);

/// --sun, --sun-angles, --point (repeatable).
struct LightArgs {
  std::vector<std::string> suns, sun_angles, points;
};
void add_light_options(CLI::App* sub, LightArgs& args);
/// Appends the lights of the options to the scene: suns "sun0", "sun1", … (directions, then
/// angles), then point lights "point0", … (intensity 1).
void add_lights(Scene& scene, const LightArgs& args);

/// --jobs N: processes for the light pass's exact work (OcclusionOptions::jobs; 0 = every core).
void add_jobs_option(CLI::App* sub, int& jobs);

/// Create the output directory. \throws InputError naming it when that fails.
void make_output_dir(const std::string& dir);

}  // namespace sciagraph::tools
