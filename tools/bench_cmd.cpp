// `sciagraph bench` — run time against error: the exact light pass and the floating-point
// baselines (shadow mapping R×R, ray-sampled G×G per face, the polygon pipeline on Epick and on
// Simple_cartesian<double>) on generated cities and the bundled scenes; with --robustness, the
// wrong answers, exceptions, crashes and timeouts of each method on every scene of the degenerate
// suite and the stress families. Writes bench.csv, bench.md (the table), plot-SCENE-LIGHT.svg and
// robustness.csv (+ robustness.md), prints tables and a one-line summary. Every float method runs in a child process with a time limit
// (accuracy.h). See docs/benchmarks.md.
#include "common.h"

#include "sciagraph/check/accuracy.h"
#include "sciagraph/baselines/baselines.h"
#include "sciagraph/core/generate.h"
#include "sciagraph/check/selftest.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sciagraph::tools {

std::function<int()> add_bench_command(CLI::App& app);

namespace {

namespace fs = std::filesystem;
using baselines::Method;

struct BenchArgs {
  std::vector<std::string> inputs, scenes;
  InputArgs in;
  LightArgs lights;  ///< added to every input file's scene (not to generated cities)
  std::vector<int> cities;
  std::vector<int> resolutions{256, 512, 1024, 2048, 4096, 8192};
  std::vector<int> grids{2, 4, 8, 16, 32, 64};
  std::vector<std::string> methods{"exact", "shadow-map", "ray-sampled", "float-epick", "float-cartesian"};
  bool own_bvh = false;
  bool robustness = false, robustness_only = false, quick = false;
  int points = 16;
  int oracle_points = 400;
  int jobs = 0;  ///< the exact pass's processes; 0: every core
  double timeout = 300;
  double bias = 1.0, slope_bias = 1.0;
  std::string out = "out/bench";
  bool default_scenes = true;
};

bool wants(const BenchArgs& a, const std::string& m) {
  return std::find(a.methods.begin(), a.methods.end(), m) != a.methods.end();
}

// A factory per configuration, so that the child process builds its own Method.
struct Config {
  std::string method, parameter;
  std::function<std::unique_ptr<Method>()> make;
};

std::vector<Config> configs(const BenchArgs& a, const std::vector<int>& resolutions, const std::vector<int>& grids) {
  std::vector<Config> c;
  if (wants(a, "shadow-map"))
    for (int R : resolutions)
      c.push_back({"shadow-map", "R=" + std::to_string(R), [R, &a] {
                     baselines::ShadowMapOptions o;
                     o.resolution = R;
                     o.constant_bias = a.bias;
                     o.slope_bias = a.slope_bias;
                     return baselines::make_shadow_map(o);
                   }});
  if (wants(a, "ray-sampled")) {
    for (int G : grids) c.push_back({"ray-sampled", "G=" + std::to_string(G), [G] { return baselines::make_ray_sampled(G); }});
    if (a.own_bvh && baselines::have_embree())
      for (int G : grids)
        c.push_back({"ray-sampled", "G=" + std::to_string(G) + " bvh", [G] { return baselines::make_ray_sampled(G, false); }});
  }
  if (wants(a, "float-epick"))
    c.push_back({"float-epick", "", [] { return baselines::make_float_pipeline(baselines::FloatKernel::Epick); }});
  if (wants(a, "float-cartesian"))
    c.push_back(
        {"float-cartesian", "", [] { return baselines::make_float_pipeline(baselines::FloatKernel::Cartesian); }});
  return c;
}

std::string sci(double v, int prec = 2) {
  if (!std::isfinite(v)) return "-";
  if (v == 0) return "0";
  std::ostringstream o;
  o << std::scientific << std::setprecision(prec) << v;
  return o.str();
}

std::string secs(double v) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(v < 0.1 ? 4 : 3) << v;
  return o.str();
}

void print_header(std::ostream& os) {
  os << std::left << std::setw(16) << "scene" << std::setw(11) << "light" << std::setw(16) << "method" << std::setw(12)
     << "param" << std::right << std::setw(10) << "time s" << std::setw(11) << "total err" << std::setw(11)
     << "mean face" << std::setw(11) << "max face" << std::setw(11) << "misclass" << std::setw(6) << "exc"
     << "  status\n";
}

void print_row(std::ostream& os, const AccuracyRow& r) {
  os << std::left << std::setw(16) << r.scene << std::setw(11) << r.light << std::setw(16) << r.method << std::setw(12)
     << (r.parameter.empty() ? r.engine : r.parameter) << std::right << std::setw(10) << secs(r.seconds)
     << std::setw(11) << sci(r.total_error) << std::setw(11) << sci(r.mean_face_error) << std::setw(11)
     << sci(r.max_face_error) << std::setw(11) << sci(r.misclassified_fraction()) << std::setw(6) << r.exceptions
     << "  " << r.status << (r.message.empty() ? "" : ": " + r.message.substr(0, 80)) << "\n";
}

std::string file_safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

// The rows as a Markdown table (docs/benchmarks.md takes it as is).
void write_markdown(std::ostream& os, const std::vector<AccuracyRow>& rows) {
  os << "| scene | light | faces | method | param | time s | total err | mean face err | max face err | "
        "misclassified | exceptions | status |\n|---|---|---:|---|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& r : rows)
    os << "| " << r.scene << " | " << r.light << " | " << r.faces << " | " << r.method << " | "
       << (r.parameter.empty() ? r.engine : r.parameter) << " | " << secs(r.seconds) << " | " << sci(r.total_error)
       << " | " << sci(r.mean_face_error) << " | " << sci(r.max_face_error) << " | " << sci(r.misclassified_fraction())
       << " | " << r.exceptions << " | " << r.status << " |\n";
}

struct NamedScene {
  std::string name;
  Scene scene;
};

std::vector<NamedScene> bench_scenes(const BenchArgs& a) {
  std::vector<NamedScene> out;
  std::vector<std::string> files = a.inputs;
  files.insert(files.end(), a.scenes.begin(), a.scenes.end());
  std::vector<int> cities = a.cities;
  if (a.default_scenes && files.empty() && cities.empty()) {
    const std::string d = default_data_dir() + "/scenes/";
    if (a.quick) {
      files = {d + "lecture.json"};
      cities = {100};
    } else {
      files = {d + "lecture.json", d + "room.json", d + "colonnade.json", d + "stair.json"};
      cities = {250, 1000};
    }
  }
  for (const auto& f : files) {
    // A CityJSON file on its integer grid, as `sciagraph shadows` reads it (io/load.h grid_units;
    // the areas written below are scaled back to real units), unless --point gives a position.
    io::SceneFile sf = load_input(f, a.in, a.lights.points.empty());
    add_lights(sf.scene, a.lights);
    if (sf.scene.lights.empty())
      throw InputError(f, "lights", "the scene has no light to benchmark: give --sun X,Y,Z, --sun-angles AZ,ALT or "
                                    "--point X,Y,Z, or lights in the scene file");
    if (!sf.scene.diagnostics.empty())
      std::cerr << "bench: " << f << ": " << sf.scene.diagnostics.size() << " diagnostics (first: "
                << sf.scene.diagnostics[0].where << ": " << sf.scene.diagnostics[0].what << ")\n";
    std::string name = fs::path(f).stem().string();
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".city") == 0) name.resize(name.size() - 5);
    out.push_back({name, std::move(sf.scene)});
  }
  for (int n : cities) {
    Scene s = generate_city(n, 1);
    s.lights.push_back(sun_from_angles(135, 35, "sun"));
    // A floodlight above the roofs (heights are at most 40), off the city's centre.
    const double ext = 30 * std::sqrt(static_cast<double>(n));
    s.lights.push_back(point_light({ext * 0.1, ext * 0.05, 60}, 1.0, "lamp"));
    out.push_back({"city-" + std::to_string(n), std::move(s)});
  }
  return out;
}

// One configuration measured in a child process (accuracy.h run_isolated); a crash or a timeout
// gives a row with the configuration's names. The row's parameter is the configuration's ("G=16
// bvh" where the method says "G=16").
AccuracyRow measure_isolated(const std::string& scene_name, const Scene& s, const baselines::FloatScene& fsc,
                             int light, const Reference& ref, const Config& c, const std::string& light_name,
                             double timeout) {
  AccuracyRow fallback;
  fallback.scene = scene_name;
  fallback.light = light_name;
  fallback.method = c.method;
  fallback.parameter = c.parameter;
  fallback.faces = static_cast<int>(s.faces.size());
  return run_isolated(
      [&] {
        auto m = c.make();
        AccuracyRow x = measure(s, fsc, light, ref, *m);
        x.scene = scene_name;
        x.parameter = c.parameter;
        return x;
      },
      fallback, timeout);
}

int run_sweep(const BenchArgs& a, std::vector<AccuracyRow>& rows) {
  const auto scenes = bench_scenes(a);
  const auto cfgs = configs(a, a.quick ? std::vector<int>{256, 1024} : a.resolutions,
                            a.quick ? std::vector<int>{4, 16} : a.grids);
  AccuracyOptions ao;
  ao.points_per_face = a.points;
  ao.oracle_points = a.oracle_points;
  ao.jobs = a.jobs;
  int problems = 0;
  print_header(std::cout);
  for (const auto& ns : scenes) {
    const baselines::FloatScene fsc = baselines::to_float(ns.scene);
    for (std::size_t l = 0; l < ns.scene.lights.size(); ++l) {
      const int li = static_cast<int>(l);
      const Reference ref = make_reference(ns.scene, li, ao);
      std::vector<AccuracyRow> mine;
      AccuracyRow ex = exact_row(ns.scene, ref);
      ex.scene = ns.name;
      const std::string light = ex.light;
      if (wants(a, "exact")) {
        if (ex.misclassified > 0) ++problems;  // the exact map disagrees with the exact oracle: a bug
        mine.push_back(ex);
        print_row(std::cout, ex);
      }
      for (const Config& c : cfgs) {
        const AccuracyRow r = measure_isolated(ns.name, ns.scene, fsc, li, ref, c, light, a.timeout);
        print_row(std::cout, r);
        mine.push_back(r);
      }
      std::ofstream svg(fs::path(a.out) / ("plot-" + file_safe(ns.name + "-" + light) + ".svg"));
      write_plot_svg(svg, mine,
                     ns.name + " (" + std::to_string(ns.scene.faces.size()) + " faces), " + light +
                         ": run time against error");
      const double unit_sq = ns.scene.unit * ns.scene.unit;  // areas in real units (bench.csv)
      for (AccuracyRow& r : mine) r.shadow_exact *= unit_sq, r.shadow_estimated *= unit_sq;
      rows.insert(rows.end(), mine.begin(), mine.end());
    }
  }
  return problems;
}

// ------------------------------------------------------------------------------ robustness

struct Tally {
  long long scenes = 0, misclassifies = 0, area_off = 0, exceptions = 0, crashes = 0, timeouts = 0, partial = 0;
  long long points = 0, misclassified = 0;
};

int run_robustness(const BenchArgs& a, std::vector<AccuracyRow>& rows, std::map<std::string, Tally>& tally,
                   std::vector<std::string>& order) {
  const auto cfgs = configs(a, {1024}, {16});
  AccuracyOptions ao;
  ao.points_per_face = 8;
  ao.jobs = a.jobs;
  ao.oracle_points = 1 << 30;  // every point: these scenes are small
  int visited = 0;
  auto add = [&](const std::string& key, const AccuracyRow& r) {
    if (std::find(order.begin(), order.end(), key) == order.end()) order.push_back(key);
    Tally& t = tally[key];
    ++t.scenes;
    t.points += r.points;
    t.misclassified += r.misclassified;
    if (r.misclassified > 0) ++t.misclassifies;
    if (r.status == "ok" || r.status == "partial")
      if (r.max_face_error > 1e-9) ++t.area_off;
    if (r.exceptions > 0 || r.status == "exception") ++t.exceptions;
    if (r.status == "crash") ++t.crashes;
    if (r.status == "timeout") ++t.timeouts;
    if (r.status == "partial") ++t.partial;
  };
  auto one_scene = [&](const std::string& name, const Scene& s) {
    ++visited;
    if (visited % 25 == 0) std::cerr << "bench: robustness: " << visited << " scenes\n";
    const baselines::FloatScene fsc = baselines::to_float(s);
    for (std::size_t l = 0; l < s.lights.size(); ++l) {
      const int li = static_cast<int>(l);
      const Reference ref = make_reference(s, li, ao);
      AccuracyRow ex = exact_row(s, ref);
      ex.scene = name;
      if (wants(a, "exact")) {
        add("exact", ex);
        rows.push_back(ex);
      }
      for (const Config& c : cfgs) {
        const AccuracyRow r = measure_isolated(name, s, fsc, li, ref, c, ex.light, std::min(a.timeout, 30.0));
        add(c.method + (c.parameter.empty() ? "" : " " + c.parameter), r);
        rows.push_back(r);
      }
    }
  };
  SelftestOptions so;
  if (a.quick) so.variants = {"rot-z 3-4-5", "offset 1e7", "split"};
  for_each_selftest_scene(so, [&](const std::string& c, const std::string& v, const Scene& s) {
    one_scene(c + " [" + v + "]", s);
  });
  StressOptions st;
  if (a.quick) st.eps = {1e-3, 1e-9, 1e-15};
  for_each_stress_scene(st, [&](const std::string& fam, double eps, const Scene& s) {
    std::ostringstream n;
    n << fam << " eps=" << std::setprecision(0) << std::scientific << eps;
    one_scene(n.str(), s);
  });
  return visited;
}

void print_tally(std::ostream& os, const std::map<std::string, Tally>& tally, const std::vector<std::string>& order,
                 bool markdown = false) {
  if (markdown)
    os << "| method | runs | misclassify | area error > 1e-9 | exceptions | crashes | timeouts | misclassified points |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  else
    os << std::left << std::setw(22) << "method" << std::right << std::setw(8) << "runs" << std::setw(14)
       << "misclassify" << std::setw(12) << "area>1e-9" << std::setw(12) << "exceptions" << std::setw(9) << "crashes"
       << std::setw(10) << "timeouts" << std::setw(14) << "bad points" << "\n";
  for (const auto& k : order) {
    const Tally& t = tally.at(k);
    std::ostringstream pts;
    pts << t.misclassified << "/" << t.points;
    if (markdown)
      os << "| " << k << " | " << t.scenes << " | " << t.misclassifies << " | " << t.area_off << " | " << t.exceptions
         << " | " << t.crashes << " | " << t.timeouts << " | " << pts.str() << " |\n";
    else
      os << std::left << std::setw(22) << k << std::right << std::setw(8) << t.scenes << std::setw(14)
         << t.misclassifies << std::setw(12) << t.area_off << std::setw(12) << t.exceptions << std::setw(9)
         << t.crashes << std::setw(10) << t.timeouts << std::setw(14) << pts.str() << "\n";
  }
}

int run(BenchArgs a) {
  make_output_dir(a.out);
  for (const auto& m : a.methods)
    if (m != "exact" && m != "shadow-map" && m != "ray-sampled" && m != "float-epick" && m != "float-cartesian")
      throw InputError("--method", m, "unknown method (exact, shadow-map, ray-sampled, float-epick, float-cartesian)");
  std::cout << "bench: ray-sampled engine: " << (baselines::have_embree() ? "embree" : "bvh (no Embree in this build)")
            << "\n";
  int problems = 0;
  std::vector<AccuracyRow> rows;
  if (!a.robustness_only) {
    problems += run_sweep(a, rows);
    const std::string csv = (fs::path(a.out) / "bench.csv").string();
    std::ofstream o(csv);
    write_csv(o, rows);
    std::ofstream md(fs::path(a.out) / "bench.md");
    write_markdown(md, rows);
    std::cout << "bench: wrote " << csv << ", bench.md and plot-*.svg in " << a.out << "\n";
  }
  std::size_t robust_runs = 0;
  std::map<std::string, Tally> tally;
  if (a.robustness || a.robustness_only) {
    std::vector<AccuracyRow> rrows;
    std::vector<std::string> order;
    const int n = run_robustness(a, rrows, tally, order);
    std::cout << "\nrobustness: " << n << " scenes (degenerate suite in every variant, stress families), every light\n";
    print_tally(std::cout, tally, order);
    const std::string csv = (fs::path(a.out) / "robustness.csv").string();
    std::ofstream o(csv);
    write_csv(o, rrows);
    std::ofstream md(fs::path(a.out) / "robustness.md");
    print_tally(md, tally, order, true);
    std::cout << "bench: wrote " << csv << " and robustness.md\n";
    robust_runs = rrows.size();
    if (tally.count("exact")) {
      const Tally& t = tally.at("exact");
      problems += static_cast<int>(t.misclassifies + t.exceptions + t.crashes + t.timeouts);
    }
  }
  std::cout << "bench: " << rows.size() << " measurements, " << robust_runs << " robustness runs, exact method "
            << (problems ? std::to_string(problems) + " PROBLEMS" : "0 disagreements with the oracle") << "\n";
  return problems ? 1 : 0;
}

}  // namespace

std::function<int()> add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand(
      "bench", "Run time against error: the exact light pass and floating-point baselines (docs/benchmarks.md)");
  sub->add_option("inputs", a->inputs, "scene, mesh, CityJSON or GeoJSON files (as --scene)");
  sub->add_option("--scene", a->scenes,
                  "scene, mesh, CityJSON or GeoJSON file (repeatable; default: the bundled scenes and two cities)")
      ->allow_extra_args(false);
  add_input_options(sub, a->in);
  add_light_options(sub, a->lights);
  sub->add_option("--city", a->cities, "generated city of N boxes, with a sun and a point light (repeatable)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--resolutions", a->resolutions, "shadow-map resolutions R")->delimiter(',')->check(CLI::Range(16, 16384));
  sub->add_option("--grids", a->grids, "ray-sampled grids G (G×G per face)")->delimiter(',')->check(CLI::Range(1, 1024));
  sub->add_option("--method", a->methods, "methods to run (repeatable): exact shadow-map ray-sampled float-epick float-cartesian");
  sub->add_flag("--bvh", a->own_bvh, "also run ray-sampled shadows on the project's own BVH (when Embree is the default)");
  add_jobs_option(sub, a->jobs);
  sub->add_option("--points", a->points, "sample points per face for the misclassified fraction")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--oracle-points", a->oracle_points,
                  "sample points the exact oracle re-decides for the exact row (each scene and light)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1 << 30));
  sub->add_option("--bias", a->bias, "shadow-map constant depth bias, in texels");
  sub->add_option("--slope-bias", a->slope_bias, "shadow-map slope-scaled depth bias");
  sub->add_option("--timeout", a->timeout, "seconds per measurement before it counts as a timeout")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--robustness", a->robustness,
                "also run every method on the degenerate suite and the stress families and count wrong answers");
  sub->add_flag("--robustness-only", a->robustness_only, "only the robustness counts");
  sub->add_flag("--quick", a->quick, "a small configuration (lecture + a city of 100; R 256,1024; G 4,16)");
  sub->add_option("-o,--output", a->out, "output directory (bench.csv, plot-*.svg, robustness.csv)");
  return [a]() { return run(*a); };
}

}  // namespace sciagraph::tools
