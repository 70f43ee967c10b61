// Writer tests' support (tests/io/test_writers.cpp, test_view_writers.cpp, tests/render): hand-made
// light maps, reading back what a writer wrote (text, SVG elements and paths, .vtp), and the
// "cannot write" check every writer shares. Independent of the light pass: maps are built here
// from exact chart polygons, so a writer test states its expected answer by hand.
#pragma once

#include "sciagraph/core/error.h"
#include "sciagraph/core/polygons.h"
#include "sciagraph/core/scene.h"
#include "sciagraph/light/occlusion.h"

#include <boost/test/unit_test.hpp>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sciagraph::test {

// --- Hand-made maps -------------------------------------------------------------------------

/// The polygon of 3D points `pts` (on face f's plane) in f's chart, turned counter-clockwise
/// (ccw) or clockwise (a hole).
Polygon2 chart_poly(const Face& f, const std::vector<std::array<double, 3>>& pts, bool ccw = true);
/// Idem from exact points, counter-clockwise.
Polygon2 chart_poly_exact(const Face& f, const std::vector<Point3>& pts);
/// The axis-aligned rectangle [x0, x1] × [y0, y1] at height z of a horizontal face f, in its chart.
Polygon2 square(const Face& f, double x0, double y0, double x1, double y1, double z, bool ccw = true);

/// A face's occlusion with these lit (exposed) and shadow (hidden) pieces and occluders; the
/// areas are computed exactly from the pieces.
FaceOcclusion make_fs(const Face& f, FaceState st, std::vector<PolygonWithHoles2> lit,
                      std::vector<PolygonWithHoles2> shadow, std::vector<int> occ = {});
/// The whole face lit (state Facing), or in shadow (state TurnedAway: attached shadow).
FaceOcclusion whole_lit(const Face& f);
FaceOcclusion whole_shadow(const Face& f);

// --- Reading back ---------------------------------------------------------------------------

/// The bytes of a file ("" when it cannot be read).
std::string slurp(const std::string& path);
/// Group `group` of every match of regex `re` in `text`.
std::vector<std::string> all_matches(const std::string& text, const std::string& re, int group = 1);
/// The value of attribute `name` of an element's start tag, or "".
std::string attr(const std::string& element, const std::string& name);
/// The start tag of the element with id `id` in `svg`, or "".
std::string element(const std::string& svg, const std::string& id);
/// "#rrggbb" of a pixel.
std::string hex(const std::array<std::uint8_t, 3>& c);

using PathRing = std::vector<std::array<double, 2>>;
/// The closed rings ("M x y L … Z" subpaths) of an SVG path's d attribute.
std::vector<PathRing> path_rings(const std::string& d);
/// All numbers of a d attribute as (x, y) pairs.
std::vector<std::array<double, 2>> path_points(const std::string& d);
/// Is (x, y) inside the rings by the even-odd rule?
bool inside_even_odd(const std::vector<PathRing>& rings, double x, double y);
/// Distance from (x, y) to the nearest edge of the rings (infinity without edges).
double distance_to_edges(const std::vector<PathRing>& rings, double x, double y);

/// A .vtp file read back with vtkXMLPolyDataReader (a failed read fails the test).
vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path);

/// Calls write(path) and checks that it throws InputError naming `path` with "cannot write".
template <class Write>
void expect_cannot_write(Write&& write, const std::string& path) {
  try {
    write(path);
    BOOST_ERROR("no InputError for " << path);
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.file(), path);
    BOOST_CHECK(std::string(e.what()).find("cannot write") != std::string::npos);
  }
}

}  // namespace sciagraph::test
