// io/standards.h — the standards' verdicts of a sun study (study/standards.h) as text: one line
// per verdict for the terminal, the "standards" object of sun_hours.json, and standards.csv
// (docs/sunstudy.md, "Standards"). Exact figures as rationals ("19/6" h, "3/5"), next to doubles.
#pragma once

#include "sciagraph/study/standards.h"

#include <string>
#include <vector>

namespace sciagraph::io {

/// One line per verdict: "EN 17037 window A: 3 h 10 min (19/6 h) of sun on 2026-03-21 above
/// 10°: medium", "BRE 209 …: pass", "APSH …: fail".
std::vector<std::string> standards_lines(const study::StandardsReport& report);

/// The report as a JSON object's text (SunStudyReport::standards_json).
std::string standards_json(const study::StandardsReport& report);

/// standards.csv: standard,subject,face,measure,exact,value,threshold,verdict — one row per
/// verdict (APSH: an annual and a winter row). \throws InputError(path, "", "cannot write").
void write_standards_csv(const std::string& path, const study::StandardsReport& report);

/// "3 h 10 min" ("45 min", "2 h", "1 h 0 min 5 s") of whole seconds.
std::string duration_text(long long seconds);

}  // namespace sciagraph::io
