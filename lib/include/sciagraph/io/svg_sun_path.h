// io/svg_sun_path.h — the sun-path diagram (study/sun_path.h) as an SVG drawing.
//
// Input: a SunPathDiagram. Output: an SVG file (or its text): the horizon circle and altitude
// rings every 10° (<g id="grid">, labelled along the north spoke), azimuth spokes every 30°
// labelled N, E, S, W and in degrees, north up and east right; one <path class="day …"> per day
// (id day-YYYY-MM-DD, data-date, data-declination; classes "study" and/or "reference"; the
// study's days solid, the references dashed), labelled with its date at its highest point; one
// <path class="hour"> per whole hour of local standard time (data-hour), labelled; the steps as
// dots (<circle class="step lit"> and, hollow, "step low" below the minimum altitude); a legend
// (the study, the site, the zone and the hour lines' offset, counts). A separate header from
// svg.h, whose writers draw the passes' maps: this one needs the study stage only.
// Doubles throughout. \throws InputError(path, "", "cannot write") on an unwritable path.
#pragma once

#include "sciagraph/study/sun_path.h"

#include <string>

namespace sciagraph::io {

struct SunPathSvgOptions {
  int size = 800;     ///< the diagram's width in px (the legend adds 70 px of height)
  bool steps = true;  ///< draw the steps as dots
};

/// The SVG text of the diagram.
std::string sun_path_svg(const study::SunPathDiagram& d, const SunPathSvgOptions& opt = {});

/// Writes sun_path_svg() to `path`.
void write_sun_path_svg(const std::string& path, const study::SunPathDiagram& d, const SunPathSvgOptions& opt = {});

}  // namespace sciagraph::io
