// error.h — the two error channels.
//
// Bad input (files, arguments, scene keys) throws `InputError`, whose message names the file, the
// element (line, face, vertex, key) and what is wrong; the command line turns it into one line on
// stderr and a non-zero exit. Geometric outcomes that are handled (a dropped zero-area face, a
// triangulated non-planar face) are not errors: they go into `Diagnostic` records that travel with
// the result and are printed and written by the tools.
#pragma once

#include <stdexcept>
#include <string>

namespace sciagraph {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string element, std::string what)
      : std::runtime_error(compose(file, element, what)),
        file_(std::move(file)), element_(std::move(element)) {}
  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }

 private:
  static std::string compose(const std::string& f, const std::string& e, const std::string& w) {
    std::string s = f;
    if (!e.empty()) s += (s.empty() ? "" : ": ") + e;
    return s + (s.empty() ? "" : ": ") + w;
  }
  std::string file_, element_;
};

/// A handled geometric outcome, reported next to the result (never silently dropped).
struct Diagnostic {
  std::string where;  ///< file and element, e.g. "box.obj: face 12"
  std::string what;   ///< e.g. "zero-area face dropped"
};

}  // namespace sciagraph
