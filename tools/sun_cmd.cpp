// `sciagraph sun` — the sun's position (NREL SPA) for a site and a local time, the day's sunrise,
// transit and sunset, and the scene's direction vector toward the sun; --json for scripts.
#include "commands.h"

#include "sciagraph/core/error.h"
#include "sciagraph/sun/solar.h"
#include "sciagraph/sun/time.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace sciagraph::tools {

namespace {

struct SunArgs {
  double lat = NAN, lon = NAN;
  std::string time, tz;
  double delta_t = 69.2, delta_ut1 = 0, pressure = 1013.25, temperature = 12, elevation = 0, north = 0;
  bool no_refraction = false, json = false;
};

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// InputError "--lat 91: latitude outside [-90, 90]" for a non-finite or out-of-range option.
void check(const char* option, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError("", std::string(option) + " " + num(v),
                     std::isfinite(v) ? "outside [" + num(lo) + ", " + num(hi) + "]" : "not a finite number");
}

const char* kind_name(sun::DayKind k) {
  switch (k) {
    case sun::DayKind::polar_day: return "polar day";
    case sun::DayKind::polar_night: return "polar night";
    default: return "rises and sets";
  }
}

int run(const SunArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  check("--lat", a.lat, -90, 90);
  check("--lon", a.lon, -180, 180);
  check("--delta-t", a.delta_t, -8000, 8000);
  check("--delta-ut1", a.delta_ut1, -1, 1);
  check("--pressure", a.pressure, 0, 5000);
  check("--temperature", a.temperature, -272.99, 6000);
  check("--elevation", a.elevation, -6500000, 1e8);
  check("--north", a.north, -360, 360);
  const sun::CivilTime ct = sun::resolve_time(a.time, a.tz);
  if (ct.year < -2000 || ct.year > 6000) throw InputError("", "--time " + a.time, "year outside SPA's -2000 .. 6000");

  sun::SpaInput in;
  in.year = ct.year, in.month = ct.month, in.day = ct.day, in.hour = ct.hour, in.minute = ct.minute;
  in.second = ct.second, in.timezone = ct.utc_offset_hours;
  in.delta_t = a.delta_t, in.delta_ut1 = a.delta_ut1, in.latitude = a.lat, in.longitude = a.lon;
  in.elevation = a.elevation, in.pressure = a.pressure, in.temperature = a.temperature;
  in.refraction = !a.no_refraction;
  if (const std::string why = sun::validate_spa_input(in); !why.empty()) throw InputError("", "input", why);
  const sun::SolarPosition s = sun::solar_position(in);
  const auto d = sun::sun_direction(s.azimuth, s.elevation, a.north);
  const bool events = s.day.kind == sun::DayKind::rises_and_sets;
  // An event on the other side of a daylight-saving change is shown at its own offset.
  auto event = [&](double hours) {
    const sun::CivilTime e = sun::event_time(ct, hours, a.tz);
    std::string text = sun::format_hours(e.hour + e.minute / 60.0 + e.second / 3600.0);
    if (e.utc_offset_hours != ct.utc_offset_hours) text += " (" + sun::format_civil(e).substr(19) + ")";
    return text;
  };
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (const auto& n : ct.notes) std::cerr << "note: " << n << "\n";
  if (a.json) {
    nlohmann::json j = {
        {"time", sun::format_civil(ct)}, {"zone", ct.zone}, {"latitude", a.lat}, {"longitude", a.lon},
        {"julian_day", s.jd}, {"zenith", s.zenith}, {"azimuth", s.azimuth}, {"elevation", s.elevation},
        {"declination", s.delta}, {"right_ascension", s.alpha}, {"hour_angle", s.H},
        {"refraction", in.refraction}, {"direction", {d[0], d[1], d[2]}}, {"north", a.north},
        {"day", kind_name(s.day.kind)}, {"transit", event(s.day.transit)},
        {"transit_elevation", s.day.transit_elevation}, {"notes", ct.notes}};
    j["sunrise"] = events ? nlohmann::json(event(s.day.sunrise)) : nlohmann::json(nullptr);
    j["sunset"] = events ? nlohmann::json(event(s.day.sunset)) : nlohmann::json(nullptr);
    std::cout << std::setprecision(10) << j.dump(2) << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(5);
  std::cout << "time       " << sun::format_civil(ct) << " (" << ct.zone << ")\n"
            << "site       latitude " << a.lat << ", longitude " << a.lon << ", elevation " << a.elevation << " m\n"
            << "zenith     " << s.zenith << " deg" << (in.refraction ? " (refraction corrected)" : " (no refraction)") << "\n"
            << "azimuth    " << s.azimuth << " deg (from north, eastward)\n"
            << "elevation  " << s.elevation << " deg\n"
            << "direction  " << std::setprecision(9) << d[0] << " " << d[1] << " " << d[2]
            << " (scene, z up, north = +y turned " << std::setprecision(3) << a.north << " deg counter-clockwise)\n";
  if (events)
    std::cout << "sunrise    " << event(s.day.sunrise) << "\n";
  else
    std::cout << "sunrise    none (" << kind_name(s.day.kind) << ")\n";
  std::cout << "transit    " << event(s.day.transit) << " (elevation " << std::setprecision(3)
            << s.day.transit_elevation << " deg)\n";
  if (events)
    std::cout << "sunset     " << event(s.day.sunset) << "\n";
  else
    std::cout << "sunset     none (" << kind_name(s.day.kind) << ")\n";
  std::cout << std::defaultfloat << std::setprecision(6) << "sun: azimuth " << s.azimuth << " deg, elevation "
            << s.elevation << " deg at " << sun::format_civil(ct) << ", " << kind_name(s.day.kind) << "; SPA in "
            << seconds << " s\n";
  return 0;
}

}  // namespace

std::function<int()> add_sun_command(CLI::App& app) {
  auto args = std::make_shared<SunArgs>();
  CLI::App* sub = app.add_subcommand("sun", "the sun's position (NREL SPA), sunrise/transit/sunset, direction vector");
  sub->add_option("--lat", args->lat, "latitude, degrees north")->required();
  sub->add_option("--lon", args->lon, "longitude, degrees east")->required();
  sub->add_option("--time", args->time, "local time YYYY-MM-DDTHH:MM[:SS][Z|+hh:mm]")->required();
  sub->add_option("--tz", args->tz, "IANA zone (Europe/Amsterdam), fixed offset (+02:00) or Z; default UTC");
  sub->add_option("--delta-t", args->delta_t, "TT - UT1 in seconds")->capture_default_str();
  sub->add_option("--delta-ut1", args->delta_ut1, "UT1 - UTC in seconds")->capture_default_str();
  sub->add_option("--pressure", args->pressure, "mean pressure, mbar")->capture_default_str();
  sub->add_option("--temperature", args->temperature, "mean temperature, deg C")->capture_default_str();
  sub->add_option("--elevation", args->elevation, "site elevation, m")->capture_default_str();
  sub->add_flag("--no-refraction", args->no_refraction, "no atmospheric refraction (airless geometry)");
  sub->add_option("--north", args->north, "scene north: degrees from +y, counter-clockwise seen from +z")
      ->capture_default_str();
  sub->add_flag("--json", args->json, "print one JSON object");
  return [args]() { return run(*args); };
}

}  // namespace sciagraph::tools
