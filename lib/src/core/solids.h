// core/solids.h (private) — the solids of a mesh: connected components of its faces, each decided
// closed, capped and convex (scene.h, Solid, has the contract; solids.cpp the method).
#pragma once

#include "sciagraph/core/scene.h"

#include <vector>

namespace sciagraph::detail {

/// The exact Newell normal of a loop (scene.cpp; twice the area vector, not unit).
Vector3 newell_normal(const std::vector<Point3>& loop);
/// The axis of n's largest absolute component (scene.cpp: the one a face's chart drops).
int dominant_axis_of(const Vector3& n);
/// Six times the exact signed volume enclosed by faces[which] (scene.cpp; outward = positive).
FT enclosed_volume6(const std::vector<Face>& faces, const std::vector<int>& which);

/// Split `faces` (the kept faces of mesh `mesh_id`, about to be appended to scene.faces from
/// index mesh.first_face) into solids: appends them to scene.solids, sets each face's `solid`,
/// and sets mesh.first_solid, solid_count and the summaries closed / capped / convex.
/// `vertices`: the mesh's exact vertices, indexed by the faces' vidx and hole_vidx.
void add_solids(Scene& scene, Mesh& mesh, int mesh_id, std::vector<Face>& faces);

/// One open solid per face (add_exact_polygons: nothing analysed).
void add_open_solids(Scene& scene, Mesh& mesh, int mesh_id, std::vector<Face>& faces);

}  // namespace sciagraph::detail
