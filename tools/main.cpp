#include "commands.h"

#include "sciagraph/core/error.h"

#include <iostream>

int main(int argc, char** argv) {
  sciagraph::tools::use_huge_heap();
  CLI::App app{"sciagraph — exact shadows and visibility for polyhedral scenes"};
  app.require_subcommand(1);
  auto run_shadows = sciagraph::tools::add_shadows_command(app);
  auto run_view = sciagraph::tools::add_view_command(app);
  auto run_selftest = sciagraph::tools::add_selftest_command(app);
  auto run_bench = sciagraph::tools::add_bench_command(app);
  auto run_sun = sciagraph::tools::add_sun_command(app);
  auto run_sunstudy = sciagraph::tools::add_sunstudy_command(app);
  auto run_merge = sciagraph::tools::add_merge_command(app);
  auto run_render = sciagraph::tools::add_render_command(app);
  auto run_trace = sciagraph::tools::add_trace_command(app);
  auto run_show = sciagraph::tools::add_show_command(app, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (app.got_subcommand("shadows")) return run_shadows();
    if (app.got_subcommand("view")) return run_view();
    if (app.got_subcommand("selftest")) return run_selftest();
    if (app.got_subcommand("bench")) return run_bench();
    if (app.got_subcommand("sun")) return run_sun();
    if (app.got_subcommand("sunstudy")) return run_sunstudy();
    if (app.got_subcommand("merge")) return run_merge();
    if (app.got_subcommand("render")) return run_render();
    if (app.got_subcommand("trace")) return run_trace();
    if (app.got_subcommand("show")) return run_show();
  } catch (const sciagraph::InputError& e) {
    std::cerr << "sciagraph: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sciagraph: internal error: " << e.what() << "\n";
    return 3;
  }
  return 1;
}
