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

/// Local hours [0, 24) as "HH:MM:SS" (rounded to the second).
std::string format_hours(double hours);

/// "2026-03-21T12:00:00+01:00".
std::string format_civil(const CivilTime& t);

}  // namespace sciagraph::sun
