// core/shells.h (private) — does a closed surface bound a volume? (scene.h, Solid::encloses)
//
// The light pass skips the back faces of a closed solid: a segment toward a light outside the
// solid that enters it through a back face leaves it through a front face. That holds when the
// surface's winding number is 0 or 1 everywhere, which for a closed, consistently oriented
// surface means: embedded (no two faces meet except along the edges and at the vertices they
// share) and outward (positive enclosed volume). Real city models break both: a building whose
// parts overlap inside one welded shell, or whose shell is inside out, has points of winding
// number −1 or 2, and a ray from such a point crosses back faces only (3DBAG tile 5910: a roof
// point of a building whose wall pierces its roof was mapped lit; the exact oracle finds two
// back faces on its way to the sun).
//
// Method: the faces (and caps) as triangles over the solid's welded vertex ids; candidate pairs
// from their boxes (CGAL::box_self_intersection_d, closed boxes, so touching counts); each pair
// decided exactly by what it shares: three vertices → overlap; an edge → overlap only when
// coplanar with both opposite vertices on one side; one vertex → the edge opposite it in either
// triangle meets the other triangle; nothing → any contact. Triangles of one face are a valid
// triangulation and are not compared. Touching elsewhere counts as meeting: conservative (the
// solid is then open, which is exact, only slower).
#pragma once

#include "sciagraph/core/kernel.h"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace sciagraph::detail {

/// A triangle of a shell: indices into the shell's points (distinct points, welded), and the
/// index of the face or cap it belongs to.
struct ShellTriangle {
  std::array<int, 3> v;
  int owner;
};

/// The smallest pair (owner a < owner b) of faces or caps whose triangles meet other than along
/// shared edges and at shared vertices, or nothing. Triangles must be non-degenerate.
std::optional<std::pair<int, int>> first_crossing(const std::vector<Point3>& points,
                                                  const std::vector<ShellTriangle>& triangles);

}  // namespace sciagraph::detail
