// core/select.cpp — faces chosen by city attributes or a region (see core/select.h).
#include "sciagraph/core/select.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace sciagraph {

namespace {

const char* kinds_help = "expected id:ID, type:TYPE, semantic:NAME or box:XMIN,YMIN,XMAX,YMAX";

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, ',')) out.push_back(item);
  if (!s.empty() && s.back() == ',') out.emplace_back();
  return out;
}

bool parse_number(const std::string& s, double& x) {
  try {
    std::size_t used = 0;
    x = std::stod(s, &used);
    return used == s.size() && std::isfinite(x);
  } catch (const std::exception&) {
    return false;
  }
}

// "a, b, c" of at most 12 names, then "…".
std::string name_list(const std::set<std::string>& names) {
  std::string s;
  int n = 0;
  for (const auto& x : names) {
    if (n++ == 12) return s + ", …";
    s += (s.empty() ? "" : ", ") + x;
  }
  return s;
}

// Does face f's extent in x and y meet the closed box (exact)?
bool meets_box(const Face& f, const std::array<double, 4>& b) {
  if (f.bbox[3] < b[0] || f.bbox[0] > b[2] || f.bbox[4] < b[1] || f.bbox[1] > b[3]) return false;  // outward-rounded
  FT x0 = f.vertices[0].x(), x1 = x0, y0 = f.vertices[0].y(), y1 = y0;
  for (const Point3& p : f.vertices) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  return !(x1 < FT(b[0]) || x0 > FT(b[2]) || y1 < FT(b[1]) || y0 > FT(b[3]));
}

bool matches(const Scene& scene, const Face& f, const FaceSelector& s) {
  const Mesh& m = scene.meshes[f.mesh_id];
  switch (s.kind) {
    case FaceSelector::Kind::Id:
      return m.name == s.value || std::find(m.parents.begin(), m.parents.end(), s.value) != m.parents.end();
    case FaceSelector::Kind::Type: return m.object_type == s.value;
    case FaceSelector::Kind::Semantic:
      return f.semantic >= 0 && f.semantic < static_cast<int>(scene.semantics.size()) &&
             scene.semantics[f.semantic] == s.value;
    case FaceSelector::Kind::Box: return meets_box(f, s.box);
  }
  return false;
}

// Why selector s matches nothing: what the scene has instead.
std::string nothing_matches(const Scene& scene, const FaceSelector& s) {
  std::set<std::string> have;
  switch (s.kind) {
    case FaceSelector::Kind::Id:
      return "no mesh or CityObject \"" + s.value + "\" in the scene (nor a parent of one)";
    case FaceSelector::Kind::Type:
      for (const Mesh& m : scene.meshes)
        if (!m.object_type.empty()) have.insert(m.object_type);
      return "no face of object type \"" + s.value + "\" (" +
             (have.empty() ? std::string("the scene has no city objects") : "types in the scene: " + name_list(have)) +
             ")";
    case FaceSelector::Kind::Semantic:
      have.insert(scene.semantics.begin(), scene.semantics.end());
      return "no face with semantic \"" + s.value + "\" (" +
             (have.empty() ? std::string("the scene has no semantic surfaces")
                           : "semantics in the scene: " + name_list(have)) +
             ")";
    case FaceSelector::Kind::Box: {
      double b[6] = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      for (const Face& f : scene.faces)
        for (int k = 0; k < 3; ++k) b[k] = std::min(b[k], f.bbox[k]), b[k + 3] = std::max(b[k + 3], f.bbox[k + 3]);
      std::ostringstream o;
      o << "no face meets the box (the scene's extent in scene coordinates: x " << b[0] << " .. " << b[3] << ", y "
        << b[1] << " .. " << b[4] << ")";
      return o.str();
    }
  }
  return "";
}

}  // namespace

std::vector<FaceSelector> parse_face_selectors(const std::string& text, const std::string& option) {
  std::vector<FaceSelector> out;
  const std::vector<std::string> items = split_commas(text);
  const std::string at = option + " " + text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string& item = items[i];
    const std::size_t colon = item.find(':');
    if (item.empty()) throw InputError("", at, "empty selector (" + std::string(kinds_help) + ")");
    if (colon == std::string::npos)
      throw InputError("", at, "'" + item + "' is not a selector (" + kinds_help + ")");
    FaceSelector s;
    const std::string kind = item.substr(0, colon);
    s.value = item.substr(colon + 1);
    s.text = item;
    if (kind == "id") s.kind = FaceSelector::Kind::Id;
    else if (kind == "type") s.kind = FaceSelector::Kind::Type;
    else if (kind == "semantic") s.kind = FaceSelector::Kind::Semantic;
    else if (kind == "box") s.kind = FaceSelector::Kind::Box;
    else throw InputError("", at, "unknown selector kind '" + kind + "' in '" + item + "' (" + kinds_help + ")");
    if (s.kind == FaceSelector::Kind::Box) {
      std::vector<std::string> nums{s.value};
      while (nums.size() < 4 && i + 1 < items.size()) nums.push_back(items[++i]);
      s.text = "box:" + nums[0];
      for (std::size_t k = 1; k < nums.size(); ++k) s.text += "," + nums[k];
      if (nums.size() != 4) throw InputError("", at, "'" + s.text + "': a box needs four numbers XMIN,YMIN,XMAX,YMAX");
      for (int k = 0; k < 4; ++k)
        if (!parse_number(nums[k], s.box[k]))
          throw InputError("", at, "'" + s.text + "': '" + nums[k] + "' is not a finite number");
      if (s.box[0] > s.box[2] || s.box[1] > s.box[3])
        throw InputError("", at, "'" + s.text + "': XMIN > XMAX or YMIN > YMAX");
    } else if (s.value.empty()) {
      throw InputError("", at, "'" + item + "': empty name");
    }
    out.push_back(std::move(s));
  }
  if (out.empty()) throw InputError("", at, std::string("no selector (") + kinds_help + ")");
  return out;
}

std::vector<char> select_faces(const Scene& scene, const std::vector<FaceSelector>& selectors,
                               const std::string& option) {
  const std::size_t nf = scene.faces.size();
  // Per kind, the faces some selector of that kind chooses; every selector must choose one.
  constexpr int kKinds = 4;
  std::vector<std::vector<char>> by_kind(kKinds);
  for (const FaceSelector& s : selectors) {
    auto& mask = by_kind[static_cast<int>(s.kind)];
    if (mask.empty()) mask.assign(nf, 0);
    bool any = false;
    for (std::size_t i = 0; i < nf; ++i)
      if (matches(scene, scene.faces[i], s)) mask[i] = 1, any = true;
    if (!any) throw InputError("", option + " " + s.text, nothing_matches(scene, s));
  }
  std::vector<char> out(nf, 1);
  bool any = false;
  for (std::size_t i = 0; i < nf; ++i) {
    for (const auto& mask : by_kind)
      if (!mask.empty() && !mask[i]) out[i] = 0;
    any = any || out[i];
  }
  if (!any) {
    std::string all;
    for (const FaceSelector& s : selectors) all += (all.empty() ? "" : ",") + s.text;
    throw InputError("", option + " " + all,
                     "each selector matches some face, but no face matches them all (selectors of different "
                     "kinds must all hold)");
  }
  return out;
}

}  // namespace sciagraph
