// io/file_text.cpp — see file_text.h.
#include "io/file_text.h"

#include "sciagraph/core/error.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace sciagraph::io {

std::string read_file_text(const std::string& path, const std::string& kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "file not found");
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a " + kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  return ss.str();
}

}  // namespace sciagraph::io
