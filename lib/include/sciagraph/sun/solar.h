// solar.h — the sun's position for a site and an instant: NREL's Solar Position Algorithm (SPA;
// Reda & Andreas, "Solar Position Algorithm for Solar Radiation Applications", NREL/TP-560-34302,
// 2004, revised 2008; ±0.0003° over the years −2000…6000), the day's sunrise, transit and sunset
// (the report's appendix A.2), and the scene's direction vector toward the sun.
//
// Inputs: a local civil time with its UTC offset (time.h turns IANA zones, fixed offsets and ISO
// times into one), the site (latitude, longitude east-positive, elevation), ΔT = TT − UT and
// ΔUT1 = UT1 − UTC in seconds, and the atmosphere (pressure in mbar, temperature in °C) for the
// refraction correction, or none. Outputs: every intermediate quantity of the report (so the tests
// can compare them with its tabulated example), the topocentric zenith, azimuth (from north,
// eastward, 0…360°) and elevation (90° − zenith), and the day's events, polar day and polar night
// reported as such (never NaN). Preconditions: validate_spa_input() accepts the input (the tools
// check their options first and throw InputError naming the option). What is exact: nothing — SPA
// is double-precision arithmetic throughout. The scene's direction vector is made exact once, from
// these doubles, by exact_direction.h (each double is a dyadic rational, converted without error).
#pragma once

#include <array>
#include <string>

namespace sciagraph::sun {

/// The refraction-corrected sun's upper limb at the horizon: h0′ = −(0.26667° + 0.5667°).
inline constexpr double kSunRadiusDeg = 0.26667;
inline constexpr double kStandardRefractionDeg = 0.5667;

/// One SPA evaluation's input (the report's Table 1 names in comments).
struct SpaInput {
  int year = 2000, month = 1, day = 1;  ///< local civil date (Gregorian after 1582-10-15)
  int hour = 0, minute = 0;
  double second = 0;                    ///< local civil time, second in [0, 60)
  double timezone = 0;                  ///< UTC offset of the local time, hours (east positive)
  double delta_ut1 = 0;                 ///< ΔUT1 = UT1 − UTC, seconds, (−1, 1)
  double delta_t = 69.2;                ///< ΔT = TT − UT1, seconds (≈ 69 s around 2026)
  double latitude = 0;                  ///< φ, degrees, north positive, [−90, 90]
  double longitude = 0;                 ///< σ, degrees, east positive, [−180, 180]
  double elevation = 0;                 ///< E, metres above sea level
  double pressure = 1013.25;            ///< P, mbar (annual local mean)
  double temperature = 12;              ///< T, °C (annual local mean)
  bool refraction = true;               ///< false: airless geometry (Δe = 0, h0′ = −0.26667°)
  double atmos_refract = kStandardRefractionDeg;  ///< refraction at the horizon, degrees
  double slope = 0;                     ///< ω, surface slope from the horizontal, degrees (3.16)
  double azm_rotation = 0;              ///< γ, surface azimuth rotation from south, westward, degrees
  bool day_events = true;               ///< false: SolarPosition::day is left default (A.2 costs
                                        ///< four more geocentric evaluations; a time series needs none)
};

/// What happens on the day: the sun rises and sets, stays up (polar day), or stays down.
enum class DayKind { rises_and_sets, polar_day, polar_night };

/// Sunrise, transit, sunset of the local date of the input (appendix A.2), in local hours of
/// the input's UTC offset, [0, 24). Sunrise and sunset are meaningful only for rises_and_sets;
/// the transit (the sun's upper culmination) always is.
struct DayEvents {
  DayKind kind = DayKind::rises_and_sets;
  double sunrise = 0, transit = 0, sunset = 0;  ///< local hours
  double transit_elevation = 0;                 ///< topocentric, without refraction, degrees
};

/// Every quantity of the report for one instant (units: degrees unless stated).
struct SolarPosition {
  double jd = 0, jde = 0, jc = 0, jce = 0, jme = 0;  ///< Julian (ephemeris) day, century, millennium (3.1)
  double L = 0, B = 0, R = 0;                ///< heliocentric longitude, latitude, radius (AU) (3.2)
  double theta = 0, beta = 0;                ///< geocentric longitude Θ and latitude β (3.3)
  double delta_psi = 0, delta_epsilon = 0;   ///< nutation in longitude and obliquity (3.4)
  double epsilon0 = 0;                       ///< mean obliquity, arc seconds (3.5.1)
  double epsilon = 0;                        ///< true obliquity (3.5.2)
  double delta_tau = 0;                      ///< aberration correction (3.6)
  double lambda = 0;                         ///< apparent sun longitude (3.7)
  double nu0 = 0, nu = 0;                    ///< mean and apparent sidereal time at Greenwich (3.8)
  double alpha = 0, delta = 0;               ///< geocentric right ascension and declination (3.9, 3.10)
  double H = 0;                              ///< observer local hour angle (3.11)
  double xi = 0, delta_alpha = 0;            ///< equatorial horizontal parallax, parallax in α (3.12)
  double alpha_prime = 0, delta_prime = 0;   ///< topocentric right ascension and declination (3.12)
  double H_prime = 0;                        ///< topocentric local hour angle (3.13)
  double e0 = 0, delta_e = 0;                ///< elevation without refraction, refraction correction (3.14)
  double zenith = 0;                         ///< topocentric zenith angle (3.14)
  double azimuth_astro = 0;                  ///< astronomers' azimuth, from south, westward (3.15)
  double azimuth = 0;                        ///< from north, eastward, [0, 360) (3.15)
  double elevation = 0;                      ///< 90 − zenith
  double incidence = 0;                      ///< incidence angle on the input's surface (3.16, eq. 47)
  DayEvents day;                             ///< the input's local date (A.2)
};

/// "" when the input is within SPA's ranges, else what is wrong ("latitude 91 is outside
/// [-90, 90]"); the tools turn it into InputError naming their option.
std::string validate_spa_input(const SpaInput& in);

/// The sun's position at the input's instant and (unless !in.day_events) the events of its local date.
/// \pre validate_spa_input(in).empty()
SolarPosition solar_position(const SpaInput& in);

/// Julian day of a local civil time (report eq. 4), ΔUT1 included.
double julian_day(int year, int month, int day, int hour, int minute, double second,
                  double delta_ut1, double timezone);

/// The unit vector toward the sun in scene coordinates (z up), from the azimuth (from north,
/// eastward) and elevation in degrees. The scene's north is +y turned by `north_deg`
/// counter-clockwise seen from above (+z): north_deg = 90 puts north on −x. East is north turned
/// 90° clockwise. Doubles; exact_direction.h makes them exact.
std::array<double, 3> sun_direction(double azimuth_deg, double elevation_deg, double north_deg = 0);

}  // namespace sciagraph::sun
