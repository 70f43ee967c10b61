// io/json.h — summary.json of a light pass (nlohmann-json).
//
// Top level: the input files (sources), the origin (real = written + origin: doubles and their
// exact decimals; lengths and areas are written in real units, × Scene::unit and unit²) and the
// CRS. Per face (face_id, part, mesh_id, mesh; the city attributes object,
// object_type, parents, semantic, null or empty for plain meshes) and light: state, area,
// exposed_area, hidden_area as doubles and
// as exact strings ("p/q", or "p/q*sqrt(r/s)" where the 3D area is irrational), the occluders
// (face ids), per light totals (exact and double), the statistics (candidate pairs, skipped faces,
// Booleans, timings) and the scene's diagnostics (dropped or triangulated faces).
//
// The observer's pass (view.h before):
// - `write_depth_order_json`: nodes (piece, face index, face_id, part, mesh_id, object, object_type,
//   semantic, split), edges [j, i] (piece j hides part of piece i), order, cycles, splits,
//   resolved; per light the occlusion graph from FaceOcclusion::occluders: edges [occluder face_id,
//   receiver face_id] (deduplicated, sorted) and face_edges [occluder index, receiver index].
// Exactness: geometry is exact up to the writers, which convert to double at the end (pixels,
// VTK points); colours are doubles. Every writer throws InputError(path, "", "cannot write") on
// an unwritable path and std::invalid_argument when its inputs do not match the scene.
#pragma once

#include "sciagraph/light/occlusion.h"
#include "sciagraph/view/depth_order.h"

#include <string>
#include <vector>

namespace sciagraph::io {

/// Write the summary of `maps` to `path`. \throws InputError when the file cannot be written.
void write_summary_json(const std::string& path, const Scene& scene, const std::vector<OcclusionMap>& maps);

/// The depth order and the per-light occlusion graphs as JSON.
void write_depth_order_json(const std::string& path, const Scene& scene, const DepthOrder& order,
                            const std::vector<OcclusionMap>& light_maps);

}  // namespace sciagraph::io
