// trace/accel.h, AccelKind::Bvh: the project's own bounding volume hierarchy over the triangles and
// the surfaces (leaf primitives by their SurfaceSet boxes).
//
// Build: top-down binned SAH (Wald 2007, "On fast construction of SAH-based BVHs"): for each axis
// the primitives' centroids in 16 bins, the split between bins with the least
// N_left·A_left + N_right·A_right (surface areas of the bins' boxes); leaves of at most 4
// primitives; a split that leaves one side empty (all centroids in one bin) falls back to the
// median along the widest centroid axis, as does every split below depth 96, which bounds the
// depth by 96 + log2 n (the traversal's fixed stack). Nodes are flattened depth first: a node's
// left child follows it, the right child's index is stored; leaf primitives are copied in leaf
// order (locality), each with its key (the index in TraceGeometry, for the ties of
// accel_detail.h). Boxes are exact: min / max of the double vertices.
// Traversal: closest hit nearest child first, children beyond the best hit so far (its t is the
// shrinking tmax) skipped, also when popped; any hit for occluded, returning at the first.
#include "accel_detail.h"

#include <algorithm>
#include <cmath>

namespace sciagraph::trace::detail {

namespace {

struct Box {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -lo;
  void grow(const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void grow(const Box& b) { lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi); }
  double area() const {
    if (lo[0] > hi[0]) return 0;
    const Vec3 e = hi - lo;
    return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
  }
};

constexpr int kBins = 16;
constexpr int kLeaf = 4;
constexpr int kMedianDepth = 96;
constexpr int kStack = 192;

class BvhAccel final : public Accel {
 public:
  explicit BvhAccel(const TraceGeometry& g) : g_(g) {
    const int nt = static_cast<int>(g.triangles.size());
    const int n = nt + (g.surfaces ? g.surfaces->size() : 0);
    boxes_.resize(static_cast<std::size_t>(n));
    centroids_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      Box& b = boxes_[static_cast<std::size_t>(i)];
      if (i < nt) {
        const TraceTriangle& t = g.triangles[static_cast<std::size_t>(i)];
        b.grow(t.a), b.grow(t.b), b.grow(t.c);
      } else {
        const auto& s = g.surfaces->box(i - nt);
        b.grow(Vec3(s[0], s[1], s[2])), b.grow(Vec3(s[3], s[4], s[5]));
      }
      centroids_[static_cast<std::size_t>(i)] = 0.5 * (b.lo + b.hi);
    }
    std::vector<int> prims(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) prims[static_cast<std::size_t>(i)] = i;
    if (n > 0) build(prims, 0, n, 0);
    tris_.reserve(prims.size());
    for (int p : prims) {
      keys_.push_back(p);
      tris_.push_back(p < nt ? g.triangles[static_cast<std::size_t>(p)] : TraceTriangle{});
    }
    boxes_.clear(), boxes_.shrink_to_fit();
    centroids_.clear(), centroids_.shrink_to_fit();
    nodes = nodes_.size();
  }
  AccelKind kind() const override { return AccelKind::Bvh; }

  Hit closest(const RayQuery& q, AccelCounters* c) const override {
    const PreparedRay r = prepare(q);
    if (c) ++c->rays;
    Best best;
    if (nodes_.empty()) return best.hit;
    const long long nt = static_cast<long long>(g_.triangles.size());
    struct Entry { int node; double near; };
    Entry stack[kStack];
    int sp = 0;
    double near;
    if (!slab(r, nodes_[0].lo, nodes_[0].hi, r.tmin, r.tmax, near)) return best.hit;
    stack[sp++] = {0, near};
    while (sp > 0) {
      const Entry e = stack[--sp];
      if (e.near > best.hit.t) continue;  // the best hit so far is nearer than this subtree
      int i = e.node;
      for (;;) {
        if (c) ++c->node_visits;
        const Node& nd = nodes_[static_cast<std::size_t>(i)];
        if (nd.count > 0) {
          for (int j = nd.index; j < nd.index + nd.count; ++j) {
            const long long key = keys_[static_cast<std::size_t>(j)];
            if (key < nt) test_triangle(r, tris_[static_cast<std::size_t>(j)], key, best, c);
            else test_surface(r, *g_.surfaces, static_cast<int>(key - nt), key, best, c);
          }
          break;
        }
        const int l = i + 1, rr = nd.index;
        const double tmax = std::min(r.tmax, best.hit.t);
        double nl, nr;
        const bool hl = slab(r, nodes_[static_cast<std::size_t>(l)].lo, nodes_[static_cast<std::size_t>(l)].hi, r.tmin, tmax, nl);
        const bool hr = slab(r, nodes_[static_cast<std::size_t>(rr)].lo, nodes_[static_cast<std::size_t>(rr)].hi, r.tmin, tmax, nr);
        if (hl && hr) {
          if (nl <= nr) stack[sp++] = {rr, nr}, i = l;
          else stack[sp++] = {l, nl}, i = rr;
        } else if (hl) {
          i = l;
        } else if (hr) {
          i = rr;
        } else {
          break;
        }
      }
    }
    return best.hit;
  }

  bool occluded(const RayQuery& q, AccelCounters* c) const override {
    const PreparedRay r = prepare(q);
    if (c) ++c->rays;
    if (nodes_.empty()) return false;
    const long long nt = static_cast<long long>(g_.triangles.size());
    int stack[kStack];
    int sp = 0;
    double near, t, u, v;
    if (!slab(r, nodes_[0].lo, nodes_[0].hi, r.tmin, r.tmax, near)) return false;
    stack[sp++] = 0;
    while (sp > 0) {
      const int i = stack[--sp];
      if (c) ++c->node_visits;
      const Node& nd = nodes_[static_cast<std::size_t>(i)];
      if (nd.count > 0) {
        for (int j = nd.index; j < nd.index + nd.count; ++j) {
          const long long key = keys_[static_cast<std::size_t>(j)];
          if (key >= nt) {
            if (surface_occludes(r, *g_.surfaces, static_cast<int>(key - nt), c)) return true;
            continue;
          }
          const TraceTriangle& tri = tris_[static_cast<std::size_t>(j)];
          if (tri.face == r.skip_face) continue;
          if (c) ++c->triangle_tests;
          if (hit_triangle(r, tri.a, tri.b, tri.c, r.tmin, r.tmax, t, u, v)) return true;
        }
        continue;
      }
      for (int child : {nd.index, i + 1})
        if (slab(r, nodes_[static_cast<std::size_t>(child)].lo, nodes_[static_cast<std::size_t>(child)].hi, r.tmin, r.tmax, near))
          stack[sp++] = child;
    }
    return false;
  }

 private:
  struct Node {
    double lo[3], hi[3];
    int index;  ///< leaf: first primitive (in tris_ / keys_); interior: the right child
    int count;  ///< leaf: primitives (> 0); interior: 0
  };

  // Node for prims[begin, end) (reordered in place); returns its index.
  int build(std::vector<int>& prims, int begin, int end, int depth) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    Box box, cbox;
    for (int i = begin; i < end; ++i) {
      box.grow(boxes_[static_cast<std::size_t>(prims[static_cast<std::size_t>(i)])]);
      cbox.grow(centroids_[static_cast<std::size_t>(prims[static_cast<std::size_t>(i)])]);
    }
    for (int k = 0; k < 3; ++k) nodes_[static_cast<std::size_t>(id)].lo[k] = box.lo[k], nodes_[static_cast<std::size_t>(id)].hi[k] = box.hi[k];
    const int n = end - begin;
    if (n <= kLeaf) {
      nodes_[static_cast<std::size_t>(id)].index = begin;
      nodes_[static_cast<std::size_t>(id)].count = n;
      return id;
    }
    const int mid = depth < kMedianDepth ? sah_split(prims, begin, end, cbox) : -1;
    const int split = mid > begin && mid < end ? mid : median_split(prims, begin, end, cbox);
    build(prims, begin, split, depth + 1);
    const int right = build(prims, split, end, depth + 1);
    nodes_[static_cast<std::size_t>(id)].index = right;
    nodes_[static_cast<std::size_t>(id)].count = 0;
    return id;
  }

  // The binned SAH split of prims[begin, end): the partition point, or -1 (no split separates).
  int sah_split(std::vector<int>& prims, int begin, int end, const Box& cbox) {
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_bin = -1;
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = cbox.lo[axis], ext = cbox.hi[axis] - lo;
      if (!(ext > 0)) continue;
      Box bins[kBins];
      int counts[kBins] = {};
      for (int i = begin; i < end; ++i) {
        const int p = prims[static_cast<std::size_t>(i)];
        const int b = bin_of(centroids_[static_cast<std::size_t>(p)][axis], lo, ext);
        ++counts[b];
        bins[b].grow(boxes_[static_cast<std::size_t>(p)]);
      }
      // Sweep: the right sides' areas and counts from the right, then the left sides.
      double right_area[kBins];
      int right_count[kBins];
      Box acc;
      int cnt = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.grow(bins[b]), cnt += counts[b];
        right_area[b] = acc.area(), right_count[b] = cnt;
      }
      acc = Box{}, cnt = 0;
      for (int b = 1; b < kBins; ++b) {  // split between bin b-1 and b
        acc.grow(bins[b - 1]), cnt += counts[b - 1];
        if (cnt == 0 || right_count[b] == 0) continue;
        const double cost = cnt * acc.area() + right_count[b] * right_area[b];
        if (cost < best_cost) best_cost = cost, best_axis = axis, best_bin = b;
      }
    }
    if (best_axis < 0) return -1;
    const double lo = cbox.lo[best_axis], ext = cbox.hi[best_axis] - lo;
    auto it = std::partition(prims.begin() + begin, prims.begin() + end, [&](int p) {
      return bin_of(centroids_[static_cast<std::size_t>(p)][best_axis], lo, ext) < best_bin;
    });
    return static_cast<int>(it - prims.begin());
  }

  int median_split(std::vector<int>& prims, int begin, int end, const Box& cbox) {
    const Vec3 e = cbox.hi - cbox.lo;
    const int axis = e[0] >= e[1] && e[0] >= e[2] ? 0 : (e[1] >= e[2] ? 1 : 2);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(prims.begin() + begin, prims.begin() + mid, prims.begin() + end, [&](int a, int b) {
      const double ca = centroids_[static_cast<std::size_t>(a)][axis], cb = centroids_[static_cast<std::size_t>(b)][axis];
      return ca < cb || (ca == cb && a < b);
    });
    return mid;
  }

  static int bin_of(double x, double lo, double ext) {
    const int b = static_cast<int>(kBins * ((x - lo) / ext));
    return std::min(kBins - 1, std::max(0, b));
  }

  const TraceGeometry& g_;
  std::vector<Node> nodes_;
  std::vector<TraceTriangle> tris_;  ///< leaf primitives in leaf order (surfaces: a blank entry)
  std::vector<long long> keys_;      ///< their keys (triangle index; triangles + k for surface k)
  std::vector<Box> boxes_;           ///< build only
  std::vector<Vec3> centroids_;      ///< build only
};

}  // namespace

std::unique_ptr<Accel> make_bvh(const TraceGeometry& g) { return std::make_unique<BvhAccel>(g); }

}  // namespace sciagraph::trace::detail
