// Shadow mapping (baselines.h): depth maps rendered from the light, read with a depth bias.
//
// Rendering. Every triangle of every face (front or back: a face turned away from the light
// still occludes) is rasterized with edge functions at texel centres, top-left fill rule (a
// centre on an edge shared by two triangles belongs to exactly one), nearest depth kept (float).
// - Sun: one orthographic map looking along −dir. Its rectangle is the scene's bounding box
//   projected onto the plane ⊥ dir, with square texels: R texels along the longer side, as many
//   as needed (≤ R) along the other. Depth = distance along −dir from the plane ⊥ dir through the
//   scene box's centre (linear in the image, interpolated linearly).
// - Point light: a cube map, six 90° perspective maps R×R around the light (faces ±x, ±y, ±z;
//   a direction belongs to the face of its largest component). Depth = distance along the cube
//   face's axis (z-view depth, not the radial distance); 1/depth is interpolated linearly in the
//   image. Triangles are clipped to depth ≥ ε (detail::origin_epsilon) before projection.
// Query in_shadow(face, p): the attached test (sampling.h); else p's texel (nearest texel, no
// PCF), shadow iff depth(p) − bias > stored depth, bias = texel · (constant_bias + slope_bias ·
// min(tan θ, 10)), θ the angle between the face's normal and the direction to the light, texel
// the texel's world size (sun: map extent / R; cube map: 2·depth(p)/R, its size at p's depth).
// Areas: a face in attached shadow counts whole without sampling; another is sampled at the
// cell centres of a gu × gv grid over its chart's bounding box with square chart cells sized so
// that about one sample falls on each texel the face covers (the texel centres its triangles
// covered when rendered, visible or hidden; at least 1), gu and gv each capped at
// kMaxGrid = 4096 (16.7 M samples per face);
// area = face area × shadowed fraction (a face without a cell centre inside: its representative
// point). Single-threaded. One map set per method, replaced by each run().
#include "baselines/sampling.h"

#include "sciagraph/baselines/baselines.h"

#include <algorithm>
#include <cmath>

namespace sciagraph::baselines {

using namespace detail;

namespace {

constexpr int kMaxGrid = 4096;

struct DepthMap {
  int w = 0, h = 0;
  std::vector<float> depth;  ///< row-major, +inf where nothing was drawn
  void reset(int w_, int h_) {
    w = w_, h = h_;
    depth.assign(static_cast<std::size_t>(w) * h, INFINITY);
  }
  float at(double x, double y) const {
    const int i = std::clamp(static_cast<int>(std::floor(x)), 0, w - 1);
    const int j = std::clamp(static_cast<int>(std::floor(y)), 0, h - 1);
    return depth[static_cast<std::size_t>(j) * w + i];
  }
};

/// A vertex in image space: x, y in texel units (texel (i, j) has its centre at (i+½, j+½)) and
/// q, the attribute that is linear in the image (sun: depth; cube map: 1/depth).
struct ImageVertex { double x, y, q; };

/// Rasterize one triangle into m at texel centres (top-left rule), keeping the nearest depth:
/// depth = q, or 1/q when `inverse`. Returns the number of texel centres it covers.
long long rasterize(DepthMap& m, ImageVertex a, ImageVertex b, ImageVertex c, bool inverse) {
  double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  if (area == 0 || !std::isfinite(area)) return 0;  // edge-on to the light (or degenerate)
  if (area < 0) std::swap(b, c), area = -area;        // counter-clockwise from here on
  const ImageVertex v[3] = {a, b, c};
  // Edge k runs from v[k+1] to v[k+2] (opposite v[k]): E_k(x, y) = A x + B y + C > 0 inside.
  double A[3], B[3], C[3];
  bool top_left[3];
  for (int k = 0; k < 3; ++k) {
    const ImageVertex &p = v[(k + 1) % 3], &q = v[(k + 2) % 3];
    const double dx = q.x - p.x, dy = q.y - p.y;
    A[k] = -dy, B[k] = dx, C[k] = dy * p.x - dx * p.y;
    top_left[k] = dy < 0 || (dy == 0 && dx > 0);
  }
  const double ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
  const double xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
  const int j0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
  const int j1 = std::min(m.h - 1, static_cast<int>(std::floor(ymax - 0.5)));
  const int ib0 = std::max(0, static_cast<int>(std::ceil(xmin - 0.5)));
  const int ib1 = std::min(m.w - 1, static_cast<int>(std::floor(xmax - 0.5)));
  if (j0 > j1 || ib0 > ib1) return 0;
  const double inv_area = 1.0 / area;
  long long covered = 0;
  for (int j = j0; j <= j1; ++j) {
    const double py = j + 0.5;
    // The row's span from the three half-planes (widened by a texel; the edge tests decide).
    double lo = ib0, hi = ib1;
    for (int k = 0; k < 3; ++k) {
      const double r = B[k] * py + C[k];
      if (A[k] > 0) lo = std::max(lo, std::floor(-r / A[k] - 0.5) - 1);
      else if (A[k] < 0) hi = std::min(hi, std::ceil(-r / A[k] - 0.5) + 1);
      else if (r < 0) lo = hi + 1;
    }
    if (!(lo <= hi)) continue;  // then ib0 <= lo <= hi <= ib1
    float* row = m.depth.data() + static_cast<std::size_t>(j) * m.w;
    for (int i = static_cast<int>(lo); i <= static_cast<int>(hi); ++i) {
      const double px = i + 0.5;
      double e[3];
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        e[k] = A[k] * px + B[k] * py + C[k];
        in = e[k] > 0 || (e[k] == 0 && top_left[k]);
      }
      if (!in) continue;
      ++covered;
      const double q = (e[0] * v[0].q + e[1] * v[1].q + e[2] * v[2].q) * inv_area;
      const float d = static_cast<float>(inverse ? 1.0 / q : q);
      if (d < row[i]) row[i] = d;
    }
  }
  return covered;
}

class ShadowMapMethod final : public Method {
 public:
  explicit ShadowMapMethod(const ShadowMapOptions& opt) : opt_(opt) { opt_.resolution = std::max(1, opt_.resolution); }

  std::string name() const override { return "shadow-map"; }
  std::string parameter() const override { return "R=" + std::to_string(opt_.resolution); }
  double parameter_value() const override { return opt_.resolution; }
  std::string engine() const override { return "raster"; }

  void run(const Scene&, const FloatScene& fs, const Light& light) override {
    fs_ = fs;
    light_ = to_float(light);
    covered_.assign(fs_.faces.size(), 0);
    if (light_.sun) render_sun(); else render_cube();
    areas_.assign(fs_.faces.size(), 0.0);
    for (std::size_t i = 0; i < fs_.faces.size(); ++i) areas_[i] = face_area(static_cast<int>(i));
  }

  const std::vector<double>& shadow_areas() const override { return areas_; }

  bool in_shadow(int face, const Vec3d& p) const override {
    const FloatFace& f = fs_.faces[face];
    return attached_shadow(f, light_) || lit_side_in_shadow(f, p);
  }

 private:
  // ---- sun: one orthographic map --------------------------------------------------------------
  SunFrame frame_;
  Vec3d centre_;
  DepthMap sun_map_;

  ImageVertex sun_image(const Vec3d& x) const {
    return {(dot(x, frame_.u) - frame_.u0) / frame_.texel, (dot(x, frame_.v) - frame_.v0) / frame_.texel,
            -dot(sub(x, centre_), light_.dir)};
  }

  void render_sun() {
    cube_.clear();
    frame_ = sun_frame(fs_, light_.dir, opt_.resolution);
    const auto& b = fs_.bbox;
    centre_ = {(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2};
    sun_map_.reset(frame_.w, frame_.h);
    for (std::size_t i = 0; i < fs_.faces.size(); ++i)
      for (const auto& t : fs_.faces[i].tris) {
        const auto& v = fs_.faces[i].v;
        covered_[i] += rasterize(sun_map_, sun_image(v[t[0]]), sun_image(v[t[1]]), sun_image(v[t[2]]), false);
      }
  }

  // ---- point light: a cube map ----------------------------------------------------------------
  std::vector<DepthMap> cube_;  ///< faces +x −x +y −y +z −z
  double near_ = 0;

  // Cube face k looks along axis k/2, sign + for even k; image axes (k/2+1)%3, (k/2+2)%3.
  static double face_depth(int k, const Vec3d& d) { return (k & 1) ? -d[k >> 1] : d[k >> 1]; }
  ImageVertex cube_image(int k, const Vec3d& d) const {
    const int a = k >> 1;
    const double z = face_depth(k, d), half = 0.5 * opt_.resolution;
    return {(d[(a + 1) % 3] / z + 1) * half, (d[(a + 2) % 3] / z + 1) * half, 1 / z};
  }

  void render_cube() {
    sun_map_ = DepthMap{};
    near_ = origin_epsilon(fs_);
    cube_.resize(6);
    for (auto& m : cube_) m.reset(opt_.resolution, opt_.resolution);
    std::vector<Vec3d> clipped;
    for (std::size_t fi = 0; fi < fs_.faces.size(); ++fi)
      for (const auto& t : fs_.faces[fi].tris) {
        const FloatFace& f = fs_.faces[fi];
        const Vec3d d[3] = {sub(f.v[t[0]], light_.pos), sub(f.v[t[1]], light_.pos), sub(f.v[t[2]], light_.pos)};
        for (int k = 0; k < 6; ++k) {
          const double z[3] = {face_depth(k, d[0]), face_depth(k, d[1]), face_depth(k, d[2])};
          if (z[0] <= near_ && z[1] <= near_ && z[2] <= near_) continue;
          // Clip to depth >= near (Sutherland–Hodgman, one plane).
          clipped.clear();
          for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3;
            const bool in_i = z[i] >= near_, in_j = z[j] >= near_;
            if (in_i) clipped.push_back(d[i]);
            if (in_i != in_j) clipped.push_back(add(d[i], scale(sub(d[j], d[i]), (near_ - z[i]) / (z[j] - z[i]))));
          }
          for (std::size_t i = 1; i + 1 < clipped.size(); ++i)
            covered_[fi] += rasterize(cube_[k], cube_image(k, clipped[0]), cube_image(k, clipped[i]),
                                      cube_image(k, clipped[i + 1]), true);
        }
      }
  }

  static int cube_face_of(const Vec3d& d) {
    int a = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(d[k]) > std::abs(d[a])) a = k;
    return 2 * a + (d[a] < 0 ? 1 : 0);
  }

  // ---- queries ----------------------------------------------------------------------------------
  // The map's answer at p on face f, which faces the light (the attached test is done).
  bool lit_side_in_shadow(const FloatFace& f, const Vec3d& p) const {
    if (light_.sun) {
      const ImageVertex x = sun_image(p);
      const double bias = frame_.texel * (opt_.constant_bias + opt_.slope_bias * clamped_tan(dot(f.n, light_.dir)));
      return x.q - bias > sun_map_.at(x.x, x.y);
    }
    const Vec3d d = sub(p, light_.pos);
    const int k = cube_face_of(d);
    const double z = face_depth(k, d);
    if (!(z > 0)) return true;  // p at the light
    const ImageVertex x = cube_image(k, d);
    const double texel = 2 * z / opt_.resolution;
    const double bias = texel * (opt_.constant_bias + opt_.slope_bias * clamped_tan(dot(f.n, d) / norm(d)));
    return z - bias > cube_[k].at(x.x, x.y);
  }

  double face_area(int i) const {
    const FloatFace& f = fs_.faces[i];
    if (attached_shadow(f, light_)) return f.area;
    const double n = static_cast<double>(std::max<long long>(1, covered_[i]));
    double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
    for (const Vec3d& p : f.v) {
      u0 = std::min(u0, p[f.ua]), u1 = std::max(u1, p[f.ua]);
      v0 = std::min(v0, p[f.ub]), v1 = std::max(v1, p[f.ub]);
    }
    const double chart_area = f.area * std::abs(f.n[f.axis]);
    const double h = std::sqrt(chart_area / n);  // chart cell side
    auto cells = [&](double ext) {
      const double c = std::ceil(ext / h);
      return c >= kMaxGrid ? kMaxGrid : std::max(1, static_cast<int>(c));
    };
    long long shadowed = 0;
    long long total = for_grid_points(f, cells(u1 - u0), cells(v1 - v0), [&](const Vec3d& p) {
      if (lit_side_in_shadow(f, p)) ++shadowed;
    });
    if (total == 0) total = 1, shadowed = lit_side_in_shadow(f, representative_point(f)) ? 1 : 0;
    return f.area * static_cast<double>(shadowed) / static_cast<double>(total);
  }

  ShadowMapOptions opt_;
  FloatScene fs_;
  FloatLight light_;
  std::vector<double> areas_;
  std::vector<long long> covered_;  ///< per face: texel centres its triangles cover (hidden or not)
};

}  // namespace

namespace detail {

SunFrame sun_frame(const FloatScene& fs, const Vec3d& w, int R) {
  SunFrame f;
  const Vec3d helper = std::abs(w[2]) < 0.9 ? Vec3d{0, 0, 1} : Vec3d{1, 0, 0};
  f.u = normalized(cross(helper, w));
  f.v = cross(w, f.u);
  const auto& b = fs.bbox;
  double ulo = INFINITY, uhi = -INFINITY, vlo = INFINITY, vhi = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Vec3d c{b[(k & 1) ? 3 : 0], b[(k & 2) ? 4 : 1], b[(k & 4) ? 5 : 2]};
    ulo = std::min(ulo, dot(c, f.u)), uhi = std::max(uhi, dot(c, f.u));
    vlo = std::min(vlo, dot(c, f.v)), vhi = std::max(vhi, dot(c, f.v));
  }
  // A margin of 2^-20 of the extent keeps the box's own corners off the map's border.
  const double ext = std::max(uhi - ulo, vhi - vlo), margin = std::ldexp(ext, -20);
  ulo -= margin, uhi += margin, vlo -= margin, vhi += margin;
  f.texel = ext > 0 ? std::max(uhi - ulo, vhi - vlo) / R : 1;
  f.u0 = ulo, f.v0 = vlo;
  f.w = std::clamp(static_cast<int>(std::ceil((uhi - ulo) / f.texel)), 1, R);
  f.h = std::clamp(static_cast<int>(std::ceil((vhi - vlo) / f.texel)), 1, R);
  return f;
}

}  // namespace detail

std::unique_ptr<Method> make_shadow_map(const ShadowMapOptions& opt) {
  return std::make_unique<ShadowMapMethod>(opt);
}

}  // namespace sciagraph::baselines
