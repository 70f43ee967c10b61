// io/json_read.cpp — see json_read.h.
#include "io/json_read.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

namespace sciagraph::io::jsonr {

namespace {

bool identifier(const std::string& k) {
  if (k.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(k[0])) return false;
  return std::all_of(k.begin(), k.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

// Tracks the JSON path during parsing to report duplicate keys and to name the element a
// number-range error happened in.
template <class Json>
class PathTracker {
 public:
  PathTracker(const std::string& origin, bool dotted) : origin_(origin), dotted_(dotted) {}
  bool operator()(int /*depth*/, typename Json::parse_event_t ev, Json& parsed) {
    using E = typename Json::parse_event_t;
    switch (ev) {
      case E::object_start:
      case E::array_start:
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        stack_.push_back({ev == E::array_start, -1, {}, {}});
        break;
      case E::object_end:
      case E::array_end:
        if (!stack_.empty()) stack_.pop_back();
        break;
      case E::key: {
        Frame& f = stack_.back();
        std::string k = parsed.template get<std::string>();
        if (!f.keys.insert(k).second) throw InputError(origin_, member(path(), k, stack_.size() - 1), "duplicate key");
        f.key = std::move(k);
        break;
      }
      case E::value:
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        break;
    }
    return true;
  }
  // Path of the value being parsed when the parser stopped (the next array element, or the
  // value of the last key read).
  std::string pending_path() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    return top.array ? index_path(path(), static_cast<std::size_t>(top.index + 1))
                     : member(path(), top.key, stack_.size() - 1);
  }

 private:
  struct Frame {
    bool array;
    long index;
    std::string key;
    std::set<std::string> keys;
  };
  // Path of `key` in the object at stack level `level`. Quoted paths: the keys of the object
  // under the top-level "CityObjects" are CityObject ids, always quoted.
  std::string member(const std::string& parent, const std::string& key, std::size_t level) const {
    if (dotted_) return dotted_path(parent, key);
    return key_path(parent, key, level == 1 && !stack_[0].array && stack_[0].key == "CityObjects");
  }
  std::string path() const {  // of the innermost open container
    std::string p;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i)
      p = stack_[i].array ? index_path(p, static_cast<std::size_t>(stack_[i].index)) : member(p, stack_[i].key, i);
    return p;
  }
  std::string origin_;
  bool dotted_;
  std::vector<Frame> stack_;
};

std::string after(const std::string& msg, const std::string& mark, const std::string& sep) {
  const auto at = msg.find(sep, msg.find(mark));
  return at == std::string::npos ? msg : msg.substr(at + sep.size());
}

// Streams the file and stops at the top-level "type" member.
struct TypeScan : nlohmann::json_sax<json> {
  int depth = 0;
  bool want = false, found = false;
  std::string type;
  bool key(string_t& k) override { want = depth == 1 && k == "type"; return true; }
  bool string(string_t& s) override {
    if (want && depth == 1) { found = true; type = s; return false; }
    return true;
  }
  bool start_object(std::size_t) override { ++depth; want = false; return true; }
  bool end_object() override { --depth; return true; }
  bool start_array(std::size_t) override { ++depth; want = false; return true; }
  bool end_array() override { --depth; return true; }
  bool null() override { want = false; return true; }
  bool boolean(bool) override { want = false; return true; }
  bool number_integer(number_integer_t) override { want = false; return true; }
  bool number_unsigned(number_unsigned_t) override { want = false; return true; }
  bool number_float(number_float_t, const string_t&) override { want = false; return true; }
  bool binary(binary_t&) override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }
};

}  // namespace

std::string top_level_type(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  TypeScan scan;
  json::sax_parse(in, &scan, nlohmann::detail::input_format_t::json, /*strict=*/false);
  return scan.found ? scan.type : "";
}

std::string key_path(const std::string& parent, const std::string& key, bool quoted) {
  if (quoted || !identifier(key)) return parent + "[" + json(key).dump() + "]";
  return dotted_path(parent, key);
}

std::string dotted_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

const char* type_name(nlohmann::json::value_t t) {
  using V = nlohmann::json::value_t;
  switch (t) {
    case V::null: return "null";
    case V::object: return "an object";
    case V::array: return "an array";
    case V::string: return "a string";
    case V::boolean: return "a boolean";
    case V::number_integer:
    case V::number_unsigned: return "an integer";
    case V::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string fmt(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

template <class Json>
Json parse(const std::string& text, const std::string& origin, const std::string& what, const ParseOptions& opt) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(origin, "", "empty " + what);
  PathTracker<Json> tracker(origin, opt.dotted);
  try {
    return Json::parse(text, std::ref(tracker), /*allow_exceptions=*/true, opt.comments);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based count of bytes read when the error was found.
    const std::size_t byte = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, col = 1;
    for (std::size_t i = 0; i < byte; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    throw InputError(origin,
                     "line " + std::to_string(line) + ", column " + std::to_string(col) + " (byte " +
                         std::to_string(e.byte) + ")",
                     "invalid JSON: " + after(e.what(), "parse error", ": "));
  } catch (const nlohmann::json::out_of_range& e) {
    // nlohmann-json rejects a number literal that overflows a double (e.g. 1e999).
    throw InputError(origin, tracker.pending_path(), "not a finite number (" + after(e.what(), "", "] ") + ")");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin, "", std::string("invalid JSON: ") + e.what());
  }
}

template json parse<json>(const std::string&, const std::string&, const std::string&, const ParseOptions&);
template nlohmann::json parse<nlohmann::json>(const std::string&, const std::string&, const std::string&,
                                              const ParseOptions&);

const json& Access::object(const json& v, const std::string& path) const {
  if (!v.is_object()) fail(path, std::string("expected an object, got ") + type_name(v));
  return v;
}
const json& Access::array(const json& v, const std::string& path) const {
  if (!v.is_array()) fail(path, std::string("expected an array, got ") + type_name(v));
  return v;
}
std::string Access::string(const json& v, const std::string& path) const {
  if (!v.is_string()) fail(path, std::string("expected a string, got ") + type_name(v));
  return v.get<std::string>();
}
double Access::number(const json& v, const std::string& path) const {
  if (!v.is_number()) fail(path, std::string("expected a number, got ") + type_name(v));
  const double x = v.get<double>();
  // A JSON integer beyond 2^53 would be rounded: refuse it (every number is taken exactly).
  const bool inexact = v.is_number_unsigned()
                           ? !(x < 1.8446744073709552e19) || static_cast<unsigned long long>(x) != v.get<unsigned long long>()
                           : v.is_number_integer() && (!(std::fabs(x) < 9.2233720368547758e18) ||
                                                       static_cast<long long>(x) != v.get<long long>());
  if (inexact) fail(path, "integer " + v.dump() + " is not exact as a double (beyond 2^53)");
  if (!std::isfinite(x)) fail(path, "not a finite number (outside the double range)");
  return x;
}
const json& Access::member(const json& obj, const std::string& path, const char* key,
                           const std::string& what_for) const {
  auto it = obj.find(key);
  if (it == obj.end()) fail(key_path(path, key), "missing (" + what_for + ")");
  return *it;
}
Diagnostic Access::diagnostic(const std::string& path, const std::string& what) const {
  return {origin + (path.empty() ? "" : ": " + path), what};
}

bool number_text(const std::string& s, double& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

bool name_ends_with(const std::string& path, const std::string& suffix) {
  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string stem_without(const std::string& source, std::initializer_list<const char*> suffixes) {
  const std::string s = std::filesystem::path(source).filename().string();
  for (const char* ext : suffixes) {
    const std::size_t n = std::strlen(ext);
    if (s.size() > n && s.compare(s.size() - n, n, ext) == 0) return s.substr(0, s.size() - n);
  }
  return s;
}

}  // namespace sciagraph::io::jsonr
