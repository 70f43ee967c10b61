// study/series.cpp — expand_steps() (series.h): the study's time steps in UTC instants, each
// with the sun's position (SPA at the sample instant), its direction and the exact direction.
//
// Days are walked as instants, not as clock readings: a day's window is [the instant of
// day_start, the instant of day_end) of the local date (sun::Zone::instant, which resolves a
// spring-forward gap to its end), cut into steps of step_seconds from its start, the last one
// shortened to the window's end. So the sum of the durations is the window's true length, 23 h
// on a spring-forward day, 25 h on an autumn day.
#include "sciagraph/study/series.h"

#include "sciagraph/core/error.h"
#include "sciagraph/sun/exact_direction.h"
#include "sciagraph/sun/solar.h"
#include "study/series_detail.h"
#include "study/study_json.h"

#include <algorithm>

namespace sciagraph::study {

namespace {

constexpr long long kUs = 1000000;

/// SPA's input for the site at a civil time.
sun::SpaInput spa_input(const Site& site, const sun::CivilTime& t) {
  sun::SpaInput in;
  in.year = t.year, in.month = t.month, in.day = t.day, in.hour = t.hour, in.minute = t.minute;
  in.second = t.second, in.timezone = t.utc_offset_hours;
  in.latitude = site.latitude, in.longitude = site.longitude, in.elevation = site.elevation;
  in.pressure = site.pressure, in.temperature = site.temperature, in.refraction = site.refraction;
  in.delta_t = site.delta_t, in.delta_ut1 = site.delta_ut1;
  in.day_events = false;  // a step needs the position only (A.2 would cost four more evaluations)
  return in;
}

/// One step of [start, start + seconds) with its sun at `sample` (UTC microseconds).
Step make_step(const Study& study, const sun::Zone& zone, sun::UtcMicros start, long long seconds,
               sun::UtcMicros sample, const std::string& min_reason) {
  Step s;
  s.start = zone.civil(start);
  s.sample = zone.civil(sample);
  s.seconds = seconds;
  s.start_utc = start;
  s.sample_utc = sample;
  const sun::SolarPosition p = sun::solar_position(spa_input(study.site, s.sample));
  s.zenith = p.zenith, s.azimuth = p.azimuth, s.elevation = p.elevation;
  s.direction = sun::sun_direction(p.azimuth, p.elevation, study.site.north_deg);
  if (p.elevation <= 0) {
    s.skipped = true;
    s.skip_reason = "sun below the horizon";
  } else if (p.elevation < study.min_altitude_deg) {
    s.skipped = true;
    s.skip_reason = min_reason;
  } else {
    s.exact = sun::exact_direction(s.direction);
  }
  return s;
}

}  // namespace

sun::SolarPosition detail::sun_at(const Site& site, sun::UtcMicros t) {
  const long long day = (t >= 0 ? t : t - (kMicrosPerDay - 1)) / kMicrosPerDay;
  const long long us = t - day * kMicrosPerDay;
  sun::CivilTime c;
  civil_from_days(day, c.year, c.month, c.day);
  c.hour = int(us / 3600000000LL);
  c.minute = int(us / 60000000LL % 60);
  c.second = double(us % 60000000LL) * 1e-6;
  return sun::solar_position(spa_input(site, c));
}

std::vector<Step> expand_steps(const Study& study) {
  const sun::Zone zone = detail::site_zone(study);
  const TimeSeries& t = study.times;
  if (t.step_seconds <= 0) throw InputError(study.path, "times.step_minutes", "the step must be positive");
  const std::string min_reason = "sun below the minimum altitude " + detail::fmt(study.min_altitude_deg) + "°";
  const long long step = t.step_seconds * kUs;
  std::vector<Step> steps;

  if (t.kind == TimeSeries::Kind::Instants) {
    std::vector<sun::UtcMicros> at;
    for (std::size_t i = 0; i < t.instants.size(); ++i)
      at.push_back(sun::utc_instant(
          detail::resolve_instant(study, t.instants[i], detail::index_path("times.instants", i))));
    std::sort(at.begin(), at.end());
    for (const sun::UtcMicros i : at) {
      const sun::UtcMicros start = t.sample_centre ? i - step / 2 : i;
      steps.push_back(make_step(study, zone, start, t.step_seconds, i, min_reason));
    }
  } else {
    long long first = 0, last = 0;
    detail::day_range(t, first, last);
    steps.reserve(std::size_t((last - first + 1) * ((t.day_end_seconds - t.day_start_seconds) / t.step_seconds + 1)));
    for (long long day = first; day <= last; ++day) {
      int y = 0, m = 0, d = 0;
      detail::civil_from_days(day, y, m, d);
      const sun::UtcMicros begin = zone.instant(y, m, d, t.day_start_seconds * kUs);
      const sun::UtcMicros end = zone.instant(y, m, d, t.day_end_seconds * kUs);
      for (sun::UtcMicros s = begin; s < end; s += step) {
        const long long dur = std::min(step, end - s);
        steps.push_back(make_step(study, zone, s, dur / kUs, t.sample_centre ? s + dur / 2 : s, min_reason));
      }
    }
  }
  for (std::size_t i = 0; i < steps.size(); ++i) steps[i].index = int(i);
  return steps;
}

}  // namespace sciagraph::study
