// The ray tracer (trace/tracer.h): the binary ray tree of the lecture, shaded with the raster back
// end's lighting models and textures.
#include "sciagraph/trace/tracer.h"

#include "sciagraph/core/error.h"
#include "sciagraph/shade/lighting.h"
#include "sciagraph/shade/pixel_camera.h"
#include "sciagraph/shade/texture.h"
#include "sciagraph/view/camera.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

namespace sciagraph::trace {

using shade::LightSample;
using shade::Rgb;
using shade::SurfacePoint;

Vec3 reflect(const Vec3& d, const Vec3& n) { return d - 2 * d.dot(n) * n; }

bool refract(const Vec3& d, const Vec3& n, double n1, double n2, Vec3& out) {
  const double eta = n1 / n2;
  const double cos_i = -d.dot(n);
  const double sin2_t = eta * eta * std::max(0.0, 1 - cos_i * cos_i);
  if (sin2_t > 1) return false;
  const double cos_t = std::sqrt(1 - sin2_t);
  out = eta * d + (eta * cos_i - cos_t) * n;
  return true;
}

long long TraceStats::rays() const {
  long long s = 0;
  for (long long r : rays_per_level) s += r;
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 to_vec(const Point3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }
Vec3 to_vec(const Vector3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }
Vec3 unit(const Vec3& v) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : v;
}

// A face in doubles (the threads read only these).
struct FaceT {
  Vec3 n{0, 0, 1};  // unit front normal
  double c = 0;     // n·X on the face's plane
  double c_tol = 0; // the rounding of n·X − c at the face's points (see on_plane)
  bool cull_back = false;  // an opaque one-sided face of a closed solid: its back is never seen
  // ... and never shadows: a closed solid that bounds a volume (Solid::encloses), as the light pass
  // (a self-intersecting or inside-out "closed" solid's back faces occlude there).
  bool cull_back_shadow = false;
  const Material* mat = nullptr;
  bool two_sided = false;
  bool textured = false;
  shade::FaceUv uv;
};

// The transmitted direction at an interface of index r, the ray arriving on the front (entering:
// 1 → r) or the back (leaving: r → 1) with nv the normal on its side: unbent for r = 1 (a thin
// sheet), Snell's otherwise; false under total internal reflection.
bool transmitted(const Vec3& d, const Vec3& nv, bool front, double r, Vec3& dt) {
  if (r == 1.0) {
    dt = d;
    return true;
  }
  return refract(d, nv, front ? 1.0 : r, front ? r : 1.0, dt);
}

// Per-thread tallies, summed at the end.
struct Tally {
  std::vector<long long> rays;
  long long shadow = 0, pruned_depth = 0, pruned_weight = 0, tir = 0, surface_hits = 0, face_hits = 0, misses = 0;
  AccelCounters accel;
};

// What the primary ray of a pixel centre saw (TraceResult::face / lit).
struct Primary {
  int face = -1;
  std::uint32_t lit = 0;
};

struct Tracer {
  const Scene& scene;
  const TraceOptions& opt;
  const shade::Textures* textures;
  std::unique_ptr<SurfaceSet> surfaces;
  TraceGeometry geometry;
  std::unique_ptr<Accel> accel;
  shade::PixelCamera pc;
  shade::LightingSettings set;
  std::vector<FaceT> faces;
  std::vector<shade::LightD> lights;
  Rgb background{1, 1, 1};
  bool any_transparent = false;
  double parallel_back = 0;  // parallel cameras: how far behind the window plane rays start
  int W = 0, H = 0, n = 1;

  Tracer(const Scene& s, const Camera* camera, const TraceOptions& o, const shade::Textures* t)
      : scene(s), opt(o), textures(t) {
    n = o.samples;
    if (camera) {
      pc = shade::PixelCamera(*camera, o.samples);
      W = camera->width;
      H = camera->height;
    }
    set.ambient = o.ambient >= 0 ? o.ambient : s.ambient;
    set.d0 = o.d0 >= 0 ? o.d0 : s.d0;
    set.attenuation = o.attenuation;
    for (int c = 0; c < 3; ++c) background[c] = shade::srgb_decode(o.background[static_cast<std::size_t>(c)] / 255.0);
    prepare_faces();
    prepare_lights();
  }

  bool uses_textures(const Material& m) const { return opt.textures && textures && shade::Textures::any(m); }

  void prepare_faces() {
    faces.resize(scene.faces.size());
    for (std::size_t i = 0; i < scene.faces.size(); ++i) {
      const Face& f = scene.faces[i];
      FaceT& ft = faces[i];
      ft.n = unit(to_vec(f.normal));
      ft.c = ft.n.dot(to_vec(f.vertices[0]));
      double extent = 0;
      for (const Point3& p : f.vertices) extent = std::max(extent, to_vec(p).lpNorm<Eigen::Infinity>());
      ft.c_tol = 1e-12 * (extent + 1);
      ft.mat = &scene.material_of(f);
      ft.two_sided = ft.mat->two_sided;
      ft.textured = uses_textures(*ft.mat);
      const Solid& solid = scene.solids[static_cast<std::size_t>(f.solid)];
      ft.cull_back = !ft.two_sided && ft.mat->kp <= 0 && solid.closed;
      ft.cull_back_shadow = ft.cull_back && solid.encloses;
      if (ft.textured) ft.uv = shade::fit_face_uv(f);
      any_transparent = any_transparent || ft.mat->kp > 0 ||
                        (ft.textured && std::any_of(ft.mat->textures.begin(), ft.mat->textures.end(), [](const TextureSpec& ts) {
                          return ts.target == "kp" || ts.target == "opacity";
                        }));
    }
    for (const AlgebraicSurface& a : scene.surfaces) any_transparent = any_transparent || a.material.kp > 0;
  }

  void prepare_lights() {
    for (const Light& l : scene.lights) lights.push_back(shade::light_in_doubles(l));
  }


  // The scene's box: faces and the surfaces' own bounds (those without one are clipped to it).
  std::array<double, 6> scene_box() const {
    std::array<double, 6> b{kInf, kInf, kInf, -kInf, -kInf, -kInf};
    auto add = [&](const Vec3& p) {
      for (int k = 0; k < 3; ++k) {
        b[static_cast<std::size_t>(k)] = std::min(b[static_cast<std::size_t>(k)], p[k]);
        b[static_cast<std::size_t>(k + 3)] = std::max(b[static_cast<std::size_t>(k + 3)], p[k]);
      }
    };
    for (const Face& f : scene.faces) {
      if (scene.meshes[static_cast<std::size_t>(f.mesh_id)].surface >= 0) continue;
      add(Vec3(f.bbox[0], f.bbox[1], f.bbox[2]));
      add(Vec3(f.bbox[3], f.bbox[4], f.bbox[5]));
    }
    for (const AlgebraicSurface& a : scene.surfaces) {
      if (a.bound == AlgebraicSurface::Bound::Box) {
        add(Vec3(a.box_lo[0], a.box_lo[1], a.box_lo[2]));
        add(Vec3(a.box_hi[0], a.box_hi[1], a.box_hi[2]));
      } else if (a.bound == AlgebraicSurface::Bound::Sphere) {
        const Vec3 c(a.centre[0], a.centre[1], a.centre[2]);
        add(c - Vec3::Constant(a.radius));
        add(c + Vec3::Constant(a.radius));
      }
    }
    if (!(b[0] <= b[3])) b = {-1, -1, -1, 1, 1, 1};
    return b;
  }

  void build(TraceStats& st) {
    const auto t0 = Clock::now();
    const std::array<double, 6> box = scene_box();
    if (!scene.surfaces.empty()) surfaces = std::make_unique<SurfaceSet>(scene.surfaces, box);
    geometry = make_geometry(scene, surfaces.get());
    accel = make_accel(opt.accel, geometry);
    const Vec3 lo(box[0], box[1], box[2]), hi(box[3], box[4], box[5]);
    if (W > 0 && !pc.perspective) {
      // A parallel camera sees the whole line of sight (every t): start the rays behind the box.
      const Vec3 o0 = pc.base;
      parallel_back = (o0 - 0.5 * (lo + hi)).norm() + 0.5 * (hi - lo).norm() + 1;
    }
    st.seconds_build = since(t0);
  }

  // Does point X lie on face f's plane, to within the rounding of a hit point there?
  // (c_tol: 1e-12 of the coordinates' magnitude, some 4,000 roundings of the hit point o + t·d and
  // of n·X.)
  bool on_plane(const FaceT& f, const Vec3& X) const { return std::abs(f.n.dot(X) - f.c) <= f.c_tol; }

  // Where a secondary ray starts: the point and the normal of the face (or surface) it leaves.
  struct Origin {
    Vec3 p, n;
  };
  Origin origin_of(const Vec3& X, const Hit& h) const {
    return {X, h.face >= 0 ? faces[static_cast<std::size_t>(h.face)].n : surfaces->normal(h.surface, X)};
  }

  // The closest hit that counts: past the back faces of closed opaque solids (never the first
  // thing seen or an occluder, as in the exact passes) and, for a ray leaving a surface point, past
  // the root at its origin on a neighbouring face: a ray from X meets the plane of a face G that
  // holds X only at X itself, and when it leaves G's plane to the same side as it leaves its
  // origin face's (d·n_G and d·n_F of one sign: coplanar neighbours across an edge, faces meeting
  // at a vertex) it enters neither — that hit is dropped, as the origin face itself is skipped.
  // A ray that leaves its face into the front of a face touching it (a glass block standing on
  // the floor: out of the block's bottom, into the floor) keeps the hit at its origin.
  Hit closest(RayQuery q, const Origin* origin, Tally& tl, bool shadow = false) const {
    const double dn_origin = origin ? q.d.dot(origin->n) : 0;
    for (int guard = 0;; ++guard) {
      const Hit h = accel->closest(q, &tl.accel);
      if (!h.hit() || h.face < 0 || guard > 64) return h;
      const FaceT& f = faces[static_cast<std::size_t>(h.face)];
      const double dn = q.d.dot(f.n);
      const bool culled = (shadow ? f.cull_back_shadow : f.cull_back) && dn > 0;
      const bool at_origin = origin && ((dn > 0 && dn_origin > 0) || (dn < 0 && dn_origin < 0)) && on_plane(f, origin->p);
      if (!culled && !at_origin) return h;
      q.tmin = h.t;
    }
  }

  const Material& material_of(const Hit& h) const {
    return h.face >= 0 ? *faces[static_cast<std::size_t>(h.face)].mat : surfaces->surface(h.surface).material;
  }

  // Fraction of light `li` reaching X (leaving the hit `from`): 0 behind an opaque face, the
  // product of kp of the transparent ones crossed.
  double transmission(const Vec3& X, const Hit& from, const shade::LightD& L, Tally& tl) const {
    RayQuery q;
    q.o = X;
    q.skip_face = from.face;
    q.origin_surface = from.surface;
    if (L.sun) {
      q.d = L.l;
      q.tmax = kInf;
    } else {
      q.d = L.position - X;
      q.tmax = 1;
    }
    ++tl.shadow;
    // Opaque scenes: the any-hit query, confirmed by the filtered closest hit when it says blocked.
    if (!any_transparent && !accel->occluded(q, &tl.accel)) return 1.0;
    double T = 1;
    Origin origin = origin_of(X, from);
    for (int guard = 0; guard < 1000; ++guard) {
      const Hit h = closest(q, &origin, tl, true);
      if (!h.hit()) return T;
      const double kp = material_of(h).kp;
      if (kp <= 0) return 0;
      T *= kp;
      // Go on from the crossing: the remaining segment toward the light.
      const Vec3 Y = q.o + h.t * q.d;
      origin = origin_of(Y, h);
      q.o = Y;
      q.skip_face = h.face;
      q.origin_surface = h.surface;
      if (L.sun) {
        q.tmax = kInf;
      } else {
        q.d = L.position - Y;
        q.tmax = 1;
      }
      ++tl.shadow;
    }
    return T;
  }

  // Radiance along the ray (o, unit d) of tree level `depth` and weight `weight`; `prim` (primary
  // rays only) receives the hit face and lit flags; `pruned` sums the weights of branches not cast.
  Rgb radiance(const RayQuery& q, int depth, double weight, Tally& tl, double& pruned, Primary* prim,
               const Vec3* dpdx_dir = nullptr, const Vec3* dpdy_dir = nullptr, const Origin* origin = nullptr) const {
    ++tl.rays[static_cast<std::size_t>(depth)];
    const Hit h = closest(q, origin, tl);
    if (!h.hit()) {
      ++tl.misses;
      return background;
    }
    const Vec3 X = q.o + h.t * q.d;
    Vec3 ng;  // geometric normal, front / outward
    const Material* mat;
    const FaceT* ft = nullptr;
    if (h.face >= 0) {
      ++tl.face_hits;
      ft = &faces[static_cast<std::size_t>(h.face)];
      ng = ft->n;
      mat = ft->mat;
    } else {
      ++tl.surface_hits;
      ng = surfaces->normal(h.surface, X);
      mat = &surfaces->surface(h.surface).material;
    }
    const double dn = q.d.dot(ng);
    const bool front = dn < 0;
    const Vec3 nv = front ? ng : Vec3(-ng);  // on the side the ray comes from
    SurfacePoint s = shade::surface_from(*mat);
    s.p = X;
    s.n = nv;
    s.e = -q.d;
    if (uses_textures(*mat)) {
      shade::TextureQuery tq;
      tq.p = X;
      tq.n = nv;
      if (ft) {
        tq.face = &scene.faces[static_cast<std::size_t>(h.face)];
        tq.uv = &ft->uv;
      }
      // Primary rays: the footprint from the neighbouring pixels' rays met with the tangent plane.
      if (dpdx_dir && dpdy_dir) {
        auto on_plane = [&](const Vec3& dir) -> Vec3 {
          const double den = dir.dot(ng);
          if (std::abs(den) < 1e-300) return Vec3::Zero();
          const double t = (X - q.o).dot(ng) / den;
          return q.o + t * dir - X;
        };
        tq.dpdx = on_plane(*dpdx_dir);
        tq.dpdy = on_plane(*dpdy_dir);
      }
      textures->apply(*mat, tq, s);
    }
    // Local shading: ambient + each light's term scaled by its shadow ray's transmission.
    Rgb I0 = shade::ambient_term(s, set);
    std::uint32_t lit = 0;
    for (std::size_t li = 0; li < lights.size(); ++li) {
      const shade::LightD& L = lights[li];
      LightSample ls = shade::sample_light(L, X);
      const double nl = ls.l.dot(ng);
      // The exact passes' rule: a one-sided face is lit only on its front; a two-sided one on
      // either side.
      // A surface is lit on the side the ray sees.
      const bool faces_light = !ft ? ls.l.dot(s.n) > 0 : !ft->two_sided ? nl > 0 : nl != 0;
      const bool contributes = ls.l.dot(s.n) > 0;
      if (!faces_light || !(contributes || prim)) continue;
      const double T = transmission(X, h, L, tl);
      if (T <= 0) continue;
      if (li < 32) lit |= 1u << li;
      if (!contributes) continue;
      ls.radiance *= T;
      I0 += shade::light_term(s, ls, set);
    }
    if (prim) {
      prim->face = h.face < 0 ? -2 : front || ft->two_sided ? h.face : -1;
      prim->lit = prim->face >= 0 ? lit : 0;
    }
    // The tree: I = (1 − kp)((1 − μ) I0 + μ I_r) + kp (F I_r + (1 − F) I_t).
    const double kp = std::clamp(s.kp, 0.0, 1.0), mu = std::clamp(mat->mirror, 0.0, 1.0);
    if (kp <= 0 && mu <= 0) return I0;
    const double r = mat->refractive_index;
    double F = 0;
    Vec3 dt;
    bool can_refract = true;
    if (kp > 0) {
      const double eta = front ? r : 1.0 / r;  // n2 / n1 at the interface
      F = r == 1.0 ? 0.0 : shade::fresnel_dielectric(std::min(1.0, -q.d.dot(nv)), eta);
      can_refract = transmitted(q.d, nv, front, r, dt);
      if (!can_refract) {
        F = 1;
        ++tl.tir;
      }
    }
    const double wl = (1 - kp) * (1 - mu), wr = (1 - kp) * mu + kp * F, wt = kp * (1 - F);
    Rgb I = wl * I0;
    auto child = [&](double w, const Vec3& dir) {
      if (w <= 0) return;
      const double cw = weight * w;
      if (depth + 1 > opt.max_depth) {
        ++tl.pruned_depth;
        pruned += cw;
        return;
      }
      if (cw < opt.min_weight) {
        ++tl.pruned_weight;
        pruned += cw;
        return;
      }
      RayQuery c;
      c.o = X;
      c.d = unit(dir);
      c.tmin = 0;
      c.tmax = kInf;
      c.skip_face = h.face;
      c.origin_surface = h.surface;
      const Origin org{X, ng};
      I += w * radiance(c, depth + 1, cw, tl, pruned, nullptr, nullptr, nullptr, &org);
    };
    child(wr, reflect(q.d, nv));
    if (can_refract) child(wt, dt);
    return I;
  }

  // The transmitted branch from (o, d) (transmitted_path).
  std::vector<PathPoint> path(const Vec3& o, const Vec3& d, int max_hits) const {
    std::vector<PathPoint> out;
    RayQuery q;
    q.o = o;
    q.d = unit(d);
    Tally tl;
    Origin org;
    for (int k = 0; k < max_hits; ++k) {
      const Hit h = closest(q, k > 0 ? &org : nullptr, tl);
      if (!h.hit()) break;
      PathPoint pp;
      pp.p = q.o + h.t * q.d;
      pp.face = h.face;
      pp.surface = h.surface;
      const Vec3 ng = h.face >= 0 ? faces[static_cast<std::size_t>(h.face)].n : surfaces->normal(h.surface, pp.p);
      const bool front = q.d.dot(ng) < 0;
      const Vec3 nv = front ? ng : Vec3(-ng);
      const Material& m = material_of(h);
      pp.d_out = q.d;
      if (m.kp <= 0) {
        out.push_back(pp);
        break;
      }
      Vec3 dt;
      if (!transmitted(q.d, nv, front, m.refractive_index, dt)) {
        pp.tir = true;
        dt = reflect(q.d, nv);
      }
      pp.d_out = unit(dt);
      out.push_back(pp);
      org = {pp.p, ng};
      q.o = pp.p;
      q.d = pp.d_out;
      q.skip_face = h.face;
      q.origin_surface = h.surface;
    }
    return out;
  }

  // Largest radiance a ray can carry: the local terms' bound (weights sum to 1 down the tree).
  double local_bound() const {
    double best = background.maxCoeff();
    auto of = [&](const Material& m) {
      const double C = std::max({m.color[0], m.color[1], m.color[2]});
      const double S = std::max({m.specular_color[0], m.specular_color[1], m.specular_color[2]});
      double v = m.kt * set.ambient * C;
      double kz = m.kz;
      if (m.specular == Material::Specular::TorranceSparrow && m.kz > 0) return kInf;
      if (m.k_psi != Material::KPsi::Constant && m.kz > 0) {
        const double f0 = shade::fresnel_dielectric(1.0, m.refractive_index);
        kz = f0 > 0 ? m.kz / f0 : m.kz;
      }
      for (const shade::LightD& L : lights) {
        const double a = L.sun ? 1.0 : set.attenuation == shade::Attenuation::Linear ? set.d0 : 0.0;
        if (a <= 0 && !L.sun) return kInf;
        v += L.radiance.maxCoeff() * (m.kr * C + kz * S) / a;
      }
      best = std::max(best, v);
      return v;
    };
    double worst = 0;
    for (const Mesh& m : scene.meshes) worst = std::max(worst, of(m.material));
    for (const Material& m : scene.materials) worst = std::max(worst, of(m));
    for (const AlgebraicSurface& a : scene.surfaces) worst = std::max(worst, of(a.material));
    return std::max(best, worst);
  }

  void run(TraceResult& res) {
    TraceStats& st = res.stats;
    const auto t0 = Clock::now();
    res.image.width = W;
    res.image.height = H;
    res.image.rgb.assign(static_cast<std::size_t>(W) * H * 3, 0.f);
    res.pruned.assign(static_cast<std::size_t>(W) * H, 0.f);
    if (opt.record) {
      res.face.assign(static_cast<std::size_t>(W) * H, -1);
      res.lit.assign(static_cast<std::size_t>(W) * H, 0);
    }
    int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    constexpr int kBand = 8;
    const int bands = (H + kBand - 1) / kBand;
    threads = std::max(1, std::min(threads, bands));
    std::atomic<int> next{0};
    std::vector<Tally> tallies(static_cast<std::size_t>(threads));
    std::vector<double> max_pruned(static_cast<std::size_t>(threads), 0.0);
    const double inv = 1.0 / (n * n);
    auto work = [&](int ti) {
      Tally& tl = tallies[static_cast<std::size_t>(ti)];
      tl.rays.assign(static_cast<std::size_t>(opt.max_depth) + 1, 0);
      for (int b = next++; b < bands; b = next++) {
        for (int y = b * kBand; y < std::min(H, (b + 1) * kBand); ++y)
          for (int x = 0; x < W; ++x) {
            Rgb sum(0, 0, 0);
            double pruned = 0;
            const bool centre_ray = opt.record && n % 2 == 0;  // an even grid has no sample at the centre
            Primary prim;
            for (int sy = 0; sy < n; ++sy)
              for (int sx = 0; sx < n; ++sx) {
                const double px = x * n + sx + 0.5, py = y * n + sy + 0.5;
                const bool is_centre = opt.record && !centre_ray && 2 * sx + 1 == n && 2 * sy + 1 == n;
                sum += primary(px, py, tl, pruned, is_centre ? &prim : nullptr);
              }
            if (centre_ray) {
              double ignored = 0;
              Tally scratch;
              scratch.rays.assign(static_cast<std::size_t>(opt.max_depth) + 1, 0);
              primary((x + 0.5) * n, (y + 0.5) * n, scratch, ignored, &prim);
            }
            const std::size_t k = static_cast<std::size_t>(y) * W + x;
            for (int c = 0; c < 3; ++c) res.image.rgb[k * 3 + static_cast<std::size_t>(c)] = static_cast<float>(sum[c] * inv);
            res.pruned[k] = static_cast<float>(pruned * inv);
            max_pruned[static_cast<std::size_t>(ti)] = std::max(max_pruned[static_cast<std::size_t>(ti)], pruned * inv);
            if (opt.record) {
              res.face[k] = prim.face;
              res.lit[k] = prim.lit;
            }
          }
      }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work, i);
    work(0);
    for (auto& t : pool) t.join();
    st.rays_per_level.assign(static_cast<std::size_t>(opt.max_depth) + 1, 0);
    for (std::size_t i = 0; i < tallies.size(); ++i) {
      const Tally& tl = tallies[i];
      for (std::size_t l = 0; l < tl.rays.size(); ++l) st.rays_per_level[l] += tl.rays[l];
      st.shadow_rays += tl.shadow;
      st.pruned_depth += tl.pruned_depth;
      st.pruned_weight += tl.pruned_weight;
      st.total_internal_reflections += tl.tir;
      st.surface_hits += tl.surface_hits;
      st.face_hits += tl.face_hits;
      st.misses += tl.misses;
      st.accel += tl.accel;
      st.max_pruned_weight = std::max(st.max_pruned_weight, max_pruned[i]);
    }
    st.threads = threads;
    st.max_local_radiance = local_bound();
    st.seconds_trace = since(t0);
  }

  // The primary ray through pixel point (px, py) of the n-times finer grid.
  Rgb primary(double px, double py, Tally& tl, double& pruned, Primary* prim) const {
    Vec3 o, d, dx, dy, o2;
    pc.ray(px, py, o, d);
    RayQuery q;
    q.d = unit(d);
    q.o = pc.perspective ? o : Vec3(o - parallel_back * q.d);
    q.tmin = 0;
    q.tmax = kInf;
    if (!pc.perspective) return radiance(q, 0, 1.0, tl, pruned, prim);
    // Ray differentials for the texture footprint: the rays one camera pixel over.
    pc.ray(px + n, py, o2, dx);
    pc.ray(px, py + n, o2, dy);
    return radiance(q, 0, 1.0, tl, pruned, prim, &dx, &dy);
  }
};

}  // namespace

std::vector<PathPoint> transmitted_path(const Scene& scene, const Vec3& o, const Vec3& d, int max_hits, AccelKind accel) {
  TraceOptions opt;
  opt.accel = accel;
  Tracer tr(scene, nullptr, opt, nullptr);
  TraceStats st;
  tr.build(st);
  return tr.path(o, d, max_hits);
}

TraceResult trace(const Scene& scene, const Camera& camera, const TraceOptions& opt, const shade::Textures* textures) {
  const auto t0 = Clock::now();
  if (opt.samples < 1 || opt.samples > 16) throw InputError("", "samples", "must be 1..16, got " + std::to_string(opt.samples));
  if (opt.max_depth < 0 || opt.max_depth > 64) throw InputError("", "depth", "must be 0..64, got " + std::to_string(opt.max_depth));
  if (!(opt.min_weight >= 0 && opt.min_weight <= 1))
    throw InputError("", "min-weight", "must be in [0, 1], got " + std::to_string(opt.min_weight));
  if (opt.threads < 0) throw InputError("", "threads", "must be >= 0");
  if (scene.lights.size() > 32 && opt.record)
    throw InputError("", "lights", "at most 32 lights are recorded per pixel (" + std::to_string(scene.lights.size()) + " given)");
  TraceResult res;
  Tracer tr(scene, &camera, opt, textures);
  tr.build(res.stats);
  tr.run(res);
  res.stats.seconds_total = since(t0);
  return res;
}

}  // namespace sciagraph::trace
