// The depth-sort DAG and the painter's order (see depth_order.h).
#include "sciagraph/view/depth_order.h"

#include "sciagraph/core/polygons.h"

#include "sciagraph/view/window.h"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

namespace sciagraph {

namespace {

// Strongly connected components (Tarjan, iterative) of nodes [0, n) with adjacency `adj`.
std::vector<std::vector<int>> sccs(int n, const std::vector<std::vector<int>>& adj) {
  std::vector<int> index(n, -1), low(n, 0), stack;
  std::vector<char> on(n, 0);
  std::vector<std::vector<int>> out;
  int counter = 0;
  for (int s = 0; s < n; ++s) {
    if (index[s] >= 0) continue;
    std::vector<std::pair<int, std::size_t>> call{{s, 0}};
    index[s] = low[s] = counter++;
    stack.push_back(s);
    on[s] = 1;
    while (!call.empty()) {
      auto& [v, k] = call.back();
      if (k < adj[v].size()) {
        const int w = adj[v][k++];
        if (index[w] < 0) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on[w] = 1;
          call.push_back({w, 0});
        } else if (on[w]) {
          low[v] = std::min(low[v], index[w]);
        }
      } else {
        if (low[v] == index[v]) {
          std::vector<int> comp;
          int w;
          do {
            w = stack.back();
            stack.pop_back();
            on[w] = 0;
            comp.push_back(w);
          } while (w != v);
          out.push_back(std::move(comp));
        }
        const int done = v;
        call.pop_back();
        if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      }
    }
  }
  return out;
}

// Split chart polygon `poly` of face f by the line where plane `pl` cuts it: both sides, or
// the polygon itself when the line does not cross its interior.
std::vector<Polygon2> split(const Face& f, const Polygon2& poly, const Plane3& pl, bool& did) {
  const detail::ChartLine g = detail::chart_line(f, pl);
  did = false;
  bool pos = false, neg = false;
  for (const auto& p : poly.container()) {
    const CGAL::Sign s = CGAL::sign(g.at(p));
    pos |= s == CGAL::POSITIVE;
    neg |= s == CGAL::NEGATIVE;
  }
  if (!pos || !neg) return {poly};
  std::vector<Polygon2> out;
  if (poly.is_convex()) {
    const std::vector<Point2> in(poly.vertices_begin(), poly.vertices_end());
    const detail::ChartLine h{-g.A, -g.B, -g.C};
    for (const auto& side : {g, h}) {
      const std::vector<Point2> part = detail::clip_halfplane(in, side);
      if (part.size() >= 3) {
        Polygon2 q(part.begin(), part.end());
        if (CGAL::is_positive(q.area())) out.push_back(std::move(q));
      }
    }
  } else {
    // Non-convex: intersect with the two half-planes clipped to a box around the polygon.
    FT x0 = poly[0].x(), x1 = x0, y0 = poly[0].y(), y1 = y0;
    for (const auto& p : poly.container()) {
      x0 = CGAL::min(x0, p.x()); x1 = CGAL::max(x1, p.x());
      y0 = CGAL::min(y0, p.y()); y1 = CGAL::max(y1, p.y());
    }
    const std::vector<Point2> box{{x0 - 1, y0 - 1}, {x1 + 1, y0 - 1}, {x1 + 1, y1 + 1}, {x0 - 1, y1 + 1}};
    const detail::ChartLine h{-g.A, -g.B, -g.C};
    for (const auto& side : {g, h}) {
      const std::vector<Point2> half = detail::clip_halfplane(box, side);
      const Region r = intersection(Region{PolygonWithHoles2(poly)},
                                    Region{PolygonWithHoles2(Polygon2(half.begin(), half.end()))});
      for (const auto& pwh : r) out.push_back(pwh.outer_boundary());  // pieces of a simple polygon
    }
  }
  did = out.size() > 1;
  return out;
}

// The graph under construction: pieces (in DepthOrder), which are still nodes, and the edges.
using EdgeSet = std::set<std::pair<int, int>>;

// Nodes: faces with a visible part inside the window (or, with a node mask, the faces marked 1
// that face the eye); edges j -> i where face j hides part of i.
void initial_graph(const Scene& scene, const Camera& camera, const OcclusionMap& from_eye,
                   const std::vector<char>* nodes, DepthOrder& d, EdgeSet& edges) {
  const int nf = static_cast<int>(scene.faces.size());
  const std::vector<Plane3> frustum = camera.frustum();
  std::vector<int> node_of(nf, -1);
  for (int i = 0; i < nf; ++i) {
    const FaceOcclusion& vs = from_eye.faces[i];
    if (nodes) {
      if (!(*nodes)[i] || vs.state != FaceState::Facing) continue;
      node_of[i] = static_cast<int>(d.pieces.size());
      d.pieces.push_back({i, scene.faces[i].polygon});
      continue;
    }
    if (vs.state != FaceState::Facing || vs.exposed.empty()) continue;
    bool whole = false;
    const auto k = detail::window_in_chart(scene.faces[i], frustum, whole);
    if (!whole) {
      if (k.size() < 3) continue;
      if (area(intersection(vs.exposed, Region{PolygonWithHoles2(Polygon2(k.begin(), k.end()))})) == 0) continue;
    }
    node_of[i] = static_cast<int>(d.pieces.size());
    d.pieces.push_back({i, scene.faces[i].polygon});
  }
  for (int i = 0; i < nf; ++i) {
    if (node_of[i] < 0) continue;
    for (int j : from_eye.faces[i].occluders)
      if (node_of[j] >= 0) edges.insert({node_of[j], node_of[i]});
  }
}

// The components of the graph with a cycle (more than one node).
std::vector<std::vector<int>> cyclic_components(int n, const EdgeSet& edges) {
  std::vector<std::vector<int>> adj(n);
  for (const auto& [j, i] : edges) adj[j].push_back(i);
  std::vector<std::vector<int>> cyc;
  for (auto& c : sccs(n, adj))
    if (c.size() > 1) cyc.push_back(c);
  return cyc;
}

// The faces of each cyclic component, sorted and unique (DepthOrder::cycles).
void record_cycles(const DepthOrder& d, const std::vector<std::vector<int>>& cyc, std::vector<std::vector<int>>& out) {
  for (const auto& c : cyc) {
    std::vector<int> faces;
    for (int v : c) faces.push_back(d.pieces[v].face);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    out.push_back(faces);
  }
}

// The pieces that replace a component's nodes: each split by the planes of the component's
// other faces. New pieces are appended to d (alive), old ones marked dead; `new_of` maps an old
// node to its pieces, and `polys` / `poly_node` hold each new piece in 3D and its node.
void split_component(const Scene& scene, const std::vector<int>& comp, DepthOrder& d, std::vector<char>& alive,
                     std::map<int, std::vector<int>>& new_of, std::vector<std::vector<Point3>>& polys,
                     std::vector<int>& poly_node) {
  std::set<int> comp_faces;
  for (int v : comp) comp_faces.insert(d.pieces[v].face);
  for (int v : comp) {
    const int fi = d.pieces[v].face;
    const Face& f = scene.faces[fi];
    std::vector<Polygon2> parts{d.pieces[v].chart};
    for (int fj : comp_faces) {
      if (fj == fi) continue;
      std::vector<Polygon2> next;
      for (const auto& p : parts) {
        bool did = false;
        for (auto& q : split(f, p, scene.faces[fj].plane, did)) next.push_back(std::move(q));
        d.splits += did;
      }
      parts = std::move(next);
    }
    alive[v] = 0;
    for (auto& p : parts) {
      const int id = static_cast<int>(d.pieces.size());
      d.pieces.push_back({fi, p});
      alive.push_back(1);
      new_of[v].push_back(id);
      std::vector<Point3> loop;
      for (const auto& q : p.container()) loop.push_back(f.lift(q));
      polys.push_back(std::move(loop));
      poly_node.push_back(id);
    }
  }
}

// One component split and its edges rebuilt: outside the component, conservatively to/from
// every piece; inside, recomputed on the pieces with the same occlusion engine.
void resolve_component(const Scene& scene, const Camera& camera, const std::vector<int>& comp, DepthOrder& d,
                       std::vector<char>& alive, EdgeSet& edges) {
  std::map<int, std::vector<int>> new_of;  // old node -> new nodes
  std::vector<std::vector<Point3>> polys;
  std::vector<int> poly_node;
  split_component(scene, comp, d, alive, new_of, polys, poly_node);
  EdgeSet next_edges;
  const std::set<int> cs(comp.begin(), comp.end());
  for (const auto& [j, i] : edges) {
    const bool jc = cs.count(j), ic = cs.count(i);
    if (jc && ic) continue;
    if (!jc && !ic) next_edges.insert({j, i});
    else if (ic) for (int p : new_of[i]) next_edges.insert({j, p});
    else for (int p : new_of[j]) next_edges.insert({p, i});
  }
  Scene sub;
  for (std::size_t k = 0; k < polys.size(); ++k) {
    Material m = scene.meshes[scene.faces[d.pieces[poly_node[k]].face].mesh_id].material;
    add_exact_polygons(sub, {polys[k]}, "piece", m);
  }
  OcclusionOptions so;
  so.back_faces_occlude = false;
  so.parallel = false;
  const OcclusionMap pm = compute_occlusion(sub, camera.source(), so);
  for (std::size_t k = 0; k < sub.faces.size(); ++k) {
    const int pi = poly_node[sub.faces[k].mesh_id];
    for (int q : pm.faces[k].occluders) {
      const int pj = poly_node[sub.faces[q].mesh_id];
      if (d.pieces[pi].face != d.pieces[pj].face) next_edges.insert({pj, pi});
    }
  }
  edges = std::move(next_edges);
}

// Painter's order: a piece may be drawn once every piece it hides is drawn; among the ready
// ones the farthest (largest depth of its centroid) first. A leftover cycle is appended by
// depth (d.resolved = false) so that every piece is drawn once.
void painters_order(const Scene& scene, const Camera& camera, const std::vector<char>& alive, const EdgeSet& edges,
                    DepthOrder& d) {
  const int n = static_cast<int>(d.pieces.size());
  std::vector<int> waiting(n, 0);
  std::vector<std::vector<int>> after(n);
  for (const auto& [j, i] : edges) {
    waiting[j]++;
    after[i].push_back(j);
  }
  std::vector<double> depth(n, 0);
  for (int v = 0; v < n; ++v) {
    if (!alive[v]) continue;
    const Face& f = scene.faces[d.pieces[v].face];
    double s = 0;
    for (const auto& p : d.pieces[v].chart.container()) s += CGAL::to_double(camera.depth(f.lift(p)));
    depth[v] = s / static_cast<double>(d.pieces[v].chart.size());
  }
  auto cmp = [&](int a, int b) { return depth[a] < depth[b] || (depth[a] == depth[b] && a > b); };
  std::priority_queue<int, std::vector<int>, decltype(cmp)> ready(cmp);
  for (int v = 0; v < n; ++v)
    if (alive[v] && waiting[v] == 0) ready.push(v);
  std::vector<char> done(n, 0);
  while (!ready.empty()) {
    const int v = ready.top();
    ready.pop();
    d.order.push_back(v);
    done[v] = 1;
    for (int w : after[v])
      if (--waiting[w] == 0) ready.push(w);
  }
  if (static_cast<int>(d.order.size()) < static_cast<int>(std::count(alive.begin(), alive.end(), 1))) {
    d.resolved = false;
    std::vector<int> rest;
    for (int v = 0; v < n; ++v)
      if (alive[v] && !done[v]) rest.push_back(v);
    std::sort(rest.begin(), rest.end(), [&](int a, int b) { return depth[a] > depth[b]; });
    d.order.insert(d.order.end(), rest.begin(), rest.end());
  }
}

// Drop dead nodes: renumber so that pieces holds only the final nodes.
void drop_dead_nodes(const std::vector<char>& alive, DepthOrder& d) {
  const int n = static_cast<int>(d.pieces.size());
  std::vector<int> renum(n, -1);
  std::vector<DepthPiece> final_pieces;
  for (int v = 0; v < n; ++v)
    if (alive[v]) {
      renum[v] = static_cast<int>(final_pieces.size());
      final_pieces.push_back(d.pieces[v]);
    }
  for (auto& e : d.edges) e = {renum[e.first], renum[e.second]};
  for (auto& v : d.order) v = renum[v];
  d.pieces = std::move(final_pieces);
}

}  // namespace

namespace {

DepthOrder build_depth_order(const Scene& scene, const Camera& camera, const OcclusionMap& from_eye,
                             const std::vector<char>* nodes) {
  DepthOrder d;
  EdgeSet edges;
  initial_graph(scene, camera, from_eye, nodes, d, edges);
  std::vector<char> alive(d.pieces.size(), 1);
  // Up to three rounds of splitting the cyclic components; a cycle left after them is reported.
  for (int round = 0; round < 4; ++round) {
    const auto cyc = cyclic_components(static_cast<int>(d.pieces.size()), edges);
    if (cyc.empty()) break;
    if (round == 0) record_cycles(d, cyc, d.cycles);
    if (round == 3) {
      d.resolved = false;
      break;
    }
    for (const auto& comp : cyc) resolve_component(scene, camera, comp, d, alive, edges);
  }
  for (const auto& e : edges) d.edges.push_back(e);
  painters_order(scene, camera, alive, edges, d);
  drop_dead_nodes(alive, d);
  return d;
}

}  // namespace

DepthOrder depth_order(const Scene& scene, const Camera& camera, const OcclusionMap& from_eye) {
  return build_depth_order(scene, camera, from_eye, nullptr);
}

DepthOrder depth_order(const Scene& scene, const Camera& camera, const OcclusionMap& from_eye,
                       const std::vector<char>& nodes) {
  return build_depth_order(scene, camera, from_eye, &nodes);
}

}  // namespace sciagraph
