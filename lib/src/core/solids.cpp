// core/solids.cpp — a mesh's faces as solids (scene.h, Solid; solids.h).
//
// Closedness, caps and convexity used to be decided per mesh, from the mesh's index lists. A city
// written as one OBJ mesh (as converted LoD2 models are) was then one open, non-convex "solid":
// every back face became an occluder, no building was cast as one hull, and the cap test
// compared every boundary loop with every vertex of the mesh (O(loops × vertices): 32 % of a
// one-mesh 4,000-box run, in Oriented_side_3). Per connected component, a one-mesh city is the
// same set of solids as a city of one mesh per building, and the light pass gives the same map
// (tests/light, shadows_solids).
//
// Method, O(E log E) in the ring edges E:
//  1. Weld: vertices with equal exact coordinates get one id (the smallest index among them).
//  2. Every ring edge (outer rings and holes' rings, consecutive repeats removed) as an
//     undirected key with its direction; sorted by key.
//  3. Union-find over faces: an edge used exactly twice, once in each direction, joins its faces.
//  4. Per component (ids in the order of first faces), per edge key: used once each way within
//     the component → interior; once → a boundary edge of the component; otherwise non-manifold
//     (neither closed nor capped).
//  5. No boundary edge: closed. Else the boundary edges are chained into loops, each capped when
//     planar with non-zero area and the component (its own vertices only) on or behind its plane.
//  6. Convex: every face plane has the component's vertices on or behind it, some strictly.
//  7. Encloses (a closed or capped solid that is not convex): the exact volume of its faces and
//     caps is positive and no two of them meet except along shared edges and at shared vertices
//     (core/shells.h). Else it is taken as open, and reported (Scene::diagnostics).
//
// The one place that decides closedness, for every mesh source (mesh files, inline meshes,
// CityJSON, GeoJSON, generators); the scene file checks a "closed" claim against it (Mesh::closed:
// every solid closed). Until the house, read_mesh also ran OpenMesh's test — read by nothing but
// that claim check. This one stays because it sees the faces the pass sees (zero-area faces
// dropped, repeats removed by exact coordinates, non-planar faces triangulated), it also finds
// capped solids, and it covers the CityJSON and GeoJSON meshes. Measured then, per mesh, on the
// 648 meshes of the bundled data: the two agreed on 644; three 3DBAG buildings were "closed" for
// OpenMesh and open here: the exact triangulation of a non-planar roof puts a diagonal on an edge
// two other faces share. Conservative: the pass then also tests their back faces, no result changes.
#include "core/solids.h"

#include "core/shells.h"
#include "sciagraph/core/convex_cells.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace sciagraph::detail {

namespace {

// canon[v]: the smallest index of a vertex with v's exact coordinates.
std::vector<int> weld_by_point(const std::vector<Point3>& p) {
  std::vector<int> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const CGAL::Comparison_result c = CGAL::compare_xyz(p[a], p[b]);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && a < b);
  });
  std::vector<int> canon(p.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    canon[order[i]] = i > 0 && p[order[i]] == p[order[i - 1]] ? canon[order[i - 1]] : order[i];
  return canon;
}

// A ring as welded ids, consecutive repeats (also last = first) removed.
std::vector<int> welded_ring(const std::vector<int>& ring, const std::vector<int>& canon) {
  std::vector<int> r;
  r.reserve(ring.size());
  for (int v : ring)
    if (r.empty() || r.back() != canon[v]) r.push_back(canon[v]);
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  return r;
}

// Union-find whose roots are the smallest element of their set.
struct Forest {
  std::vector<int> parent;
  explicit Forest(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct RingEdge {
  int lo, hi;    // welded ids, lo < hi
  int face;      // index in the mesh's kept faces
  bool forward;  // the face runs lo -> hi
};

// The mesh's faces as welded rings (rings[f][0] the outer ring, then holes) and their edges
// sorted by key.
struct MeshRings {
  std::vector<std::vector<std::vector<int>>> rings;
  std::vector<RingEdge> edges;
};

MeshRings mesh_rings(const std::vector<Face>& faces, const std::vector<int>& canon) {
  MeshRings m;
  m.rings.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    m.rings[f].push_back(welded_ring(faces[f].vidx, canon));
    for (const auto& h : faces[f].hole_vidx) m.rings[f].push_back(welded_ring(h, canon));
    for (const auto& r : m.rings[f])
      for (std::size_t k = 0; r.size() > 1 && k < r.size(); ++k) {
        const int a = r[k], b = r[(k + 1) % r.size()];
        m.edges.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), a < b});
      }
  }
  std::sort(m.edges.begin(), m.edges.end(), [](const RingEdge& x, const RingEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
  });
  return m;
}

// Calls fn(first, last) for each run of edges with one key.
template <class Fn>
void for_each_key(const std::vector<RingEdge>& e, Fn&& fn) {
  for (std::size_t i = 0, j = 0; i < e.size(); i = j) {
    for (j = i + 1; j < e.size() && e[j].lo == e[i].lo && e[j].hi == e[i].hi;) ++j;
    fn(i, j);
  }
}

// Per component: its boundary edges (welded ids, from -> to) and whether some edge is
// non-manifold within it.
struct Boundaries {
  std::vector<std::vector<std::pair<int, int>>> edges;
  std::vector<char> non_manifold;
};

Boundaries component_boundaries(const std::vector<RingEdge>& e, const std::vector<int>& comp, int ncomp) {
  Boundaries b;
  b.edges.resize(ncomp);
  b.non_manifold.assign(ncomp, 0);
  std::vector<std::pair<int, bool>> uses;  // (component, forward)
  for_each_key(e, [&](std::size_t i, std::size_t j) {
    uses.clear();
    for (std::size_t k = i; k < j; ++k) uses.emplace_back(comp[e[k].face], e[k].forward);
    std::sort(uses.begin(), uses.end());
    for (std::size_t s = 0, t = 0; s < uses.size(); s = t) {
      int fwd = 0, bwd = 0;
      for (t = s; t < uses.size() && uses[t].first == uses[s].first; ++t) (uses[t].second ? fwd : bwd)++;
      const int c = uses[s].first;
      if (fwd == 1 && bwd == 1) continue;
      if (fwd + bwd == 1) b.edges[c].push_back(fwd ? std::make_pair(e[i].lo, e[i].hi) : std::make_pair(e[i].hi, e[i].lo));
      else b.non_manifold[c] = 1;
    }
  });
  return b;
}

// The caps of a solid from its boundary edges (indices into s.vertices): true when every loop
// closes, is planar with non-zero area and has the solid on or behind its plane.
bool find_caps(Solid& s, const std::vector<std::pair<int, int>>& boundary, std::vector<std::vector<int>>& cap_loops) {
  std::map<int, int> next;
  for (const auto& [a, b] : boundary)
    if (!next.emplace(a, b).second) return false;  // two boundary edges leave a: not a loop
  while (!next.empty()) {
    std::vector<int> loop;
    const int start = next.begin()->first;
    int v = start;
    do {
      auto it = next.find(v);
      if (it == next.end()) return false;  // open chain: not cappable
      loop.push_back(v);
      v = it->second;
      next.erase(it);
    } while (v != start && loop.size() <= s.vertices.size());
    if (v != start) return false;
    std::vector<Point3> cap;  // the cap runs against the boundary direction
    for (auto it = loop.rbegin(); it != loop.rend(); ++it) cap.push_back(s.vertices[*it]);
    const Vector3 n = newell_normal(cap);
    if (n == CGAL::NULL_VECTOR) return false;
    const Plane3 pl(cap[0], n);
    for (const auto& p : cap)
      if (!pl.has_on(p)) return false;
    for (const auto& p : s.vertices)
      if (pl.oriented_side(p) == CGAL::ON_POSITIVE_SIDE) return false;
    s.caps.push_back(n);
    s.cap_planes.push_back(pl);
    cap_loops.emplace_back(loop.rbegin(), loop.rend());
  }
  return true;
}

// Convexity (exact) of a closed or capped solid: every vertex on or behind every face's plane, and
// some vertex strictly behind each (a flat, zero-volume solid is no convex solid: its hull is not
// its shadow). Not decided (false) beyond 4e6 vertex-plane tests.
bool is_convex_solid(const Solid& s, const std::vector<Face>& faces, const std::vector<int>& local_faces) {
  if (!(s.closed || s.capped) || local_faces.size() * s.vertices.size() > 4000000) return false;
  for (int f : local_faces) {
    bool behind = false;
    for (const auto& p : s.vertices) {
      const CGAL::Oriented_side side = faces[f].plane.oriented_side(p);
      if (side == CGAL::ON_POSITIVE_SIDE) return false;
      if (side == CGAL::ON_NEGATIVE_SIDE) behind = true;
    }
    if (!behind) return false;
  }
  return true;
}

// Triangles of loop `pts` (a face's corners or a cap, in a chart) using every point, none
// degenerate: `given` when it is such, else the loop's constrained triangulation. False when the
// loop cannot be triangulated so (not simple).
bool shell_triangles(const std::vector<Point2>& pts, std::vector<std::array<int, 3>> given,
                     std::vector<std::array<int, 3>>& out) {
  std::vector<char> used(pts.size(), 0);
  bool ok = !given.empty();
  for (const auto& t : given) {
    ok = ok && !CGAL::collinear(pts[t[0]], pts[t[1]], pts[t[2]]);
    for (int k : t) used[k] = 1;
  }
  ok = ok && std::find(used.begin(), used.end(), 0) == used.end();
  if (ok) {
    out = std::move(given);
    return true;
  }
  return triangulate_simple(pts, out);
}

// Why solid s (closed or capped, not convex) bounds no volume (Solid::encloses), or "" when it
// does, or "-" for a flat capped solid (not reported): the sign of the enclosed volume, exact,
// then its faces (local_faces, in `faces`; a corner's local id is local[canon[vidx]]) and caps
// (cap_loops, local ids, outward) as triangles, tested for crossings (core/shells.h).
std::string shell_defect(const Solid& s, const std::vector<Face>& faces, const std::vector<int>& local_faces,
                         const std::vector<std::vector<int>>& cap_loops, const std::vector<int>& canon,
                         const std::vector<int>& local) {
  auto face_name = [&](int k) {
    if (k >= static_cast<int>(local_faces.size()))
      return "the cap of boundary loop " + std::to_string(k - static_cast<int>(local_faces.size()));
    const Face& f = faces[local_faces[k]];
    return "face " + std::to_string(f.face_id) + (f.part ? " part " + std::to_string(f.part) : std::string());
  };
  // Six times the enclosed volume: the faces' (scene.cpp), then Σ p·N over the caps.
  std::vector<FT> terms{enclosed_volume6(faces, local_faces)};
  for (std::size_t c = 0; c < cap_loops.size(); ++c)
    terms.push_back(s.caps[c] * (s.vertices[cap_loops[c][0]] - CGAL::ORIGIN));
  const CGAL::Sign volume = CGAL::sign(pairwise_sum(std::move(terms)));
  // A flat capped solid (a planar sheet, capped by its own back side) encloses nothing, and says
  // nothing: its faces face the light only when its caps do, so no back face was ever skipped.
  if (volume == CGAL::ZERO && s.capped) return "-";
  if (volume != CGAL::POSITIVE) return "encloses no positive volume (its faces point inward)";
  std::vector<ShellTriangle> tris;
  std::vector<std::array<int, 3>> t;
  std::vector<Point2> chart;
  std::vector<int> ids;
  for (std::size_t k = 0; k < local_faces.size(); ++k) {
    const Face& f = faces[local_faces[k]];
    ids.clear();
    chart.clear();
    int n = 0;
    auto corners = [&](const std::vector<int>& vidx) {
      for (int v : vidx) ids.push_back(local[canon[v]]), chart.push_back(f.chart_corner(n++));
    };
    corners(f.vidx);
    for (const auto& h : f.hole_vidx) corners(h);
    t.clear();
    if (f.has_holes()) {
      t = f.triangles;  // the constrained triangulation of its rings (scene.cpp), or none
    } else {
      std::vector<std::array<int, 3>> given = f.triangles;
      if (given.empty() && f.convex)
        for (int i = 1; i + 1 < static_cast<int>(f.vertices.size()); ++i) given.push_back({0, i, i + 1});
      shell_triangles(chart, std::move(given), t);
    }
    if (t.empty()) return face_name(static_cast<int>(k)) + " could not be triangulated to test the surface";
    for (const auto& tri : t) tris.push_back({{ids[tri[0]], ids[tri[1]], ids[tri[2]]}, static_cast<int>(k)});
  }
  for (std::size_t c = 0; c < cap_loops.size(); ++c) {
    const int axis = dominant_axis_of(s.caps[c]);
    chart.clear();
    for (int v : cap_loops[c]) chart.emplace_back(s.vertices[v].cartesian((axis + 1) % 3), s.vertices[v].cartesian((axis + 2) % 3));
    t.clear();
    const int owner = static_cast<int>(local_faces.size() + c);
    if (!triangulate_simple(chart, t)) return face_name(owner) + " is not a simple loop";
    for (const auto& tri : t) tris.push_back({{cap_loops[c][tri[0]], cap_loops[c][tri[1]], cap_loops[c][tri[2]]}, owner});
  }
  if (const auto crossing = first_crossing(s.vertices, tris))
    return face_name(crossing->first) + " and " + face_name(crossing->second) +
           " meet other than along shared edges (the surface intersects or touches itself)";
  return "";
}

// The solid of component c: faces, vertices and rings renumbered locally, then its topology.
// `local` maps welded ids to local ones (all -1 on entry and on return). `defect`: why a closed or
// capped solid does not enclose a volume (Solid::encloses), else empty.
Solid make_solid(int mesh_id, int first_face, const Mesh& mesh, const std::vector<Face>& faces,
                 const MeshRings& mr, const std::vector<int>& local_faces, const Boundaries& bnd, int c,
                 const std::vector<int>& canon, std::vector<int>& local, std::string& defect) {
  Solid s;
  s.mesh = mesh_id;
  std::vector<int> welded;  // local id -> welded id
  auto to_local = [&](const std::vector<int>& ring) {
    std::vector<int> r;
    r.reserve(ring.size());
    for (int v : ring) {
      if (local[v] < 0) {
        local[v] = static_cast<int>(welded.size());
        welded.push_back(v);
        s.vertices.push_back(mesh.vertices[v]);
      }
      r.push_back(local[v]);
    }
    return r;
  };
  for (std::size_t k = 0; k < local_faces.size(); ++k) {
    const int f = local_faces[k];
    s.faces.push_back(first_face + f);
    s.loops.push_back(to_local(mr.rings[f][0]));
    for (std::size_t h = 1; h < mr.rings[f].size(); ++h)
      s.hole_loops.emplace_back(static_cast<int>(k), to_local(mr.rings[f][h]));
  }
  std::vector<std::vector<int>> cap_loops;
  if (!bnd.non_manifold[c]) {
    if (bnd.edges[c].empty()) {
      s.closed = true;
    } else {
      std::vector<std::pair<int, int>> boundary;
      for (const auto& [a, b] : bnd.edges[c]) boundary.emplace_back(local[a], local[b]);
      s.capped = find_caps(s, boundary, cap_loops);
      if (!s.capped) s.caps.clear(), s.cap_planes.clear(), cap_loops.clear();
    }
  }
  s.convex = is_convex_solid(s, faces, local_faces);
  // A convex solid's faces all lie on the boundary of its hull, facing out: it bounds the hull.
  if (s.convex) s.encloses = true;
  else if (s.closed || s.capped) {
    defect = shell_defect(s, faces, local_faces, cap_loops, canon, local);
    s.encloses = defect.empty();
  }
  for (int v : welded) local[v] = -1;
  return s;
}

}  // namespace

void add_solids(Scene& scene, Mesh& mesh, int mesh_id, std::vector<Face>& faces) {
  const std::vector<int> canon = weld_by_point(mesh.vertices);
  const MeshRings mr = mesh_rings(faces, canon);
  Forest forest(faces.size());
  for_each_key(mr.edges, [&](std::size_t i, std::size_t j) {
    if (j - i == 2 && mr.edges[i].forward != mr.edges[i + 1].forward) forest.unite(mr.edges[i].face, mr.edges[i + 1].face);
  });
  // Component ids in the order of first faces (a root is the smallest face of its set).
  std::vector<int> comp(faces.size(), -1);
  std::vector<std::vector<int>> members;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int r = forest.find(static_cast<int>(f));
    if (comp[r] < 0) {
      comp[r] = static_cast<int>(members.size());
      members.emplace_back();
    }
    comp[f] = comp[r];
    members[comp[f]].push_back(static_cast<int>(f));
  }
  const int ncomp = static_cast<int>(members.size());
  const Boundaries bnd = component_boundaries(mr.edges, comp, ncomp);
  mesh.first_solid = static_cast<int>(scene.solids.size());
  mesh.solid_count = ncomp;
  std::vector<int> local(mesh.vertices.size(), -1);
  std::string defect;
  for (int c = 0; c < ncomp; ++c) {
    defect.clear();
    scene.solids.push_back(make_solid(mesh_id, mesh.first_face, mesh, faces, mr, members[c], bnd, c, canon, local, defect));
    for (int f : members[c]) faces[f].solid = mesh.first_solid + c;
    // A two-sided mesh's back faces always occlude (light/units.cpp): nothing to report.
    if (!defect.empty() && defect != "-" && !mesh.material.two_sided)
      scene.diagnostics.push_back({mesh.source + ": mesh '" + mesh.name + "'",
                                   "closed solid " + std::to_string(mesh.first_solid + c) + ": " + defect +
                                       "; taken as open (its back faces occlude)"});
  }
  mesh.closed = true;
  for (int c = 0; c < ncomp; ++c) mesh.closed = mesh.closed && scene.solids[mesh.first_solid + c].closed;
  mesh.capped = ncomp == 1 && scene.solids[mesh.first_solid].capped;
  mesh.convex = ncomp == 1 && scene.solids[mesh.first_solid].convex;
}

void add_open_solids(Scene& scene, Mesh& mesh, int mesh_id, std::vector<Face>& faces) {
  mesh.first_solid = static_cast<int>(scene.solids.size());
  mesh.solid_count = static_cast<int>(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    Solid s;
    s.mesh = mesh_id;
    s.faces.push_back(mesh.first_face + static_cast<int>(k));
    s.vertices = faces[k].vertices;
    std::vector<int> loop(faces[k].vertices.size());
    std::iota(loop.begin(), loop.end(), 0);
    s.loops.push_back(std::move(loop));
    faces[k].solid = mesh.first_solid + static_cast<int>(k);
    scene.solids.push_back(std::move(s));
  }
}

}  // namespace sciagraph::detail
