// io/file_text.h — private to io/ (not installed): a whole input file as bytes, for every reader
// (mesh files, scene files, CityJSON, GeoJSON).
#pragma once

#include <string>

namespace sciagraph::io {

/// The bytes of the file at `path` (possibly none). `kind` names what was expected in the
/// directory message ("mesh file" -> "is a directory, not a mesh file").
/// \throws InputError(path, "", …): "file not found", "is a directory, not a <kind>", "cannot open
/// file", "read error".
std::string read_file_text(const std::string& path, const std::string& kind);

}  // namespace sciagraph::io
