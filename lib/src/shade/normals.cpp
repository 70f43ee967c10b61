// normals.cpp — vertex normals through OpenMesh (see normals.h).
//
// Per scene mesh: one OpenMesh PolyMesh whose vertices are the distinct double coordinates of the
// mesh's rings (a hash table from coordinates to vertex handles), faces added by their outer rings.
// A corner's normal circulates the faces around its vertex (OpenMesh's vertex–face circulator) and
// averages those within the crease angle. Faces that OpenMesh refuses are kept in a side list per
// vertex, so a complex edge still smooths.
#include "sciagraph/shade/normals.h"

#include <OpenMesh/Core/IO/Options.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace sciagraph::shade {

namespace {

using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
using V3 = Eigen::Vector3d;

struct Key {
  double x, y, z;
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    const std::hash<double> h;
    std::size_t s = h(k.x);
    s ^= h(k.y) + 0x9e3779b97f4a7c15ULL + (s << 6) + (s >> 2);
    s ^= h(k.z) + 0x9e3779b97f4a7c15ULL + (s << 6) + (s >> 2);
    return s;
  }
};

Key key_of(const Point3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

V3 unit_normal(const Face& f) {
  V3 n(CGAL::to_double(f.normal.x()), CGAL::to_double(f.normal.y()), CGAL::to_double(f.normal.z()));
  const double len = n.norm();
  return len > 0 ? V3(n / len) : V3(0, 0, 1);
}

}  // namespace

VertexNormals vertex_normals(const Scene& scene, double crease_deg, const std::vector<char>* needed) {
  if (!(crease_deg >= 0 && crease_deg <= 180))
    throw std::invalid_argument("vertex_normals: crease angle " + std::to_string(crease_deg) + " not in [0, 180]");
  const double cos_crease = std::cos(crease_deg * M_PI / 180.0);
  VertexNormals out;
  out.corner.resize(scene.faces.size());
  out.face.resize(scene.faces.size());
  for (std::size_t i = 0; i < scene.faces.size(); ++i) out.face[i] = unit_normal(scene.faces[i]);

  // OpenMesh reports refused faces on its error stream; they are counted here instead.
  omerr().disable();
  for (const Mesh& mesh : scene.meshes) {
    const int f0 = mesh.first_face, f1 = mesh.first_face + mesh.face_count;
    bool any = needed == nullptr;
    for (int i = f0; i < f1 && !any; ++i) any = (*needed)[static_cast<std::size_t>(i)] != 0;
    if (!any) continue;
    OMesh om;
    std::unordered_map<Key, OMesh::VertexHandle, KeyHash> vertex;
    auto handle = [&](const Point3& p) {
      const Key k = key_of(p);
      auto it = vertex.find(k);
      if (it != vertex.end()) return it->second;
      const OMesh::VertexHandle v = om.add_vertex(OMesh::Point(static_cast<float>(k.x), static_cast<float>(k.y),
                                                               static_cast<float>(k.z)));
      vertex.emplace(k, v);
      return v;
    };
    // Scene face of each OpenMesh face; faces per vertex that OpenMesh refused.
    std::vector<int> scene_face;
    std::unordered_map<int, std::vector<int>> refused;  // vertex index → scene faces
    for (int i = f0; i < f1; ++i) {
      const Face& f = scene.faces[static_cast<std::size_t>(i)];
      std::vector<OMesh::VertexHandle> ring;
      for (const Point3& p : f.vertices) ring.push_back(handle(p));
      for (const auto& h : f.holes)
        for (const Point3& p : h) handle(p);
      const OMesh::FaceHandle fh = om.add_face(ring);
      if (fh.is_valid()) {
        if (static_cast<std::size_t>(fh.idx()) >= scene_face.size()) scene_face.resize(fh.idx() + 1, -1);
        scene_face[static_cast<std::size_t>(fh.idx())] = i;
      } else {
        ++out.complex_faces;
        for (const auto& v : ring) refused[v.idx()].push_back(i);
      }
      // Holes' corners are not on an OpenMesh face: they join through the side list.
      for (const auto& h : f.holes)
        for (const Point3& p : h) refused[handle(p).idx()].push_back(i);
    }
    out.vertices += static_cast<long long>(om.n_vertices());
    for (int i = f0; i < f1; ++i) {
      if (needed && !(*needed)[static_cast<std::size_t>(i)]) continue;
      const Face& f = scene.faces[static_cast<std::size_t>(i)];
      const V3& nf = out.face[static_cast<std::size_t>(i)];
      const int corners = static_cast<int>(f.vertices.size()) + [&] {
        int c = 0;
        for (const auto& h : f.holes) c += static_cast<int>(h.size());
        return c;
      }();
      auto& normals = out.corner[static_cast<std::size_t>(i)];
      normals.reserve(static_cast<std::size_t>(corners));
      for (int k = 0; k < corners; ++k) {
        const OMesh::VertexHandle v = vertex.at(key_of(f.corner(k)));
        V3 sum = nf;
        auto add = [&](int j) {
          if (j == i || j < 0) return;
          const V3& nj = out.face[static_cast<std::size_t>(j)];
          if (nf.dot(nj) >= cos_crease) sum += nj;
        };
        for (auto fit = om.cvf_iter(v); fit.is_valid(); ++fit) add(scene_face[static_cast<std::size_t>(fit->idx())]);
        if (auto it = refused.find(v.idx()); it != refused.end()) {
          int last = -1;  // a face listed twice at one vertex (its ring and a hole) counts once
          for (int j : it->second) {
            if (j != last) add(j);
            last = j;
          }
        }
        const double len = sum.norm();
        normals.push_back(len > 0 ? V3(sum / len) : nf);
      }
    }
  }
  omerr().enable();
  return out;
}

}  // namespace sciagraph::shade
