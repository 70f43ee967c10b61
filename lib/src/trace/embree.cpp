// trace/accel.h, AccelKind::Embree: Intel Embree 3 (the version Debian ships, as the baselines use:
// lib/src/baselines/ray_sampled.cpp).
//
// One device per process (rtcNewDevice once, on the first Embree structure; kept until exit). A
// scene per structure: RTC_SCENE_FLAG_ROBUST (Embree's watertight triangle test, no culling
// shortcuts) and RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION; build quality high.
//  * Triangles: one triangle geometry of all TraceGeometry::triangles (three float vertices each:
//    Embree 3 stores only floats; equal doubles round to equal floats, so shared edges stay
//    shared and robust mode stays watertight), primID = the triangle's index → its face.
//  * Surfaces: a user geometry, one primitive per surface, bounds from SurfaceSet::box rounded
//    outward to floats; the intersect / occluded callbacks call SurfaceSet::intersect on the
//    query's own double ray (the context carries the queries), so surfaces see no float rounding.
//  * skip_face: a context filter function (RTCIntersectContext::filter), installed only in the
//    contexts of calls with a ray that skips a face. Chosen over a geometry intersect filter,
//    which Embree calls for every candidate hit of every ray: with the context filter, primary
//    rays (no skip face) pay nothing, and a secondary ray pays one call per candidate triangle
//    hit (a table look-up primID → face, a comparison).
//  * t: Embree's float t is refined in doubles on the hit triangle's plane
//    (n·(a − o) / n·d, the double vertices), so t has the accuracy of the other structures (the
//    tracer spawns secondary rays from it); Embree's u, v are kept. A refined t at or below tmin
//    (a float hit that is, in doubles, behind the interval's start) re-issues the ray from just
//    beyond Embree's t, up to 4 times; one at or beyond tmax is no hit (it was the closest).
//  * occluded: the float interval widened by 2^-20, every candidate hit decided in doubles on its
//    plane against the open (tmin, tmax) (and skip_face) by an occlusion context filter.
// closest_n: groups of rays with one origin or one direction (camera rays) in packets of the
// device's native width (RTC_DEVICE_PROPERTY_NATIVE_RAY{16,8,4}_SUPPORTED: 8 with AVX2), the
// coherent flag set; other groups ray by ray (packets lose on incoherent rays); the benchmark (bench/trace_rays.cpp) also measures
// rtcIntersect1 and streams (rtcIntersect1M) through detail::set_embree_batch.
#include "accel_detail.h"

#ifdef SCIAGRAPH_HAS_EMBREE
#include <embree3/rtcore.h>

#include <Eigen/Geometry>

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace sciagraph::trace::detail {

namespace {

RTCDevice device() {
  static RTCDevice d = [] {
    RTCDevice dev = rtcNewDevice(nullptr);
    if (!dev) throw std::runtime_error("trace: Embree device: error " + std::to_string(rtcGetDeviceError(nullptr)));
    return dev;
  }();
  return d;
}

// The context of one call: Embree's first (the callbacks get a pointer to it), then the queries
// of the call's rays (ray id = index) and the double t of a surface hit per ray.
constexpr int kMaxBatch = 64;
struct Context {
  RTCIntersectContext rtc;
  const RayQuery* queries = nullptr;
  const TraceGeometry* g = nullptr;
  double surface_t[kMaxBatch];
};

float down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, INFINITY) : f;
}

void skip_face_filter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const Context*>(args->context);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] != -1) continue;
    const unsigned id = RTCRayN_id(args->ray, args->N, k);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, k);
    if (ctx->g->triangles[prim].face == ctx->queries[id].skip_face) args->valid[k] = 0;
  }
}

// The t of ray q on triangle prim's plane, in doubles (Embree's float t where the ray is
// parallel to it in doubles).
double plane_t(const TraceGeometry& g, unsigned prim, const RayQuery& q, float tfar) {
  const TraceTriangle& tri = g.triangles[prim];
  const Vec3 n = (tri.b - tri.a).cross(tri.c - tri.a);
  const double den = n.dot(q.d);
  const double t = den != 0 ? n.dot(tri.a - q.o) / den : static_cast<double>(tfar);
  return std::isfinite(t) ? t : static_cast<double>(tfar);
}

// Occlusion: skip_face, and the candidate's t decided in doubles against the query's open
// interval (the float interval given to Embree is wider by 2^-20).
void occlusion_filter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const Context*>(args->context);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] != -1) continue;
    const RayQuery& q = ctx->queries[RTCRayN_id(args->ray, args->N, k)];
    const unsigned prim = RTCHitN_primID(args->hit, args->N, k);
    if (ctx->g->triangles[prim].face == q.skip_face) {
      args->valid[k] = 0;
      continue;
    }
    const double t = plane_t(*ctx->g, prim, q, RTCRayN_tfar(args->ray, args->N, k));
    if (!(t > q.tmin && t < q.tmax)) args->valid[k] = 0;
  }
}

void surface_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* g = static_cast<const TraceGeometry*>(args->geometryUserPtr);
  const auto& b = g->surfaces->box(static_cast<int>(args->primID));
  RTCBounds* o = args->bounds_o;
  o->lower_x = down(b[0]), o->lower_y = down(b[1]), o->lower_z = down(b[2]);
  o->upper_x = up(b[3]), o->upper_y = up(b[4]), o->upper_z = up(b[5]);
}

void surface_intersect(const RTCIntersectFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<Context*>(args->context);
  const int k = static_cast<int>(args->primID);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned j = 0; j < args->N; ++j) {
    if (args->valid[j] != -1) continue;
    const unsigned id = RTCRayN_id(ray, args->N, j);
    const RayQuery& q = ctx->queries[id];
    float& tfar = RTCRayN_tfar(ray, args->N, j);
    double t;
    const double hi = std::min(q.tmax, static_cast<double>(tfar));
    if (!(q.tmin < hi) || !ctx->g->surfaces->intersect(k, q.o, q.d, q.tmin, hi, q.origin_surface == k, t) ||
        !(t < q.tmax))
      continue;
    tfar = static_cast<float>(t);
    ctx->surface_t[id] = t;
    RTCHitN_u(hit, args->N, j) = 0, RTCHitN_v(hit, args->N, j) = 0;
    RTCHitN_Ng_x(hit, args->N, j) = 0, RTCHitN_Ng_y(hit, args->N, j) = 0, RTCHitN_Ng_z(hit, args->N, j) = 1;
    RTCHitN_primID(hit, args->N, j) = args->primID;
    RTCHitN_geomID(hit, args->N, j) = args->geomID;
    RTCHitN_instID(hit, args->N, j, 0) = args->context->instID[0];
  }
}

void surface_occluded(const RTCOccludedFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const Context*>(args->context);
  const int k = static_cast<int>(args->primID);
  for (unsigned j = 0; j < args->N; ++j) {
    if (args->valid[j] != -1) continue;
    const RayQuery& q = ctx->queries[RTCRayN_id(args->ray, args->N, j)];
    double t;
    if (ctx->g->surfaces->intersect(k, q.o, q.d, q.tmin, q.tmax, q.origin_surface == k, t) && t < q.tmax)
      RTCRayN_tfar(args->ray, args->N, j) = -INFINITY;
  }
}

class EmbreeAccel final : public Accel {
 public:
  explicit EmbreeAccel(const TraceGeometry& g) : g_(g) {
    RTCDevice dev = device();
    scene_ = rtcNewScene(dev);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    const std::size_t nt = g.triangles.size();
    if (nt > 0) {
      RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vb = static_cast<float*>(
          rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * nt));
      auto* ib = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
      for (std::size_t i = 0; i < nt; ++i) {
        const TraceTriangle& t = g.triangles[i];
        for (const Vec3* p : {&t.a, &t.b, &t.c})
          for (int k = 0; k < 3; ++k) *vb++ = static_cast<float>((*p)[k]);
        for (int k = 0; k < 3; ++k) *ib++ = static_cast<unsigned>(3 * i + static_cast<std::size_t>(k));
      }
      rtcCommitGeometry(geom);
      tri_geom_ = rtcAttachGeometry(scene_, geom);
      rtcReleaseGeometry(geom);
    }
    if (g.surfaces && g.surfaces->size() > 0) {
      RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(g.surfaces->size()));
      rtcSetGeometryUserData(geom, const_cast<TraceGeometry*>(&g));
      rtcSetGeometryBoundsFunction(geom, &surface_bounds, nullptr);
      rtcSetGeometryIntersectFunction(geom, &surface_intersect);
      rtcSetGeometryOccludedFunction(geom, &surface_occluded);
      rtcCommitGeometry(geom);
      surface_geom_ = rtcAttachGeometry(scene_, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) native_ = 16;
    else if (rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) native_ = 8;
    else if (rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) native_ = 4;
    else native_ = 1;
  }
  ~EmbreeAccel() override { rtcReleaseScene(scene_); }
  AccelKind kind() const override { return AccelKind::Embree; }
  void set_batch(int b) { batch_ = b; }

  Hit closest(const RayQuery& q, AccelCounters* c) const override {
    if (c) ++c->rays;
    Context ctx;
    init(ctx, &q, q.skip_face >= 0, false);
    RTCRayHit rh;
    float tnear = down(std::max(0.0, q.tmin));
    for (int attempt = 0;; ++attempt) {
      set_ray(rh.ray, q, tnear, 0);
      rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene_, &ctx.rtc, &rh);
      Hit h;
      if (finish(ctx, q, rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, 0, h) || attempt == 3) return h;
      if (!(rh.ray.tfar < INFINITY)) return h;
      tnear = std::nextafter(rh.ray.tfar, INFINITY);  // a float hit behind tmin in doubles: go on
    }
  }

  bool occluded(const RayQuery& q, AccelCounters* c) const override {
    if (c) ++c->rays;
    Context ctx;
    init(ctx, &q, false, false);
    // Embree's float interval is closed and rounded: widen it by 2^-20 and let the filter decide
    // each candidate in doubles against the open (tmin, tmax). One filter call per candidate hit;
    // the first accepted ends the traversal.
    ctx.rtc.filter = &occlusion_filter;
    RTCRay ray;
    set_ray(ray, q, down(std::max(0.0, q.tmin) * (1 - 0x1p-20)), 0);
    ray.tfar = up(q.tmax * (1 + 0x1p-20));
    rtcOccluded1(scene_, &ctx.rtc, &ray);
    return ray.tfar == -INFINITY;
  }

  void closest_n(const RayQuery* q, Hit* h, int n, AccelCounters* c) const override {
    if (c) c->rays += n;
    if (batch_ == 1) {
      for (int i = 0; i < n; ++i) h[i] = closest(q[i], nullptr);
      return;
    }
    const int mode = batch_ < 0 ? native_ : batch_;
    const int w = mode == 0 ? kMaxBatch : mode;
    for (int s = 0; s < n; s += w) {
      const int m = std::min(w, n - s);
      if (batch_ < 0 && !coherent(q + s, m)) {
        for (int i = s; i < s + m; ++i) h[i] = closest(q[i], nullptr);
        continue;
      }
      switch (mode) {
        case 0: stream(q + s, h + s, m); break;
        case 4: packet<4>(q + s, h + s, m, &rtcIntersect4); break;
        case 16: packet<16>(q + s, h + s, m, &rtcIntersect16); break;
        default: packet<8>(q + s, h + s, m, &rtcIntersect8); break;
      }
    }
  }

 private:
  // Coherent enough for packets: one origin (a perspective camera's rays) or one direction (a
  // parallel camera's). Measured (docs/accel.md): packets of 8 give 1.9× rtcIntersect1 on
  // primary rays, and 0.3× on random ones.
  static bool coherent(const RayQuery* q, int m) {
    bool same_o = true, same_d = true;
    for (int i = 1; i < m && (same_o || same_d); ++i) same_o &= q[i].o == q[0].o, same_d &= q[i].d == q[0].d;
    return same_o || same_d;
  }

  void init(Context& ctx, const RayQuery* q, bool skip, bool coherent) const {
    rtcInitIntersectContext(&ctx.rtc);
    ctx.rtc.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    ctx.rtc.filter = skip ? &skip_face_filter : nullptr;
    ctx.queries = q;
    ctx.g = &g_;
  }

  static void set_ray(RTCRay& r, const RayQuery& q, float tnear, unsigned id) {
    r.org_x = static_cast<float>(q.o[0]), r.org_y = static_cast<float>(q.o[1]), r.org_z = static_cast<float>(q.o[2]);
    r.dir_x = static_cast<float>(q.d[0]), r.dir_y = static_cast<float>(q.d[1]), r.dir_z = static_cast<float>(q.d[2]);
    r.tnear = tnear;
    r.tfar = up(q.tmax);
    r.time = 0;
    r.mask = 0xFFFFFFFFu;
    r.id = id;
    r.flags = 0;
  }

  // Embree's answer for ray `id` of ctx → h. \returns false for a float hit that is at or
  // before tmin in doubles (the caller re-issues the ray beyond it).
  bool finish(const Context& ctx, const RayQuery& q, float tfar, unsigned geom, unsigned prim, float u, float v,
              unsigned id, Hit& h) const {
    h = Hit{};
    if (geom == RTC_INVALID_GEOMETRY_ID) return true;
    if (geom == surface_geom_) {
      h.t = ctx.surface_t[id];
      h.surface = static_cast<int>(prim);
      return true;
    }
    const double t = plane_t(g_, prim, q, tfar);
    if (!(t > q.tmin)) return false;
    if (!(t < q.tmax)) return true;
    h.t = t;
    h.face = g_.triangles[prim].face;
    h.u = u, h.v = v;
    return true;
  }

  template <int N, class P>
  void packet(const RayQuery* q, Hit* h, int m, void (*fn)(const int*, RTCScene, RTCIntersectContext*, P*)) const {
    static_assert(sizeof(P) == sizeof(RTCRayHitNt<N>), "Embree's packet layout");
    Context ctx;
    bool skip = false;
    for (int i = 0; i < m; ++i) skip |= q[i].skip_face >= 0;
    init(ctx, q, skip, true);
    alignas(64) RTCRayHitNt<N> p;
    alignas(64) int valid[N];
    for (int k = 0; k < N; ++k) {
      RTCRay r;
      if (k < m) set_ray(r, q[k], down(std::max(0.0, q[k].tmin)), static_cast<unsigned>(k));
      else set_ray(r, RayQuery{}, 1, 0), r.tfar = 0;  // a well-formed empty lane (see ray_sampled.cpp)
      valid[k] = k < m ? -1 : 0;
      p.ray.org_x[k] = r.org_x, p.ray.org_y[k] = r.org_y, p.ray.org_z[k] = r.org_z, p.ray.tnear[k] = r.tnear;
      p.ray.dir_x[k] = r.dir_x, p.ray.dir_y[k] = r.dir_y, p.ray.dir_z[k] = r.dir_z, p.ray.time[k] = 0;
      p.ray.tfar[k] = r.tfar, p.ray.mask[k] = r.mask, p.ray.id[k] = r.id, p.ray.flags[k] = 0;
      p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    fn(valid, scene_, &ctx.rtc, reinterpret_cast<P*>(&p));
    for (int k = 0; k < m; ++k)
      if (!finish(ctx, q[k], p.ray.tfar[k], p.hit.geomID[k], p.hit.primID[k], p.hit.u[k], p.hit.v[k],
                  static_cast<unsigned>(k), h[k]))
        h[k] = closest(q[k], nullptr);  // rare: the single-ray path re-issues it
  }
  void stream(const RayQuery* q, Hit* h, int m) const {
    Context ctx;
    bool skip = false;
    for (int i = 0; i < m; ++i) skip |= q[i].skip_face >= 0;
    init(ctx, q, skip, true);
    RTCRayHit rh[kMaxBatch];
    for (int k = 0; k < m; ++k) {
      set_ray(rh[k].ray, q[k], down(std::max(0.0, q[k].tmin)), static_cast<unsigned>(k));
      rh[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect1M(scene_, &ctx.rtc, rh, static_cast<unsigned>(m), sizeof(RTCRayHit));
    for (int k = 0; k < m; ++k)
      if (!finish(ctx, q[k], rh[k].ray.tfar, rh[k].hit.geomID, rh[k].hit.primID, rh[k].hit.u, rh[k].hit.v,
                  static_cast<unsigned>(k), h[k]))
        h[k] = closest(q[k], nullptr);
  }

  const TraceGeometry& g_;
  RTCScene scene_ = nullptr;
  unsigned tri_geom_ = RTC_INVALID_GEOMETRY_ID, surface_geom_ = RTC_INVALID_GEOMETRY_ID;
  int native_ = 1;  ///< the device's native packet width
  /// closest_n: −1 (auto: native packets for coherent groups, else rtcIntersect1), 1
  /// (rtcIntersect1), 4 / 8 / 16 (packets), 0 (rtcIntersect1M)
  int batch_ = -1;
};

}  // namespace

std::unique_ptr<Accel> make_embree(const TraceGeometry& g) { return std::make_unique<EmbreeAccel>(g); }

void set_embree_batch(Accel& a, int batch) {
  if (auto* e = dynamic_cast<EmbreeAccel*>(&a)) e->set_batch(batch);
}

}  // namespace sciagraph::trace::detail

#else

namespace sciagraph::trace::detail {
void set_embree_batch(Accel&, int) {}
}  // namespace sciagraph::trace::detail

#endif  // SCIAGRAPH_HAS_EMBREE
