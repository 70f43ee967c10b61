#include "commands.h"

int main(int argc, char** argv) {
  sciagraph::tools::use_huge_heap();
  CLI::App app{"sciagraph — exact shadows and visibility for polyhedral scenes"};
  app.require_subcommand(1);
  return sciagraph::tools::run_command_line(
      app, argc, argv,
      {{"shadows", sciagraph::tools::add_shadows_command(app)},
       {"view", sciagraph::tools::add_view_command(app)},
       {"selftest", sciagraph::tools::add_selftest_command(app)},
       {"bench", sciagraph::tools::add_bench_command(app)},
       {"sun", sciagraph::tools::add_sun_command(app)},
       {"sunstudy", sciagraph::tools::add_sunstudy_command(app)},
       {"merge", sciagraph::tools::add_merge_command(app)},
       {"render", sciagraph::tools::add_render_command(app)},
       {"trace", sciagraph::tools::add_trace_command(app)},
       {"show", sciagraph::tools::add_show_command(app, argc, argv)}});
}
