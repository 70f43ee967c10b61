// study/series_detail.h — what the study-file reader (study_file.cpp) and the step expansion
// (series.cpp) and the sun-path diagram (sun_path.cpp) share: the site's zone, the instants of a
// list (each error naming the key), date arithmetic, SPA at a UTC instant.
#pragma once

#include "sciagraph/study/series.h"
#include "sciagraph/sun/solar.h"
#include "sciagraph/sun/time.h"

#include <cstdio>
#include <string>

namespace sciagraph::study::detail {

/// The site's zone. \throws InputError(study.path, "site.timezone", "unknown time zone …").
sun::Zone site_zone(const Study& study);

/// The civil time of `text` (an instant of the list) in the site's zone.
/// \throws InputError(study.path, key, "\"text\": …") for a malformed time, a date that does not
/// exist or a local time in a spring-forward gap.
sun::CivilTime resolve_instant(const Study& study, const std::string& text, const std::string& key);

// Days since 1970-01-01 of a proleptic Gregorian date and back (H. Hinnant's public-domain
// "chrono-compatible low-level date algorithms"); date arithmetic stays out of the sun stage's
// interface.
inline long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}
inline void civil_from_days(long long z, int& y, int& m, int& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = int(doy - (153 * mp + 2) / 5 + 1);
  m = int(mp < 10 ? mp + 3 : mp - 9);
  y = int(yoe + era * 400 + (m <= 2));
}
inline long long days_of(const std::string& iso) {  // "YYYY-MM-DD", checked by read_study
  int y = 0, m = 0, d = 0;
  std::sscanf(iso.c_str(), "%d-%d-%d", &y, &m, &d);
  return days_from_civil(y, unsigned(m), unsigned(d));
}

inline constexpr long long kMicrosPerDay = 86400LL * 1000000LL;

/// SPA's position of the sun at the site at the UTC instant `t` (the day's events not computed).
sun::SolarPosition sun_at(const Site& site, sun::UtcMicros t);

/// The first and last day (days_from_civil) of a Day, Range or Year series.
inline void day_range(const TimeSeries& t, long long& first, long long& last) {
  if (t.kind == TimeSeries::Kind::Year) {
    first = days_from_civil(t.year, 1, 1);
    last = days_from_civil(t.year, 12, 31);
  } else {
    first = days_of(t.from);
    last = t.kind == TimeSeries::Kind::Day ? first : days_of(t.to);
  }
}

}  // namespace sciagraph::study::detail
