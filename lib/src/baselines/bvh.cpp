// The own BVH (bvh.h): binned SAH build, any-hit shadow-ray traversal.
#include "baselines/bvh.h"

#include "baselines/sampling.h"

#include <algorithm>
#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sciagraph::baselines::detail {

namespace {

struct Box {
  double lo[3] = {INFINITY, INFINITY, INFINITY};
  double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  void grow(const double* p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  void grow(const Box& b) { grow(b.lo), grow(b.hi); }
  double half_area() const {
    if (lo[0] > hi[0]) return 0;
    const double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
    return x * y + y * z + z * x;
  }
};

constexpr int kBins = 16;
constexpr int kLeaf = 4;
// Beyond this depth, halves instead of SAH: the traversal stack (kStack) then always suffices.
constexpr int kMaxSahDepth = 96;
constexpr int kStack = 192;

struct Builder {
  std::vector<Box> box;
  std::vector<std::array<double, 3>> centre;
  std::vector<int> idx;
};

// The best binned-SAH split of b.idx[begin, end) over the centroids' box `cb`, on each axis
// (axis -1: none, when every centroid is the same or the node is too deep).
struct SahSplit {
  int axis = -1, bin = 0;
};

int bin_of(const Builder& b, const Box& cb, int t, int axis, double ext) {
  return std::min(kBins - 1, static_cast<int>(kBins * (b.centre[t][axis] - cb.lo[axis]) / ext));
}

SahSplit best_sah_split(const Builder& b, const Box& cb, int begin, int end, int depth) {
  SahSplit best;
  double best_cost = INFINITY;
  for (int axis = 0; axis < 3 && depth < kMaxSahDepth; ++axis) {
    const double ext = cb.hi[axis] - cb.lo[axis];
    if (!(ext > 0)) continue;
    Box bin_box[kBins];
    int bin_count[kBins] = {};
    for (int i = begin; i < end; ++i) {
      const int t = b.idx[i], k = bin_of(b, cb, t, axis, ext);
      ++bin_count[k], bin_box[k].grow(b.box[t]);
    }
    double right_area[kBins];
    int right_count[kBins];
    Box acc;
    int cnt = 0;
    for (int k = kBins - 1; k > 0; --k) {
      acc.grow(bin_box[k]), cnt += bin_count[k];
      right_area[k] = acc.half_area(), right_count[k] = cnt;
    }
    acc = Box{}, cnt = 0;
    for (int k = 0; k + 1 < kBins; ++k) {
      acc.grow(bin_box[k]), cnt += bin_count[k];
      if (cnt == 0 || right_count[k + 1] == 0) continue;
      const double cost = acc.half_area() * cnt + right_area[k + 1] * right_count[k + 1];
      if (cost < best_cost) best_cost = cost, best.axis = axis, best.bin = k + 1;
    }
  }
  return best;
}

// Partition b.idx[begin, end) at the split's bin; returns the middle.
int partition_at(Builder& b, const Box& cb, int begin, int end, const SahSplit& split) {
  const double ext = cb.hi[split.axis] - cb.lo[split.axis];
  auto* it = std::partition(b.idx.data() + begin, b.idx.data() + end,
                            [&](int t) { return bin_of(b, cb, t, split.axis, ext) < split.bin; });
  return static_cast<int>(it - b.idx.data());
}

}  // namespace

void Bvh::build(const FloatScene& fs) {
  tris_.clear();
  nodes_.clear();
  std::vector<Tri> all;
  for (std::size_t fi = 0; fi < fs.faces.size(); ++fi) {
    const FloatFace& f = fs.faces[fi];
    for (const auto& t : f.tris)
      all.push_back({f.v[t[0]], sub(f.v[t[1]], f.v[t[0]]), sub(f.v[t[2]], f.v[t[0]]), static_cast<int>(fi)});
  }
  if (all.empty()) return;
  Builder b;
  const int n = static_cast<int>(all.size());
  b.box.resize(n), b.centre.resize(n), b.idx.resize(n);
  for (int i = 0; i < n; ++i) {
    const Vec3d p1 = add(all[i].a, all[i].e1), p2 = add(all[i].a, all[i].e2);
    b.box[i].grow(all[i].a.data()), b.box[i].grow(p1.data()), b.box[i].grow(p2.data());
    for (int k = 0; k < 3; ++k) b.centre[i][k] = 0.5 * (b.box[i].lo[k] + b.box[i].hi[k]);
    b.idx[i] = i;
  }
  nodes_.reserve(2 * n);
  nodes_.push_back({});
  struct Job { int node, begin, end, depth; };
  std::vector<Job> jobs{{0, 0, n, 0}};
  while (!jobs.empty()) {
    const Job j = jobs.back();
    jobs.pop_back();
    Box bounds, cb;
    for (int i = j.begin; i < j.end; ++i) bounds.grow(b.box[b.idx[i]]), cb.grow(b.centre[b.idx[i]].data());
    Node& node = nodes_[j.node];
    for (int k = 0; k < 3; ++k) node.lo[k] = bounds.lo[k], node.hi[k] = bounds.hi[k];
    const int count = j.end - j.begin;
    auto make_leaf = [&] { node.first = j.begin, node.count = count; };
    if (count <= kLeaf) { make_leaf(); continue; }
    int mid = j.begin + count / 2;  // one centroid for all, or too deep: split the list in halves
    const SahSplit split = best_sah_split(b, cb, j.begin, j.end, j.depth);
    if (split.axis >= 0) mid = partition_at(b, cb, j.begin, j.end, split);
    const int left = static_cast<int>(nodes_.size());
    node.first = left, node.count = 0;  // `node` is not used after the push_back below
    nodes_.push_back({});
    nodes_.push_back({});
    jobs.push_back({left + 1, mid, j.end, j.depth + 1});
    jobs.push_back({left, j.begin, mid, j.depth + 1});
  }
  tris_.reserve(n);
  for (int i = 0; i < n; ++i) tris_.push_back(all[b.idx[i]]);
}

bool Bvh::occluded(const Vec3d& o, const Vec3d& d, double tnear, double tfar, int skip_face) const {
  if (nodes_.empty()) return false;
  // A zero direction component gets a huge finite inverse: its slab is then all or nothing
  // within [tnear, tfar] (tfar is finite), and never NaN.
  double inv[3];
  for (int k = 0; k < 3; ++k) inv[k] = d[k] != 0 ? 1.0 / d[k] : 1e300;
  // Entry parameters of the ray into the boxes of nodes a and b (within [tnear, tfar]; +inf
  // where it misses), both at once with SSE2 where there is SSE2.
#if defined(__SSE2__)
  const __m128d ok[3] = {_mm_set1_pd(o[0]), _mm_set1_pd(o[1]), _mm_set1_pd(o[2])};
  const __m128d ik[3] = {_mm_set1_pd(inv[0]), _mm_set1_pd(inv[1]), _mm_set1_pd(inv[2])};
  const __m128d tn = _mm_set1_pd(tnear), tf = _mm_set1_pd(tfar), miss = _mm_set1_pd(INFINITY);
  auto enter2 = [&](const Node& a, const Node& b, double& ta, double& tb) {
    __m128d t0 = tn, t1 = tf;
    for (int k = 0; k < 3; ++k) {
      const __m128d x = _mm_mul_pd(_mm_sub_pd(_mm_set_pd(b.lo[k], a.lo[k]), ok[k]), ik[k]);
      const __m128d y = _mm_mul_pd(_mm_sub_pd(_mm_set_pd(b.hi[k], a.hi[k]), ok[k]), ik[k]);
      t0 = _mm_max_pd(t0, _mm_min_pd(x, y));
      t1 = _mm_min_pd(t1, _mm_max_pd(x, y));
    }
    const __m128d hit = _mm_cmple_pd(t0, t1);
    const __m128d t = _mm_or_pd(_mm_and_pd(hit, t0), _mm_andnot_pd(hit, miss));
    _mm_storel_pd(&ta, t);
    _mm_storeh_pd(&tb, t);
  };
#else
  auto enter = [&](const Node& nd) {
    double t0 = tnear, t1 = tfar;
    for (int k = 0; k < 3; ++k) {
      const double a = (nd.lo[k] - o[k]) * inv[k], b = (nd.hi[k] - o[k]) * inv[k];
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
    }
    return t0 <= t1 ? t0 : INFINITY;
  };
  auto enter2 = [&](const Node& a, const Node& b, double& ta, double& tb) { ta = enter(a), tb = enter(b); };
#endif
  int stack[kStack];
  int top = 0;
  {
    double t_root, unused;
    enter2(nodes_[0], nodes_[0], t_root, unused);
    if (t_root == INFINITY) return false;
  }
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[stack[--top]];
    if (nd.count == 0) {  // push the children the ray enters, the nearer one on top
      const int l = nd.first, r = nd.first + 1;
      double tl, tr;
      enter2(nodes_[l], nodes_[r], tl, tr);
      if (tl <= tr) {
        if (tr != INFINITY) stack[top++] = r;
        if (tl != INFINITY) stack[top++] = l;
      } else {
        if (tl != INFINITY) stack[top++] = l;
        stack[top++] = r;
      }
      continue;
    }
    for (int i = nd.first; i < nd.first + nd.count; ++i) {
      const Tri& t = tris_[i];
      if (t.face == skip_face) continue;
      // Möller–Trumbore.
      const Vec3d pv = cross(d, t.e2);
      const double det = dot(t.e1, pv);
      if (det == 0) continue;  // the ray is parallel to the triangle's plane
      const double inv_det = 1.0 / det;
      const Vec3d tv = sub(o, t.a);
      const double u = dot(tv, pv) * inv_det;
      if (u < 0 || u > 1) continue;
      const Vec3d qv = cross(tv, t.e1);
      const double v = dot(d, qv) * inv_det;
      if (v < 0 || u + v > 1) continue;
      const double tt = dot(t.e2, qv) * inv_det;
      if (tt > tnear && tt < tfar) return true;
    }
  }
  return false;
}

}  // namespace sciagraph::baselines::detail
