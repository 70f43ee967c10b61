// study/standards.h — the sunlight standards of a study file (`"standards"`, docs/sunstudy.md,
// "Standards"), each evaluated on its own exact sun-hours run, with a pass / fail verdict and
// the figures behind it.
//
// Input: the Study (its `raw_json` standards object, read by read_standards), the Scene.
// Output: per standard its figures and verdicts (StandardsReport). Three standards:
// - EN 17037 (2018, 5.3, exposure to sunlight): on one day between 1 February and 21 March, the
//   sun hours at each reference point counting only steps with the sun at or above a minimum
//   altitude; "high" >= 4 h, "medium" >= 3 h, "minimum" >= 1.5 h, else "fail". The minimum
//   altitude is required (`min_altitude_deg`): the standard's national annexes and its
//   latitude-dependent informative table differ, and the table is not reproduced here.
// - BRE 209 (BR 209, 2022, 3.3.17, gardens and open spaces): the share of the chosen faces' area
//   that gets >= 2 h of sun on 21 March; pass when >= 1/2, or >= 0.8 times the existing
//   situation's share (`before`).
// - APSH (BR 209, 3.2, annual probable sunlight hours): a year at hourly steps, each weighted by
//   the probability of sunshine of its (month, local hour) from a CSV file; at each window point
//   the weighted sun as a share of the weighted sun of an unobstructed horizontal plane (the
//   year's total); pass when the annual share >= 25 % and the winter one (21 September to
//   21 March, of the same annual total) >= 5 %. With the existing situation's scene
//   (`before_scene`: the study's scene is the proposal), the loss rule of BR 209 3.2.11 instead:
//   a window is adversely affected — fails — when it gets less than 25 % annual or less than 5 %
//   in winter, AND less than 0.8 times its former share in either period, AND its annual share
//   falls by more than 4 % of APSH (the total); otherwise it passes (`loss_ratio`, `max_loss`
//   change 0.8 and 0.04). Both scenes' shares are of the same total (the site's unobstructed
//   horizontal plane), so they compare exactly. Only the points are needed: each step's light
//   pass over the points' faces, the point located in the lit part (no map: a year's overlay of
//   a whole façade's shadow edges costs minutes where the passes cost a second).
// Exact: every run is the exact sun study (sunstudy.h; EN 17037 and APSH at the points only); hours are whole seconds, APSH weights
// are whole numbers (a step's seconds times its probability in per mille), the BRE area fraction
// is an exact rational when the chosen faces' areas are rational or share one slope, and every
// threshold is the rational of the decimal written. Approximate: the sun positions (SPA, each
// step's sun at its centre, as in the study) and the BRE fraction of faces of several slopes
// (then a double, flagged). A point on a boundary between regions gets its lower value.
// Bad input (unknown keys, a date outside EN 17037's range, an unknown point, a bad probability
// file): InputError naming the file and the key (`standards.en17037.date`) or the CSV's line.
#pragma once

#include "sciagraph/core/kernel.h"
#include "sciagraph/core/scene.h"
#include "sciagraph/study/series.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sciagraph::study {

struct En17037Spec {
  std::string date;                  ///< YYYY-MM-DD, 1 February … 21 March
  double min_altitude_deg = 0;       ///< required
  long long step_seconds = 0;        ///< the steps of the day
  std::vector<std::string> points;   ///< names of the study's points (the file's default: all)
};

struct Bre209Spec {
  std::string date;                  ///< default: 21 March of the study's year
  std::string receivers;             ///< face selectors (core/select.h)
  long long min_seconds = 7200;      ///< `min_hours` (2)
  FT min_fraction = FT(1) / 2;       ///< `min_fraction` (0.5)
  std::optional<FT> before;          ///< the existing situation's fraction, if given
  FT before_ratio = FT(4) / 5;       ///< `before_ratio` (0.8)
  long long step_seconds = 0;
};

struct ApshSpec {
  std::string probability_file;      ///< resolved from the study's folder
  int year = 0;                      ///< default: the study's year
  std::vector<std::string> points;
  FT annual_min = FT(1) / 4, winter_min = FT(1) / 20;
  std::string before_scene;          ///< the existing situation (resolved; "" = no loss rule)
  FT loss_ratio = FT(4) / 5;         ///< `before_ratio`: "less than 0.8 times its former value"
  FT max_loss = FT(1) / 25;          ///< `max_loss`: the annual reduction that counts, of APSH
  /// Probability of sunshine in per mille, [month - 1][local hour]; absent rows are 0.
  std::array<std::array<int, 24>, 12> permille{};
};

struct Standards {
  std::optional<En17037Spec> en17037;
  std::optional<Bre209Spec> bre209;
  std::optional<ApshSpec> apsh;
  bool empty() const { return !en17037 && !bre209 && !apsh; }
};

/// Reads `study.raw_json` (empty: no standards) and the APSH probability file. read_study keeps
/// the object as text; the commands call this right after it, before any light pass.
/// \throws InputError naming the study file and the key, or the CSV file and its line.
Standards read_standards(const Study& study);

/// Reads a probability file (docs/sunstudy.md, "APSH probability file") into `permille`.
/// \throws InputError(path, "line L", …).
std::array<std::array<int, 24>, 12> read_probability_csv(const std::string& path);

/// An exact rational of the decimal a double was written as (its shortest round-trip text:
/// 0.1 → 1/10, not the binary double).
FT decimal_rational(double x);
/// The exact rational of a decimal as written: an optional sign, digits with an optional point,
/// an optional exponent of up to 4 digits ("-0.7" is -7/10, "1e-3" is 1/1000). False when `text`
/// is not such a decimal (nan, inf, hexadecimal).
bool rational_of_decimal(const std::string& text, FT& out);

struct En17037Point {
  std::string name;
  int face = -1;
  long long seconds = 0, seconds_hi = 0;  ///< lo, hi as PointHours (hi > lo: on a boundary)
  std::string rating;                     ///< "high", "medium", "minimum", "fail"
  bool pass() const { return rating != "fail"; }
};
struct En17037Result {
  En17037Spec spec;
  int steps = 0, lit_steps = 0;           ///< of the day; lit = at or above the minimum altitude
  long long lit_seconds = 0;              ///< an unobstructed point facing the sun all day would get these
  std::vector<En17037Point> points;
};

struct Bre209Result {
  Bre209Spec spec;
  int faces = 0;
  bool exact = false;                     ///< fraction is exact (else only fraction_double)
  FT fraction = 0;                        ///< sunny area / area
  double fraction_double = 0;
  ExactArea area, sunny_area;             ///< valid when exact (one scale_sq)
  double area_double = 0, sunny_area_double = 0;
  bool pass = false;
  std::string why;                        ///< "≥ 1/2", "≥ 4/5 of before 3/5", "< 1/2"
};

struct ApshPoint {
  std::string name;
  int face = -1;
  long long annual = 0, winter = 0;       ///< weighted seconds (second · per mille)
  bool on_boundary = false;               ///< some step's shadow edge passes through the point (counted unlit)
  /// The face's outward azimuth from the site's north (degrees, eastward; -1: a horizontal face).
  /// BR 209 applies APSH to windows facing within 90° of due south: reported, not enforced.
  double facing_deg = -1;
  FT annual_share = 0, winter_share = 0;  ///< of ApshResult::total
  bool pass = false;
  /// With a `before_scene`: the same point's figures there, and why it passes or fails the loss rule.
  bool has_before = false;
  int before_face = -1;
  long long before_annual = 0, before_winter = 0;
  FT before_annual_share = 0, before_winter_share = 0;
  std::string why;                        ///< "meets 1/4 and 1/20", "keeps 4/5 of before", …
};
struct ApshResult {
  ApshSpec spec;
  int lit_steps = 0;                      ///< steps with sun and a probability > 0
  long long total = 0;                    ///< weighted seconds of an unobstructed horizontal plane
  std::vector<ApshPoint> points;
};

struct StandardsReport {
  std::optional<En17037Result> en17037;
  std::optional<Bre209Result> bre209;
  std::optional<ApshResult> apsh;
  int passes() const;
  int fails() const;
};

struct StandardsOptions {
  int jobs = 1;                           ///< as StudyOptions::jobs
  /// The scene of ApshSpec::before_scene, loaded by the command (the study stage reads no scene
  /// files). Required when an APSH spec has a before_scene.
  const Scene* apsh_before = nullptr;
  /// Progress: (standard, lit steps done, lit steps total).
  std::function<void(const std::string&, long long, long long)> progress;
};

/// EN 17037 at the points (see the contract). \throws InputError when a point is on no face.
En17037Result evaluate_en17037(const Scene& scene, const Study& study, const En17037Spec& spec,
                               const StandardsOptions& opt = {});
/// BRE 209's garden test on the chosen faces. \throws InputError when the selectors match none.
Bre209Result evaluate_bre209(const Scene& scene, const Study& study, const Bre209Spec& spec,
                             const StandardsOptions& opt = {});
/// BRE 209's figures from given steps and receivers (what evaluate_bre209 does after choosing
/// them; tests give steps with exact directions). \pre receivers has one entry per face.
Bre209Result bre209_on_steps(const Scene& scene, const std::vector<Step>& steps, const std::vector<char>& receivers,
                             const Bre209Spec& spec, const StandardsOptions& opt = {});
/// BR 209 3.2.11's verdict on a point with its before figures (has_before): sets pass and why.
void apsh_loss_verdict(ApshPoint& p, const ApshSpec& spec);
/// APSH at the points (with spec.before_scene: in both scenes, the loss rule). \throws
/// InputError when a point is on no face (of either scene).
ApshResult evaluate_apsh(const Scene& scene, const Study& study, const ApshSpec& spec,
                         const StandardsOptions& opt = {});
/// Every standard of `st`.
StandardsReport evaluate_standards(const Scene& scene, const Study& study, const Standards& st,
                                   const StandardsOptions& opt = {});

/// EN 17037's rating of `seconds` of sun.
std::string en17037_rating(long long seconds);

}  // namespace sciagraph::study
