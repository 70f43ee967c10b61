// study/sun_path.cpp — sun_path_diagram() (sun_path.h): the days shown, their paths sampled in
// time with the horizon crossings bisected, the hour lines across the days, the steps as dots.
#include "sciagraph/study/sun_path.h"

#include "study/series_detail.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace sciagraph::study {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long long kHour = 3600LL * 1000000LL;

struct Day {
  long long days = 0;  // since 1970-01-01
  bool in_study = false, reference = false;
};

std::string iso_date(long long days) {
  int y = 0, m = 0, d = 0;
  detail::civil_from_days(days, y, m, d);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", y, m, d);
  return buf;
}

/// The study's days (see the contract: more than max_days become the 21st of each month).
std::vector<long long> study_days(const Study& study, const std::vector<Step>& steps, int max_days) {
  const TimeSeries& t = study.times;
  std::vector<long long> all;
  if (t.kind == TimeSeries::Kind::Instants) {
    std::set<long long> s;
    for (const Step& st : steps) s.insert(detail::days_from_civil(st.sample.year, unsigned(st.sample.month), unsigned(st.sample.day)));
    all.assign(s.begin(), s.end());
  } else {
    long long first = 0, last = 0;
    detail::day_range(t, first, last);
    for (long long d = first; d <= last; ++d) all.push_back(d);
  }
  if (int(all.size()) <= max_days) return all;
  std::vector<long long> picked;
  for (const long long d : all) {
    int y = 0, m = 0, dd = 0;
    detail::civil_from_days(d, y, m, dd);
    if (dd == 21) picked.push_back(d);
  }
  if (!picked.empty()) return picked;
  for (int i = 0; i < max_days; ++i) picked.push_back(all[std::size_t(i) * (all.size() - 1) / std::size_t(max_days - 1)]);
  return picked;
}

/// The sun's path on one local date: samples while up, crossings bisected.
std::vector<std::vector<SkyPoint>> day_runs(const Site& site, const sun::Zone& zone, long long days, int sample_minutes,
                                            sun::DayKind& kind) {
  int y = 0, m = 0, d = 0;
  detail::civil_from_days(days, y, m, d);
  const sun::UtcMicros begin = zone.instant(y, m, d, 0), end = zone.instant(y, m, d, 24 * kHour);
  const long long step = sample_minutes * 60LL * 1000000LL;
  std::vector<std::vector<SkyPoint>> runs;
  auto elev = [&](sun::UtcMicros t) { return detail::sun_at(site, t); };
  sun::UtcMicros t0 = begin;
  sun::SolarPosition p0 = elev(t0);
  bool up0 = p0.elevation > 0, any_up = up0, any_down = !up0;
  if (up0) runs.push_back({sky_point(p0.azimuth, p0.elevation)});
  while (t0 < end) {
    const sun::UtcMicros t1 = std::min(end, t0 + step);
    const sun::SolarPosition p1 = elev(t1);
    const bool up1 = p1.elevation > 0;
    if (up1 != up0) {  // bisect the crossing to 0.1 s
      sun::UtcMicros lo = t0, hi = t1;
      while (hi - lo > 100000) {
        const sun::UtcMicros mid = lo + (hi - lo) / 2;
        ((elev(mid).elevation > 0) == up0 ? lo : hi) = mid;
      }
      const sun::SolarPosition pc = elev(up0 ? lo : hi);
      const SkyPoint c = sky_point(pc.azimuth, 0);
      if (up1) runs.push_back({c});
      else runs.back().push_back(c);
    }
    if (up1) runs.back().push_back(sky_point(p1.azimuth, p1.elevation));
    any_up = any_up || up1;
    any_down = any_down || !up1;
    t0 = t1;
    p0 = p1;
    up0 = up1;
  }
  kind = !any_down ? sun::DayKind::polar_day : !any_up ? sun::DayKind::polar_night : sun::DayKind::rises_and_sets;
  return runs;
}

}  // namespace

SkyPoint sky_point(double azimuth_deg, double elevation_deg) {
  const double e = std::clamp(elevation_deg, 0.0, 90.0);
  const double r = std::tan((90.0 - e) / 2.0 * kPi / 180.0);
  const double a = azimuth_deg * kPi / 180.0;
  return {azimuth_deg, elevation_deg, r * std::sin(a), r * std::cos(a)};
}

SunPathDiagram sun_path_diagram(const Study& study, const std::vector<Step>& steps, const SunPathOptions& opt) {
  const sun::Zone zone = detail::site_zone(study);
  SunPathDiagram dg;
  dg.title = study.path.empty() ? "sun path" : study.path.substr(study.path.find_last_of('/') + 1);
  dg.latitude = study.site.latitude;
  dg.longitude = study.site.longitude;
  dg.zone = zone.name();
  for (double e = opt.ring_step_deg; e < 90 - 1e-9; e += opt.ring_step_deg) dg.rings_deg.push_back(e);
  for (double a = 0; a < 360 - 1e-9; a += opt.spoke_step_deg) dg.spokes_deg.push_back(a);

  // The days shown: the study's, then the references not among them.
  std::vector<Day> days;
  for (const long long d : study_days(study, steps, std::max(2, opt.max_days))) days.push_back({d, true, false});
  if (opt.reference_days && !days.empty()) {
    int y = 0, m = 0, dd = 0;
    detail::civil_from_days(days.front().days, y, m, dd);
    for (const unsigned month : {3u, 6u, 12u}) {
      const long long r = detail::days_from_civil(y, month, 21);
      auto it = std::find_if(days.begin(), days.end(), [&](const Day& x) { return x.days == r; });
      if (it != days.end()) it->reference = true;
      else days.push_back({r, false, true});
    }
  }
  std::vector<std::pair<DayPath, long long>> paths;
  for (const Day& d : days) {
    DayPath p;
    p.date = iso_date(d.days);
    p.in_study = d.in_study;
    p.reference = d.reference;
    int y = 0, m = 0, dd = 0;
    detail::civil_from_days(d.days, y, m, dd);
    p.declination = detail::sun_at(study.site, zone.instant(y, m, dd, 12 * kHour)).delta;
    p.runs = day_runs(study.site, zone, d.days, std::max(1, opt.sample_minutes), p.kind);
    paths.emplace_back(std::move(p), d.days);
  }
  std::stable_sort(paths.begin(), paths.end(), [](const auto& a, const auto& b) { return a.first.declination < b.first.declination; });
  if (!paths.empty()) {
    int y = 0, m = 0, dd = 0;
    detail::civil_from_days(paths.front().second, y, m, dd);
    dg.standard_offset_hours = zone.standard_offset_hours(zone.instant(y, m, dd, 12 * kHour));
  }

  // Hour lines in local standard time, across 21 December … 21 June of the first day's year:
  // the declination rises through its whole range, so each line is one smooth curve (the study's
  // days would zigzag between the two halves of the year by the equation of time).
  std::vector<long long> hour_days;
  if (!paths.empty()) {
    int y = 0, m = 0, dd = 0;
    detail::civil_from_days(paths.front().second, y, m, dd);
    hour_days.push_back(detail::days_from_civil(y - 1, 12, 21));
    for (unsigned month = 1; month <= 6; ++month) hour_days.push_back(detail::days_from_civil(y, month, 21));
  }
  for (int h = 0; h < 24; ++h) {
    HourLine line;
    line.hour = h;
    bool open = false;
    for (const long long d : hour_days) {
      int y = 0, m = 0, dd = 0;
      detail::civil_from_days(d, y, m, dd);
      const double off = zone.standard_offset_hours(zone.instant(y, m, dd, 12 * kHour));
      const sun::UtcMicros t = d * detail::kMicrosPerDay + h * kHour - std::llround(off * 3600.0) * 1000000LL;
      const sun::SolarPosition s = detail::sun_at(study.site, t);
      if (s.elevation <= 0) {
        open = false;
        continue;
      }
      if (!open) line.runs.emplace_back();
      open = true;
      line.runs.back().push_back(sky_point(s.azimuth, s.elevation));
    }
    if (!line.runs.empty()) dg.hours.push_back(std::move(line));
  }
  for (auto& [p, d] : paths) dg.days.push_back(std::move(p));

  for (const Step& s : steps) {
    if (s.elevation <= 0) continue;
    (s.skipped ? dg.low_steps : dg.lit_steps).push_back(sky_point(s.azimuth, s.elevation));
  }
  return dg;
}

}  // namespace sciagraph::study
