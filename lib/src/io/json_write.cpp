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

void write_json_streamed(const std::string& path, nlohmann::ordered_json& root, const std::string& key,
                         std::size_t count, const std::function<nlohmann::ordered_json(std::size_t)>& element,
                         int indent) {
  // The array's place in root's text: a marker string nothing else can be (a control character,
  // which the serializer escapes).
  const std::string marker = "\x01sciagraph-streamed-array\x01";
  root[key] = marker;
  const std::string text = root.dump(indent);
  const std::string quoted = nlohmann::ordered_json(marker).dump();
  const std::size_t at = text.find(quoted);
  if (at == std::string::npos || text.find(quoted, at + 1) != std::string::npos)
    throw std::logic_error("write_json_streamed: the array's place in the text was not found once");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write");
  out.write(text.data(), static_cast<std::streamsize>(at));
  // A top-level key's value is printed at one indent, its elements at two: the serializer's
  // nesting, by indenting every line of each element's own dump after the first.
  const std::string inner(2 * static_cast<std::size_t>(indent), ' ');
  if (count == 0) {
    out << "[]";
  } else {
    out << "[\n";
    std::string buf;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string one = element(i).dump(indent);
      buf.clear();
      buf += inner;
      for (char c : one) {
        buf += c;
        if (c == '\n') buf += inner;
      }
      buf += i + 1 < count ? ",\n" : "\n";
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    }
    out << std::string(static_cast<std::size_t>(indent), ' ') << ']';
  }
  out.write(text.data() + at + quoted.size(), static_cast<std::streamsize>(text.size() - at - quoted.size()));
  out << '\n';
  out.flush();
  if (!out) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::io::jsonw
