// io/xml.h — text for XML/SVG attributes and content: the one escaper of every SVG writer (the
// maps, the painter's picture, the bench plots). Escapes & < > " and '; nothing else changes.
#pragma once

#include <string>

namespace sciagraph::io {

inline std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

}  // namespace sciagraph::io
