// The sun-path diagram (study/sun_path.h) and its SVG (io/svg_sun_path.h): the projection, the
// equinox path rising in the east and setting in the west, the transit on the north–south axis
// (south of the zenith in the north, north of it in the south), hour lines, the days shown, and
// an SVG that is well-formed XML with one path per day.
#include "sciagraph/core/error.h"
#include "support.h"
#include "sciagraph/io/svg_sun_path.h"
#include "sciagraph/study/series.h"
#include "sciagraph/study/sun_path.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace sciagraph;
using namespace sciagraph::study;
namespace fs = std::filesystem;

namespace {

const std::string kData = SCIAGRAPH_DATA_DIR;

using test::TempDir;  // tests/support.h

Study study_at(const TempDir& dir, double lat, double lon, const std::string& zone, const std::string& times) {
  const std::string path = (dir.dir / "s.study.json").string();
  std::ofstream(path) << "{\"scene\": \"" << kData << "/scenes/lecture.json\", \"site\": {\"latitude\": " << lat
                      << ", \"longitude\": " << lon << ", \"timezone\": \"" << zone << "\"}, \"times\": " << times << "}\n";
  return read_study(path);
}

const DayPath& day_of(const SunPathDiagram& d, const std::string& date) {
  for (const DayPath& p : d.days)
    if (p.date == date) return p;
  BOOST_FAIL("no day " << date);
  return d.days.front();
}

/// Well-formed XML, checked by hand (no XML library in the tests): one root element, tags
/// nested and closed, attributes quoted, text and attribute values without a raw '<' or a bare
/// '&'. Returns "" or what is wrong.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> open;
  std::size_t i = 0;
  int roots = 0;
  auto entity_ok = [&](std::size_t at) {
    const std::size_t semi = s.find(';', at);
    if (semi == std::string::npos || semi - at > 8) return false;
    const std::string e = s.substr(at + 1, semi - at - 1);
    return e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos" || (!e.empty() && e[0] == '#');
  };
  while (i < s.size()) {
    if (s[i] == '&' && !entity_ok(i)) return "bare & at byte " + std::to_string(i);
    if (s[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i]))) return "text outside the root at byte " + std::to_string(i);
      ++i;
      continue;
    }
    if (s.compare(i, 5, "<?xml") == 0) {
      if (i != 0) return "XML declaration not at the start";
      i = s.find("?>", i);
      if (i == std::string::npos) return "unterminated declaration";
      i += 2;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      i = s.find("-->", i);
      if (i == std::string::npos) return "unterminated comment";
      i += 3;
      continue;
    }
    const bool closing = s[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '-' || s[j] == ':' || s[j] == '_')) ++j;
    const std::string name = s.substr(name_start, j - name_start);
    if (name.empty()) return "a tag without a name at byte " + std::to_string(i);
    if (closing) {
      if (open.empty() || open.back() != name) return "</" + name + "> does not close <" + (open.empty() ? "" : open.back()) + ">";
      open.pop_back();
      j = s.find('>', j);
      if (j == std::string::npos) return "unterminated tag";
      i = j + 1;
      continue;
    }
    // Attributes: name="value".
    while (true) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size()) return "unterminated <" + name + ">";
      if (s[j] == '>' || s.compare(j, 2, "/>") == 0) break;
      const std::size_t a = j;
      while (j < s.size() && s[j] != '=' && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '>') ++j;
      if (j == a || j >= s.size() || s[j] != '=' || j + 1 >= s.size() || s[j + 1] != '"') return "malformed attribute in <" + name + "> at byte " + std::to_string(a);
      const std::size_t end = s.find('"', j + 2);
      if (end == std::string::npos) return "unterminated attribute value";
      for (std::size_t k = j + 2; k < end; ++k) {
        if (s[k] == '<') return "'<' in an attribute value at byte " + std::to_string(k);
        if (s[k] == '&' && !entity_ok(k)) return "bare & in an attribute value at byte " + std::to_string(k);
      }
      j = end + 1;
    }
    if (open.empty() && ++roots > 1) return "a second root element <" + name + ">";
    if (s[j] == '>') {
      open.push_back(name);
      i = j + 1;
    } else {
      i = j + 2;
    }
  }
  return open.empty() ? (roots == 1 ? "" : "no root element") : "<" + open.back() + "> not closed";
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(study_sun_path)

BOOST_AUTO_TEST_CASE(projection) {
  const SkyPoint z = sky_point(123, 90), n = sky_point(0, 0), e = sky_point(90, 0), s = sky_point(180, 45);
  BOOST_CHECK_EQUAL(z.x, 0.0);
  BOOST_CHECK_EQUAL(z.y, 0.0);
  BOOST_CHECK_EQUAL(n.x, 0.0);
  BOOST_CHECK_CLOSE(n.y, 1.0, 1e-12);  // north up (tan 45° in doubles)
  BOOST_CHECK_CLOSE(e.x, 1.0, 1e-12);  // east right
  BOOST_CHECK_SMALL(e.y, 1e-15);
  BOOST_CHECK_CLOSE(-s.y, std::tan(22.5 * M_PI / 180), 1e-12);  // r = tan((90° − e)/2)
}

// 21 March: the sun rises near east and sets near west. The rising point is off due east by the
// declination (≤ 0.5° around 21 March) and by the refraction (0.57° lower horizon), which move it
// along the horizon by at most (0.5° + 0.57°·sin φ)/cos φ (the diurnal circle meets the
// horizon at 90° − φ): 0.51° at 0.5° N, 1.54° at Delft.
BOOST_AUTO_TEST_CASE(equinox_rises_east_sets_west) {
  TempDir dir("sunpath");
  const struct { double lat, lon; const char* zone; } sites[] = {{0.5, 0.0, "UTC"}, {52.0, 4.36, "Europe/Amsterdam"}};
  for (const auto& site : sites) {
    const double phi = site.lat * M_PI / 180, tol = (0.5 + 0.57 * std::sin(phi)) / std::cos(phi);
    BOOST_TEST_CONTEXT("latitude " << site.lat) {
      const Study s = study_at(dir, site.lat, site.lon, site.zone, R"({"date": "2026-03-21", "step_minutes": 30})");
      const SunPathDiagram d = sun_path_diagram(s, expand_steps(s));
      const DayPath& p = day_of(d, "2026-03-21");
      BOOST_CHECK(p.in_study);
      BOOST_CHECK(p.reference);
      BOOST_REQUIRE_EQUAL(p.runs.size(), 1u);
      const SkyPoint& rise = p.runs[0].front();
      const SkyPoint& set = p.runs[0].back();
      BOOST_CHECK_EQUAL(rise.elevation, 0.0);
      BOOST_CHECK_EQUAL(set.elevation, 0.0);
      BOOST_CHECK_LE(std::fabs(rise.azimuth - 90), tol);
      BOOST_CHECK_LE(std::fabs(set.azimuth - 270), tol);
      BOOST_CHECK_CLOSE(std::hypot(rise.x, rise.y), 1.0, 1e-9);  // on the horizon circle
      for (const SkyPoint& q : p.runs[0]) BOOST_CHECK_GE(q.elevation, 0.0);
    }
  }
}

// The highest point of a day's path is its transit: on the north–south axis (to the sampling's
// resolution: no farther from it than its neighbour sample), south of the zenith at Delft in
// June, north of it at Cape Town.
BOOST_AUTO_TEST_CASE(transit_on_the_meridian) {
  TempDir dir("sunpath");
  const struct { double lat, lon; const char* zone; bool south; } sites[] = {{52.0, 4.36, "Europe/Amsterdam", true},
                                                                          {-33.9, 18.4, "Africa/Johannesburg", false}};
  for (const auto& site : sites) {
    BOOST_TEST_CONTEXT("latitude " << site.lat) {
      const Study s = study_at(dir, site.lat, site.lon, site.zone, R"({"date": "2026-06-21"})");
      const SunPathDiagram d = sun_path_diagram(s, expand_steps(s));
      BOOST_CHECK_EQUAL(d.days.size(), 3u);  // 21 June is the study's; 21 March and 21 December
      for (const DayPath& p : d.days) {
        BOOST_TEST_CONTEXT(p.date) {
          BOOST_REQUIRE_EQUAL(p.runs.size(), 1u);
          const auto& run = p.runs[0];
          std::size_t top = 0;
          for (std::size_t i = 0; i < run.size(); ++i)
            if (run[i].elevation > run[top].elevation) top = i;
          BOOST_REQUIRE(top > 0 && top + 1 < run.size());
          const double meridian = site.south ? 180.0 : 0.0;
          const auto off = [&](const SkyPoint& q) { return std::fabs(std::remainder(q.azimuth - meridian, 360.0)); };
          BOOST_CHECK_LE(off(run[top]), std::max(off(run[top - 1]), off(run[top + 1])));
          BOOST_CHECK(site.south ? run[top].y < 0 : run[top].y > 0);
        }
      }
      // Days in order of declination; 21 December the lowest.
      for (std::size_t i = 1; i < d.days.size(); ++i) BOOST_CHECK_LE(d.days[i - 1].declination, d.days[i].declination);
      BOOST_CHECK_EQUAL(d.days.front().date, "2026-12-21");
    }
  }
}

// Hour lines: whole hours of local standard time, one point on each 21st from December to June
// with the sun up. At Delft (UTC+01:00) 12:00 is before the solar noon (about 12:43):
// every point of the 12 o'clock line is east of south.
BOOST_AUTO_TEST_CASE(hour_lines) {
  TempDir dir("sunpath");
  const Study s = study_at(dir, 52.0, 4.36, "Europe/Amsterdam", R"({"date": "2026-06-21"})");
  const SunPathDiagram d = sun_path_diagram(s, expand_steps(s));
  BOOST_CHECK_EQUAL(d.standard_offset_hours, 1.0);
  BOOST_REQUIRE(!d.hours.empty());
  for (std::size_t i = 1; i < d.hours.size(); ++i) BOOST_CHECK_LT(d.hours[i - 1].hour, d.hours[i].hour);
  bool noon = false;
  for (const HourLine& h : d.hours) {
    for (const auto& run : h.runs)
      for (const SkyPoint& q : run) BOOST_CHECK_GT(q.elevation, 0.0);
    if (h.hour != 12) continue;
    noon = true;
    BOOST_REQUIRE_EQUAL(h.runs.size(), 1u);
    BOOST_CHECK_EQUAL(h.runs[0].size(), 7u);  // the 21st of December, January … June
    for (const SkyPoint& q : h.runs[0]) BOOST_CHECK(q.azimuth < 180 && q.azimuth > 150);
  }
  BOOST_CHECK(noon);
  // In June the sun is up from about 04:20 to 21:05 standard time (05:20–22:05 CEST).
  BOOST_CHECK_EQUAL(d.hours.front().hour, 5);
  BOOST_CHECK_EQUAL(d.hours.back().hour, 21);
}

// A year is shown by the 21st of each month (the references among them).
BOOST_AUTO_TEST_CASE(year_days) {
  TempDir dir("sunpath");
  const Study s = study_at(dir, 52.0, 4.36, "Europe/Amsterdam", R"({"year": 2026, "step_minutes": 60})");
  const std::vector<Step> steps = expand_steps(s);
  const SunPathDiagram d = sun_path_diagram(s, steps);
  BOOST_CHECK_EQUAL(d.days.size(), 12u);
  int refs = 0;
  for (const DayPath& p : d.days) {
    BOOST_CHECK_EQUAL(p.date.substr(8), "21");
    BOOST_CHECK(p.in_study);
    refs += p.reference;
  }
  BOOST_CHECK_EQUAL(refs, 3);
  std::size_t up = 0;
  for (const Step& st : steps) up += st.elevation > 0;
  BOOST_CHECK_EQUAL(d.lit_steps.size() + d.low_steps.size(), up);
}

// The SVG: well-formed XML, one path per day, one per hour line, one dot per step with the sun
// up; the file is the text.
BOOST_AUTO_TEST_CASE(svg) {
  TempDir dir("sunpath");
  const std::string path = (dir.dir / "s.study.json").string();
  std::ofstream(path) << "{\"scene\": \"" << kData << "/scenes/lecture.json\", \"site\": {\"latitude\": 52, \"longitude\": 4.36, "
                      << "\"timezone\": \"Europe/Amsterdam\"}, \"times\": {\"from\": \"2026-05-01\", \"to\": \"2026-05-03\", "
                      << "\"step_minutes\": 20}, \"min_altitude_deg\": 10}\n";
  const Study s = read_study(path);
  const SunPathDiagram d = sun_path_diagram(s, expand_steps(s));
  BOOST_CHECK_EQUAL(d.days.size(), 6u);  // three study days and three references
  BOOST_CHECK(!d.low_steps.empty());
  const std::string svg = io::sun_path_svg(d);
  BOOST_CHECK_EQUAL(xml_problem(svg), "");
  BOOST_CHECK_EQUAL(count(svg, "<path class=\"day"), d.days.size());
  BOOST_CHECK_EQUAL(count(svg, "<path class=\"hour\""), d.hours.size());
  BOOST_CHECK_EQUAL(count(svg, "<circle class=\"step lit\""), d.lit_steps.size());
  BOOST_CHECK_EQUAL(count(svg, "<circle class=\"step low\""), d.low_steps.size());
  BOOST_CHECK_EQUAL(count(svg, "class=\"day study\" id=\"day-2026-05-02\""), 1u);
  BOOST_CHECK_EQUAL(count(svg, "class=\"day reference\" id=\"day-2026-12-21\""), 1u);
  BOOST_CHECK_EQUAL(count(svg, ">N</text>"), 1u);
  BOOST_CHECK_EQUAL(xml_problem("<svg><g></svg>"), "</svg> does not close <g>");  // the checker checks
  BOOST_CHECK_EQUAL(xml_problem("<svg a=\"x & y\"/>"), "bare & in an attribute value at byte 10");
  const std::string file = (dir.dir / "sun_path.svg").string();
  io::write_sun_path_svg(file, d);
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  BOOST_CHECK(text.str() == svg);
  BOOST_CHECK_THROW(io::write_sun_path_svg((dir.dir / "no" / "such" / "dir.svg").string(), d), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
