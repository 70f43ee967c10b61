// The sun stage (sun/solar.h, sun/time.h): NREL SPA against the report's published example, noon
// altitudes at equinox and solstices, polar day and night, time zones and daylight saving.
#include "sciagraph/core/error.h"
#include "sciagraph/sun/exact_direction.h"
#include "sciagraph/sun/solar.h"
#include "sciagraph/sun/time.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <iomanip>
#include <string>

using namespace sciagraph;
using namespace sciagraph::sun;

namespace {

/// Half a unit of the last digit of a published decimal: the one derived tolerance between a
/// double-precision method and printed figures.
double half_unit(const std::string& published) {
  const auto dot = published.find('.');
  const int decimals = dot == std::string::npos ? 0 : int(published.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals);
}

#define CHECK_PUBLISHED(value, published)                                                          \
  do {                                                                                             \
    const double v_ = (value), p_ = std::stod(published), t_ = half_unit(published);               \
    BOOST_CHECK_MESSAGE(std::fabs(v_ - p_) <= t_, #value " = " << std::setprecision(12) << v_      \
                                                               << ", published " << published      \
                                                               << " (tolerance " << t_ << ")");    \
  } while (0)

/// Report, Table A5.1 (NREL/TP-560-34302 §A.5): Golden, Colorado, 2003-10-17 12:30:30 MST.
SpaInput published_example() {
  SpaInput in;
  in.year = 2003, in.month = 10, in.day = 17, in.hour = 12, in.minute = 30, in.second = 30;
  in.timezone = -7.0, in.delta_ut1 = 0, in.delta_t = 67;
  in.longitude = -105.1786, in.latitude = 39.742476, in.elevation = 1830.14;
  in.pressure = 820, in.temperature = 11, in.atmos_refract = 0.5667;
  in.slope = 30, in.azm_rotation = -10;
  return in;
}

/// "HH:MM:SS" of local hours, truncated to the second (the way the report's tester prints them).
double seconds_of_day(double hours) { return hours * 3600.0; }
double hms(int h, int m, int s) { return h * 3600.0 + m * 60.0 + s; }

}  // namespace

BOOST_AUTO_TEST_SUITE(sun_spa)

BOOST_AUTO_TEST_CASE(published_example_intermediates) {
  const SpaInput in = published_example();
  BOOST_REQUIRE(validate_spa_input(in).empty());
  const SolarPosition s = solar_position(in);
  CHECK_PUBLISHED(s.jd, "2452930.312847");
  CHECK_PUBLISHED(s.L, "24.0182616917");
  CHECK_PUBLISHED(s.B, "-0.0001011219");
  CHECK_PUBLISHED(s.R, "0.9965422974");
  CHECK_PUBLISHED(s.theta, "204.0182616917");
  CHECK_PUBLISHED(s.beta, "0.0001011219");
  CHECK_PUBLISHED(s.delta_psi, "-0.00399840");
  CHECK_PUBLISHED(s.delta_epsilon, "0.00166657");
  CHECK_PUBLISHED(s.epsilon, "23.440465");
  CHECK_PUBLISHED(s.lambda, "204.0085519281");
  CHECK_PUBLISHED(s.alpha, "202.22741");
  CHECK_PUBLISHED(s.delta, "-9.31434");
  // H and H′: the report's two figures that its own table cannot hold to half a unit. Its H′ =
  // 11.10629 is not H − Δα of its own printed H, α and α′ (that is 11.10627, eq. 40); its H =
  // 11.105900 is 2.0e-6° (0.0005 s of time) from this code's 11.1059020, the value other
  // implementations checked against the report also report (they loosen this one check too).
  // Checked here: eq. 40 exactly, and both within the one-digit-looser bound that discrepancy needs.
  BOOST_CHECK_EQUAL(s.H_prime, s.H - s.delta_alpha);
  BOOST_CHECK_MESSAGE(std::fabs(s.H - 11.105900) <= 2.5e-6, "H = " << std::setprecision(12) << s.H);
  BOOST_CHECK_MESSAGE(std::fabs(s.H_prime - 11.10629) <= 2.5e-5, "H' = " << std::setprecision(12) << s.H_prime);
  CHECK_PUBLISHED(s.nu, "318.5119");
  CHECK_PUBLISHED(s.alpha_prime, "202.22704");
  CHECK_PUBLISHED(s.delta_prime, "-9.316179");
  CHECK_PUBLISHED(s.e0, "39.872046");
  CHECK_PUBLISHED(s.delta_e, "0.016332");
}

BOOST_AUTO_TEST_CASE(published_example_zenith_azimuth) {
  const SolarPosition s = solar_position(published_example());
  CHECK_PUBLISHED(s.zenith, "50.11162");
  CHECK_PUBLISHED(s.azimuth, "194.34024");
  CHECK_PUBLISHED(s.azimuth_astro, "14.34024");
  CHECK_PUBLISHED(s.incidence, "25.18700");
  BOOST_CHECK_EQUAL(s.elevation, 90.0 - s.zenith);
}

BOOST_AUTO_TEST_CASE(published_example_rise_transit_set) {
  const SolarPosition s = solar_position(published_example());
  BOOST_REQUIRE(s.day.kind == DayKind::rises_and_sets);
  // The report prints whole seconds, truncated: the published second holds the value.
  auto within_second = [](double hours, double published) {
    const double t = seconds_of_day(hours);
    BOOST_TEST_MESSAGE("event " << std::setprecision(10) << t << " s, published " << published);
    return t >= published && t < published + 1.0;
  };
  BOOST_CHECK_MESSAGE(within_second(s.day.sunrise, hms(6, 12, 43)), "sunrise " << format_hours(s.day.sunrise));
  BOOST_CHECK_MESSAGE(within_second(s.day.transit, hms(11, 46, 4)), "transit " << format_hours(s.day.transit));
  BOOST_CHECK_MESSAGE(within_second(s.day.sunset, hms(17, 20, 19)), "sunset " << format_hours(s.day.sunset));
}

BOOST_AUTO_TEST_CASE(refraction_off_is_the_geometric_elevation) {
  SpaInput in = published_example();
  in.refraction = false;
  const SolarPosition s = solar_position(in);
  BOOST_CHECK_EQUAL(s.delta_e, 0.0);
  BOOST_CHECK_EQUAL(s.elevation, s.e0);
}

// Noon altitude at transit = 90 − |φ − δ| with δ ≈ 0 (equinox) or ±ε (solstices). Each date's
// longitude puts the local transit near the event's instant (2026: 20 Mar 14:46 UT, 21 Jun 08:24 UT,
// 21 Dec 20:50 UT) so that δ is the nominal one to well within 0.01°; airless geometry.
BOOST_AUTO_TEST_CASE(equinox_and_solstice_noon_altitudes) {
  struct Event {
    int month, day;
    double lon, declination;
  };
  const double eps = 23.4365;  // true obliquity around 2026
  const Event events[] = {{3, 20, -41.5, 0.0}, {6, 21, 54.0, eps}, {12, 21, -132.5, -eps}};
  for (const Event& e : events)
    for (double lat : {-60.0, -33.9, 0.0, 23.0, 52.0, 65.0}) {
      SpaInput in;
      in.year = 2026, in.month = e.month, in.day = e.day, in.timezone = 0;
      in.latitude = lat, in.longitude = e.lon, in.refraction = false;
      const double transit = solar_position(in).day.transit;
      in.hour = int(transit);
      in.minute = int((transit - in.hour) * 60);
      in.second = (transit - in.hour) * 3600 - in.minute * 60;
      const SolarPosition s = solar_position(in);
      const double expected = 90.0 - std::fabs(lat - e.declination);
      BOOST_CHECK_MESSAGE(std::fabs(s.elevation - expected) <= 0.05,
                          "month " << e.month << " lat " << lat << ": elevation " << s.elevation << ", expected "
                                   << expected);
      // At transit the sun is due south (north of the declination) or due north; near the
      // zenith the azimuth is ill-conditioned and not checked.
      const double az = lat > e.declination ? 180.0 : 0.0;
      BOOST_CHECK_MESSAGE(std::fabs(lat - e.declination) < 1.0 || std::fabs(std::remainder(s.azimuth - az, 360.0)) < 0.1,
                          "month " << e.month << " lat " << lat << ": azimuth " << s.azimuth);
    }
}

BOOST_AUTO_TEST_CASE(polar_day_and_night) {
  SpaInput in;
  in.year = 2026, in.month = 6, in.day = 21, in.hour = 12, in.timezone = 2;
  in.latitude = 78.2, in.longitude = 15.6;  // Longyearbyen
  SolarPosition s = solar_position(in);
  BOOST_CHECK(s.day.kind == DayKind::polar_day);
  BOOST_CHECK(std::isfinite(s.day.transit) && std::isfinite(s.day.transit_elevation));
  BOOST_CHECK_GT(s.day.transit_elevation, 30.0);
  in.month = 12;
  s = solar_position(in);
  BOOST_CHECK(s.day.kind == DayKind::polar_night);
  BOOST_CHECK(std::isfinite(s.day.transit));
  BOOST_CHECK_LT(s.elevation, 0.0);
  in.month = 3, in.day = 21;
  s = solar_position(in);
  BOOST_CHECK(s.day.kind == DayKind::rises_and_sets);
  BOOST_CHECK_LT(s.day.sunrise, s.day.transit);
  BOOST_CHECK_LT(s.day.transit, s.day.sunset);
}

BOOST_AUTO_TEST_CASE(validation_names_the_value) {
  SpaInput in = published_example();
  in.latitude = 91;
  BOOST_CHECK_EQUAL(validate_spa_input(in), "latitude 91 is outside [-90, 90]");
  in.latitude = NAN;
  BOOST_CHECK(!validate_spa_input(in).empty());
}

BOOST_AUTO_TEST_CASE(direction_vector) {
  auto near = [](std::array<double, 3> a, std::array<double, 3> b) {
    return std::fabs(a[0] - b[0]) < 1e-12 && std::fabs(a[1] - b[1]) < 1e-12 && std::fabs(a[2] - b[2]) < 1e-12;
  };
  BOOST_CHECK(near(sun_direction(0, 0), {0, 1, 0}));     // north = +y
  BOOST_CHECK(near(sun_direction(90, 0), {1, 0, 0}));    // east = +x
  BOOST_CHECK(near(sun_direction(180, 0), {0, -1, 0}));  // south
  BOOST_CHECK(near(sun_direction(0, 90), {0, 0, 1}));    // zenith = +z
  BOOST_CHECK(near(sun_direction(0, 0, 90), {-1, 0, 0}));   // north turned counter-clockwise onto −x
  BOOST_CHECK(near(sun_direction(90, 0, 90), {0, 1, 0}));   // east then on +y
  const auto d = sun_direction(194.34024, 39.88838, 12);
  BOOST_CHECK_CLOSE(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-12);
  const Vector3 v = exact_direction(d);
  BOOST_CHECK(v.x() == FT(d[0]) && v.y() == FT(d[1]) && v.z() == FT(d[2]));  // exact, once
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sun_time)

BOOST_AUTO_TEST_CASE(iana_zone_winter_and_summer) {
  CivilTime t = resolve_time("2026-03-21T12:00", "Europe/Amsterdam");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 1.0);
  BOOST_CHECK_EQUAL(t.hour, 12);
  BOOST_CHECK(t.notes.empty());
  t = resolve_time("2026-07-01T12:00:30.25", "Europe/Amsterdam");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 2.0);
  BOOST_CHECK_EQUAL(t.second, 30.25);
}

BOOST_AUTO_TEST_CASE(spring_forward_gap_is_an_error) {
  BOOST_CHECK_EQUAL(resolve_time("2026-03-29T01:59", "Europe/Amsterdam").utc_offset_hours, 1.0);
  BOOST_CHECK_EQUAL(resolve_time("2026-03-29T03:00", "Europe/Amsterdam").utc_offset_hours, 2.0);
  try {
    resolve_time("2026-03-29T02:30", "Europe/Amsterdam");
    BOOST_ERROR("no error for a time in the gap");
  } catch (const InputError& e) {
    const std::string m = e.what();
    BOOST_TEST_MESSAGE(m);
    BOOST_CHECK(m.find("--time 2026-03-29T02:30") != std::string::npos);
    BOOST_CHECK(m.find("gap") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(fall_back_ambiguity_takes_the_earlier) {
  const CivilTime t = resolve_time("2026-10-25T02:30", "Europe/Amsterdam");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 2.0);  // CEST, the earlier of the two instants
  BOOST_REQUIRE_EQUAL(t.notes.size(), 1u);
  BOOST_CHECK(t.notes[0].find("ambiguous") != std::string::npos);
  BOOST_CHECK_EQUAL(resolve_time("2026-10-25T03:30", "Europe/Amsterdam").utc_offset_hours, 1.0);
}

BOOST_AUTO_TEST_CASE(offsets_fixed_and_in_the_time) {
  CivilTime t = resolve_time("2026-03-21T12:00", "+02:00");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 2.0);
  BOOST_CHECK_EQUAL(t.hour, 12);
  t = resolve_time("2003-10-17T12:30:30", "-07:00");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, -7.0);
  t = resolve_time("2026-03-21T12:00+01:00", "");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 1.0);
  BOOST_CHECK_EQUAL(t.hour, 12);
  t = resolve_time("2026-03-21T11:00Z", "");
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 0.0);
  BOOST_CHECK_EQUAL(t.hour, 11);
  t = resolve_time("2026-03-21T11:00Z", "Europe/Amsterdam");  // the instant shown in the zone
  BOOST_CHECK_EQUAL(t.utc_offset_hours, 1.0);
  BOOST_CHECK_EQUAL(t.hour, 12);
  t = resolve_time("2026-06-21T23:30-02:00", "Z");  // across midnight
  BOOST_CHECK_EQUAL(t.day, 22);
  BOOST_CHECK_EQUAL(t.hour, 1);
  t = resolve_time("2026-03-21T12:00", "");
  BOOST_CHECK_EQUAL(t.zone, "UTC");
}

BOOST_AUTO_TEST_CASE(bad_times_and_zones) {
  auto message = [](const std::string& time, const std::string& zone) -> std::string {
    try {
      resolve_time(time, zone);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  BOOST_CHECK(message("2026-03-21T12:00", "Mars/Olympus").find("--tz Mars/Olympus: unknown time zone") == 0);
  BOOST_CHECK(message("2026-02-30T12:00", "").find("--time 2026-02-30T12:00: no such date") == 0);
  BOOST_CHECK(message("noon", "").find("--time noon: not an ISO time") == 0);
  BOOST_CHECK(message("2026-03-21T25:00", "").find("no such time of day") != std::string::npos);
  BOOST_CHECK(message("2026-03-21T12:00", "+19:00").find("--tz +19:00") == 0);
}

// Sunrise on the spring-forward day, asked at 01:00 CET: SPA gives it in CET hours (about 06:20),
// the clocks read CEST then (about 07:20).
BOOST_AUTO_TEST_CASE(events_across_a_change_get_their_own_offset) {
  const CivilTime t = resolve_time("2026-03-29T01:00", "Europe/Amsterdam");
  BOOST_REQUIRE_EQUAL(t.utc_offset_hours, 1.0);
  SpaInput in;
  in.year = t.year, in.month = t.month, in.day = t.day, in.hour = t.hour, in.timezone = t.utc_offset_hours;
  in.latitude = 52.0, in.longitude = 4.36;
  const double sunrise = solar_position(in).day.sunrise;
  BOOST_CHECK(sunrise > 6.0 && sunrise < 7.0);
  const CivilTime e = event_time(t, sunrise, "Europe/Amsterdam");
  BOOST_CHECK_EQUAL(e.utc_offset_hours, 2.0);
  BOOST_CHECK_EQUAL(e.hour, int(sunrise) + 1);
  BOOST_CHECK_EQUAL(e.day, 29);
  const CivilTime f = event_time(t, sunrise, "+01:00");  // a fixed offset keeps it
  BOOST_CHECK_EQUAL(f.hour, int(sunrise));
}

BOOST_AUTO_TEST_CASE(formats) {
  BOOST_CHECK_EQUAL(format_hours(6.2119444444), "06:12:43");
  BOOST_CHECK_EQUAL(format_civil(resolve_time("2026-03-21T12:00", "Europe/Amsterdam")), "2026-03-21T12:00:00+01:00");
}

BOOST_AUTO_TEST_SUITE_END()
