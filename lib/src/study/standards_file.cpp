// study/standards_file.cpp — read_standards() (standards.h): the study file's "standards"
// object, key by key (unknown keys listed, each error naming the study file and the key), and
// the APSH probability file (CSV, errors naming its line).
#include "sciagraph/study/standards.h"

#include "study/study_json.h"

#include <gmpxx.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace sciagraph::study {

namespace {

using detail::Access;
using detail::json;
using detail::member_path;

/// "YYYY-MM-DD" that exists; month and day out.
std::string read_date(const Access& a, const json& v, const std::string& path, int& month, int& day) {
  const std::string s = a.string(v, path);
  static const std::regex re(R"(^(\d{4})-(\d{2})-(\d{2})$)");
  std::smatch m;
  if (!std::regex_match(s, m, re)) a.fail(path, "\"" + s + "\" is not a date YYYY-MM-DD");
  const int y = std::stoi(m[1]);
  month = std::stoi(m[2]);
  day = std::stoi(m[3]);
  static const int len[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  if (month < 1 || month > 12 || day < 1 || day > len[month - 1] || (month == 2 && day == 29 && !leap))
    a.fail(path, "\"" + s + "\": no such date");
  return s;
}

/// The study's (first) year: of its date, range, year or first instant.
int study_year(const Study& s) {
  const TimeSeries& t = s.times;
  if (t.kind == TimeSeries::Kind::Year) return t.year;
  const std::string& iso = t.kind == TimeSeries::Kind::Instants ? t.instants.front() : t.from;
  return std::atoi(iso.substr(0, 4).c_str());
}

std::string march_21(int year) {
  char b[16];
  std::snprintf(b, sizeof b, "%04d-03-21", year);
  return b;
}

/// Minutes → whole seconds in (0, 86400].
long long step_seconds(const Access& a, const json& v, const std::string& path) {
  const double minutes = a.number(v, path);
  const double s = minutes * 60;
  if (minutes <= 0 || s > 86400) a.fail(path, "expected minutes in (0, 1440], got " + detail::fmt(minutes));
  if (std::fabs(s - std::round(s)) > 1e-9 * s)
    a.fail(path, detail::fmt(minutes) + " minutes is not a whole number of seconds");
  return static_cast<long long>(std::round(s));
}

/// The steps of a standard's day: `step_minutes` if given, else the study's step (a list of
/// instants has durations, not a step: then 10 minutes).
long long day_step(const Access& a, const json& v, const std::string& p, const Study& study) {
  if (v.contains("step_minutes")) return step_seconds(a, v["step_minutes"], member_path(p, "step_minutes"));
  return study.times.kind == TimeSeries::Kind::Instants ? 600 : study.times.step_seconds;
}

/// A fraction in [0, 1] (or [0, hi]) as the exact rational of its decimal.
FT fraction(const Access& a, const json& v, const std::string& path, double hi = 1) {
  return decimal_rational(a.number_in(v, path, 0, hi));
}

/// Names of the study's points; absent = all of them.
std::vector<std::string> read_point_names(const Access& a, const json& v, const std::string& p, const Study& study) {
  const std::string pp = member_path(p, "points");
  std::vector<std::string> out;
  if (!v.contains("points")) {
    for (const QueryPoint& q : study.points) out.push_back(q.name);
    if (out.empty()) a.fail(p, "the study has no \"points\" (give the window points there)");
    return out;
  }
  const json& arr = a.array(v["points"], pp);
  if (arr.empty()) a.fail(pp, "empty (name at least one of the study's points)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string pi = detail::index_path(pp, i);
    const std::string name = a.string(arr[i], pi);
    bool known = false;
    for (const QueryPoint& q : study.points) known = known || q.name == name;
    if (!known) {
      std::string names;
      for (const QueryPoint& q : study.points) names += (names.empty() ? "" : ", ") + q.name;
      a.fail(pi, "\"" + name + "\" is not one of the study's points (" + (names.empty() ? "none" : names) + ")");
    }
    if (!seen.insert(name).second) a.fail(pi, "\"" + name + "\" named twice");
    out.push_back(name);
  }
  return out;
}

En17037Spec read_en17037(const Access& a, const json& v, const Study& study) {
  const std::string p = "standards.en17037";
  a.object(v, p);
  a.known_keys(v, p, {"comment", "date", "min_altitude_deg", "step_minutes", "points"});
  En17037Spec s;
  int m = 0, d = 0;
  if (v.contains("date")) {
    s.date = read_date(a, v["date"], member_path(p, "date"), m, d);
    if (!((m == 2) || (m == 3 && d <= 21)))
      a.fail(member_path(p, "date"), "\"" + s.date + "\" is not between 1 February and 21 March (EN 17037, 5.3)");
  } else {
    s.date = march_21(study_year(study));
  }
  // EN 17037's minimum altitude depends on the site (national annex, latitude, horizon): no
  // default is guessed.
  s.min_altitude_deg = a.number_in(
      a.member(v, p, "min_altitude_deg", "the minimum sun altitude of EN 17037, degrees (national annex)"),
      member_path(p, "min_altitude_deg"), 0, 90);
  s.step_seconds = day_step(a, v, p, study);
  s.points = read_point_names(a, v, p, study);
  return s;
}

Bre209Spec read_bre209(const Access& a, const json& v, const Study& study) {
  const std::string p = "standards.bre209";
  a.object(v, p);
  a.known_keys(v, p, {"comment", "date", "receivers", "min_hours", "min_fraction", "before", "before_ratio",
                      "step_minutes"});
  Bre209Spec s;
  int m = 0, d = 0;
  s.date = v.contains("date") ? read_date(a, v["date"], member_path(p, "date"), m, d) : march_21(study_year(study));
  s.receivers = a.string(a.member(v, p, "receivers", "the garden or open space: face selectors such as "
                                                     "\"semantic:GroundSurface\" or \"id:garden\""),
                         member_path(p, "receivers"));
  if (s.receivers.empty()) a.fail(member_path(p, "receivers"), "empty (face selectors)");
  if (v.contains("min_hours")) {
    const std::string k = member_path(p, "min_hours");
    const double h = a.number_in(v["min_hours"], k, 0, 24);
    const double sec = h * 3600;
    if (std::fabs(sec - std::round(sec)) > 1e-9 * std::max(1.0, sec))
      a.fail(k, detail::fmt(h) + " h is not a whole number of seconds");
    s.min_seconds = static_cast<long long>(std::round(sec));
  }
  if (v.contains("min_fraction")) s.min_fraction = fraction(a, v["min_fraction"], member_path(p, "min_fraction"));
  if (v.contains("before")) s.before = fraction(a, v["before"], member_path(p, "before"));
  if (v.contains("before_ratio")) s.before_ratio = fraction(a, v["before_ratio"], member_path(p, "before_ratio"));
  s.step_seconds = day_step(a, v, p, study);
  return s;
}

ApshSpec read_apsh(const Access& a, const json& v, const Study& study) {
  const std::string p = "standards.apsh";
  a.object(v, p);
  a.known_keys(v, p, {"comment", "probability_file", "year", "points", "annual_min", "winter_min", "before_scene",
                      "before_ratio", "max_loss"});
  ApshSpec s;
  const std::string k = member_path(p, "probability_file");
  const std::string file = a.string(
      a.member(v, p, "probability_file", "a CSV of month,hour,probability (docs/sunstudy.md)"), k);
  if (file.empty()) a.fail(k, "empty file name");
  namespace fs = std::filesystem;
  const fs::path fp(file);
  s.probability_file = (fp.is_absolute() ? fp : fs::path(study.path).parent_path() / fp).lexically_normal().string();
  if (!fs::is_regular_file(s.probability_file))
    a.fail(k, "\"" + file + "\": no such file (looked for " + s.probability_file + ")");
  s.year = v.contains("year") ? int(a.integer_in(v["year"], member_path(p, "year"), 1, 6000)) : study_year(study);
  s.points = read_point_names(a, v, p, study);
  if (v.contains("annual_min")) s.annual_min = fraction(a, v["annual_min"], member_path(p, "annual_min"));
  if (v.contains("winter_min")) s.winter_min = fraction(a, v["winter_min"], member_path(p, "winter_min"));
  if (v.contains("before_scene")) {  // the existing situation: BR 209 3.2.11's loss rule
    const std::string kb = member_path(p, "before_scene");
    const std::string b = a.string(v["before_scene"], kb);
    if (b.empty()) a.fail(kb, "empty file name");
    const fs::path bp(b);
    s.before_scene = (bp.is_absolute() ? bp : fs::path(study.path).parent_path() / bp).lexically_normal().string();
    if (!fs::is_regular_file(s.before_scene)) a.fail(kb, "\"" + b + "\": no such file (looked for " + s.before_scene + ")");
  }
  for (const char* key : {"before_ratio", "max_loss"})
    if (v.contains(key) && s.before_scene.empty())
      a.fail(member_path(p, key), "needs \"before_scene\" (the existing situation)");
  if (v.contains("before_ratio")) s.loss_ratio = fraction(a, v["before_ratio"], member_path(p, "before_ratio"));
  if (v.contains("max_loss")) s.max_loss = fraction(a, v["max_loss"], member_path(p, "max_loss"));
  s.permille = read_probability_csv(s.probability_file);
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

FT decimal_rational(double x) {
  // The shortest text that reads back as x is the decimal the user wrote (or an equal one).
  FT v;
  return rational_of_decimal(detail::fmt(x), v) ? v : exact(x);
}

bool rational_of_decimal(const std::string& text, FT& out) {
  static const std::regex re(R"(^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d{1,4}))?$)");
  std::smatch m;
  if (!std::regex_match(text, m, re) || m[2].length() + m[3].length() == 0) return false;
  const mpz_class digits(m[2].str() + m[3].str(), 10);
  const long e = (m[4].matched ? std::stol(m[4]) : 0) - static_cast<long>(m[3].length());
  mpz_class ten;
  mpz_ui_pow_ui(ten.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
  mpq_class q = e < 0 ? mpq_class(digits, ten) : mpq_class(digits * ten);
  q.canonicalize();
  if (m[1].str() == "-") q = -q;
  out = FT(q);
  return true;
}

std::array<std::array<int, 24>, 12> read_probability_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read");
  std::array<std::array<int, 24>, 12> pm{};
  std::array<std::array<bool, 24>, 12> seen{};
  std::string line;
  int n = 0;
  bool header = false;
  static const std::regex row(R"(^(\d{1,2})\s*,\s*(\d{1,2})\s*,\s*(0|1|0?\.\d{1,3}|0\.|1\.0{0,3})$)");
  while (std::getline(in, line)) {
    ++n;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const std::string where = "line " + std::to_string(n);
    if (!header) {
      std::string h;
      for (char c : s)
        if (c != ' ' && c != '\t') h += c;
      if (h != "month,hour,probability")
        throw InputError(path, where, "expected the header \"month,hour,probability\", got \"" + s + "\"");
      header = true;
      continue;
    }
    std::smatch m;
    if (!std::regex_match(s, m, row))
      throw InputError(path, where, "\"" + s + "\": expected month,hour,probability (month 1-12, local hour 0-23, "
                                               "a probability 0…1 with at most 3 decimals)");
    const int mo = std::stoi(m[1]), h = std::stoi(m[2]);
    if (mo < 1 || mo > 12) throw InputError(path, where, "month " + m[1].str() + " out of range 1-12");
    if (h > 23) throw InputError(path, where, "hour " + m[2].str() + " out of range 0-23");
    std::string p = m[3].str();
    const auto dot = p.find('.');
    const std::string whole = dot == std::string::npos ? p : p.substr(0, dot);
    std::string frac = dot == std::string::npos ? "" : p.substr(dot + 1);
    frac.resize(3, '0');
    const int v = (whole == "1" ? 1000 : 0) + std::stoi(frac);
    if (v > 1000) throw InputError(path, where, "probability " + p + " above 1");
    if (seen[mo - 1][h]) throw InputError(path, where, "month " + std::to_string(mo) + ", hour " + std::to_string(h) + " given twice");
    seen[mo - 1][h] = true;
    pm[mo - 1][h] = v;
  }
  if (!header) throw InputError(path, "", "empty probability file (expected the header \"month,hour,probability\")");
  return pm;
}

Standards read_standards(const Study& study) {
  Standards st;
  if (study.raw_json.empty()) return st;
  const json root = json::parse(study.raw_json);  // read_study checked it is an object
  const Access a{study.path};
  a.known_keys(root, "standards", {"comment", "en17037", "bre209", "apsh"});
  if (root.contains("comment")) a.string(root["comment"], "standards.comment");
  if (root.contains("en17037")) st.en17037 = read_en17037(a, root["en17037"], study);
  if (root.contains("bre209")) st.bre209 = read_bre209(a, root["bre209"], study);
  if (root.contains("apsh")) st.apsh = read_apsh(a, root["apsh"], study);
  return st;
}

}  // namespace sciagraph::study
