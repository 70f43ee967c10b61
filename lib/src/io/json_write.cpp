// io/json_write.cpp — see json_write.h.
#include "io/json_write.h"

#include "sciagraph/core/error.h"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace sciagraph::io::jsonw {

void check_map_sizes(const char* writer, const char* map_kind, const Scene& scene,
                     const std::vector<OcclusionMap>& maps) {
  for (std::size_t m = 0; m < maps.size(); ++m)
    if (maps[m].faces.size() != scene.faces.size())
      throw std::invalid_argument(std::string(writer) + ": " + map_kind + " " + std::to_string(m) + " has " +
                                  std::to_string(maps[m].faces.size()) + " faces, the scene " +
                                  std::to_string(scene.faces.size()));
}

void write_json(const std::string& path, const nlohmann::ordered_json& j, int indent) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write");
  out << std::setw(indent) << j << '\n';  // serialized into the stream: no second copy as one string
  out.flush();
  if (!out) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::io::jsonw
