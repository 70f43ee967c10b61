// sciagraph-show — the program `sciagraph show` becomes (tools/show_cmd.cpp): the same command,
// linked with VTK's rendering modules, which no other command loads.
#include "../commands.h"

int main(int argc, char** argv) {
  sciagraph::tools::use_huge_heap();
  CLI::App app{"sciagraph show — 3D pictures through VTK (run as `sciagraph show`)"};
  app.require_subcommand(1);
  return sciagraph::tools::run_command_line(app, argc, argv,
                                           {{"show", sciagraph::tools::add_show_command(app, argc, argv)}});
}
