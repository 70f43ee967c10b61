// Ray-sampled shadows (baselines.h): G×G grid samples per face, one shadow ray each, through
// Embree (packets of 16, rtcOccluded16) when the build has it, else through the own BVH.
//
// Self-hits. A shadow ray from p on face i must not count face i itself: every triangle knows
// its face (Embree: primID → face through `prim_face`; the ray's `id` holds i; an occlusion
// filter rejects hits with face == id), so no part of face i, on whichever side and however
// rounded, can occlude its own samples. Other faces through p (a face touching the receiver
// along the ray's start) are skipped by starting the ray at tnear = origin_epsilon (2^-20 of the
// scene's size; detail::origin_epsilon): the exact semantics' open segment, with a margin for
// the float coordinates Embree stores. A sun ray ends at 2·diagonal + ε (it has left the scene's
// box by then); a point-light segment p + t·(light − p) runs over (ε/|light − p|, 1 − ε/|light − p|).
// The method is single-threaded (Embree's device too: "threads=1"), like the other baselines.
#include "baselines/bvh.h"
#include "baselines/sampling.h"

#include "sciagraph/baselines/baselines.h"

#include <stdexcept>

#ifdef SCIAGRAPH_HAS_EMBREE
#include <embree3/rtcore.h>
#endif

namespace sciagraph::baselines {

using namespace detail;

bool have_embree() {
#ifdef SCIAGRAPH_HAS_EMBREE
  return true;
#else
  return false;
#endif
}

namespace {

class RaySampled final : public Method {
 public:
  RaySampled(int grid, bool embree) : g_(std::max(1, grid)), embree_(embree && have_embree()) {}
  ~RaySampled() override {
    release_scene();
#ifdef SCIAGRAPH_HAS_EMBREE
    if (device_) rtcReleaseDevice(device_);
#endif
  }

  std::string name() const override { return "ray-sampled"; }
  std::string parameter() const override { return "G=" + std::to_string(g_); }
  double parameter_value() const override { return g_; }
  std::string engine() const override {
#ifdef SCIAGRAPH_HAS_EMBREE
    if (embree_) return "embree " RTC_VERSION_STRING;
#endif
    return "bvh";
  }

  void run(const Scene&, const FloatScene& fs, const Light& light) override {
    fs_ = fs;
    light_ = to_float(light);
    eps_ = origin_epsilon(fs_);
    sun_tfar_ = 2 * scene_diagonal(fs_) + eps_;
    build();
    areas_.assign(fs_.faces.size(), 0.0);
    std::vector<Vec3d> pts;
    for (std::size_t i = 0; i < fs_.faces.size(); ++i) {
      const FloatFace& f = fs_.faces[i];
      if (attached_shadow(f, light_)) { areas_[i] = f.area; continue; }
      pts.clear();
      for_grid_points(f, g_, g_, [&](const Vec3d& p) { pts.push_back(p); });
      if (pts.empty()) pts.push_back(representative_point(f));
      areas_[i] = f.area * static_cast<double>(count_occluded(static_cast<int>(i), pts)) / pts.size();
    }
  }

  const std::vector<double>& shadow_areas() const override { return areas_; }

  bool in_shadow(int face, const Vec3d& p) const override {
    if (attached_shadow(fs_.faces[face], light_)) return true;
    return count_occluded(face, {p}) > 0;
  }

 private:
  // The ray from p toward the light: direction and parameter interval (see the file comment).
  struct Ray { Vec3d d; double tnear, tfar; };
  Ray ray_from(const Vec3d& p) const {
    if (light_.sun) return {light_.dir, eps_, sun_tfar_};
    const Vec3d d = sub(light_.pos, p);
    const double len = norm(d);
    return {d, eps_ / len, 1 - eps_ / len};
  }

  long long count_occluded(int face, const std::vector<Vec3d>& pts) const {
#ifdef SCIAGRAPH_HAS_EMBREE
    if (embree_) return count_embree(face, pts);
#endif
    long long n = 0;
    for (const Vec3d& p : pts) {
      const Ray r = ray_from(p);
      if (r.tnear < r.tfar && bvh_.occluded(p, r.d, r.tnear, r.tfar, face)) ++n;
    }
    return n;
  }

#ifdef SCIAGRAPH_HAS_EMBREE
  // Rejects a candidate hit on the ray's own face (ray.id = face index).
  static void skip_own_face(const RTCFilterFunctionNArguments* args) {
    const auto* prim_face = static_cast<const int*>(args->geometryUserPtr);
    for (unsigned k = 0; k < args->N; ++k) {
      if (args->valid[k] != -1) continue;
      const unsigned prim = RTCHitN_primID(args->hit, args->N, k);
      if (prim_face[prim] == static_cast<int>(RTCRayN_id(args->ray, args->N, k))) args->valid[k] = 0;
    }
  }

  long long count_embree(int face, const std::vector<Vec3d>& pts) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    long long n = 0;
    for (std::size_t s = 0; s < pts.size(); s += 16) {
      RTCRay16 rays;
      alignas(64) int valid[16];
      for (int k = 0; k < 16; ++k) {
        const std::size_t i = s + k;
        // An unused lane is a well-formed empty ray (tnear > tfar) too: without the 16-wide
        // kernels (AVX-512) Embree 3.13 runs rtcOccluded16 through its stream path, which ignores
        // `valid` and takes every lane with tnear <= tfar — uninitialised lanes then failed its
        // assertion `all(valid, ray.valid())` at random (a partial last packet of a face).
        valid[k] = 0;
        rays.org_x[k] = rays.org_y[k] = rays.org_z[k] = 0;
        rays.dir_x[k] = rays.dir_y[k] = 0;
        rays.dir_z[k] = 1;
        rays.tnear[k] = 1;
        rays.tfar[k] = 0;
        rays.time[k] = 0;
        rays.mask[k] = 0;
        rays.id[k] = 0;
        rays.flags[k] = 0;
        if (i >= pts.size()) continue;
        const Ray r = ray_from(pts[i]);
        if (!(r.tnear < r.tfar)) continue;
        valid[k] = -1;
        rays.org_x[k] = static_cast<float>(pts[i][0]);
        rays.org_y[k] = static_cast<float>(pts[i][1]);
        rays.org_z[k] = static_cast<float>(pts[i][2]);
        rays.dir_x[k] = static_cast<float>(r.d[0]);
        rays.dir_y[k] = static_cast<float>(r.d[1]);
        rays.dir_z[k] = static_cast<float>(r.d[2]);
        rays.tnear[k] = static_cast<float>(r.tnear);
        rays.tfar[k] = static_cast<float>(r.tfar);
        rays.time[k] = 0;
        rays.mask[k] = 0xFFFFFFFFu;
        rays.id[k] = static_cast<unsigned>(face);
        rays.flags[k] = 0;
      }
      rtcOccluded16(valid, scene_, &ctx, &rays);
      for (int k = 0; k < 16; ++k)
        if (valid[k] == -1 && rays.tfar[k] == -INFINITY) ++n;
    }
    return n;
  }
#endif

  void build() {
    release_scene();
#ifdef SCIAGRAPH_HAS_EMBREE
    if (embree_) {
      if (!device_) device_ = rtcNewDevice("threads=1");
      if (!device_)
        throw std::runtime_error("ray-sampled: Embree device: error " + std::to_string(rtcGetDeviceError(nullptr)));
      std::size_t nv = 0, nt = 0;
      for (const FloatFace& f : fs_.faces) nv += f.v.size(), nt += f.tris.size();
      scene_ = rtcNewScene(device_);
      rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
      rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
      if (nt == 0) {  // nothing can occlude: an empty scene
        rtcCommitScene(scene_);
        return;
      }
      RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                             3 * sizeof(float), nv));
      auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                3 * sizeof(unsigned), nt));
      prim_face_.clear();
      prim_face_.reserve(nt);
      unsigned base = 0;
      for (std::size_t i = 0; i < fs_.faces.size(); ++i) {
        const FloatFace& f = fs_.faces[i];
        for (const Vec3d& p : f.v)
          for (int k = 0; k < 3; ++k) *vb++ = static_cast<float>(p[k]);
        for (const auto& t : f.tris) {
          for (int k = 0; k < 3; ++k) *ib++ = base + static_cast<unsigned>(t[k]);
          prim_face_.push_back(static_cast<int>(i));
        }
        base += static_cast<unsigned>(f.v.size());
      }
      rtcSetGeometryUserData(geom, prim_face_.data());
      rtcSetGeometryOccludedFilterFunction(geom, &RaySampled::skip_own_face);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene_, geom);
      rtcReleaseGeometry(geom);
      rtcCommitScene(scene_);
      return;
    }
#endif
    bvh_.build(fs_);
  }

  // The previous run's RTCScene (one per run(); the device lives as long as the method).
  void release_scene() {
#ifdef SCIAGRAPH_HAS_EMBREE
    if (scene_) rtcReleaseScene(scene_), scene_ = nullptr;
#endif
  }

  int g_;
  bool embree_;
  FloatScene fs_;
  FloatLight light_;
  double eps_ = 0, sun_tfar_ = 0;
  Bvh bvh_;
  std::vector<double> areas_;
#ifdef SCIAGRAPH_HAS_EMBREE
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<int> prim_face_;  ///< face index of each Embree primitive (primID)
#endif
};

}  // namespace

std::unique_ptr<Method> make_ray_sampled(int grid, bool embree) {
  return std::make_unique<RaySampled>(grid, embree);
}

}  // namespace sciagraph::baselines
