// io/json_read.cpp — see json_read.h.
#include "io/json_read.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace sciagraph::io::jsonr {

namespace fs = std::filesystem;

namespace {

bool identifier(const std::string& k) {
  if (k.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(k[0])) return false;
  return std::all_of(k.begin(), k.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

// Tracks the JSON path during parsing to report duplicate keys and to name the element a
// number-range error happened in.
class PathTracker {
 public:
  explicit PathTracker(const std::string& origin) : origin_(origin) {}
  bool operator()(int /*depth*/, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        stack_.push_back({ev == json::parse_event_t::array_start, -1, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack_.empty()) stack_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = stack_.back();
        std::string k = parsed.get<std::string>();
        if (!f.keys.insert(k).second)
          throw InputError(origin_, key_path(path(), k, quoted(stack_.size() - 1)), "duplicate key");
        f.key = std::move(k);
        break;
      }
      case json::parse_event_t::value:
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        break;
    }
    return true;
  }
  // Path of the value being parsed when the parser stopped.
  std::string pending_path() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    return top.array ? index_path(path(), static_cast<std::size_t>(top.index + 1))
                     : key_path(path(), top.key, quoted(stack_.size() - 1));
  }

 private:
  struct Frame {
    bool array;
    long index;
    std::string key;
    std::set<std::string> keys;
  };
  // Keys of the object at stack level `level` are CityObject ids when its parent key is
  // "CityObjects" at the top level.
  bool quoted(std::size_t level) const {
    return level == 1 && !stack_[0].array && stack_[0].key == "CityObjects";
  }
  std::string path() const {  // of the innermost open container
    std::string p;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i)
      p = stack_[i].array ? index_path(p, static_cast<std::size_t>(stack_[i].index))
                          : key_path(p, stack_[i].key, quoted(i));
    return p;
  }
  std::string origin_;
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
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string fmt(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "file not found");
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  return ss.str();
}

json parse(const std::string& text, const std::string& origin, const std::string& what) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(origin, "", "empty " + what);
  PathTracker tracker(origin);
  try {
    return json::parse(text, std::ref(tracker), /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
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
  } catch (const json::out_of_range& e) {
    // nlohmann-json rejects a number literal that overflows a double (e.g. 1e999).
    throw InputError(origin, tracker.pending_path(), "not a finite number (" + after(e.what(), "", "] ") + ")");
  } catch (const json::exception& e) {
    throw InputError(origin, "", std::string("invalid JSON: ") + e.what());
  }
}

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

}  // namespace sciagraph::io::jsonr
