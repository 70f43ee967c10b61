// shade/normals.h — vertex normals for Gouraud and Phong shading: the lecture's average of the
// normals of the faces that meet at a vertex, with a crease angle that keeps sharp edges sharp.
//
// Input: a scene (its faces' exact normals converted to unit doubles) and a crease angle.
// Output: per face, one unit normal per corner (Face::corner order: the outer ring, then the holes'
// rings), on the face's front side: the mean of the unit normals of the faces of the same mesh
// around that vertex whose normals make an angle of at most `crease_deg` with this face's (the face
// itself always counts). A cube (90° edges) therefore stays flat at any crease below 90°, and a
// tessellated sphere goes smooth. Adjacency comes from an OpenMesh polygon mesh per scene mesh,
// vertices merged where their coordinates are equal (triangle soups join too); faces OpenMesh cannot
// add (a complex edge: more than two faces on one edge, as city models have) are added on their own
// vertices and still find their neighbours through the merged-vertex table; holes' corners likewise.
// A two-sided face's corner normals follow its front; the renderer flips them to the viewer's side.
// Doubles only: shading is approximate by nature; the exact maps never read this.
#pragma once

#include "sciagraph/core/scene.h"

#include <Eigen/Core>

#include <vector>

namespace sciagraph::shade {

struct VertexNormals {
  std::vector<std::vector<Eigen::Vector3d>> corner;  ///< per face, per corner (Face::corner order)
  std::vector<Eigen::Vector3d> face;                 ///< per face: its unit normal
  long long vertices = 0;      ///< distinct vertices over the meshes
  long long complex_faces = 0; ///< faces OpenMesh refused (added on their own vertices)
};

/// Vertex normals of `scene` (see the contract). `needed` (optional, per face): only the faces
/// marked 1 get corner normals (the others' `corner` entries stay empty); the face normals are
/// always filled. \throws std::invalid_argument when crease_deg is not in [0, 180].
VertexNormals vertex_normals(const Scene& scene, double crease_deg = 30.0, const std::vector<char>* needed = nullptr);

}  // namespace sciagraph::shade
