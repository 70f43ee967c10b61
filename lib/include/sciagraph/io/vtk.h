// io/vtk.h — the shadow map as VTK PolyData (.vtp, vtkXMLPolyDataWriter), for ParaView.
//
// Every lit and every shadow piece of every face and light becomes polygon cells in 3D (lifted
// exactly onto the face's plane, then converted to double). A piece with holes is split into
// hole-free convex cells (exact vertical decomposition) since VTK polygons have no holes. Cell
// data: face_id (input face, 0-based across the scene), mesh_id, light_id, lit (1 lit, 0
// shadow), area (of the cell, double). Field data: light names.
#pragma once

#include "sciagraph/shadows.h"

#include <string>
#include <vector>

namespace sciagraph::io {

/// Write `maps` of `scene` to `path` (.vtp). \throws InputError when the file cannot be written.
void write_shadows_vtp(const std::string& path, const Scene& scene, const std::vector<ShadowMap>& maps);

}  // namespace sciagraph::io
