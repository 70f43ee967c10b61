// depth_order.h — the depth-sort DAG of a view and the painter's order.
//
// Input: the view pass's occlusion result (for each face, the faces that hide part of it).
// Output: the graph with an edge j → i when face j hides part of face i, its strongly connected
// components, and a painter's order — farthest first: a face that hides no other, then faces
// that hide only faces already drawn (the lecture's rule). Cycles (cyclic overlap,
// interpenetrating faces) are resolved by splitting the faces of a component exactly along the
// lines where the other faces' planes cut them, and recomputing the relation on the pieces,
// until an order exists; the pieces and the number of splits are reported. Exact. The same DAG
// over a given set of faces (the view pass's transparent faces, for compositing) by the overload
// with a node mask.
#pragma once

#include "sciagraph/view/camera.h"
#include "sciagraph/light/occlusion.h"

#include <vector>

namespace sciagraph {

struct DepthPiece {
  int face = 0;        ///< index into Scene::faces of the face it comes from
  Polygon2 chart;      ///< the piece in that face's chart (the whole face when not split)
};

struct DepthOrder {
  std::vector<DepthPiece> pieces;            ///< nodes: faces, or pieces of split faces
  std::vector<std::pair<int, int>> edges;    ///< (j, i): piece j hides part of piece i
  std::vector<int> order;                    ///< painter's order of pieces, farthest first
  std::vector<std::vector<int>> cycles;      ///< components with a cycle, as faces, before splitting
  int splits = 0;                            ///< faces split to break cycles
  bool resolved = true;                      ///< false if cycles remained after the split rounds
};

/// The DAG of `from_eye` (the OcclusionMap from the eye) over the faces visible in it, and its
/// painter's order. Faces wholly invisible are left out.
DepthOrder depth_order(const Scene& scene, const Camera& camera, const OcclusionMap& from_eye);

/// The DAG over the faces marked 1 in `nodes` that face the eye in `from_eye`, whether or not a
/// part of them is exposed in it (every such face is a node), with the edges of `from_eye`'s
/// occluder lists between them; cycles are split as above. The view pass's transparent overlays
/// (visibility.h) use it with a map from the eye in which only those faces occlude and receive,
/// with complete occluder lists (early_cover off): their back-to-front order.
DepthOrder depth_order(const Scene& scene, const Camera& camera, const OcclusionMap& from_eye,
                       const std::vector<char>& nodes);

}  // namespace sciagraph
