// bvh.h (private) — the project's own bounding volume hierarchy for shadow rays (the ray-sampled
// baseline without Embree). Triangles of a FloatScene in doubles; binned SAH build (16 bins per
// axis, leaves of at most 4 triangles); any-hit traversal with slab tests and Möller–Trumbore.
#pragma once

#include "sciagraph/baselines/baselines.h"

#include <vector>

namespace sciagraph::baselines::detail {

class Bvh {
 public:
  /// Every triangle of every face of fs (FloatFace::tris), tagged with its face index.
  void build(const FloatScene& fs);
  /// Does the ray o + t·d meet, for some t with tnear < t < tfar, a triangle of a face other
  /// than `skip_face`? Triangle edges count as hits (Möller–Trumbore with inclusive bounds).
  /// \pre tfar is finite.
  bool occluded(const Vec3d& o, const Vec3d& d, double tnear, double tfar, int skip_face) const;
  std::size_t triangle_count() const { return tris_.size(); }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Tri {
    Vec3d a, e1, e2;
    int face;
  };
  struct Node {
    double lo[3], hi[3];
    int first;  ///< leaf: first triangle; interior: left child (right = first + 1)
    int count;  ///< leaf: triangle count (> 0); interior: 0
  };
  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
};

}  // namespace sciagraph::baselines::detail
