// The sciagraph command: one thin file per subcommand; each parses into an options struct, calls
// the library, writes, and prints a one-line summary.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <utility>
#include <vector>

namespace sciagraph::tools {

/// The heap on transparent huge pages (tools/huge_heap.cpp); nothing without tcmalloc.
void use_huge_heap();

/// A main's work after its subcommands are registered (tools/main.cpp, tools/show/main.cpp):
/// parses the command line, runs the subcommand given (by name, in `commands`), and reports its
/// errors — an InputError as "sciagraph: error: …" (exit 2), any other exception as "sciagraph:
/// internal error: …" (exit 3), a parse error as CLI11 does. Defined in common.cpp.
int run_command_line(CLI::App& app, int argc, char** argv,
                     const std::vector<std::pair<const char*, std::function<int()>>>& commands);

/// Registers `sciagraph shadows`; the returned function runs it after parsing.
std::function<int()> add_shadows_command(CLI::App& app);
/// Registers `sciagraph view`; the returned function runs it after parsing.
std::function<int()> add_view_command(CLI::App& app);

/// Registers `sciagraph selftest` (the degenerate suite and stress families).
std::function<int()> add_selftest_command(CLI::App& app);

/// Registers `sciagraph bench` (run time against error of the exact method and the baselines).
std::function<int()> add_bench_command(CLI::App& app);

/// Registers `sciagraph sun` (solar position, sunrise/transit/sunset, the scene's sun direction).
std::function<int()> add_sun_command(CLI::App& app);

/// Registers `sciagraph sunstudy` (exact sun-hours maps of a study file; --shard k/N).
std::function<int()> add_sunstudy_command(CLI::App& app);

/// Registers `sciagraph merge` (a sharded study's partial maps summed exactly).
std::function<int()> add_merge_command(CLI::App& app);

/// Registers `sciagraph render` (the raster back end: the exact visible-face map shaded).
std::function<int()> add_render_command(CLI::App& app);

/// Registers `sciagraph trace` (the ray tracer: binary ray tree, shadow rays, algebraic surfaces).
std::function<int()> add_trace_command(CLI::App& app);

/// Registers `sciagraph show` (3D pictures through VTK). `argc`/`argv`: the whole command line,
/// which it runs again under xvfb-run when there is no display.
std::function<int()> add_show_command(CLI::App& app, int argc, char** argv);

}  // namespace sciagraph::tools
