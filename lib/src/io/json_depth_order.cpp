// io/json_depth_order.cpp — the depth order and the light occlusion graphs as JSON (see io/json.h).
#include "sciagraph/io/json.h"

#include "io/attributes.h"
#include "io/json_write.h"

#include <nlohmann/json.hpp>

#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace sciagraph::io {

namespace {

using Json = nlohmann::ordered_json;

// \throws std::invalid_argument for the first piece, light map, edge, order entry, cycle face or
// occluder (of a face that was computed) that does not fit the scene or the pieces.
void check_inputs(const Scene& scene, const DepthOrder& d, const std::vector<OcclusionMap>& light_maps) {
  const int nf = static_cast<int>(scene.faces.size());
  const int np = static_cast<int>(d.pieces.size());
  for (int v = 0; v < np; ++v)
    if (d.pieces[v].face < 0 || d.pieces[v].face >= nf)
      throw std::invalid_argument("write_depth_order_json: piece " + std::to_string(v) + " names face " +
                                  std::to_string(d.pieces[v].face) + ", the scene has " + std::to_string(nf));
  jsonw::check_map_sizes("write_depth_order_json", "light map", scene, light_maps);
  auto check_face = [&](int i, const char* what) {
    if (i < 0 || i >= nf)
      throw std::invalid_argument(std::string("write_depth_order_json: ") + what + " names face " +
                                  std::to_string(i) + ", the scene has " + std::to_string(nf));
  };
  for (const auto& [a, b] : d.edges)
    if (a < 0 || a >= np || b < 0 || b >= np)
      throw std::invalid_argument("write_depth_order_json: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                  ") outside the " + std::to_string(np) + " pieces");
  for (const int v : d.order)
    if (v < 0 || v >= np)
      throw std::invalid_argument("write_depth_order_json: the order names piece " + std::to_string(v) + " of " +
                                  std::to_string(np));
  for (const auto& c : d.cycles)
    for (const int i : c) check_face(i, "a cycle");
  for (const OcclusionMap& m : light_maps)
    for (int i = 0; i < nf; ++i)
      if (m.faces[i].state != FaceState::Skipped)
        for (const int o : m.faces[i].occluders) check_face(o, "an occluder list");
}

// The "depth_order" object: nodes (one per piece), edges, order, cycles, splits, resolved.
Json depth_json(const Scene& scene, const DepthOrder& d) {
  std::vector<int> pieces_of(scene.faces.size(), 0);
  for (const auto& p : d.pieces) pieces_of[p.face]++;
  Json depth;
  depth["pieces"] = static_cast<int>(d.pieces.size());
  Json nodes = Json::array();
  for (std::size_t v = 0; v < d.pieces.size(); ++v) {
    const DepthPiece& p = d.pieces[v];
    const Face& f = scene.faces[p.face];
    const bool split = pieces_of[p.face] > 1 || p.chart.container() != f.polygon.container();
    // The city attributes, as in summary.json: results join back to the model's objects.
    const Mesh* obj = attrs::city_object(scene, f);
    const std::string* sem = attrs::semantic(scene, f);
    nodes.push_back({{"piece", static_cast<int>(v)},
                     {"face", p.face},
                     {"face_id", f.face_id},
                     {"part", f.part},
                     {"mesh_id", f.mesh_id},
                     {"object", obj ? Json(obj->name) : Json(nullptr)},
                     {"object_type", obj ? Json(obj->object_type) : Json(nullptr)},
                     {"semantic", sem ? Json(*sem) : Json(nullptr)},
                     {"split", split},
                     {"vertices", p.chart.size()}});
  }
  depth["nodes"] = std::move(nodes);
  Json edges = Json::array();
  for (const auto& [a, b] : d.edges) edges.push_back({a, b});
  depth["edges_note"] = "[j, i]: piece j hides part of piece i (j is nearer); draw i before j";
  depth["edges"] = std::move(edges);
  depth["order"] = d.order;
  Json cycles = Json::array(), cycle_ids = Json::array();
  for (const auto& c : d.cycles) {
    Json ids = Json::array();
    for (const int i : c) ids.push_back(scene.faces[i].face_id);
    cycles.push_back(c);
    cycle_ids.push_back(std::move(ids));
  }
  depth["cycles"] = std::move(cycles);
  depth["cycle_face_ids"] = std::move(cycle_ids);
  depth["splits"] = d.splits;
  depth["resolved"] = d.resolved;
  return depth;
}

// One light's occlusion graph: edges by face id (deduplicated, sorted) and by face index.
Json light_graph_json(const Scene& scene, const OcclusionMap& m) {
  Json L;
  L["light"] = m.light;
  if (m.light >= 0 && m.light < static_cast<int>(scene.lights.size())) {
    L["name"] = scene.lights[m.light].name;
    L["type"] = scene.lights[m.light].is_sun() ? "sun" : "point";
  }
  std::set<std::pair<int, int>> by_id;
  Json face_edges = Json::array();
  int receivers = 0;
  for (int i = 0; i < static_cast<int>(scene.faces.size()); ++i) {
    const FaceOcclusion& fs = m.faces[i];
    if (fs.state == FaceState::Skipped) continue;
    ++receivers;
    for (const int o : fs.occluders) {
      face_edges.push_back({o, i});
      by_id.insert({scene.faces[o].face_id, scene.faces[i].face_id});
    }
  }
  Json id_edges = Json::array();
  for (const auto& [a, b] : by_id) id_edges.push_back({a, b});
  L["faces_computed"] = receivers;
  L["edges_note"] = "[occluder face_id, receiver face_id]: the occluder shadows part of the receiver";
  L["edges"] = std::move(id_edges);
  L["face_edges"] = std::move(face_edges);
  return L;
}

}  // namespace

void write_depth_order_json(const std::string& path, const Scene& scene, const DepthOrder& d,
                            const std::vector<OcclusionMap>& light_maps) {
  check_inputs(scene, d, light_maps);
  Json j;
  j["scene"] = {{"faces", static_cast<int>(scene.faces.size())},
                {"meshes", scene.meshes.size()},
                {"lights", scene.lights.size()}};
  j["depth_order"] = depth_json(scene, d);
  Json lights = Json::array();
  for (const OcclusionMap& m : light_maps) lights.push_back(light_graph_json(scene, m));
  j["lights"] = std::move(lights);
  jsonw::write_json(path, j, 1);
}

}  // namespace sciagraph::io
