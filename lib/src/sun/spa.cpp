// spa.cpp — NREL's SPA, step by step with the report's section and equation numbers
// (docs/sun.md). Double precision throughout.
#include "sciagraph/sun/solar.h"

#include "sun/spa_tables.h"

#include <cmath>
#include <iterator>
#include <sstream>

namespace sciagraph::sun {

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double d) { return d * kPi / 180.0; }
double deg(double r) { return r * 180.0 / kPi; }

/// Degrees into [0, 360).
double limit_degrees(double d) {
  double l = 360.0 * (d / 360.0 - std::floor(d / 360.0));
  if (l < 0) l += 360.0;
  if (l >= 360.0) l -= 360.0;
  return l;
}
/// Degrees into [−180, 180].
double limit_180pm(double d) {
  double l = limit_degrees(d);
  return l > 180.0 ? l - 360.0 : l;
}
double limit_zero2one(double v) {
  double l = v - std::floor(v);
  return l < 0 ? l + 1.0 : l;
}
double poly3(double a, double b, double c, double d, double x) { return ((a * x + b) * x + c) * x + d; }

// 3.2: Σ A·cos(B + C·JME) over one table (eq. 9).
template <std::size_t N>
double term_sum(const tables::Term (&t)[N], double jme) {
  double s = 0;
  for (const auto& r : t) s += r.a * std::cos(r.b + r.c * jme);
  return s;
}
// eq. 11/12: (Σ_i X_i·JME^i) / 10^8.
double series(const double* sums, int count, double jme) {
  double s = 0, p = 1;
  for (int i = 0; i < count; ++i, p *= jme) s += sums[i] * p;
  return s / 1.0e8;
}

/// 3.2: heliocentric longitude L, latitude B (degrees) and radius R (AU).
void heliocentric(double jme, SolarPosition& s) {
  const double l[] = {term_sum(tables::L0, jme), term_sum(tables::L1, jme), term_sum(tables::L2, jme),
                      term_sum(tables::L3, jme), term_sum(tables::L4, jme), term_sum(tables::L5, jme)};
  const double b[] = {term_sum(tables::B0, jme), term_sum(tables::B1, jme)};
  const double r[] = {term_sum(tables::R0, jme), term_sum(tables::R1, jme), term_sum(tables::R2, jme),
                      term_sum(tables::R3, jme), term_sum(tables::R4, jme)};
  s.L = limit_degrees(deg(series(l, 6, jme)));
  s.B = deg(series(b, 2, jme));
  s.R = series(r, 5, jme);
}

/// 3.4: nutation in longitude and obliquity (eqs. 15–23), degrees.
void nutation(double jce, SolarPosition& s) {
  const double x[5] = {
      poly3(1.0 / 189474.0, -0.0019142, 445267.11148, 297.85036, jce),   // X0 mean elongation moon–sun
      poly3(-1.0 / 300000.0, -0.0001603, 35999.05034, 357.52772, jce),   // X1 mean anomaly of the sun
      poly3(1.0 / 56250.0, 0.0086972, 477198.867398, 134.96298, jce),    // X2 mean anomaly of the moon
      poly3(1.0 / 327270.0, -0.0036825, 483202.017538, 93.27191, jce),   // X3 moon's argument of latitude
      poly3(1.0 / 450000.0, 0.0020708, -1934.136261, 125.04452, jce)};   // X4 moon's ascending node
  double psi = 0, eps = 0;
  for (const auto& t : tables::NUTATION) {
    double arg = 0;
    for (int j = 0; j < 5; ++j) arg += x[j] * t.y[j];
    arg = rad(arg);
    psi += (t.a + t.b * jce) * std::sin(arg);
    eps += (t.c + t.d * jce) * std::cos(arg);
  }
  s.delta_psi = psi / 36000000.0;
  s.delta_epsilon = eps / 36000000.0;
}

/// 3.5.1: the mean obliquity of the ecliptic in arc seconds (eq. 24), U = JME/10.
double mean_obliquity(double jme) {
  const double u = jme / 10.0;
  return 84381.448 +
         u * (-4680.93 + u * (-1.55 + u * (1999.25 + u * (-51.38 + u * (-249.67 + u * (-39.05 + u * (7.12 + u * (27.87 + u * (5.79 + u * 2.45)))))))));
}

/// 3.1–3.10: the geocentric quantities of one Julian day (ΔT in seconds).
void geocentric(double jd, double delta_t, SolarPosition& s) {
  s.jd = jd;
  s.jc = (jd - 2451545.0) / 36525.0;                  // eq. 5
  s.jde = jd + delta_t / 86400.0;                     // eq. 6
  s.jce = (s.jde - 2451545.0) / 36525.0;              // eq. 7
  s.jme = s.jce / 10.0;                               // eq. 8
  heliocentric(s.jme, s);                             // 3.2
  s.theta = limit_degrees(s.L + 180.0);               // eq. 13
  s.beta = -s.B;                                      // eq. 14
  nutation(s.jce, s);                                 // 3.4
  s.epsilon0 = mean_obliquity(s.jme);                 // eq. 24
  s.epsilon = s.epsilon0 / 3600.0 + s.delta_epsilon;  // eq. 25
  s.delta_tau = -20.4898 / (3600.0 * s.R);            // eq. 26
  s.lambda = s.theta + s.delta_psi + s.delta_tau;     // eq. 27
  s.nu0 = limit_degrees(280.46061837 + 360.98564736629 * (jd - 2451545.0) + 0.000387933 * s.jc * s.jc -
                        s.jc * s.jc * s.jc / 38710000.0);       // eq. 28
  s.nu = s.nu0 + s.delta_psi * std::cos(rad(s.epsilon));        // eq. 29
  const double lam = rad(s.lambda), eps = rad(s.epsilon), bet = rad(s.beta);
  s.alpha = limit_degrees(deg(std::atan2(std::sin(lam) * std::cos(eps) - std::tan(bet) * std::sin(eps),
                                         std::cos(lam))));                                       // eq. 30
  s.delta = deg(std::asin(std::sin(bet) * std::cos(eps) + std::cos(bet) * std::sin(eps) * std::sin(lam)));  // eq. 31
}

/// 3.11–3.15: hour angle, parallax, topocentric zenith and azimuth at the site.
void topocentric(const SpaInput& in, SolarPosition& s) {
  s.H = limit_degrees(s.nu + in.longitude - s.alpha);  // eq. 32
  s.xi = 8.794 / (3600.0 * s.R);                       // eq. 33
  const double phi = rad(in.latitude), xi = rad(s.xi), h = rad(s.H), dl = rad(s.delta);
  const double u = std::atan(0.99664719 * std::tan(phi));                                  // eq. 34
  const double x = std::cos(u) + in.elevation / 6378140.0 * std::cos(phi);                 // eq. 35
  const double y = 0.99664719 * std::sin(u) + in.elevation / 6378140.0 * std::sin(phi);    // eq. 36
  const double da = std::atan2(-x * std::sin(xi) * std::sin(h), std::cos(dl) - x * std::sin(xi) * std::cos(h));  // eq. 37
  s.delta_alpha = deg(da);
  s.alpha_prime = s.alpha + s.delta_alpha;  // eq. 38
  s.delta_prime = deg(std::atan2((std::sin(dl) - y * std::sin(xi)) * std::cos(da),
                                 std::cos(dl) - x * std::sin(xi) * std::cos(h)));  // eq. 39
  s.H_prime = s.H - s.delta_alpha;                                                 // eq. 40
  const double hp = rad(s.H_prime), dp = rad(s.delta_prime);
  s.e0 = deg(std::asin(std::sin(phi) * std::sin(dp) + std::cos(phi) * std::cos(dp) * std::cos(hp)));  // eq. 41
  s.delta_e = 0;
  // eq. 42, applied while the sun is above the refracted horizon (as NREL's spa.c does).
  if (in.refraction && s.e0 >= -(kSunRadiusDeg + in.atmos_refract))
    s.delta_e = in.pressure / 1010.0 * 283.0 / (273.0 + in.temperature) * 1.02 /
                (60.0 * std::tan(rad(s.e0 + 10.3 / (s.e0 + 5.11))));
  s.elevation = s.e0 + s.delta_e;  // eq. 43
  s.zenith = 90.0 - s.elevation;   // eq. 44
  s.azimuth_astro = limit_degrees(deg(std::atan2(std::sin(hp), std::cos(hp) * std::sin(phi) - std::tan(dp) * std::cos(phi))));  // eq. 45
  s.azimuth = limit_degrees(s.azimuth_astro + 180.0);  // eq. 46
  const double z = rad(s.zenith), w = rad(in.slope);
  s.incidence = deg(std::acos(std::cos(z) * std::cos(w) +
                              std::sin(w) * std::sin(z) * std::cos(rad(s.azimuth_astro - in.azm_rotation))));  // eq. 47
}

/// A.2 eq. 24–25 (appendix numbering): α′ or δ′ interpolated at day fraction n from the values
/// at D−1, D, D+1. A jump of more than 2° in a difference is α passing 360 → 0: it is wrapped to
/// (−180, 180] (the report reduces it to its fractional part; wrapping keeps the step's size).
double interpolate(const double v[3], double n) {
  double a = v[1] - v[0], b = v[2] - v[1];
  if (std::fabs(a) >= 2.0) a = limit_180pm(a);
  if (std::fabs(b) >= 2.0) b = limit_180pm(b);
  const double c = b - a;
  return v[1] + n * (a + b + c * n) / 2.0;
}

/// A.2: sunrise, transit and sunset of the input's local date.
DayEvents day_events(const SpaInput& in) {
  const double h0p = in.refraction ? -(kSunRadiusDeg + in.atmos_refract) : -kSunRadiusDeg;
  // A.2.1: ν at 0 h UT of the date (ΔT = 0), and α, δ at 0 h TT of D−1, D, D+1.
  const double jd0 = julian_day(in.year, in.month, in.day, 0, 0, 0, 0, 0);
  SolarPosition g;
  geocentric(jd0, 0, g);
  const double nu = g.nu;
  double alpha[3], delta[3];
  for (int i = 0; i < 3; ++i) {
    geocentric(jd0 + (i - 1), 0, g);
    alpha[i] = g.alpha;
    delta[i] = g.delta;
  }
  const double phi = rad(in.latitude);
  // A.2.3: the approximate transit m0 (day fraction, UT) and the local hour angle at h0′.
  const double m0 = (alpha[1] - in.longitude - nu) / 360.0;
  const double arg = (std::sin(rad(h0p)) - std::sin(phi) * std::sin(rad(delta[1]))) /
                     (std::cos(phi) * std::cos(rad(delta[1])));
  DayEvents ev;
  double h0 = 0;
  if (arg < -1.0)
    ev.kind = DayKind::polar_day;
  else if (arg > 1.0)
    ev.kind = DayKind::polar_night;
  else
    h0 = deg(std::acos(arg));  // [0, 180]
  double m[3] = {limit_zero2one(m0), limit_zero2one(m0 - h0 / 360.0), limit_zero2one(m0 + h0 / 360.0)};
  double hp[3], hh[3], dp[3];
  for (int i = 0; i < 3; ++i) {
    const double nui = nu + 360.985647 * m[i];          // A.2.8
    const double n = m[i] + in.delta_t / 86400.0;       // A.2.9
    const double ap = interpolate(alpha, n);            // A.2.10
    dp[i] = interpolate(delta, n);
    hp[i] = limit_180pm(nui + in.longitude - ap);       // A.2.11
    hh[i] = deg(std::asin(std::sin(phi) * std::sin(rad(dp[i])) +
                          std::cos(phi) * std::cos(rad(dp[i])) * std::cos(rad(hp[i]))));  // A.2.12
  }
  auto local = [&](double frac) { return 24.0 * limit_zero2one(frac + in.timezone / 24.0); };
  ev.transit = local(m[0] - hp[0] / 360.0);  // A.2.13
  ev.transit_elevation = hh[0];
  if (ev.kind == DayKind::rises_and_sets) {
    auto corr = [&](int i) {
      return (hh[i] - h0p) / (360.0 * std::cos(rad(dp[i])) * std::cos(phi) * std::sin(rad(hp[i])));
    };
    ev.sunrise = local(m[1] + corr(1));  // A.2.14
    ev.sunset = local(m[2] + corr(2));   // A.2.15
  }
  return ev;
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

double julian_day(int year, int month, int day, int hour, int minute, double second, double delta_ut1,
                  double timezone) {
  // eq. 4: INT(365.25 (Y + 4716)) + INT(30.6001 (M + 1)) + D + B − 1524.5, D with the day fraction.
  const double d = day + (hour - timezone + (minute + (second + delta_ut1) / 60.0) / 60.0) / 24.0;
  if (month < 3) {
    month += 12;
    --year;
  }
  double jd = std::floor(365.25 * (year + 4716.0)) + std::floor(30.6001 * (month + 1)) + d - 1524.5;
  if (jd > 2299160.0) {  // Gregorian calendar
    const int a = year / 100;
    jd += 2 - a + a / 4;
  }
  return jd;
}

std::string validate_spa_input(const SpaInput& in) {
  std::ostringstream os;
  auto range = [&](const char* name, double v, double lo, double hi) {
    if (!finite(v) || v < lo || v > hi) {
      if (os.tellp() == 0) os << name << " " << v << " is outside [" << lo << ", " << hi << "]";
    }
  };
  range("year", in.year, -2000, 6000);
  range("month", in.month, 1, 12);
  range("day", in.day, 1, 31);
  range("hour", in.hour, 0, 24);
  range("minute", in.minute, 0, 59);
  range("second", in.second, 0, 60);
  range("timezone", in.timezone, -18, 18);
  range("delta-ut1", in.delta_ut1, -1, 1);
  range("delta-t", in.delta_t, -8000, 8000);
  range("latitude", in.latitude, -90, 90);
  range("longitude", in.longitude, -180, 180);
  range("elevation", in.elevation, -6500000, 1e8);
  range("pressure", in.pressure, 0, 5000);
  range("temperature", in.temperature, -272.99, 6000);
  range("atmos-refract", in.atmos_refract, -5, 5);
  range("slope", in.slope, -360, 360);
  range("azm-rotation", in.azm_rotation, -360, 360);
  return os.str();
}

SolarPosition solar_position(const SpaInput& in) {
  SolarPosition s;
  const double jd = julian_day(in.year, in.month, in.day, in.hour, in.minute, in.second, in.delta_ut1, in.timezone);
  geocentric(jd, in.delta_t, s);
  topocentric(in, s);
  if (in.day_events) s.day = day_events(in);
  return s;
}

std::array<double, 3> sun_direction(double azimuth_deg, double elevation_deg, double north_deg) {
  const double a = rad(azimuth_deg), e = rad(elevation_deg), t = rad(north_deg);
  // North = +y turned counter-clockwise by t; east = north turned clockwise by 90°.
  const double nx = -std::sin(t), ny = std::cos(t);
  const double ex = ny, ey = -nx;
  const double horiz = std::cos(e);
  return {horiz * (std::sin(a) * ex + std::cos(a) * nx), horiz * (std::sin(a) * ey + std::cos(a) * ny),
          std::sin(e)};
}

static_assert(std::size(tables::L0) == 64 && std::size(tables::L1) == 34 && std::size(tables::L2) == 20 &&
              std::size(tables::L3) == 7 && std::size(tables::L4) == 3 && std::size(tables::L5) == 1);
static_assert(std::size(tables::B0) == 5 && std::size(tables::B1) == 2);
static_assert(std::size(tables::R0) == 40 && std::size(tables::R1) == 10 && std::size(tables::R2) == 6 &&
              std::size(tables::R3) == 2 && std::size(tables::R4) == 1);

}  // namespace sciagraph::sun
