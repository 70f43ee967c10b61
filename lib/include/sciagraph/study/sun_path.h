// study/sun_path.h — the sun-path diagram of a study: the sky hemisphere in stereographic
// projection with the sun's daily paths, hour lines and the study's steps.
//
// Input: a study (its site and days) and its steps (expand_steps). Output: the diagram's curves
// as doubles in the unit disc, written by io/svg_sun_path.h. Projection: stereographic from the
// nadir, the zenith at the centre and the horizon the unit circle, r = tan((90° − elevation)/2);
// azimuth from north, eastward, drawn as architects do: north up, east right
// (x = r·sin az, y = r·cos az, y up). The diagram is in true north (the scene's north_deg does
// not turn it). Days: each of the study's days — a series of more than `max_days` days is shown
// by the 21st of each month it covers — and, as references, 21 March, 21 June and 21 December of
// the study's first year; each day's path is the sun's apparent (refraction-corrected) position
// every `sample_minutes` while it is up, from local midnight to the next, the horizon crossings
// found by bisection in time (to 0.1 s). Hour lines: the sun at each whole hour of local standard
// time (the zone's offset without daylight saving, so that a line does not jump on the days the
// clocks change) on the 21st of December (of the year before) and of January … June, joined in
// that order — the declination rises through its whole range, so each line is one curve (no
// analemma: a day is one point of a line). Steps: every step whose sun is up, at its sample's
// azimuth and elevation (lit, or skipped below the minimum altitude). Nothing is exact here:
// SPA is double precision and so is the picture.
#pragma once

#include "sciagraph/study/series.h"
#include "sciagraph/sun/solar.h"

#include <string>
#include <vector>

namespace sciagraph::study {

/// A point of the sky and where it is drawn.
struct SkyPoint {
  double azimuth = 0, elevation = 0;  ///< degrees, azimuth from north eastward, elevation ≥ 0
  double x = 0, y = 0;                ///< the unit disc, north +y, east +x
};

/// The stereographic position of a direction in the sky (see the contract); elevation in [0, 90].
SkyPoint sky_point(double azimuth_deg, double elevation_deg);

/// The sun's path on one local date.
struct DayPath {
  std::string date;             ///< "2026-03-21"
  bool in_study = false;        ///< one of the study's days
  bool reference = false;       ///< 21 March, 21 June or 21 December
  sun::DayKind kind = sun::DayKind::rises_and_sets;
  double declination = 0;       ///< the sun's at local noon, degrees
  std::vector<std::vector<SkyPoint>> runs;  ///< the parts above the horizon, in time order
};

/// The sun at one whole hour of local standard time across the days shown.
struct HourLine {
  int hour = 0;  ///< 0 … 23, local standard time
  std::vector<std::vector<SkyPoint>> runs;  ///< 21 December … 21 June, split where the sun is down
};

struct SunPathOptions {
  int sample_minutes = 5;        ///< along a day's path
  int max_days = 12;             ///< more study days than this: the 21st of each month
  bool reference_days = true;    ///< add 21 March, 21 June, 21 December
  double ring_step_deg = 10;     ///< altitude rings
  double spoke_step_deg = 30;    ///< azimuth spokes
};

struct SunPathDiagram {
  std::string title;             ///< the study file's name
  double latitude = 0, longitude = 0;
  std::string zone;              ///< the site's zone
  double standard_offset_hours = 0;  ///< of the hour lines (the zone's, on the first day)
  std::vector<double> rings_deg;     ///< altitudes of the rings (10, 20, … 80)
  std::vector<double> spokes_deg;    ///< azimuths of the spokes (0, 30, … 330)
  std::vector<DayPath> days;         ///< in order of declination, lowest first
  std::vector<HourLine> hours;       ///< hours at which the sun is up on some day shown
  std::vector<SkyPoint> lit_steps;   ///< the steps that cast a light pass
  std::vector<SkyPoint> low_steps;   ///< up, but below the study's minimum altitude
};

/// The diagram of `study` with its `steps` (expand_steps(study)). \throws InputError as
/// expand_steps does (an unknown zone).
SunPathDiagram sun_path_diagram(const Study& study, const std::vector<Step>& steps, const SunPathOptions& opt = {});

}  // namespace sciagraph::study
