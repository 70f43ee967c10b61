// io/view_json.cpp — the depth order and the light occlusion graphs as JSON (see io/view.h).
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/io/json.h"

#include "sciagraph/core/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>
#include <utility>

namespace sciagraph::io {

void write_depth_order_json(const std::string& path, const Scene& scene, const DepthOrder& d,
                            const std::vector<OcclusionMap>& light_maps) {
  using nlohmann::ordered_json;
  const int nf = static_cast<int>(scene.faces.size());
  const int np = static_cast<int>(d.pieces.size());
  for (int v = 0; v < np; ++v)
    if (d.pieces[v].face < 0 || d.pieces[v].face >= nf)
      throw std::invalid_argument("write_depth_order_json: piece " + std::to_string(v) + " names face " +
                                  std::to_string(d.pieces[v].face) + ", the scene has " + std::to_string(nf));
  for (std::size_t l = 0; l < light_maps.size(); ++l)
    if (static_cast<int>(light_maps[l].faces.size()) != nf)
      throw std::invalid_argument("write_depth_order_json: light map " + std::to_string(l) + " has " +
                                  std::to_string(light_maps[l].faces.size()) + " faces, the scene " +
                                  std::to_string(nf));
  auto check_face = [&](int i, const char* what) {
    if (i < 0 || i >= nf)
      throw std::invalid_argument(std::string("write_depth_order_json: ") + what + " names face " +
                                  std::to_string(i) + ", the scene has " + std::to_string(nf));
  };

  std::vector<int> pieces_of(nf, 0);
  for (const auto& p : d.pieces) pieces_of[p.face]++;

  ordered_json j;
  j["scene"] = {{"faces", nf}, {"meshes", scene.meshes.size()}, {"lights", scene.lights.size()}};

  ordered_json depth;
  depth["pieces"] = np;
  ordered_json nodes = ordered_json::array();
  for (int v = 0; v < np; ++v) {
    const DepthPiece& p = d.pieces[v];
    const Face& f = scene.faces[p.face];
    const bool split = pieces_of[p.face] > 1 || p.chart.container() != f.polygon.container();
    nodes.push_back({{"piece", v},
                     {"face", p.face},
                     {"face_id", f.face_id},
                     {"part", f.part},
                     {"mesh_id", f.mesh_id},
                     {"split", split},
                     {"vertices", p.chart.size()}});
  }
  depth["nodes"] = std::move(nodes);
  ordered_json edges = ordered_json::array();
  for (const auto& [a, b] : d.edges) {
    if (a < 0 || a >= np || b < 0 || b >= np)
      throw std::invalid_argument("write_depth_order_json: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                  ") outside the " + std::to_string(np) + " pieces");
    edges.push_back({a, b});
  }
  depth["edges_note"] = "[j, i]: piece j hides part of piece i (j is nearer); draw i before j";
  depth["edges"] = std::move(edges);
  for (const int v : d.order)
    if (v < 0 || v >= np)
      throw std::invalid_argument("write_depth_order_json: the order names piece " + std::to_string(v) + " of " +
                                  std::to_string(np));
  depth["order"] = d.order;
  ordered_json cycles = ordered_json::array(), cycle_ids = ordered_json::array();
  for (const auto& c : d.cycles) {
    ordered_json ids = ordered_json::array();
    for (const int i : c) {
      check_face(i, "a cycle");
      ids.push_back(scene.faces[i].face_id);
    }
    cycles.push_back(c);
    cycle_ids.push_back(std::move(ids));
  }
  depth["cycles"] = std::move(cycles);
  depth["cycle_face_ids"] = std::move(cycle_ids);
  depth["splits"] = d.splits;
  depth["resolved"] = d.resolved;
  j["depth_order"] = std::move(depth);

  ordered_json lights = ordered_json::array();
  for (const OcclusionMap& m : light_maps) {
    ordered_json L;
    L["light"] = m.light;
    if (m.light >= 0 && m.light < static_cast<int>(scene.lights.size())) {
      L["name"] = scene.lights[m.light].name;
      L["type"] = scene.lights[m.light].is_sun() ? "sun" : "point";
    }
    std::set<std::pair<int, int>> by_id;
    ordered_json face_edges = ordered_json::array();
    int receivers = 0;
    for (int i = 0; i < nf; ++i) {
      const FaceOcclusion& fs = m.faces[i];
      if (fs.state == FaceState::Skipped) continue;
      ++receivers;
      for (const int o : fs.occluders) {
        check_face(o, "an occluder list");
        face_edges.push_back({o, i});
        by_id.insert({scene.faces[o].face_id, scene.faces[i].face_id});
      }
    }
    ordered_json id_edges = ordered_json::array();
    for (const auto& [a, b] : by_id) id_edges.push_back({a, b});
    L["faces_computed"] = receivers;
    L["edges_note"] = "[occluder face_id, receiver face_id]: the occluder shadows part of the receiver";
    L["edges"] = std::move(id_edges);
    L["face_edges"] = std::move(face_edges);
    lights.push_back(std::move(L));
  }
  j["lights"] = std::move(lights);

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write");
  out << j.dump(1) << "\n";
  out.flush();
  if (!out) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::io
