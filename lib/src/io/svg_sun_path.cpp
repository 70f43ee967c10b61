// io/svg_sun_path.cpp — write_sun_path_svg() (io/svg_sun_path.h).
#include "sciagraph/io/svg_sun_path.h"

#include "sciagraph/core/error.h"
#include "sciagraph/io/xml.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sciagraph::io {

namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::fabs(x) < 5e-3 ? 0.0 : x);
  return buf;
}

struct Frame {
  double cx, cy, r;
  double X(const study::SkyPoint& p) const { return cx + r * p.x; }
  double Y(const study::SkyPoint& p) const { return cy - r * p.y; }
};

std::string path_data(const Frame& f, const std::vector<std::vector<study::SkyPoint>>& runs) {
  std::string d;
  for (const auto& run : runs) {
    for (std::size_t i = 0; i < run.size(); ++i)
      d += (d.empty() ? "" : " ") + std::string(i == 0 ? "M" : "L") + num(f.X(run[i])) + "," + num(f.Y(run[i]));
  }
  return d;
}

/// The highest point of the runs (a label's anchor); false when there is none.
bool highest(const std::vector<std::vector<study::SkyPoint>>& runs, study::SkyPoint& out) {
  bool any = false;
  for (const auto& run : runs)
    for (const auto& p : run)
      if (!any || p.elevation > out.elevation) out = p, any = true;
  return any;
}

std::string offset_text(double hours) {
  const long long m = std::llround(hours * 60), a = m < 0 ? -m : m;
  char buf[32];
  std::snprintf(buf, sizeof buf, "UTC%c%02lld:%02lld", m < 0 ? '-' : '+', a / 60, a % 60);
  return buf;
}

void grid(std::ostream& o, const Frame& f, const study::SunPathDiagram& d) {
  o << "<g id=\"grid\">\n";
  o << "<circle class=\"horizon\" cx=\"" << num(f.cx) << "\" cy=\"" << num(f.cy) << "\" r=\"" << num(f.r) << "\"/>\n";
  for (const double e : d.rings_deg) {
    const study::SkyPoint p = study::sky_point(0, e);
    o << "<circle class=\"ring\" data-altitude=\"" << num(e) << "\" cx=\"" << num(f.cx) << "\" cy=\"" << num(f.cy)
      << "\" r=\"" << num(f.r * p.y) << "\"/>\n";
    o << "<text class=\"ring-label\" x=\"" << num(f.X(p) + 3) << "\" y=\"" << num(f.Y(p) - 2) << "\">" << std::llround(e) << "°</text>\n";
  }
  for (const double a : d.spokes_deg) {
    const study::SkyPoint p = study::sky_point(a, 0);
    o << "<line class=\"spoke\" data-azimuth=\"" << num(a) << "\" x1=\"" << num(f.cx) << "\" y1=\"" << num(f.cy)
      << "\" x2=\"" << num(f.X(p)) << "\" y2=\"" << num(f.Y(p)) << "\"/>\n";
    const long long ai = std::llround(a);
    const std::string label = ai == 0 ? "N" : ai == 90 ? "E" : ai == 180 ? "S" : ai == 270 ? "W" : std::to_string(ai) + "°";
    const double lx = f.cx + (f.r + 18) * p.x, ly = f.cy - (f.r + 18) * p.y + 4;
    o << "<text class=\"azimuth-label" << (label.size() == 1 ? " cardinal" : "") << "\" x=\"" << num(lx) << "\" y=\""
      << num(ly) << "\" text-anchor=\"middle\">" << label << "</text>\n";
  }
  o << "</g>\n";
}

}  // namespace

std::string sun_path_svg(const study::SunPathDiagram& d, const SunPathSvgOptions& opt) {
  const double size = std::max(200, opt.size), legend = 70;
  const Frame f{size / 2, legend + size / 2, size / 2 - 40};
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(size) << "\" height=\"" << num(size + legend)
    << "\" viewBox=\"0 0 " << num(size) << " " << num(size + legend) << "\">\n"
    << "<style>\n"
       "text{font-family:sans-serif;font-size:11px;fill:#333}\n"
       ".horizon{fill:#fffdf6;stroke:#333;stroke-width:1.2}\n"
       ".ring,.spoke{fill:none;stroke:#c8c8c8;stroke-width:0.6}\n"
       ".cardinal{font-size:15px;font-weight:bold}\n"
       ".hour{fill:none;stroke:#4a6fb5;stroke-width:0.8}\n"
       ".hour-label{fill:#4a6fb5;font-size:10px}\n"
       ".day{fill:none;stroke:#d07a00;stroke-width:1.6}\n"
       ".day.reference:not(.study){stroke:#8a8a8a;stroke-width:1;stroke-dasharray:5,3}\n"
       ".day-label{font-size:10px}\n"
       ".step.lit{fill:#e0400a}\n"
       ".step.low{fill:none;stroke:#e0400a;stroke-width:0.6}\n"
       "</style>\n";
  o << "<g id=\"legend\">\n<text class=\"title\" x=\"10\" y=\"20\" style=\"font-size:15px\">Sun path — "
    << xml_escape(d.title) << "</text>\n"
    << "<text x=\"10\" y=\"38\">" << num(std::fabs(d.latitude)) << (d.latitude < 0 ? "° S, " : "° N, ")
    << num(std::fabs(d.longitude)) << (d.longitude < 0 ? "° W, " : "° E, ") << xml_escape(d.zone)
    << "; stereographic, north up; hour lines in local standard time (" << offset_text(d.standard_offset_hours)
    << ")</text>\n"
    << "<text x=\"10\" y=\"56\">" << d.days.size() << " days, " << d.lit_steps.size() << " lit steps"
    << (d.low_steps.empty() ? "" : ", " + std::to_string(d.low_steps.size()) + " below the minimum altitude")
    << "</text>\n</g>\n";
  grid(o, f, d);

  o << "<g id=\"hours\">\n";
  for (const study::HourLine& h : d.hours) {
    o << "<path class=\"hour\" id=\"hour-" << h.hour << "\" data-hour=\"" << h.hour << "\" d=\"" << path_data(f, h.runs)
      << "\"/>\n";
    // The label at the line's end nearest the zenith.
    study::SkyPoint top;
    if (highest(h.runs, top))
      o << "<text class=\"hour-label\" x=\"" << num(f.X(top)) << "\" y=\"" << num(f.Y(top) - 5)
        << "\" text-anchor=\"middle\">" << h.hour << "</text>\n";
  }
  o << "</g>\n<g id=\"days\">\n";
  std::vector<double> labelled;  // declinations already labelled: days within 1.5° share a place
  for (const study::DayPath& day : d.days) {
    o << "<path class=\"day" << (day.in_study ? " study" : "") << (day.reference ? " reference" : "") << "\" id=\"day-"
      << day.date << "\" data-date=\"" << day.date << "\" data-declination=\"" << num(day.declination) << "\" d=\""
      << path_data(f, day.runs) << "\"/>\n";
    study::SkyPoint top;
    const bool crowded = std::any_of(labelled.begin(), labelled.end(), [&](double x) { return std::fabs(x - day.declination) < 1.5; });
    if (!crowded && highest(day.runs, top)) labelled.push_back(day.declination);
    if (!crowded && highest(day.runs, top))
      o << "<text class=\"day-label\" x=\"" << num(f.X(top) + 4) << "\" y=\"" << num(f.Y(top) + 12) << "\">"
        << day.date.substr(5) << "</text>\n";
  }
  o << "</g>\n";
  if (opt.steps) {
    o << "<g id=\"steps\">\n";
    const std::string r = d.lit_steps.size() + d.low_steps.size() > 1500 ? "1" : "2";  // a year's hours: smaller
    for (const auto& p : d.low_steps)
      o << "<circle class=\"step low\" cx=\"" << num(f.X(p)) << "\" cy=\"" << num(f.Y(p)) << "\" r=\"" << r << "\"/>\n";
    for (const auto& p : d.lit_steps)
      o << "<circle class=\"step lit\" cx=\"" << num(f.X(p)) << "\" cy=\"" << num(f.Y(p)) << "\" r=\"" << r << "\"/>\n";
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_sun_path_svg(const std::string& path, const study::SunPathDiagram& d, const SunPathSvgOptions& opt) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot write");
  out << sun_path_svg(d, opt);
  if (!out) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::io
