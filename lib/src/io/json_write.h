// io/json_write.h — private to io/ (not installed): what the JSON writers (json_summary.cpp,
// json_depth_order.cpp) share: the check of their maps against the scene and the file writing.
#pragma once

#include "sciagraph/light/occlusion.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sciagraph::io::jsonw {

/// \throws std::invalid_argument("<writer>: <map_kind> i has N faces, the scene M") for the first
/// map that does not have one FaceOcclusion per face of the scene.
void check_map_sizes(const char* writer, const char* map_kind, const Scene& scene,
                     const std::vector<OcclusionMap>& maps);

/// Writes j.dump(indent) and a newline to `path` (replacing it).
/// \throws InputError(path, "", "cannot write") when the file cannot be opened or written.
void write_json(const std::string& path, const nlohmann::ordered_json& j, int indent);

}  // namespace sciagraph::io::jsonw
