// The study files and time steps (study/series.h): daylight-saving days, the equinox at Delft
// against SPA's sunrise and sunset, windows, sample instants, a year's count and its time, the
// exact direction, the example studies in data/studies/ and the reader's errors.
#include "sciagraph/core/error.h"
#include "support.h"
#include "sciagraph/study/series.h"
#include "sciagraph/sun/exact_direction.h"
#include "sciagraph/sun/solar.h"
#include "sciagraph/sun/time.h"

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <string>

using namespace sciagraph;
using namespace sciagraph::study;
namespace fs = std::filesystem;

namespace {

const std::string kData = SCIAGRAPH_DATA_DIR;

using test::TempDir;  // tests/support.h

/// A study file with the given site and times (and extra top-level members), in `dir`.
std::string write_study(const TempDir& dir, const std::string& name, const std::string& site,
                        const std::string& times, const std::string& extra = "") {
  const std::string path = dir.file(name);
  std::ofstream(path) << "{\"scene\": \"" << kData << "/scenes/lecture.json\", \"site\": " << site
                      << ", \"times\": " << times << (extra.empty() ? "" : ", " + extra) << "}\n";
  return path;
}
const std::string kDelft = R"({"latitude": 52.0, "longitude": 4.36, "timezone": "Europe/Amsterdam"})";
const std::string kDelftUtc = R"({"latitude": 52.0, "longitude": 4.36, "timezone": "UTC"})";

long long total_seconds(const std::vector<Step>& steps) {
  return std::accumulate(steps.begin(), steps.end(), 0LL, [](long long a, const Step& s) { return a + s.seconds; });
}

std::string input_error(const std::string& path) {
  try {
    expand_steps(read_study(path));
  } catch (const InputError& e) {
    return e.what();
  }
  BOOST_ERROR(path << " was accepted");
  return "";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(study_series)

// Days are walked in instants: 23 steps of an hour on the spring-forward day, 25 on the autumn
// day, 24 on an ordinary one; the durations sum to the day's length.
BOOST_AUTO_TEST_CASE(daylight_saving_days) {
  TempDir dir("study_dst");
  const struct { const char* date; std::size_t steps; } cases[] = {{"2026-03-29", 23}, {"2026-10-25", 25}, {"2026-03-21", 24}};
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.date) {
      const Study s = read_study(write_study(dir, "dst.json", kDelft, std::string(R"({"date": ")") + c.date + R"(", "step_minutes": 60})"));
      const std::vector<Step> steps = expand_steps(s);
      BOOST_CHECK_EQUAL(steps.size(), c.steps);
      BOOST_CHECK_EQUAL(total_seconds(steps), 3600LL * (long long)c.steps);
      for (std::size_t i = 0; i < steps.size(); ++i) {
        BOOST_CHECK_EQUAL(steps[i].index, int(i));
        BOOST_CHECK_EQUAL(steps[i].seconds, 3600);
        if (i) BOOST_CHECK_EQUAL(steps[i].start_utc - steps[i - 1].start_utc, 3600LL * 1000000);
      }
      BOOST_CHECK_EQUAL(steps.front().start.hour, 0);
      BOOST_CHECK_EQUAL(steps.back().start.hour, 23);
    }
  }
  // The spring day's clock: 00:00, 01:00 (+01:00), then 03:00 (+02:00).
  const std::vector<Step> spring = expand_steps(read_study(write_study(dir, "spring.json", kDelft, R"({"date": "2026-03-29"})")));
  BOOST_CHECK_EQUAL(spring[1].start.hour, 1);
  BOOST_CHECK_EQUAL(spring[1].start.utc_offset_hours, 1.0);
  BOOST_CHECK_EQUAL(spring[2].start.hour, 3);
  BOOST_CHECK_EQUAL(spring[2].start.utc_offset_hours, 2.0);
  // The autumn day shows 02:00 twice, at +02:00 and at +01:00.
  const std::vector<Step> autumn = expand_steps(read_study(write_study(dir, "autumn.json", kDelft, R"({"date": "2026-10-25"})")));
  BOOST_CHECK_EQUAL(autumn[2].start.hour, 2);
  BOOST_CHECK_EQUAL(autumn[3].start.hour, 2);
  BOOST_CHECK_EQUAL(autumn[2].start.utc_offset_hours, 2.0);
  BOOST_CHECK_EQUAL(autumn[3].start.utc_offset_hours, 1.0);
}

// The equinox at Delft in 10-minute steps: the lit steps are those between SPA's sunrise and
// sunset. Sunrise is the upper limb on the refracted horizon, the centre's apparent elevation
// then about −0.27°; the centre reaches 0° within 0.27° / (15°/h · cos 52°) ≈ 1.7 min, so the
// first lit sample is at or after sunrise and the last skipped one before sunrise + 5 min.
BOOST_AUTO_TEST_CASE(equinox_at_delft) {
  TempDir dir("study_equinox");
  const Study s = read_study(write_study(dir, "eq.json", kDelft, R"({"date": "2026-03-21", "step_minutes": 10})"));
  const std::vector<Step> steps = expand_steps(s);
  BOOST_REQUIRE_EQUAL(steps.size(), 144u);
  BOOST_CHECK_EQUAL(total_seconds(steps), 86400);
  sun::SpaInput in;
  in.year = 2026, in.month = 3, in.day = 21, in.hour = 12, in.timezone = 1;
  in.latitude = 52.0, in.longitude = 4.36;
  const sun::DayEvents ev = sun::solar_position(in).day;
  BOOST_REQUIRE(ev.kind == sun::DayKind::rises_and_sets);
  const sun::UtcMicros midnight = sun::utc_instant(sun::resolve_time("2026-03-21T00:00", "Europe/Amsterdam"));
  const double sunrise = double(midnight) + ev.sunrise * 3.6e9, sunset = double(midnight) + ev.sunset * 3.6e9;
  std::size_t first = steps.size(), last = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    BOOST_CHECK_EQUAL(steps[i].skipped, steps[i].elevation <= 0);
    if (steps[i].skipped) BOOST_CHECK_EQUAL(steps[i].skip_reason, "sun below the horizon");
    if (!steps[i].skipped) {
      first = std::min(first, i);
      last = std::max(last, i);
    }
  }
  BOOST_REQUIRE(first > 0 && last + 1 < steps.size());
  for (std::size_t i = first; i <= last; ++i) BOOST_CHECK(!steps[i].skipped);  // one run of daylight
  const double five_min = 5 * 60e6;
  BOOST_CHECK_GE(double(steps[first].sample_utc), sunrise);
  BOOST_CHECK_LT(double(steps[first - 1].sample_utc), sunrise + five_min);
  BOOST_CHECK_LE(double(steps[last].sample_utc), sunset);
  BOOST_CHECK_GT(double(steps[last + 1].sample_utc), sunset - five_min);
  // About 12 h of daylight at the equinox (12 h 10 min from sunrise to sunset at 52° N).
  long long lit = 0;
  for (const Step& st : steps) lit += st.skipped ? 0 : st.seconds;
  BOOST_CHECK_GE(lit, 12 * 3600 - 1200);
  BOOST_CHECK_LE(lit, 12 * 3600 + 1800);
  // Around the transit the sun is due south: azimuth ≈ 180° within a step's 2.5°.
  const auto noon = std::max_element(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.elevation < b.elevation; });
  BOOST_CHECK_CLOSE(noon->azimuth, 180.0, 100.0 * 2.5 / 180.0);
}

// The sample instant: the interval's centre by default, its start with "sample": "start"; an
// instant of a list is always its own sample.
BOOST_AUTO_TEST_CASE(sample_instants) {
  TempDir dir("study_sample");
  for (const bool centre : {true, false}) {
    const std::string times = std::string(R"({"date": "2026-06-21", "step_minutes": 15, "sample": ")") + (centre ? "centre" : "start") + "\"}";
    const std::vector<Step> steps = expand_steps(read_study(write_study(dir, "s.json", kDelft, times)));
    BOOST_REQUIRE_EQUAL(steps.size(), 96u);
    for (const Step& s : steps) BOOST_CHECK_EQUAL(s.sample_utc - s.start_utc, centre ? 450LL * 1000000 : 0LL);
    BOOST_CHECK_EQUAL(steps[0].sample.minute, centre ? 7 : 0);
    BOOST_CHECK_EQUAL(steps[0].sample.second, centre ? 30.0 : 0.0);
  }
  const std::vector<Step> inst = expand_steps(read_study(write_study(
      dir, "i.json", kDelft, R"({"instants": ["2026-03-21T15:00", "2026-03-21T09:00"], "duration_minutes": 30})")));
  BOOST_REQUIRE_EQUAL(inst.size(), 2u);
  BOOST_CHECK_EQUAL(inst[0].sample.hour, 9);  // in time order
  BOOST_CHECK_EQUAL(inst[0].sample.minute, 0);
  BOOST_CHECK_EQUAL(inst[0].start.hour, 8);
  BOOST_CHECK_EQUAL(inst[0].start.minute, 45);
  BOOST_CHECK_EQUAL(inst[0].seconds, 1800);
  // The instant's sun is SPA's at that instant.
  sun::SpaInput in;
  in.year = 2026, in.month = 3, in.day = 21, in.hour = 15, in.timezone = 1, in.latitude = 52.0, in.longitude = 4.36;
  const sun::SolarPosition p = sun::solar_position(in);
  BOOST_CHECK_EQUAL(inst[1].azimuth, p.azimuth);
  BOOST_CHECK_EQUAL(inst[1].elevation, p.elevation);
}

// A daily window: steps from day_start, the last one cut at day_end; the minimum altitude.
BOOST_AUTO_TEST_CASE(window_and_minimum_altitude) {
  TempDir dir("study_window");
  const std::vector<Step> steps = expand_steps(read_study(write_study(
      dir, "w.json", kDelft, R"({"from": "2026-03-20", "to": "2026-03-22", "step_minutes": 25, "day_start": "08:00", "day_end": "16:00"})",
      R"("min_altitude_deg": 30)")));
  BOOST_REQUIRE_EQUAL(steps.size(), 3u * 20);  // 480 min = 19 × 25 + 5
  BOOST_CHECK_EQUAL(total_seconds(steps), 3 * 8 * 3600);
  BOOST_CHECK_EQUAL(steps[0].start.hour, 8);
  BOOST_CHECK_EQUAL(steps[19].seconds, 300);
  BOOST_CHECK_EQUAL(steps[19].start.hour, 15);
  BOOST_CHECK_EQUAL(steps[19].start.minute, 55);
  BOOST_CHECK_EQUAL(steps[20].start.day, 21);
  int low = 0;
  for (const Step& s : steps) {
    BOOST_CHECK_EQUAL(s.skipped, s.elevation < 30);
    if (!s.skipped) continue;
    ++low;
    BOOST_CHECK_EQUAL(s.skip_reason, "sun below the minimum altitude 30°");
  }
  BOOST_CHECK_GT(low, 0);  // 08:00 at the equinox: the sun is at about 12°
}

// A year: 8,760 hourly steps in UTC and in a zone with daylight saving (23 + 25 hours); the
// 10-minute year (52,560 SPA evaluations) is timed for docs/sunstudy.md.
BOOST_AUTO_TEST_CASE(year) {
  TempDir dir("study_year");
  BOOST_CHECK_EQUAL(expand_steps(read_study(write_study(dir, "u.json", kDelftUtc, R"({"year": 2026})"))).size(), 8760u);
  const std::vector<Step> ams = expand_steps(read_study(write_study(dir, "a.json", kDelft, R"({"year": 2026, "step_minutes": 60})")));
  BOOST_CHECK_EQUAL(ams.size(), 8760u);
  BOOST_CHECK_EQUAL(total_seconds(ams), 365LL * 86400);
  for (std::size_t i = 1; i < ams.size(); ++i) BOOST_CHECK_EQUAL(ams[i].start_utc - ams[i - 1].start_utc, 3600LL * 1000000);
  BOOST_CHECK_EQUAL(expand_steps(read_study(write_study(dir, "l.json", kDelftUtc, R"({"year": 2028})"))).size(), 8784u);
  const Study ten = read_study(write_study(dir, "t.json", kDelft, R"({"year": 2026, "step_minutes": 10})"));
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Step> steps = expand_steps(ten);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_CHECK_EQUAL(steps.size(), 52560u);
  int lit = 0;
  for (const Step& s : steps) lit += !s.skipped;
  BOOST_TEST_MESSAGE("a year at 10-minute steps: " << steps.size() << " steps (" << lit << " lit) in " << sec << " s");
  BOOST_CHECK_GT(lit, 52560 * 45 / 100);  // about half the year's time is day (a little more: refraction)
  BOOST_CHECK_LT(lit, 52560 * 55 / 100);
}

// The exact direction is the doubles', converted without rounding; the doubles are
// sun_direction()'s of the step's azimuth and elevation with the site's north.
BOOST_AUTO_TEST_CASE(exact_direction_is_the_doubles) {
  TempDir dir("study_exact");
  const std::vector<Step> steps = expand_steps(read_study(write_study(
      dir, "e.json", R"({"latitude": 52.0, "longitude": 4.36, "timezone": "Europe/Amsterdam", "north_deg": 17.5})",
      R"({"date": "2026-06-21", "step_minutes": 30})")));
  int lit = 0;
  for (const Step& s : steps) {
    BOOST_CHECK(s.direction == sun::sun_direction(s.azimuth, s.elevation, 17.5));
    if (s.skipped) continue;
    ++lit;
    BOOST_CHECK(s.exact == sun::exact_direction(s.direction));
    for (int k = 0; k < 3; ++k) BOOST_CHECK_EQUAL(CGAL::to_double(s.exact[k]), s.direction[k]);
    BOOST_CHECK(s.exact.z() > 0);
  }
  BOOST_CHECK_GT(lit, 30);  // midsummer at 52° N: over 16 h of sun
}

// Every example study in data/studies/ reads, and its steps expand.
BOOST_AUTO_TEST_CASE(example_studies) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kData + "/studies")) {
    const std::string name = e.path().filename().string();
    if (name.size() < 11 || name.substr(name.size() - 11) != ".study.json") continue;
    BOOST_TEST_CONTEXT(name) {
      const Study s = read_study(e.path().string());
      BOOST_CHECK(fs::is_regular_file(s.scene));
      const std::vector<Step> steps = expand_steps(s);
      BOOST_CHECK(!steps.empty());
      BOOST_CHECK(std::any_of(steps.begin(), steps.end(), [](const Step& st) { return !st.skipped; }));
      ++n;
    }
  }
  BOOST_CHECK_GE(n, 4);
}

// The reader's errors name the file and the key (one more of each kind is in data/bad/).
BOOST_AUTO_TEST_CASE(bad_studies) {
  TempDir dir("study_bad");
  const auto has = [](const std::string& msg, const std::string& part) {
    BOOST_CHECK_MESSAGE(msg.find(part) != std::string::npos, "'" << msg << "' lacks '" << part << "'");
  };
  const std::string p = write_study(dir, "b.json", kDelft, R"({"date": "2026-03-21", "year": 2026})");
  has(input_error(p), p + ": times.year: \"date\" and \"year\" both given");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"from": "2026-03-21", "to": "2026-03-01"})")),
      "times.to: \"2026-03-01\" is before \"from\" \"2026-03-21\"");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"date": "2026-03-21", "day_start": "16:00", "day_end": "08:00"})")),
      "times.day_end: the day's window is empty");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"date": "2026-02-30"})")), "times.date: \"2026-02-30\": no such date");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"date": "2026-03-21", "step_minutes": 0})")),
      "times.step_minutes: expected a positive number of minutes");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"date": "2026-03-21", "step_minutes": "10"})")),
      "times.step_minutes: expected a number, got a string");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"date": "2026-03-21", "sample": "end"})")),
      "times.sample: \"end\": expected \"centre\" or \"start\"");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"instants": ["2026-03-21T12:00", "2026-03-21T12:30"]})")),
      "times.instants[1]: \"2026-03-21T12:30\" is less than duration_minutes (60) after \"2026-03-21T12:00\"");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"instant": "2026-03-21T12:00", "step_minutes": 10})")),
      "times.step_minutes: only with a series of days");
  has(input_error(write_study(dir, "b.json", kDelft, R"({})")), "times: no times");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"from": "2020-01-01", "to": "2029-12-31", "step_minutes": 1})")),
      "times: about 5260320 steps (3653 days of 1440), more than 2000000");
  has(input_error(write_study(dir, "b.json", R"({"latitude": 52, "timezone": "UTC"})", R"({"year": 2026})")),
      "site.longitude: missing");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"year": 2026})", R"("points": [{"name": "a", "position": [1, 2]}])")),
      "points[0].position: expected [x, y, z], got 2 numbers");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"year": 2026})", R"("min_altitude_deg": 95)")),
      "min_altitude_deg: value 95 out of range [0, 90]");
  has(input_error(write_study(dir, "b.json", kDelft, R"({"year": 2026})", R"("standards": [1])")),
      "standards: expected an object, got an array");
  {
    const std::string path = dir.file("dup.json");
    std::ofstream(path) << R"({"scene": "x", "site": {"latitude": 1, "latitude": 2}})";
    has(input_error(path), path + ": site.latitude: duplicate key");
    std::ofstream(path) << R"({"scene": "missing.json", "site": {}, "times": {}})";
    has(input_error(path), path + ": scene: \"missing.json\": no such file");
  }
  // What is stored as given: receivers, formats, points, the standards object as JSON text.
  const Study s = read_study(write_study(dir, "ok.json", kDelft, R"({"year": 2026})",
                                         R"("receivers": "semantic:RoofSurface", "formats": ["svg", "json"], "point_snap": 0.5,
                                            "points": [{"name": "w1", "position": [1, 2.5, 3]}], "standards": {"bre209": {"area": "garden"}})"));
  BOOST_CHECK_EQUAL(s.receivers, "semantic:RoofSurface");
  BOOST_CHECK_EQUAL(s.formats.size(), 2u);
  BOOST_CHECK_EQUAL(s.point_snap, 0.5);
  BOOST_REQUIRE_EQUAL(s.points.size(), 1u);
  BOOST_CHECK_EQUAL(s.points[0].position[1], 2.5);
  BOOST_CHECK_EQUAL(s.raw_json, R"({"bre209":{"area":"garden"}})");
  BOOST_CHECK_EQUAL(s.scene, kData + "/scenes/lecture.json");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(study_crs_north)

// The grid convergence: RD New at Delft (the examples' hand value, −0.81°), at Amersfoort (0),
// UTM 31N east of its central meridian 3° E (positive: true north counter-clockwise of grid
// north), 32N west of 9° E (negative), the southern zones' sign flips with sin φ; others refused.
BOOST_AUTO_TEST_CASE(meridian_convergence_of_known_crs) {
  using sciagraph::study::grid_convergence;
  const double rd = grid_convergence("https://www.opengis.net/def/crs/EPSG/0/7415", 52.0, 4.36, "s.json", "site.north_deg");
  BOOST_CHECK_CLOSE(rd, (4.36 - 5.38720621) * std::sin(52.0 * M_PI / 180), 1e-9);
  BOOST_CHECK(rd < -0.80 && rd > -0.82);
  BOOST_CHECK_SMALL(grid_convergence("EPSG:28992", 52.155, 5.38720621, "s.json", "x"), 1e-9);
  const double u31 = grid_convergence("EPSG:32631", 52.0, 4.36, "s.json", "x");
  BOOST_CHECK_CLOSE(u31, std::atan(std::tan(1.36 * M_PI / 180) * std::sin(52.0 * M_PI / 180)) * 180 / M_PI, 1e-9);
  BOOST_CHECK(u31 > 1.07 && u31 < 1.08);
  BOOST_CHECK(grid_convergence("EPSG:25832", 52.0, 8.0, "s.json", "x") < 0);
  BOOST_CHECK(grid_convergence("EPSG:32733", -33.9, 18.4, "s.json", "x") < 0);  // Cape Town, 15° E
  try {
    grid_convergence("EPSG:4326", 52, 4, "s.json", "site.north_deg");
    BOOST_ERROR("EPSG:4326 accepted");
  } catch (const sciagraph::InputError& e) {
    const std::string m = e.what();
    BOOST_CHECK_MESSAGE(m.find("s.json") != std::string::npos && m.find("site.north_deg") != std::string::npos &&
                            m.find("EPSG:4326") != std::string::npos, m);
  }
  BOOST_CHECK_THROW(grid_convergence("", 52, 4, "s.json", "site.north_deg"), sciagraph::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
