// `sciagraph selftest` — the degenerate-scene suite (data/degenerate/) in every variant, and with
// --stress the near-degenerate stress families; prints the tables of lib/src/selftest.cpp and
// exits non-zero when anything failed. See docs/robustness.md.
#include "sciagraph/check/selftest.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace sciagraph::tools {

/// Registers `sciagraph selftest`; the returned function runs it after parsing (0: all passed).
std::function<int()> add_selftest_command(CLI::App& app);

namespace {

struct SelftestArgs {
  std::string data;
  int points = 8;
  bool stress = false, verbose = false, no_paths = false;
  std::vector<std::string> cases;
};

int run(const SelftestArgs& a) {
  SelftestOptions opt;
  opt.data_dir = a.data;
  opt.points_per_face = a.points;
  opt.cases = a.cases;
  opt.paths = !a.no_paths;
  if (a.verbose) opt.progress = [](const std::string& c) { std::cerr << "selftest: " << c << "\n"; };
  const SelftestReport rep = run_selftest(opt);
  rep.print_table(std::cout);
  rep.print_failures(std::cout);
  bool ok = rep.ok();
  if (a.stress) {
    StressOptions so;
    so.points_per_face = a.points;
    const StressReport sr = run_stress(so);
    std::cout << "\n";
    sr.print_table(std::cout);
    ok = ok && sr.ok();
  }
  return ok ? 0 : 1;
}

}  // namespace

std::function<int()> add_selftest_command(CLI::App& app) {
  auto a = std::make_shared<SelftestArgs>();
  CLI::App* sub = app.add_subcommand(
      "selftest", "Run the degenerate-scene suite in every variant (exact checks, the oracle) and the stress families");
  sub->add_option("--data", a->data,
                  "directory of case files NAME.json (default: " + default_data_dir() + "/degenerate)");
  sub->add_option("--points", a->points, "oracle points per face and per convex map piece (K)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--case", a->cases, "run only this case (file stem; repeatable)");
  sub->add_flag("--stress", a->stress, "also run the near-degenerate stress families (eps = 1e-3 .. 1e-15)");
  sub->add_flag("--no-paths", a->no_paths,
                "skip re-running each variant on the light pass's other code paths (convex_hulls, fast_booleans, early_cover)");
  sub->add_flag("-v,--verbose", a->verbose, "name each case on stderr as it starts");
  return [a]() { return run(*a); };
}

}  // namespace sciagraph::tools
