// io/json.h — summary.json of a light pass (nlohmann-json).
//
// Per face (face_id, part, mesh_id) and light: state, area, lit_area, shadow_area as doubles and
// as exact strings ("p/q", or "p/q*sqrt(r/s)" where the 3D area is irrational), the occluders
// (face ids), per light totals (exact and double), the statistics (candidate pairs, skipped faces,
// Booleans, timings) and the scene's diagnostics (dropped or triangulated faces).
#pragma once

#include "sciagraph/shadows.h"

#include <string>
#include <vector>

namespace sciagraph::io {

/// Write the summary of `maps` to `path`. \throws InputError when the file cannot be written.
void write_summary_json(const std::string& path, const Scene& scene, const std::vector<ShadowMap>& maps);

}  // namespace sciagraph::io
