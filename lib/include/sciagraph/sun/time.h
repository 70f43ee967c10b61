// time.h — a local civil time and its UTC offset, from the command line's time and zone.
//
// Inputs: an ISO 8601 time `YYYY-MM-DDTHH:MM[:SS[.fff]]`, optionally ending in `Z` or `±hh:mm`
// (`±hhmm`, `±hh`), and a zone: an IANA name resolved through Howard Hinnant's date library on
// the system tz database (`Europe/Amsterdam`), a fixed offset (`+02:00`), `Z` / `UTC`, or "" (UTC,
// or the time's own offset). Output: the civil time in the zone with the offset in force at that
// instant, as SPA takes it. Daylight saving: a local time in a spring-forward gap is an InputError
// naming it; an ambiguous autumn time takes the earlier instant (the offset before the change)
// and says so in a note. An offset in the time fixes the instant; an IANA zone then shows it in
// that zone's local time. Bad input throws InputError naming the option and the value. Nothing
// here is approximate: seconds are kept to the microsecond.
#pragma once

#include <string>
#include <vector>

namespace date {
class time_zone;
}

namespace sciagraph::sun {

struct CivilTime {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  double second = 0;
  double utc_offset_hours = 0;     ///< east positive, in force at this instant
  std::string zone;                ///< "Europe/Amsterdam (CET)", "+02:00", "UTC"
  std::vector<std::string> notes;  ///< e.g. the ambiguous-time choice
};

/// The civil time of `time` in `zone` (see the contract above). Throws InputError.
CivilTime resolve_time(const std::string& time, const std::string& zone);

/// The civil time in `zone` of an event given as local hours of `t`'s date at `t`'s offset (as
/// SPA's sunrise/transit/sunset are): an event across a daylight-saving change gets the offset in
/// force at its own instant. `zone` as for resolve_time(); a fixed or empty zone keeps the offset.
CivilTime event_time(const CivilTime& t, double local_hours, const std::string& zone);

/// Microseconds since 1970-01-01T00:00:00Z (POSIX time: no leap seconds), the instants a study
/// walks (study/series.h).
using UtcMicros = long long;

/// A zone resolved once, for walking many instants: an IANA zone, a fixed offset or UTC, as
/// resolve_time() takes it.
class Zone {
 public:
  /// `zone` as for resolve_time() ("" = UTC). \throws InputError("", option + " " + zone, …)
  /// for an unknown zone.
  explicit Zone(const std::string& zone, const std::string& option = "--tz");
  /// The civil time of the instant `t` in this zone, with the offset in force at `t`.
  CivilTime civil(UtcMicros t) const;
  /// The instant of the local civil time `micros` after the local midnight of the date (0 ≤
  /// micros ≤ 24 h; 24 h is the next date's 00:00). A local time in a spring-forward gap maps
  /// to the gap's end (the instant the clocks jump: an interval starting in the gap starts
  /// there), an ambiguous one to the earlier instant. \pre a valid date.
  UtcMicros instant(int year, int month, int day, long long micros) const;
  /// The zone's standard offset at `t` (without daylight saving), hours east: what a sun-path
  /// diagram's hour lines are drawn in.
  double standard_offset_hours(UtcMicros t) const;
  /// "Europe/Amsterdam", "+02:00", "UTC".
  const std::string& name() const { return name_; }

 private:
  const date::time_zone* tz_ = nullptr;
  long long offset_minutes_ = 0;  ///< fixed zones
  std::string name_;
};

/// The instant of a civil time (its fields at its utc_offset_hours).
UtcMicros utc_instant(const CivilTime& t);

/// Local hours [0, 24) as "HH:MM:SS" (rounded to the second).
std::string format_hours(double hours);

/// "2026-03-21T12:00:00+01:00".
std::string format_civil(const CivilTime& t);

}  // namespace sciagraph::sun
