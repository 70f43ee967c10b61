// `sciagraph sunstudy` — a sun study from a study file: the exact sun-hours map and its outputs;
// `--shard k/N` writes a partial map instead, and `sciagraph merge` sums partial maps exactly
// and writes the same outputs as one run.
#include "commands.h"
#include "common.h"
#include "outputs.h"

#include "sciagraph/core/error.h"
#include "sciagraph/io/standards.h"
#include "sciagraph/io/sun_study.h"
#include "sciagraph/study/series.h"
#include "sciagraph/study/standards.h"
#include "sciagraph/study/sunstudy.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace sciagraph::tools {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ','))
    if (!x.empty()) out.push_back(x);
  return out;
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using io::LoadedStudy;

/// The study, its steps, standards and scene (io/sun_study.h); the notes on stderr unless quiet.
LoadedStudy load(const std::string& path, const std::string& receivers_override, bool quiet) {
  LoadedStudy L = io::load_sun_study(path, receivers_override);
  if (!quiet)
    for (const std::string& n : L.notes) std::cerr << "note: " << n << "\n";
  return L;
}

/// --formats, else the study's "formats", else the defaults.
io::StudyFormats formats(const LoadedStudy& L, const std::string& path, const std::string& option) {
  return option.empty() ? io::parse_study_formats(L.study.formats, path + ": formats")
                        : io::parse_study_formats(split_commas(option), "--formats " + option);
}

/// The study's standards, each on its own exact run (study/standards.h): one line per verdict on
/// stdout, standards.csv; a fail is a finding, not an error (the exit code stays 0).
struct StandardsOutcome {
  study::StandardsReport report;
  std::string json;
  std::string csv;  ///< the file written, "" = none
  double seconds = 0;
};

StandardsOutcome run_standards(const LoadedStudy& L, const std::string& out, int jobs, bool quiet) {
  StandardsOutcome o;
  if (L.standards.empty()) return o;
  const auto t0 = std::chrono::steady_clock::now();
  study::StandardsOptions so;
  so.jobs = jobs;
  if (!quiet)
    so.progress = [](const std::string& what, long long done, long long total) {
      std::cerr << "\r" << what << ": " << done << "/" << total << " lit steps" << std::flush;
      if (done >= total) std::cerr << "\n";
    };
  o.report = io::evaluate_sun_study_standards(L, so);
  for (const std::string& line : io::standards_lines(o.report)) std::cout << line << "\n";
  o.json = io::standards_json(o.report);
  o.csv = (fs::path(out) / "standards.csv").string();
  io::write_standards_csv(o.csv, o.report);
  o.seconds = since(t0);
  return o;
}

std::string standards_summary(const StandardsOutcome& o) {
  if (o.csv.empty()) return "";
  std::ostringstream s;
  s << "standards: " << o.report.passes() << " pass, " << o.report.fails() << " fail (" << o.seconds << " s); ";
  return s.str();
}

struct StudyArgs {
  std::string study, out = "out", formats, receivers, shard;
  int jobs = 0;
  bool quiet = false;
};

/// Writes every output of a finished map (io/sun_study.h), side by side in forked processes.
std::vector<std::string> write_all(const LoadedStudy& L, const study::SunHoursMap& map, const study::StudyStats* stats,
                                   const io::StudyFormats& f, const std::string& out, int jobs, bool quiet,
                                   const std::string& standards_json, const std::vector<std::string>* range_texts) {
  for (const auto& p : map.points)
    if (p.face < 0 && !quiet)
      std::cerr << "note: " << L.study.path << ": point '" << p.point.name << "' is on no receiver face (within "
                << L.study.point_snap << ")\n";
  return io::write_sun_study(L, map, stats, f, out, standards_json,
                             [jobs](const std::vector<OutputTask>& tasks) { write_outputs(tasks, jobs); }, range_texts);
}

int run_sunstudy(const StudyArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const LoadedStudy L = load(a.study, a.receivers, a.quiet);
  const io::StudyFormats f = formats(L, a.study, a.formats);
  study::StudyOptions opt = io::study_options(L);
  opt.jobs = a.jobs;
  if (!a.shard.empty()) {
    int k = 0, n = 0;
    char slash = 0;
    std::istringstream ss(a.shard);
    if (!(ss >> k >> slash >> n) || slash != '/' || n < 1 || k < 1 || k > n || !ss.eof())
      throw InputError("", "--shard " + a.shard, "expected k/N with 1 <= k <= N");
    opt.shard = k - 1;
    opt.shards = n;
  }
  // The shadow range's whole hours run among the study's steps (StudyOptions::extra_steps).
  io::ShadowRange range;
  if (f.range && a.shard.empty()) {
    range = io::shadow_range(L);
    io::add_range_steps(L, range, opt);
  }
  make_output_dir(a.out);
  if (f.pvd && a.shard.empty()) opt.on_step = io::step_vtp_writer(L.sf.scene, a.out);
  if (!a.quiet) {
    opt.progress = [&](long long done, long long total) {
      std::cerr << "\rsun study: " << done << "/" << total << " lit steps" << std::flush;
      if (done >= total) std::cerr << "\n";
    };
  }
  const study::StudyRun run = study::run_study(L.sf.scene, L.steps, opt);
  const auto tw = std::chrono::steady_clock::now();
  std::vector<std::string> wrote;
  StandardsOutcome std_out;
  if (!a.shard.empty()) {
    if (!L.standards.empty() && !a.quiet)
      std::cerr << "note: " << a.study << ": standards are evaluated by merge, not by a shard\n";
    const std::string p = (fs::path(a.out) / ("sun_hours." + std::to_string(opt.shard + 1) + "-of-" +
                                             std::to_string(opt.shards) + ".partial")).string();
    std::ofstream out(p);
    study::write_partial(out, run.map);
    out.flush();
    if (!out) throw InputError(p, "", "cannot write");
    wrote.push_back(p);
  } else {
    std_out = run_standards(L, a.out, a.jobs, a.quiet);
    wrote = write_all(L, run.map, &run.stats, f, a.out, a.jobs, a.quiet, std_out.json, f.range ? &run.extra : nullptr);
    if (!std_out.csv.empty()) wrote.push_back(std_out.csv);
  }
  const double writing = since(tw) - std_out.seconds;
  long long regions = 0, receivers = 0;
  for (const auto& h : run.map.faces)
    if (h.computed) {
      ++receivers;
      regions += static_cast<long long>(h.regions.size());
    }
  const study::StudyStats& st = run.stats;
  std::cout << "sunstudy: " << st.steps << " steps (" << st.lit_steps << " with sun, " << st.skipped_steps << " skipped"
            << (a.shard.empty() ? "" : "; shard " + a.shard + ": " + std::to_string(st.computed_steps) + " steps") << "), "
            << receivers << " receivers, "
            << (run.map.regions ? std::to_string(regions) + " regions" : std::string("totals only (\"map\": \"totals\")"))
            << ", " << study::hours_string(run.map.lit_seconds)
            << " h of sun at most; " << standards_summary(std_out) << "reading " << L.seconds << " s, light passes " << st.seconds_light << " s, overlay "
            << st.seconds_overlay + st.seconds_merge << " s (" << st.jobs << (st.jobs == 1 ? " process" : " processes")
            << "), writing " << writing << " s, total " << since(t0) << " s; wrote " << joined(wrote) << "\n";
  return finish(0);
}

struct MergeArgs {
  std::string study, out = "out", formats;
  std::vector<std::string> parts;
  int jobs = 0;
  bool quiet = false;
};

int run_merge(const MergeArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const LoadedStudy L = load(a.study, "", a.quiet);
  io::StudyFormats f = formats(L, a.study, a.formats);
  f.pvd = false;  // the steps' shadow maps are the shards' (never written by a shard)
  std::vector<study::SunHoursMap> parts;
  for (const std::string& p : a.parts) {
    std::ifstream in(p);
    if (!in) throw InputError(p, "", "cannot read");
    parts.push_back(study::read_partial(in, p, L.sf.scene));
  }
  const auto tm = std::chrono::steady_clock::now();
  const study::SunHoursMap map = io::merge_sun_study(L, parts, a.parts);
  const double merging = since(tm);
  make_output_dir(a.out);
  const StandardsOutcome std_out = run_standards(L, a.out, a.jobs, a.quiet);
  const auto tw = std::chrono::steady_clock::now();
  std::vector<std::string> wrote = write_all(L, map, nullptr, f, a.out, a.jobs, a.quiet, std_out.json, nullptr);
  if (!std_out.csv.empty()) wrote.push_back(std_out.csv);
  std::cout << "merge: " << parts.size() << " partial maps, " << map.steps.size() << " steps, "
            << study::hours_string(map.lit_seconds) << " h of sun at most; " << standards_summary(std_out) << "merging " << merging << " s, writing "
            << since(tw) << " s, total " << since(t0) << " s; wrote " << joined(wrote) << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_sunstudy_command(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* sub = app.add_subcommand("sunstudy", "exact sun-hours maps of a study file (site, times, receivers)");
  sub->footer("The study's \"standards\" (EN 17037, BRE 209, APSH; docs/sunstudy.md) are evaluated after the map: one "
              "line per verdict, standards.csv and sun_hours.json's \"standards\". A fail is a finding, not an error: "
              "the exit code stays 0 (2 on bad input).");
  sub->add_option("study", args->study, "study file (.json; docs/sunstudy.md)")->required();
  sub->add_option("-o,--out", args->out, "output directory")->capture_default_str();
  sub->add_option("--formats", args->formats,
                  "outputs: json,csv,vtp,svg,range,sunpath,pvd (default: the study's, else all but pvd)");
  sub->add_option("--receivers", args->receivers, "receivers, overriding the study's (selectors as for shadows)");
  sub->add_option("--shard", args->shard, "compute only shard k of N of the steps with sun, as a partial map (k/N)");
  add_jobs_option(sub, args->jobs);
  sub->add_flag("-q,--quiet", args->quiet, "no progress or notes");
  return [args]() { return run_sunstudy(*args); };
}

std::function<int()> add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* sub = app.add_subcommand("merge", "sum the partial maps of a sharded sun study exactly, write its outputs");
  sub->add_option("study", args->study, "the study file the shards ran")->required();
  sub->add_option("partials", args->parts, "the shards' .partial files")->required();
  sub->add_option("-o,--out", args->out, "output directory")->capture_default_str();
  sub->add_option("--formats", args->formats, "outputs, as for sunstudy");
  add_jobs_option(sub, args->jobs);
  sub->add_flag("-q,--quiet", args->quiet, "no notes");
  return [args]() { return run_merge(*args); };
}

}  // namespace sciagraph::tools
