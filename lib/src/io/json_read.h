// io/json_read.h — private helpers of the JSON readers (scene file, CityJSON, GeoJSON; not
// installed).
//
// Parsing with nlohmann-json while rejecting duplicate keys (which the library would otherwise
// resolve silently to the last value: a duplicate CityObject id would drop an object, a duplicate
// material key would change a coefficient), JSON paths for messages
// (`CityObjects["NL.1"].geometry[0].boundaries[0][2]`, `meshes[2].material.kz`), typed accessors
// that throw InputError(file, path, reason), and the small pieces both city readers need (file
// names, numeric strings, diagnostics). Every error is an InputError naming the file and the path.
#pragma once

#include "sciagraph/core/error.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

namespace sciagraph::io::jsonr {

using json = nlohmann::ordered_json;  // keeps members in file order (CityJSON, GeoJSON)

/// `parent.key`, or `parent["key"]` when the key is not an identifier ([A-Za-z_][A-Za-z0-9_]*)
/// or `quoted` is set (CityObject ids are always quoted).
std::string key_path(const std::string& parent, const std::string& key, bool quoted = false);
/// `parent.key` (`key` at the top) whatever the key: the scene file's paths.
std::string dotted_path(const std::string& parent, const std::string& key);
/// `parent[i]`.
std::string index_path(const std::string& parent, std::size_t i);
/// "an object", "a string", "an integer", "a number", ... for messages.
const char* type_name(nlohmann::json::value_t t);
template <class Json>
const char* type_name(const Json& v) { return type_name(v.type()); }
/// Shortest text that reads back as x ("0.1", not "0.10000000000000001").
std::string fmt(double x);

/// The string value of the top-level member "type" of a JSON file, found by a streaming scan that
/// stops there; "" when the file is unreadable, not JSON up to that point, or has none.
std::string top_level_type(const std::string& path);

/// How `parse` writes the path of a duplicate key or of an out-of-range number.
struct ParseOptions {
  bool comments = false;  ///< allow // and /* */ comments (scene files)
  bool dotted = false;    ///< paths as dotted_path (scene files), else as key_path
};

/// Parse `text` into a Json (json keeps members in file order, nlohmann::json sorts them).
/// \throws InputError(origin, element, reason): "line L, column C (byte B)" + "invalid JSON: …"
/// for syntax errors, the JSON path + "not a finite number (…)" for a number literal outside the
/// double range (1e999), the JSON path + "duplicate key" for a repeated key, "" + "empty " + `what`
/// for a text of white space only (`what` names the kind of file: "CityJSON file").
template <class Json = json>
Json parse(const std::string& text, const std::string& origin, const std::string& what,
           const ParseOptions& opt = {});

/// Typed access, each throwing InputError(origin, path, "expected …, got …").
struct Access {
  std::string origin;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(origin, path, what);
  }
  const json& object(const json& v, const std::string& path) const;
  const json& array(const json& v, const std::string& path) const;
  std::string string(const json& v, const std::string& path) const;
  /// A finite number; an integer literal must be exact as a double (beyond 2^53 it may not be).
  double number(const json& v, const std::string& path) const;
  /// `obj[key]`, which must exist ("missing …" naming `what_for` otherwise).
  const json& member(const json& obj, const std::string& path, const char* key,
                     const std::string& what_for) const;
  /// A Diagnostic at `path` of the file ("origin: path"; "origin" when path is empty).
  Diagnostic diagnostic(const std::string& path, const std::string& what) const;
};

/// A whole numeric string ("2.2", "-3e2"; std::from_chars, no sign '+', no spaces), finite.
bool number_text(const std::string& s, double& v);
/// Whether the file name of `path` ends with `suffix` (ASCII case-insensitive) after at least
/// one more character.
bool name_ends_with(const std::string& path, const std::string& suffix);
/// The file name of `source` without the first of `suffixes` it ends with (case-sensitive, and
/// only when something is left).
std::string stem_without(const std::string& source, std::initializer_list<const char*> suffixes);

}  // namespace sciagraph::io::jsonr
