// sciagraph-show — the program `sciagraph show` becomes (tools/show_cmd.cpp): the same command,
// linked with VTK's rendering modules, which no other command loads.
#include "../commands.h"

#include "sciagraph/core/error.h"

#include <iostream>

int main(int argc, char** argv) {
  sciagraph::tools::use_huge_heap();
  CLI::App app{"sciagraph show — 3D pictures through VTK (run as `sciagraph show`)"};
  app.require_subcommand(1);
  auto run_show = sciagraph::tools::add_show_command(app, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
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
