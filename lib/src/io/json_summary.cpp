// io/json_summary.cpp — summary.json of a light pass (see io/json.h).
//
// Per-face areas are written as doubles and as exact strings (ExactArea::exact_string). A light's
// total is a sum of terms planar_i · sqrt(scale_sq_i): it is written exactly (one rational) when
// every face's scale_sq is a perfect square, and as null with a "total_exact_note" otherwise.
#include "sciagraph/io/json.h"

#include "io/attributes.h"
#include "io/exact_frame.h"
#include "io/json_write.h"

#include <gmpxx.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sciagraph::io {

namespace {

using Json = nlohmann::ordered_json;

// Exact areas as GMP rationals. A face's 3D area is planar · sqrt(scale_sq); the square root is
// taken once per distinct scale (a city has few: one per wall orientation and roof pitch) and the
// values never pass through a lazy number (its interval, an MPFR conversion per value, cost more
// than the strings: perf, one-mesh city of 10,000 boxes).
class Rationals {
 public:
  /// a's 3D area into `out` when it is rational.
  bool area(const ExactArea& a, mpq_class& out) {
    const mpq_class& s = CGAL::exact(a.scale_sq);
    if (!have_ || s != scale_) {
      have_ = true;
      scale_ = s;
      ok_ = root_of(s, root_);
    }
    if (!ok_) return false;
    out = CGAL::exact(a.planar) * root_;
    return true;
  }
  /// ExactArea::exact_string's text: "p/q" when rational, else "p/q*sqrt(r/s)".
  std::string text(const ExactArea& a) {
    const mpq_class& p = CGAL::exact(a.planar);
    if (p == 0) return "0";
    mpq_class r;
    if (area(a, r)) return str(r);
    return str(p) + "*sqrt(" + str(CGAL::exact(a.scale_sq)) + ")";
  }
  static std::string str(const mpq_class& q) {
    if (q.get_den() == 1) return q.get_num().get_str();
    return q.get_num().get_str() + "/" + q.get_den().get_str();
  }

 private:
  // sqrt(q) when rational: ExactArea::rational of a unit planar area (kernel.cpp's test).
  static bool root_of(const mpq_class& q, mpq_class& root) {
    FT r;
    if (!ExactArea{FT(1), FT(q)}.rational(r)) return false;
    root = CGAL::exact(r);
    return true;
  }
  bool have_ = false, ok_ = false;
  mpq_class scale_, root_;
};

// A sum of ExactArea values: the double sum and, while every term is rational, the exact sum
// (summed pairwise: terms with unrelated denominators keep the partial sums balanced).
struct Total {
  double value = 0;
  std::vector<mpq_class> terms;
  bool rational = true;
  void add(const ExactArea& a, Rationals& q) {
    value += a.value();
    if (!rational) return;
    mpq_class r;
    if (!q.area(a, r)) {
      rational = false;
      terms.clear();
      return;
    }
    if (r != 0) terms.push_back(std::move(r));
  }
  Json exact_json() {
    if (!rational) return Json(nullptr);
    for (std::size_t width = 1; width < terms.size(); width *= 2)
      for (std::size_t i = 0; i + width < terms.size(); i += 2 * width) terms[i] += terms[i + width];
    return Json(Rationals::str(terms.empty() ? mpq_class(0) : terms[0]));
  }
};

Json vec3(const FT& x, const FT& y, const FT& z) { return Json::array({to_double(x), to_double(y), to_double(z)}); }
Json vec3_exact(const FT& x, const FT& y, const FT& z) {
  return Json::array({rational_string(x), rational_string(y), rational_string(z)});
}

Json stats_json(const OcclusionStats& s) {
  Json j;
  j["receivers"] = s.receivers;
  j["attached"] = s.attached;
  j["candidate_pairs"] = s.candidate_pairs;
  j["exact_pairs"] = s.exact_pairs;
  j["no_candidates"] = s.no_candidates;
  j["booleans"] = s.booleans;
  j["hull_casts"] = s.hull_casts;
  j["seconds_broad"] = s.seconds_broad;
  j["seconds_exact"] = s.seconds_exact;
  j["seconds_total"] = s.seconds_total;
  return j;
}

// The scene's counts.
Json scene_json(const Scene& scene) {
  return {{"faces", scene.faces.size()},
          {"meshes", scene.meshes.size()},
          {"input_faces", scene.input_faces},
          {"dropped_faces", scene.dropped_faces},
          {"triangulated_faces", scene.triangulated_faces},
          {"semantics", scene.semantics}};
}

// Where the scene came from and its frame, into `root`: real = written + origin, exactly (the
// origin's doubles and their exact decimal expansions; lengths and areas are written in real
// units whatever Scene::unit is), and the CRS as read.
void frame_json(const Scene& scene, Json& root) {
  root["sources"] = attrs::sources(scene);
  root["origin"] = Json::array({scene.origin[0], scene.origin[1], scene.origin[2]});
  root["origin_exact"] = Json::array({frame::exact_decimal(scene.origin[0]), frame::exact_decimal(scene.origin[1]),
                                      frame::exact_decimal(scene.origin[2])});
  root["crs"] = scene.crs.empty() ? Json(nullptr) : Json(scene.crs);
}

// The light of `map` (name, type, direction or position, double and exact) into `l`; nulls when
// the map names no light of the scene.
void light_identity(const Scene& scene, const OcclusionMap& map, Json& l) {
  const FT unit(scene.unit);
  l["light"] = map.light;
  if (map.light < 0 || map.light >= static_cast<int>(scene.lights.size())) {
    l["name"] = nullptr;
    l["type"] = nullptr;
    return;
  }
  const Light& L = scene.lights[map.light];
  l["name"] = L.name;
  l["type"] = L.is_sun() ? "sun" : "point";
  if (L.is_sun()) {
    l["direction"] = vec3(L.direction.x(), L.direction.y(), L.direction.z());
    l["direction_exact"] = vec3_exact(L.direction.x(), L.direction.y(), L.direction.z());
  } else {
    const FT x = L.position.x() * unit, y = L.position.y() * unit, z = L.position.z() * unit;  // real lengths
    l["position"] = vec3(x, y, z);
    l["position_exact"] = vec3_exact(x, y, z);
  }
}

// Per face of a map, its area, lit and shadow areas with their exact values known: value()'s
// double then comes from the tightest intervals, the same however the map was made (one process
// or workers). The light pass makes them exact leaves (kernel.h area_leaf), so this costs nothing
// there; a map whose areas are lazy DAGs has them evaluated here.
struct ExactAreas {
  const std::vector<ExactArea>* area = nullptr;  ///< the faces' own, one vector for every map
  std::vector<ExactArea> lit, shadow;
};
// a in real units (× Scene::unit², exactly: a new leaf), its exact values evaluated.
ExactArea tight(const ExactArea& a, const mpq_class& unit_sq) {
  CGAL::exact(a.scale_sq);
  if (unit_sq == 1) {
    CGAL::exact(a.planar);
    return a;
  }
  return ExactArea{FT(CGAL::exact(a.planar) * unit_sq), a.scale_sq};
}
ExactAreas exact_areas(const std::vector<ExactArea>& face_areas, const OcclusionMap& map, const mpq_class& unit_sq) {
  ExactAreas a;
  a.area = &face_areas;
  a.lit.reserve(map.faces.size());
  a.shadow.reserve(map.faces.size());
  for (const FaceOcclusion& fs : map.faces) {
    a.lit.push_back(tight(fs.exposed_area, unit_sq));
    a.shadow.push_back(tight(fs.hidden_area, unit_sq));
  }
  return a;
}

// A light's area, lit and shadow totals over all faces, exact while every term is rational.
Json light_totals(const OcclusionMap& map, const ExactAreas& ea, Rationals& q) {
  Total area, lit, shadow;
  for (std::size_t i = 0; i < map.faces.size(); ++i) {
    area.add((*ea.area)[i], q);
    lit.add(ea.lit[i], q);
    shadow.add(ea.shadow[i], q);
  }
  Json t;
  t["area"] = area.value;
  t["area_exact"] = area.exact_json();
  t["lit_area"] = lit.value;
  t["lit_area_exact"] = lit.exact_json();
  t["shadow_area"] = shadow.value;
  t["shadow_area_exact"] = shadow.exact_json();
  if (!area.rational || !lit.rational || !shadow.rational)
    t["total_exact_note"] =
        "some faces are not axis-aligned and have an irrational area (planar * sqrt(scale)); a "
        "total of such terms is not one rational, so the exact totals are null (per-face exact "
        "areas are in \"faces\")";
  return t;
}

// Face i of the scene: ids, mesh, and per light its state, areas and occluders (face ids).
Json face_json(const Scene& scene, std::size_t i, const std::vector<OcclusionMap>& maps,
               const std::vector<ExactAreas>& ea, Rationals& q) {
  const Face& f = scene.faces[i];
  Json jf;
  jf["face_id"] = f.face_id;
  jf["part"] = f.part;
  jf["mesh_id"] = f.mesh_id;
  jf["mesh"] = f.mesh_id >= 0 && f.mesh_id < static_cast<int>(scene.meshes.size()) ? Json(scene.meshes[f.mesh_id].name)
                                                                                   : Json(nullptr);
  const Mesh* obj = attrs::city_object(scene, f);
  const std::string* sem = attrs::semantic(scene, f);
  jf["object"] = obj ? Json(obj->name) : Json(nullptr);
  jf["object_type"] = obj ? Json(obj->object_type) : Json(nullptr);
  jf["parents"] = obj ? Json(obj->parents) : Json::array();
  jf["semantic"] = sem ? Json(*sem) : Json(nullptr);
  Json per = Json::array();
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const OcclusionMap& map = maps[m];
    const FaceOcclusion& fs = map.faces[i];
    Json p;
    p["light"] = map.light;
    p["state"] = to_string(fs.state);
    p["area"] = (*ea[m].area)[i].value();
    p["area_exact"] = q.text((*ea[m].area)[i]);
    p["lit_area"] = ea[m].lit[i].value();  // from the exact leaf: the nearest double, or next to it
    p["lit_area_exact"] = q.text(ea[m].lit[i]);
    p["shadow_area"] = ea[m].shadow[i].value();
    p["shadow_area_exact"] = q.text(ea[m].shadow[i]);
    Json occ = Json::array();
    for (int j : fs.occluders)
      occ.push_back(j >= 0 && j < static_cast<int>(scene.faces.size()) ? Json(scene.faces[j].face_id) : Json(nullptr));
    p["occluders"] = std::move(occ);
    per.push_back(std::move(p));
  }
  jf["per_light"] = std::move(per);
  return jf;
}

}  // namespace

void write_summary_json(const std::string& path, const Scene& scene, const std::vector<OcclusionMap>& maps) {
  jsonw::check_map_sizes("write_summary_json", "shadow map", scene, maps);
  Json root;
  frame_json(scene, root);
  root["scene"] = scene_json(scene);
  // Areas in real units: the scene's are × unit² (Scene::unit, exactly).
  const mpq_class unit_sq = mpq_class(scene.unit) * mpq_class(scene.unit);
  // The faces' own areas (exact leaves): the pass's (FaceOcclusion::area, Face::area as the pass
  // computed it), or Face::area without a map — not a second shoelace per face.
  std::vector<ExactArea> face_areas;
  face_areas.reserve(scene.faces.size());
  for (std::size_t i = 0; i < scene.faces.size(); ++i)
    face_areas.push_back(tight(maps.empty() ? scene.faces[i].area() : maps[0].faces[i].area, unit_sq));
  std::vector<ExactAreas> ea;
  for (const OcclusionMap& map : maps) ea.push_back(exact_areas(face_areas, map, unit_sq));
  Rationals q;
  Json lights = Json::array();
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const OcclusionMap& map = maps[m];
    Json l;
    light_identity(scene, map, l);
    l["totals"] = light_totals(map, ea[m], q);
    l["stats"] = stats_json(map.stats);
    lights.push_back(std::move(l));
  }
  root["lights"] = std::move(lights);
  root["faces"] = nullptr;  // streamed below, face by face, in this place
  Json diags = Json::array();
  for (const Diagnostic& d : scene.diagnostics) diags.push_back({{"where", d.where}, {"what", d.what}});
  root["diagnostics"] = std::move(diags);
  jsonw::write_json_streamed(path, root, "faces", scene.faces.size(),
                             [&](std::size_t i) { return face_json(scene, i, maps, ea, q); }, 2);
}

}  // namespace sciagraph::io
