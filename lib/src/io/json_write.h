// io/json_write.h — private to io/ (not installed): what the JSON writers (json_summary.cpp,
// json_depth_order.cpp) share: the check of their maps against the scene and the file writing.
#pragma once

#include "sciagraph/light/occlusion.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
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

/// Writes `root` as write_json(path, root, indent) would with root[key] an array of `count`
/// elements, element(i) each, but serializes the elements one at a time as they are built: the
/// same bytes, without the whole array in memory (summary.json of a one-mesh city of 10,000
/// boxes is 30 MB of text; its tree was built, dumped and destroyed). root[key] must be a
/// top-level key of `root`, set (to anything) where the array belongs in the key order.
/// \throws InputError(path, "", "cannot write") as write_json.
void write_json_streamed(const std::string& path, nlohmann::ordered_json& root, const std::string& key,
                         std::size_t count, const std::function<nlohmann::ordered_json(std::size_t)>& element,
                         int indent);

}  // namespace sciagraph::io::jsonw
