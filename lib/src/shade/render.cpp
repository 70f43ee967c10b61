// render.cpp — the raster back end (see render.h).
//
// Prepare (this thread, the only place that reads exact numbers): per visible face its plane,
// unit normal on the viewer's side, centroid, material, fitted UV map and — for Gouraud / Phong —
// its rings projected to pixels (clipped to the eye's near side first) with per-corner attributes:
// Gouraud the ambient term and per light the diffuse and the specular term (colour factored out,
// so textures still modulate), Phong the corner normals; per region its rings in pixel doubles, its
// bounding rows and columns and its per-light factors (lit flag × transmission).
// Shade (threads over bands of 16 rows): per band, per region overlapping it, the coverage of
// each pixel of the region's box in the band — analytic (signed-area accumulation of the region's
// edges, then a prefix sum per row) or centre samples (the half-open even-odd rule) — and, per
// covered pixel, the region's shade at the pixel centre added with that weight; a running coverage
// per pixel gives the background its share. Overlays (transparent faces) come after, back to
// front, blended I = kp·Ib + (1 − kp)·I0 with their coverage. Supersampling renders n× larger with
// centre samples and box-filters n×n blocks.
#include "sciagraph/shade/render.h"

#include "sciagraph/core/error.h"
#include "sciagraph/render/shading.h"
#include "sciagraph/shade/lighting.h"
#include "sciagraph/shade/normals.h"
#include "sciagraph/shade/pixel_camera.h"
#include "sciagraph/shade/texture.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace sciagraph::shade {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using Pt = std::array<double, 2>;
using Ring = std::vector<Pt>;

Vec3 to_vec(const Point3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }
Vec3 to_vec(const Vector3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

// A visible face in doubles.
struct FaceD {
  int face = -1;
  const Material* mat = nullptr;
  Vec3 n;              // unit, on the viewer's side
  double plane = 0;    // n·X = plane on the face
  Vec3 centroid;
  bool textured = false;
  FaceUv uv;
  // Gouraud / Phong: the rings projected to pixels and per corner `stride` attributes.
  std::vector<Ring> rings;
  std::vector<std::vector<double>> attrs;  // per ring, stride values per corner
  int stride = 0;
  double ymin = 0, ymax = 0;
  // Flat, untextured: the light terms at the centroid (ambient, then per light).
  Rgb flat_ambient{0, 0, 0};
  std::vector<Rgb> flat_light;
};

struct RegionD {
  int face = -1;  // index into faces_d
  std::vector<Ring> rings;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixel box [x0, x1) × [y0, y1)
  std::vector<double> factor;          // per light: 0 shadow, 1 lit, kp… through glass
  bool constant = false;               // flat and untextured: one colour
  Rgb colour{0, 0, 0};
  double kp = 0;                       // overlays: the face's transparency
};

Vec3 unit(const Vec3& v) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : v;
}

// Sutherland–Hodgman in 3D against the half-space (X − eye)·f ≥ eps, attributes interpolated.
void clip_near(std::vector<Vec3>& pts, std::vector<double>& at, int stride, const Vec3& eye, const Vec3& f,
               double eps) {
  const std::size_t n = pts.size();
  if (n == 0) return;
  std::vector<Vec3> op;
  std::vector<double> oa;
  auto side = [&](const Vec3& p) { return (p - eye).dot(f) - eps; };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = (k + 1) % n;
    const double sa = side(pts[k]), sb = side(pts[j]);
    if (sa >= 0) {
      op.push_back(pts[k]);
      oa.insert(oa.end(), at.begin() + static_cast<long>(k * stride), at.begin() + static_cast<long>((k + 1) * stride));
    }
    if ((sa >= 0) != (sb >= 0)) {
      const double t = sa / (sa - sb);
      op.push_back(pts[k] + t * (pts[j] - pts[k]));
      for (int c = 0; c < stride; ++c)
        oa.push_back(at[k * stride + c] + t * (at[j * stride + c] - at[k * stride + c]));
    }
  }
  pts.swap(op);
  at.swap(oa);
}

// Coverage of a region's pixels in rows [r0, r1) of its box: analytic (signed area) into `acc`
// (row-major, width bw + 2, one row per band row), then prefix sums → coverage.
void accumulate_line(double x0, double y0, double x1, double y1, int bx, int r0, int r1, int bw,
                     std::vector<double>& acc) {
  if (y0 == y1) return;
  double dir = 1;
  if (y0 > y1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
    dir = -1;
  }
  const double dxdy = (x1 - x0) / (y1 - y0);
  const int ya = std::max(static_cast<int>(std::floor(y0)), r0);
  const int yb = std::min(static_cast<int>(std::ceil(y1)), r1);
  const int width = bw + 2;
  for (int y = ya; y < yb; ++y) {
    const double top = std::max(static_cast<double>(y), y0), bottom = std::min(static_cast<double>(y + 1), y1);
    const double dy = bottom - top;
    if (dy <= 0) continue;
    const double xa = x0 + (top - y0) * dxdy - bx, xb = x0 + (bottom - y0) * dxdy - bx;
    double* row = acc.data() + static_cast<std::size_t>(y - r0) * width;
    const double d = dy * dir;
    double lo = std::min(xa, xb), hi = std::max(xa, xb);
    lo = std::clamp(lo, 0.0, static_cast<double>(bw));
    hi = std::clamp(hi, 0.0, static_cast<double>(bw));
    const double lof = std::floor(lo);
    const int i0 = static_cast<int>(lof);
    const int i1 = static_cast<int>(std::ceil(hi));
    if (i1 <= i0 + 1) {
      // Within one column: the trapezoid's share of that pixel, the rest to the next.
      const double xm = 0.5 * (lo + hi) - lof;
      row[i0] += d * (1 - xm);
      row[i0 + 1] += d * xm;
    } else {
      const double s = 1 / (hi - lo);
      const double f0 = lo - lof;
      const double a0 = 0.5 * s * (1 - f0) * (1 - f0);
      const double f1 = hi - std::ceil(hi) + 1;
      const double am = 0.5 * s * f1 * f1;
      row[i0] += d * a0;
      if (i1 == i0 + 2) {
        row[i0 + 1] += d * (1 - a0 - am);
      } else {
        const double a1 = s * (1.5 - f0);
        row[i0 + 1] += d * (a1 - a0);
        for (int i = i0 + 2; i < i1 - 1; ++i) row[i] += d * s;
        const double a2 = a1 + (i1 - i0 - 3) * s;
        row[i1 - 1] += d * (1 - a2 - am);
      }
      row[i1] += d * am;
    }
  }
}

// Centre samples: coverage 1 at pixel centres inside the rings (even-odd, half-open).
void centre_coverage(const std::vector<Ring>& rings, int bx, int r0, int r1, int bw, std::vector<double>& cov) {
  std::vector<double> xs;
  for (int y = r0; y < r1; ++y) {
    const double yc = y + 0.5;
    xs.clear();
    for (const Ring& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Pt& a = r[k];
        const Pt& b = r[(k + 1) % r.size()];
        if ((a[1] <= yc) == (b[1] <= yc)) continue;
        xs.push_back(a[0] + (yc - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
      }
    std::sort(xs.begin(), xs.end());
    double* row = cov.data() + static_cast<std::size_t>(y - r0) * (bw + 2);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 = std::max(static_cast<int>(std::ceil(xs[k] - 0.5)) - bx, 0);
      const int c1 = std::min(static_cast<int>(std::ceil(xs[k + 1] - 0.5)) - bx, bw);
      for (int c = c0; c < c1; ++c) row[c] = 1;
    }
  }
}

// The crossings of a face's projected rings with the line y = yc, sorted by x, with attributes.
struct Crossing {
  double x;
  std::size_t at;  // offset into the crossing attribute buffer
};

class Interpolator {
 public:
  // Crossings of face fd at row centre yc (clamped into the face's rows); reuses the last row.
  void row(const FaceD& fd, int face_index, double yc) {
    if (face_index == face_ && yc == yc_) return;
    face_ = face_index;
    yc_ = yc;
    const double y = std::clamp(yc, fd.ymin + 1e-9 * (1 + std::abs(fd.ymin)), fd.ymax - 1e-9 * (1 + std::abs(fd.ymax)));
    xs_.clear();
    vals_.clear();
    stride_ = fd.stride;
    for (std::size_t ri = 0; ri < fd.rings.size(); ++ri) {
      const Ring& r = fd.rings[ri];
      const std::vector<double>& at = fd.attrs[ri];
      for (std::size_t k = 0; k < r.size(); ++k) {
        const std::size_t j = (k + 1) % r.size();
        const Pt& a = r[k];
        const Pt& b = r[j];
        if ((a[1] <= y) == (b[1] <= y)) continue;
        const double t = (y - a[1]) / (b[1] - a[1]);
        xs_.push_back({a[0] + t * (b[0] - a[0]), vals_.size()});
        // IA = I1 + (I2 − I1)·t along the edge (the lecture's IA, IB).
        for (int c = 0; c < stride_; ++c)
          vals_.push_back(at[k * stride_ + c] + t * (at[j * stride_ + c] - at[k * stride_ + c]));
      }
    }
    std::sort(xs_.begin(), xs_.end(), [](const Crossing& p, const Crossing& q) { return p.x < q.x; });
    span_ = -1;
  }
  // Values at x (IP = IA + (IB − IA)(x − xA)/(xB − xA)), incrementally for consecutive pixels of
  // one span: the first pixel of a run computes IP, the next add ΔI.
  bool at(double x, double* out) {
    if (xs_.empty()) return false;
    if (span_ >= 0 && x == last_x_ + 1 && x >= xs_[span_].x && x <= xs_[span_ + 1].x) {
      for (int c = 0; c < stride_; ++c) out[c] = (cur_[c] += delta_[c]);
      last_x_ = x;
      return true;
    }
    // The span holding x (pairs of crossings, even-odd); else the nearest span, x clamped.
    int best = -1;
    double dist = 0;
    for (std::size_t k = 0; k + 1 < xs_.size(); k += 2) {
      const double d = x < xs_[k].x ? xs_[k].x - x : (x > xs_[k + 1].x ? x - xs_[k + 1].x : 0);
      if (best < 0 || d < dist) {
        best = static_cast<int>(k);
        dist = d;
      }
      if (d == 0) break;
    }
    if (best < 0) return false;
    const Crossing& A = xs_[best];
    const Crossing& B = xs_[best + 1];
    const double w = B.x - A.x;
    cur_.resize(stride_);
    delta_.resize(stride_);
    const double xc = std::clamp(x, A.x, B.x);
    const double t = w > 0 ? (xc - A.x) / w : 0;
    for (int c = 0; c < stride_; ++c) {
      const double ia = vals_[A.at + c], ib = vals_[B.at + c];
      cur_[c] = ia + (ib - ia) * t;
      delta_[c] = w > 0 ? (ib - ia) / w : 0;
      out[c] = cur_[c];
    }
    span_ = dist == 0 ? best : -1;  // increments only inside the span
    last_x_ = x;
    return true;
  }

 private:
  int face_ = -1;
  double yc_ = 0;
  int stride_ = 0;
  std::vector<Crossing> xs_;
  std::vector<double> vals_;
  int span_ = -1;
  double last_x_ = 0;
  std::vector<double> cur_, delta_;
};

// What one shading thread owns: scratch buffers, the scanline interpolator, its counts.
struct ThreadState {
  Interpolator interp;
  std::vector<double> cov;
  long long shaded = 0, lookups = 0, composited = 0;
};

double luminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

struct Renderer {
  const Scene& scene;
  const Camera& camera;
  const VisibleMap& map;
  const RenderOptions& opt;
  const Textures* textures;
  RenderStats& stats;
  PixelCamera pc;
  LightingSettings set;
  std::vector<LightD> lights;
  std::vector<FaceD> faces;
  std::vector<int> face_slot;  // scene face → index in faces, -1
  std::vector<RegionD> regions, overlays;
  int W = 0, H = 0;
  std::atomic<long long> shaded{0}, lookups{0}, composited{0};  // summed once per thread

  Renderer(const Scene& s, const Camera& c, const VisibleMap& m, const RenderOptions& o, const Textures* t,
           RenderStats& st, double scale)
      : scene(s), camera(c), map(m), opt(o), textures(t), stats(st), pc(c, scale) {
    W = static_cast<int>(std::lround(c.width * scale));
    H = static_cast<int>(std::lround(c.height * scale));
    set.ambient = opt.ambient >= 0 ? opt.ambient : scene.ambient;
    set.d0 = opt.d0 >= 0 ? opt.d0 : scene.d0;
    set.attenuation = opt.attenuation;
  }

  // Toward the eye from X.
  Vec3 toward_eye(const Vec3& X) const { return pc.perspective ? unit(pc.eye - X) : unit(-pc.dir); }

  bool uses_textures(const Material& m) const { return opt.textures && textures && Textures::any(m); }

  SurfacePoint surface(const FaceD& fd, const Vec3& X, const Vec3& n) const {
    SurfacePoint s = surface_from(*fd.mat);
    s.p = X;
    s.n = n;
    s.e = toward_eye(X);
    return s;
  }

  // The lights in doubles (shade/lighting.h LightD); the map's shadow maps name the lights their
  // flags refer to (VisibleMap::shadows[k].light).
  void prepare_lights() {
    for (const Light& l : scene.lights) lights.push_back(light_in_doubles(l));
  }

  int prepare_face(int fi, const VertexNormals* vn) {
    if (face_slot[static_cast<std::size_t>(fi)] >= 0) return face_slot[static_cast<std::size_t>(fi)];
    const Face& f = scene.faces[static_cast<std::size_t>(fi)];
    FaceD fd;
    fd.face = fi;
    fd.mat = &scene.material_of(f);
    Vec3 n = unit(to_vec(f.normal));
    const Vec3 p0 = to_vec(f.vertices[0]);
    const Vec3d c = shading::centroid(f, {n[0], n[1], n[2]});
    fd.centroid = Vec3(c[0], c[1], c[2]);
    // The viewer's side: a one-sided visible face faces the eye; a two-sided one may not.
    const Vec3 e = toward_eye(fd.centroid);
    const bool flip = n.dot(e) < 0;
    if (flip) n = -n;
    fd.n = n;
    fd.plane = n.dot(p0);
    fd.textured = uses_textures(*fd.mat);
    if (fd.textured) fd.uv = fit_face_uv(f);
    const int L = static_cast<int>(map.shadows.size());
    if (opt.shading == Shading::Flat) {
      const SurfacePoint s = surface(fd, fd.centroid, n);
      fd.flat_ambient = ambient_term(s, set);
      for (int k = 0; k < L; ++k) fd.flat_light.push_back(light_term(s, sample_light(lights[light_of(k)], fd.centroid), set));
    } else {
      // Corner attributes: Gouraud = ambient (colour factored out), per light diffuse and
      // specular; Phong = the corner normal.
      fd.stride = opt.shading == Shading::Gouraud ? 3 * (1 + 2 * L) : 3;
      const auto& cn = vn->corner[static_cast<std::size_t>(fi)];
      int corner = 0;
      auto ring = [&](const std::vector<Point3>& pts) {
        std::vector<Vec3> P;
        std::vector<double> at;
        for (const Point3& p : pts) {
          const Vec3 X = to_vec(p);
          Vec3 nc = cn.empty() ? n : cn[static_cast<std::size_t>(corner)];
          if (flip) nc = -nc;
          ++corner;
          P.push_back(X);
          if (opt.shading == Shading::Phong) {
            at.insert(at.end(), {nc[0], nc[1], nc[2]});
            continue;
          }
          SurfacePoint s = surface(fd, X, nc);
          s.color = Rgb(1, 1, 1);  // the texture's (or material's) colour multiplies per pixel
          const Rgb amb = ambient_term(s, set);
          at.insert(at.end(), {amb[0], amb[1], amb[2]});
          for (int k = 0; k < L; ++k) {
            const LightSample ls = sample_light(lights[light_of(k)], X);
            const Rgb d = diffuse_term(s, ls, set), sp = specular_term(s, ls, set);
            at.insert(at.end(), {d[0], d[1], d[2], sp[0], sp[1], sp[2]});
          }
        }
        if (pc.perspective) clip_near(P, at, fd.stride, pc.eye, unit(pc.f), 1e-9 * (1 + pc.eye.norm()));
        if (P.size() < 3) return;
        Ring r;
        for (const Vec3& X : P) r.push_back(pc.pixel(X));
        fd.rings.push_back(std::move(r));
        fd.attrs.push_back(std::move(at));
      };
      ring(f.vertices);
      for (const auto& h : f.holes) ring(h);
      fd.ymin = 1e300;
      fd.ymax = -1e300;
      for (const Ring& r : fd.rings)
        for (const Pt& p : r) {
          fd.ymin = std::min(fd.ymin, p[1]);
          fd.ymax = std::max(fd.ymax, p[1]);
        }
    }
    face_slot[static_cast<std::size_t>(fi)] = static_cast<int>(faces.size());
    faces.push_back(std::move(fd));
    return face_slot[static_cast<std::size_t>(fi)];
  }

  // Scene light index of the map's k-th shadow map.
  int light_of(int k) const { return map.shadows[static_cast<std::size_t>(k)].light; }

  RegionD prepare_region(const VisibleRegion& vr, const VertexNormals* vn) {
    RegionD rd;
    rd.face = prepare_face(vr.face, vn);
    auto ring = [&](const Polygon2& poly) {
      Ring r;
      for (auto v = poly.vertices_begin(); v != poly.vertices_end(); ++v) {
        const auto p = camera.to_pixel(*v);
        r.push_back({p[0] * pc.scale, p[1] * pc.scale});
      }
      return r;
    };
    rd.rings.push_back(ring(vr.image.outer_boundary()));
    for (auto h = vr.image.holes_begin(); h != vr.image.holes_end(); ++h) rd.rings.push_back(ring(*h));
    double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
    for (const Ring& r : rd.rings)
      for (const Pt& p : r) {
        xmin = std::min(xmin, p[0]);
        xmax = std::max(xmax, p[0]);
        ymin = std::min(ymin, p[1]);
        ymax = std::max(ymax, p[1]);
      }
    rd.x0 = std::clamp(static_cast<int>(std::floor(xmin)), 0, W);
    rd.x1 = std::clamp(static_cast<int>(std::ceil(xmax)) + 1, 0, W);
    rd.y0 = std::clamp(static_cast<int>(std::floor(ymin)), 0, H);
    rd.y1 = std::clamp(static_cast<int>(std::ceil(ymax)) + 1, 0, H);
    // Per light: the transmission factor through glass when the map has one, else the lit flag.
    for (std::size_t k = 0; k < map.shadows.size(); ++k) {
      const bool lit = k < vr.lit.size() && vr.lit[k];
      rd.factor.push_back(!lit ? 0.0 : k < vr.transmit.size() ? vr.transmit[k] : 1.0);
    }
    const FaceD& fd = faces[static_cast<std::size_t>(rd.face)];
    rd.kp = opt.transparency ? fd.mat->kp : 0.0;
    if (opt.shading == Shading::Flat && !fd.textured) {
      rd.constant = true;
      Rgb c = fd.flat_ambient;
      for (std::size_t k = 0; k < rd.factor.size(); ++k)
        if (rd.factor[k] > 0) c += rd.factor[k] * fd.flat_light[k];
      rd.colour = c;
    }
    return rd;
  }

  void prepare() {
    const auto t0 = Clock::now();
    for (const auto* list : {&map.regions, &map.overlays})
      for (const VisibleRegion& r : *list)
        if (r.face < 0 || r.face >= static_cast<int>(scene.faces.size()))
          throw std::invalid_argument("render: a region names face " + std::to_string(r.face) + ", the scene has " +
                                      std::to_string(scene.faces.size()));
    for (const auto& sm : map.shadows)
      if (sm.light < 0 || sm.light >= static_cast<int>(scene.lights.size()))
        throw std::invalid_argument("render: a shadow map names light " + std::to_string(sm.light));
    prepare_lights();
    face_slot.assign(scene.faces.size(), -1);
    VertexNormals vn;
    if (opt.shading != Shading::Flat) {
      std::vector<char> needed(scene.faces.size(), 0);
      for (const VisibleRegion& r : map.regions) needed[static_cast<std::size_t>(r.face)] = 1;
      for (const VisibleRegion& r : map.overlays) needed[static_cast<std::size_t>(r.face)] = 1;
      vn = vertex_normals(scene, opt.crease_deg, &needed);
      stats.complex_faces = vn.complex_faces;
    }
    for (const VisibleRegion& r : map.regions) regions.push_back(prepare_region(r, &vn));
    // Overlays (transparent faces' visible parts) in the map's order, back to front.
    if (opt.transparency)
      for (const VisibleRegion& r : map.overlays) overlays.push_back(prepare_region(r, &vn));
    stats.flat_regions = 0;
    for (const RegionD& r : regions) stats.flat_regions += r.constant ? 1 : 0;
    stats.seconds_prepare = since(t0);
  }

  // The shade of region rd at pixel point (px, py) (a pixel centre).
  // `kp`: set to the point's transparency (a kp texture changes it per pixel).
  Rgb shade_at(const RegionD& rd, double px, double py, ThreadState& ts, double* kp = nullptr) {
    if (kp) *kp = rd.kp;
    if (rd.constant) return rd.colour;
    const FaceD& fd = faces[static_cast<std::size_t>(rd.face)];
    Vec3 o, d;
    pc.ray(px, py, o, d);
    const double nd = fd.n.dot(d);
    const double t = nd != 0 ? (fd.plane - fd.n.dot(o)) / nd : 0;
    const Vec3 X = o + t * d;
    ++ts.shaded;
    const int L = static_cast<int>(rd.factor.size());
    double buf[3 * (1 + 2 * 16)];
    std::vector<double> big;
    double* v = buf;
    if (fd.stride > static_cast<int>(sizeof buf / sizeof buf[0])) {
      big.resize(static_cast<std::size_t>(fd.stride));
      v = big.data();
    }
    if (fd.stride > 0) {
      ts.interp.row(fd, rd.face, py);
      if (!ts.interp.at(px, v))
        for (int c = 0; c < fd.stride; ++c) v[c] = c < 3 && opt.shading == Shading::Phong ? fd.n[c] : 0;
    }
    Vec3 n = fd.n;
    if (opt.shading == Shading::Phong) n = unit(Vec3(v[0], v[1], v[2]));
    SurfacePoint s = surface(fd, opt.shading == Shading::Flat ? fd.centroid : X, n);
    const SurfacePoint s0 = s;
    if (fd.textured) {
      TextureQuery q;
      q.p = X;
      q.n = n;
      q.face = &scene.faces[static_cast<std::size_t>(fd.face)];
      q.uv = &fd.uv;
      Vec3 ox, dx, oy, dy;
      pc.ray(px + 1, py, ox, dx);
      pc.ray(px, py + 1, oy, dy);
      const double tx = fd.n.dot(dx) != 0 ? (fd.plane - fd.n.dot(ox)) / fd.n.dot(dx) : 0;
      const double ty = fd.n.dot(dy) != 0 ? (fd.plane - fd.n.dot(oy)) / fd.n.dot(dy) : 0;
      q.dpdx = ox + tx * dx - X;
      q.dpdy = oy + ty * dy - X;
      textures->apply(*fd.mat, q, s);
      ++ts.lookups;
      if (kp && opt.transparency) *kp = s.kp;
    }
    if (opt.shading == Shading::Gouraud) {
      // C·(kt·It + Σ diffuse) + Σ specular from the interpolated corner terms; a textured
      // coefficient scales its term by its ratio to the material's.
      auto ratio = [](double a, double b) { return b != 0 ? a / b : 0.0; };
      const double rt = ratio(s.kt, s0.kt), rr = ratio(s.kr, s0.kr), rz = ratio(s.kz, s0.kz);
      Rgb diff(v[0] * rt, v[1] * rt, v[2] * rt), spec(0, 0, 0);
      for (int k = 0; k < L; ++k) {
        if (!(rd.factor[static_cast<std::size_t>(k)] > 0)) continue;
        const double w = rd.factor[static_cast<std::size_t>(k)];
        const double* a = v + 3 + 6 * k;
        diff += w * rr * Rgb(a[0], a[1], a[2]);
        spec += w * rz * Rgb(a[3], a[4], a[5]);
      }
      return s.color * diff + spec;
    }
    Rgb c = ambient_term(s, set);
    for (int k = 0; k < L; ++k) {
      const double w = rd.factor[static_cast<std::size_t>(k)];
      if (!(w > 0)) continue;
      const Vec3 at = opt.shading == Shading::Flat ? fd.centroid : X;
      c += w * light_term(s, sample_light(lights[light_of(k)], at), set);
    }
    return c;
  }

  // Coverage of region rd in rows [r0, r1) into cov (width bw + 2 per row, cleared by the caller).
  void coverage(const RegionD& rd, int r0, int r1, std::vector<double>& cov) const {
    const int bw = rd.x1 - rd.x0;
    if (opt.antialias == Antialias::Analytic) {
      for (const Ring& r : rd.rings)
        for (std::size_t k = 0; k < r.size(); ++k) {
          const Pt& a = r[k];
          const Pt& b = r[(k + 1) % r.size()];
          accumulate_line(a[0], a[1], b[0], b[1], rd.x0, r0, r1, bw, cov);
        }
      // Prefix sums; the sign of the outer ring (counter-clockwise in image coordinates is
      // clockwise in pixels, y down) is taken out by the absolute value.
      for (int y = r0; y < r1; ++y) {
        double* row = cov.data() + static_cast<std::size_t>(y - r0) * (bw + 2);
        double sum = 0;
        for (int i = 0; i < bw; ++i) {
          sum += row[i];
          row[i] = std::min(std::abs(sum), 1.0);
        }
      }
    } else {
      centre_coverage(rd.rings, rd.x0, r0, r1, bw, cov);
    }
  }

  void band(int r0, int r1, std::vector<float>& out, std::vector<float>& covered, ThreadState& ts) {
    std::vector<double>& cov = ts.cov;
    auto pass = [&](const std::vector<RegionD>& list, bool overlay) {
      for (const RegionD& rd : list) {
        const int a = std::max(r0, rd.y0), b = std::min(r1, rd.y1);
        if (a >= b || rd.x0 >= rd.x1) continue;
        const int bw = rd.x1 - rd.x0;
        cov.assign(static_cast<std::size_t>(b - a) * (bw + 2), 0.0);
        coverage(rd, a, b, cov);
        for (int y = a; y < b; ++y) {
          const double* row = cov.data() + static_cast<std::size_t>(y - a) * (bw + 2);
          for (int i = 0; i < bw; ++i) {
            const double c = row[i];
            if (!(c > 1e-12)) continue;
            const int x = rd.x0 + i;
            double kp = 0;
            const Rgb s = shade_at(rd, x + 0.5, y + 0.5, ts, overlay ? &kp : nullptr);
            const std::size_t p = static_cast<std::size_t>(y) * W + x;
            float* o = out.data() + 3 * p;
            if (!overlay) {
              for (int ch = 0; ch < 3; ++ch) o[ch] += static_cast<float>(c * s[ch]);
              covered[p] += static_cast<float>(c);
            } else {
              // I = kp·Ib + (1 − kp)·I0 over the covered part: Ib + c(1 − kp)(I0 − Ib).
              const double w = c * (1 - std::clamp(kp, 0.0, 1.0));
              for (int ch = 0; ch < 3; ++ch) o[ch] = static_cast<float>(o[ch] + w * (s[ch] - o[ch]));
              ++ts.composited;
            }
          }
        }
      }
    };
    pass(regions, false);
    // Background: the part of each pixel no region covers (before the overlays, which lie over it).
    const Rgb bg(srgb_decode(opt.background[0] / 255.0), srgb_decode(opt.background[1] / 255.0),
                 srgb_decode(opt.background[2] / 255.0));
    for (int y = r0; y < r1; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * W + x;
        const double rest = std::max(0.0, 1.0 - covered[p]);
        for (int ch = 0; ch < 3; ++ch) out[3 * p + ch] += static_cast<float>(rest * bg[ch]);
      }
    if (opt.transparency) pass(overlays, true);
  }

  LinearImage run() {
    prepare();
    const auto t0 = Clock::now();
    LinearImage img;
    img.width = W;
    img.height = H;
    img.rgb.assign(static_cast<std::size_t>(W) * H * 3, 0.0f);
    std::vector<float> covered(static_cast<std::size_t>(W) * H, 0.0f);
    int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::max(1, std::min(threads, 64));
    constexpr int kBand = 16;
    const int bands = (H + kBand - 1) / kBand;
    threads = std::min(threads, std::max(1, bands));
    std::atomic<int> next{0};
    auto worker = [&] {
      ThreadState ts;
      for (int b = next.fetch_add(1); b < bands; b = next.fetch_add(1))
        band(b * kBand, std::min(H, (b + 1) * kBand), img.rgb, covered, ts);
      shaded += ts.shaded;
      lookups += ts.lookups;
      composited += ts.composited;
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    stats.threads = threads;
    stats.shaded = shaded.load();
    stats.texture_lookups = lookups.load();
    stats.composited = composited.load();
    stats.seconds_shade = since(t0);
    return img;
  }
};

}  // namespace

Shading parse_shading(const std::string& s, const std::string& what) {
  if (s == "flat") return Shading::Flat;
  if (s == "gouraud") return Shading::Gouraud;
  if (s == "phong") return Shading::Phong;
  throw InputError("", what, "unknown shading '" + s + "' (flat, gouraud, phong)");
}

Antialias parse_antialias(const std::string& s, int& samples, const std::string& what) {
  if (s == "analytic") return Antialias::Analytic;
  if (s == "none") return Antialias::None;
  if (s.size() > 2 && s.compare(0, 2, "ss") == 0) {
    const std::string n = s.substr(2);
    if (n.find_first_not_of("0123456789") == std::string::npos && n.size() <= 2) {
      const int k = std::stoi(n);
      if (k >= 2 && k <= 16) {
        samples = k;
        return Antialias::Supersample;
      }
    }
  }
  throw InputError("", what, "unknown antialiasing '" + s + "' (analytic, none, ss2 … ss16)");
}

ToneMap parse_tone_map(const std::string& s, const std::string& what) {
  if (s == "clamp") return ToneMap::Clamp;
  if (s == "reinhard") return ToneMap::Reinhard;
  throw InputError("", what, "unknown tone map '" + s + "' (clamp, reinhard)");
}

const char* to_string(Shading s) {
  switch (s) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
  }
  return "?";
}

const char* to_string(ToneMap t) { return t == ToneMap::Clamp ? "clamp" : "reinhard"; }

double srgb_encode(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 1;
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

double srgb_decode(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 1;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

LinearImage render(const Scene& scene, const Camera& camera, const VisibleMap& map, const RenderOptions& opt,
                   const Textures* textures, RenderStats* stats) {
  const auto t0 = Clock::now();
  if (!(opt.exposure > 0) || !std::isfinite(opt.exposure))
    throw InputError("", "exposure", "must be a finite number > 0");
  if (!(opt.white > 0) || !std::isfinite(opt.white)) throw InputError("", "white", "must be a finite number > 0");
  if (opt.bits != 8 && opt.bits != 16) throw InputError("", "bits", "must be 8 or 16");
  if (!(opt.crease_deg >= 0 && opt.crease_deg <= 180)) throw InputError("", "crease", "must be in [0, 180] degrees");
  if (opt.antialias == Antialias::Supersample && (opt.samples < 2 || opt.samples > 16))
    throw InputError("", "antialias", "supersampling needs 2 … 16 samples per axis");
  if (opt.ambient >= 0 ? !std::isfinite(opt.ambient) : false) throw InputError("", "ambient", "must be finite");
  const double scale = opt.antialias == Antialias::Supersample ? opt.samples : 1;
  const long long px = static_cast<long long>(camera.width * scale) * static_cast<long long>(camera.height * scale);
  if (px > kMaxRasterPixels * 4)
    throw InputError("", "image", std::to_string(px) + " pixels (with supersampling) exceed the limit");
  RenderStats local;
  RenderStats& st = stats ? *stats : local;
  st = RenderStats{};
  RenderOptions o = opt;
  if (o.antialias == Antialias::Supersample) o.antialias = Antialias::None;  // n× larger, centre samples
  Renderer r(scene, camera, map, o, textures, st, scale);
  LinearImage big = r.run();
  LinearImage img;
  if (scale == 1) {
    img = std::move(big);
  } else {
    // n×n box filter.
    const int n = opt.samples;
    img.width = camera.width;
    img.height = camera.height;
    img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 0.0f);
    const double w = 1.0 / (n * n);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          double s = 0;
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
              s += big.rgb[(static_cast<std::size_t>(y * n + j) * big.width + (x * n + i)) * 3 + ch];
          img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3 + ch] = static_cast<float>(s * w);
        }
  }
  st.pixels = static_cast<long long>(img.width) * img.height;
  st.seconds_total = since(t0);
  return img;
}

EncodedImage encode(const LinearImage& img, const RenderOptions& opt) {
  EncodedImage e;
  e.width = img.width;
  e.height = img.height;
  e.bits = opt.bits;
  const int top = opt.bits == 16 ? 65535 : 255;
  e.samples.resize(img.rgb.size());
  // The transfer function by its thresholds: the output is the number of k in 1..top with
  // v >= decode((k − ½)/top), i.e. round(top · encode(v)). A table over 4096 buckets of [0, 1]
  // gives the count at each bucket's start; a step or two up the thresholds finishes it, instead of
  // a power per sample.
  std::vector<double> threshold(static_cast<std::size_t>(top) + 1);
  for (int k = 1; k <= top; ++k) {
    const double t = (k - 0.5) / top;
    threshold[static_cast<std::size_t>(k - 1)] = opt.srgb ? srgb_decode(t) : t;
  }
  threshold[static_cast<std::size_t>(top)] = std::numeric_limits<double>::infinity();
  constexpr int kBuckets = 4096;
  std::vector<std::uint16_t> start(kBuckets + 1);
  for (int b = 0; b <= kBuckets; ++b)
    start[static_cast<std::size_t>(b)] = static_cast<std::uint16_t>(
        std::upper_bound(threshold.begin(), threshold.end() - 1, static_cast<double>(b) / kBuckets) - threshold.begin());
  auto quantize = [&](double v) -> std::uint16_t {
    if (!(v > 0)) return 0;
    if (v >= 1) return static_cast<std::uint16_t>(top);
    int k = start[static_cast<std::size_t>(v * kBuckets)];
    while (v >= threshold[static_cast<std::size_t>(k)]) ++k;
    return static_cast<std::uint16_t>(k);
  };
  const double w2 = opt.white * opt.white;
  auto work = [&](std::size_t p0, std::size_t p1) {
    for (std::size_t p = p0; p < p1; p += 3) {
      Rgb c(img.rgb[p] * opt.exposure, img.rgb[p + 1] * opt.exposure, img.rgb[p + 2] * opt.exposure);
      if (opt.tone_map == ToneMap::Reinhard) {
        // Reinhard's extended operator on luminance: L' = L (1 + L / white²) / (1 + L).
        const double L = luminance(c);
        if (L > 0) c *= (1 + L / w2) / (1 + L);
      }
      for (int ch = 0; ch < 3; ++ch) {
        e.samples[p + ch] = quantize(std::isfinite(c[ch]) ? c[ch] : 0.0);
      }
    }
  };
  const std::size_t pixels = img.rgb.size() / 3;
  const int threads = std::max(1, std::min(opt.threads > 0 ? opt.threads : static_cast<int>(std::thread::hardware_concurrency()),
                                           static_cast<int>(pixels / 65536 + 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, 3 * (pixels * t / threads), 3 * (pixels * (t + 1) / threads));
  work(0, 3 * (pixels / threads));
  for (auto& t : pool) t.join();
  return e;
}

Image EncodedImage::to_image8() const {
  Image im;
  im.width = width;
  im.height = height;
  im.rgb.resize(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k)
    im.rgb[k] = static_cast<std::uint8_t>(bits == 16 ? std::lround(samples[k] / 257.0) : samples[k]);
  return im;
}

}  // namespace sciagraph::shade
