// time.cpp — ISO times and zones (time.h) through Howard Hinnant's date library (date/tz.h,
// USE_OS_TZDB: the system's /usr/share/zoneinfo).
#include "sciagraph/sun/time.h"

#include "sciagraph/core/error.h"

#include <date/tz.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <regex>

namespace sciagraph::sun {

namespace {

using std::chrono::microseconds;
using std::chrono::minutes;
using LocalUs = date::local_time<microseconds>;
using SysUs = date::sys_time<microseconds>;

[[noreturn]] void bad(const std::string& option, const std::string& value, const std::string& what) {
  throw InputError("", option + " " + value, what);
}

/// "Z", "UTC", "±hh", "±hhmm", "±hh:mm" → minutes east of UTC; nullopt if not an offset.
std::optional<minutes> parse_offset(const std::string& s, const std::string& option, const std::string& value) {
  if (s == "Z" || s == "UTC" || s == "utc" || s == "z") return minutes(0);
  static const std::regex re(R"(^([+-])(\d{2})(?::?(\d{2}))?$)");
  std::smatch m;
  if (!std::regex_match(s, m, re)) return std::nullopt;
  const int h = std::stoi(m[2]), mi = m[3].matched ? std::stoi(m[3]) : 0;
  if (h > 18 || mi > 59) bad(option, value, "offset " + s + " is outside -18:00 .. +18:00");
  return minutes((m[1] == "-" ? -1 : 1) * (h * 60 + mi));
}

std::string offset_text(minutes off) {
  const long long t = off.count(), a = t < 0 ? -t : t;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%c%02lld:%02lld", t < 0 ? '-' : '+', a / 60, a % 60);
  return buf;
}

std::string local_text(LocalUs lt) {
  const auto day = date::floor<date::days>(lt);
  const date::year_month_day ymd{day};
  const date::hh_mm_ss<microseconds> tod{lt - day};
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02d", int(ymd.year()), unsigned(ymd.month()),
                unsigned(ymd.day()), int(tod.hours().count()), int(tod.minutes().count()),
                int(tod.seconds().count()));
  return buf;
}

CivilTime civil(LocalUs lt, minutes off, std::string zone) {
  CivilTime c;
  const auto day = date::floor<date::days>(lt);
  const date::year_month_day ymd{day};
  const date::hh_mm_ss<microseconds> tod{lt - day};
  c.year = int(ymd.year());
  c.month = int(unsigned(ymd.month()));
  c.day = int(unsigned(ymd.day()));
  c.hour = int(tod.hours().count());
  c.minute = int(tod.minutes().count());
  c.second = double(tod.seconds().count()) + double(tod.subseconds().count()) * 1e-6;
  c.utc_offset_hours = double(off.count()) / 60.0;
  c.zone = std::move(zone);
  return c;
}

}  // namespace

CivilTime resolve_time(const std::string& time, const std::string& zone) {
  static const std::regex re(
      R"(^(\d{4})-(\d{2})-(\d{2})[T ](\d{2}):(\d{2})(?::(\d{2})(?:\.(\d{1,6}))?)?(Z|z|[+-]\d{2}(?::?\d{2})?)?$)");
  std::smatch m;
  if (!std::regex_match(time, m, re))
    bad("--time", time, "not an ISO time YYYY-MM-DDTHH:MM[:SS[.ffffff]][Z|+hh:mm]");
  const date::year_month_day ymd{date::year(std::stoi(m[1])), date::month(unsigned(std::stoi(m[2]))),
                                 date::day(unsigned(std::stoi(m[3])))};
  if (!ymd.ok()) bad("--time", time, "no such date");
  const int h = std::stoi(m[4]), mi = std::stoi(m[5]), s = m[6].matched ? std::stoi(m[6]) : 0;
  if (h > 23 || mi > 59 || s > 59) bad("--time", time, "no such time of day");
  long long us = 0;
  if (m[7].matched) {
    std::string f = m[7].str();
    f.resize(6, '0');
    us = std::stoll(f);
  }
  const LocalUs lt = LocalUs(date::local_days(ymd)) + std::chrono::hours(h) + minutes(mi) + std::chrono::seconds(s) +
                     microseconds(us);
  std::optional<minutes> in_time;
  if (m[8].matched) in_time = parse_offset(m[8].str(), "--time", time);

  // The zone: a fixed offset, or an IANA name.
  std::optional<minutes> fixed;
  const date::time_zone* tz = nullptr;
  if (!zone.empty()) {
    fixed = parse_offset(zone, "--tz", zone);
    if (!fixed) {
      try {
        tz = date::locate_zone(zone);
      } catch (const std::exception&) {
        bad("--tz", zone, "unknown time zone (expected an IANA name such as Europe/Amsterdam, Z, or +hh:mm)");
      }
    }
  }

  if (in_time) {  // the instant is fixed by the time's own offset
    const SysUs sys = SysUs((lt - *in_time).time_since_epoch());
    if (tz) {
      const date::sys_info info = tz->get_info(sys);
      const auto off = date::floor<minutes>(info.offset);
      return civil(LocalUs((sys + off).time_since_epoch()), off, zone + " (" + info.abbrev + ")");
    }
    const minutes off = fixed ? *fixed : *in_time;
    return civil(LocalUs((sys + off).time_since_epoch()), off, offset_text(off));
  }
  if (!tz) {
    const minutes off = fixed ? *fixed : minutes(0);
    return civil(lt, off, zone.empty() ? "UTC" : offset_text(off));
  }
  const date::local_info info = tz->get_info(lt);
  if (info.result == date::local_info::nonexistent)
    bad("--time", time,
        "does not exist in " + zone + ": the clocks jump from " + offset_text(date::floor<minutes>(info.first.offset)) +
            " to " + offset_text(date::floor<minutes>(info.second.offset)) +
            " at " + local_text(LocalUs((info.first.end + info.first.offset).time_since_epoch())) +
            " (a spring-forward gap)");
  const auto off = date::floor<minutes>(info.first.offset);
  CivilTime c = civil(lt, off, zone + " (" + info.first.abbrev + ")");
  if (info.result == date::local_info::ambiguous)
    c.notes.push_back(time + " is ambiguous in " + zone + " (the clocks fall back from " + offset_text(off) +
                      " to " + offset_text(date::floor<minutes>(info.second.offset)) + "): took the earlier instant, " +
                      offset_text(off) + " " + info.first.abbrev);
  return c;
}

CivilTime event_time(const CivilTime& t, double local_hours, const std::string& zone) {
  const date::year_month_day ymd{date::year(t.year), date::month(unsigned(t.month)), date::day(unsigned(t.day))};
  const minutes off(std::lround(t.utc_offset_hours * 60));
  const SysUs sys = SysUs(date::sys_days(ymd).time_since_epoch()) + microseconds(std::llround(local_hours * 3.6e9)) - off;
  const date::time_zone* tz = nullptr;
  if (!zone.empty() && !parse_offset(zone, "--tz", zone)) tz = date::locate_zone(zone);  // resolve_time checked it
  if (!tz) return civil(LocalUs((sys + off).time_since_epoch()), off, t.zone);
  const date::sys_info info = tz->get_info(sys);
  const auto o = date::floor<minutes>(info.offset);
  return civil(LocalUs((sys + o).time_since_epoch()), o, zone + " (" + info.abbrev + ")");
}

Zone::Zone(const std::string& zone, const std::string& option) {
  if (zone.empty()) {
    name_ = "UTC";
    return;
  }
  if (const auto fixed = parse_offset(zone, option, zone)) {
    offset_minutes_ = fixed->count();
    name_ = fixed->count() == 0 && (zone == "Z" || zone == "z" || zone == "UTC" || zone == "utc") ? "UTC" : offset_text(*fixed);
    return;
  }
  try {
    tz_ = date::locate_zone(zone);
  } catch (const std::exception&) {
    bad(option, zone, "unknown time zone (expected an IANA name such as Europe/Amsterdam, Z, or +hh:mm)");
  }
  name_ = zone;
}

CivilTime Zone::civil(UtcMicros t) const {
  const SysUs sys{microseconds(t)};
  if (!tz_) {
    const minutes off(offset_minutes_);
    return sun::civil(LocalUs((sys + off).time_since_epoch()), off, name_);
  }
  const date::sys_info info = tz_->get_info(sys);
  const auto off = date::floor<minutes>(info.offset);
  return sun::civil(LocalUs((sys + off).time_since_epoch()), off, name_ + " (" + info.abbrev + ")");
}

double Zone::standard_offset_hours(UtcMicros t) const {
  if (!tz_) return double(offset_minutes_) / 60.0;
  // On the system's zoneinfo (USE_OS_TZDB) sys_info::save is only a flag (1 min while daylight
  // saving is in force, seen on Europe/Amsterdam: offset 7200 s, save 1 min in June), not the
  // amount: take the offset of the last period before `t` without it.
  date::sys_info info = tz_->get_info(SysUs{microseconds(t)});
  for (int i = 0; i < 8 && info.save != minutes(0); ++i) info = tz_->get_info(info.begin - std::chrono::seconds(1));
  return double(date::floor<minutes>(info.offset).count()) / 60.0;
}

UtcMicros Zone::instant(int year, int month, int day, long long micros) const {
  const date::year_month_day ymd{date::year(year), date::month(unsigned(month)), date::day(unsigned(day))};
  const LocalUs lt = LocalUs(date::local_days(ymd)) + microseconds(micros);
  if (!tz_) return (lt.time_since_epoch() - minutes(offset_minutes_)).count();
  const date::local_info info = tz_->get_info(lt);
  if (info.result == date::local_info::nonexistent) return SysUs(info.first.end).time_since_epoch().count();
  return (lt.time_since_epoch() - info.first.offset).count();
}

UtcMicros utc_instant(const CivilTime& t) {
  const date::year_month_day ymd{date::year(t.year), date::month(unsigned(t.month)), date::day(unsigned(t.day))};
  const long long midnight = std::chrono::duration_cast<microseconds>(date::sys_days(ymd).time_since_epoch()).count();
  return midnight + (t.hour * 3600LL + t.minute * 60LL) * 1000000LL + std::llround(t.second * 1e6) -
         std::llround(t.utc_offset_hours * 60) * 60000000LL;
}

std::string format_hours(double hours) {
  long long s = std::llround(hours * 3600.0);
  s = ((s % 86400) + 86400) % 86400;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

std::string format_civil(const CivilTime& t) {
  char buf[64];
  const int whole = int(std::floor(t.second));
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d", t.year, t.month, t.day, t.hour, t.minute, whole);
  return buf + offset_text(minutes(std::lround(t.utc_offset_hours * 60)));
}

}  // namespace sciagraph::sun
