// io/json_read.h — private helpers shared by the CityJSON and GeoJSON readers (not installed).
//
// Reading a whole file, parsing it with nlohmann-json while rejecting duplicate keys (which the
// library would otherwise resolve silently to the last value: a duplicate CityObject id would
// drop an object), JSON paths for messages (`CityObjects["NL.1"].geometry[0].boundaries[0][2]`),
// and typed accessors that throw InputError(file, path, reason). The scene-file reader
// (scene_json.cpp) keeps its own copy of the parsing part; they may be merged later.
#pragma once

#include "sciagraph/core/error.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sciagraph::io::jsonr {

using json = nlohmann::ordered_json;  // keeps members in file order

/// `parent.key`, or `parent["key"]` when the key is not an identifier ([A-Za-z_][A-Za-z0-9_]*)
/// or `quoted` is set (CityObject ids are always quoted).
std::string key_path(const std::string& parent, const std::string& key, bool quoted = false);
/// `parent[i]`.
std::string index_path(const std::string& parent, std::size_t i);
/// "an object", "a string", "an integer", "a number", ... for messages.
const char* type_name(const json& v);
/// Shortest text that reads back as x ("0.1", not "0.10000000000000001").
std::string fmt(double x);

/// The string value of the top-level member "type" of a JSON file, found by a streaming scan that
/// stops there; "" when the file is unreadable, not JSON up to that point, or has none.
std::string top_level_type(const std::string& path);

/// The whole file as bytes. \throws InputError (not found, a directory, unreadable).
std::string read_text(const std::string& path);

/// Parse `text`; \throws InputError(origin, element, reason): "line L, column C (byte B)" +
/// "invalid JSON: …" for syntax errors, the JSON path + "not a finite number (…)" for a number
/// literal outside the double range (1e999), the JSON path + "duplicate key" for a repeated key.
/// `what` names the kind of file in the empty-file message ("empty CityJSON file").
json parse(const std::string& text, const std::string& origin, const std::string& what);

/// Typed access, each throwing InputError(origin, path, "expected …, got …").
struct Access {
  std::string origin;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(origin, path, what);
  }
  const json& object(const json& v, const std::string& path) const;
  const json& array(const json& v, const std::string& path) const;
  std::string string(const json& v, const std::string& path) const;
  /// A finite number.
  double number(const json& v, const std::string& path) const;
  /// `obj[key]`, which must exist ("missing …" naming `what_for` otherwise).
  const json& member(const json& obj, const std::string& path, const char* key,
                     const std::string& what_for) const;
};

}  // namespace sciagraph::io::jsonr
