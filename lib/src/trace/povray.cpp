// The scene as POV-Ray 3.7 SDL (trace/povray.h).
#include "sciagraph/trace/povray.h"

#include "sciagraph/core/error.h"
#include "sciagraph/shade/pixel_camera.h"
#include "sciagraph/shade/render.h"
#include "sciagraph/trace/accel.h"
#include "sciagraph/view/camera.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace sciagraph::trace {

namespace {

using V = Eigen::Vector3d;

V to_v(const Point3& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

// Numbers as POV reads them back to the same double (17 significant digits).
std::string num(double x) {
  if (x == 0) return "0";  // also -0
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
std::string vec(const V& v) { return "<" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ">"; }
std::string vec(const Vec3d& v) { return vec(V(v[0], v[1], v[2])); }

struct Box {
  V lo = V::Constant(std::numeric_limits<double>::infinity());
  V hi = V::Constant(-std::numeric_limits<double>::infinity());
  void add(const V& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return !(lo.x() <= hi.x()); }
  V centre() const { return 0.5 * (lo + hi); }
  double diagonal() const { return empty() ? 0 : (hi - lo).norm(); }
};

struct Settings {
  double ambient = 1;  // It
};

std::string rgbt(const V& c, double kp) {
  return "rgbt <" + num(c.x()) + ", " + num(c.y()) + ", " + num(c.z()) + ", " + num(kp) + ">";
}

// The flat colour, or a planar checker colour texture as POV's checker: colour_a where
// ⌊u⌋ + ⌊v⌋ is even (shade/texture.h checker), u = scale·x + offset, v likewise; POV's checker is
// 3D (⌊x⌋ + ⌊y⌋ + ⌊z⌋), so z is stretched by 10⁶ and shifted by half that: one cell in z. The
// tracer box-filters its checker over the pixel footprint; POV samples it (edges differ).
std::string pigment(const Material& mat, double kp) {
  const V c(mat.color[0], mat.color[1], mat.color[2]);
  for (const TextureSpec& t : mat.textures) {
    if (t.target != "color" || t.source != "checker" || t.mapping != "planar" || t.scale[0] == 0 || t.scale[1] == 0)
      continue;
    const V a = c.cwiseProduct(V(t.color_a[0], t.color_a[1], t.color_a[2]));
    const V b = c.cwiseProduct(V(t.color_b[0], t.color_b[1], t.color_b[2]));
    return "pigment { checker " + rgbt(a, kp) + ", " + rgbt(b, kp) + " scale " +
           vec(V(1 / t.scale[0], 1 / t.scale[1], 1e6)) + " translate " +
           vec(V(-t.offset[0] / t.scale[0], -t.offset[1] / t.scale[1], -0.5e6)) + " }";
  }
  return "pigment { " + rgbt(c, kp) + " }";
}

std::string texture(const Material& mat, const Settings& st) {
  const double mu = std::clamp(mat.mirror, 0.0, 1.0), kp = std::clamp(mat.kp, 0.0, 1.0);
  const bool refracting = kp > 0 && mat.refractive_index != 1;
  std::ostringstream s;
  s << "texture { " << pigment(mat, kp) << " finish { ambient " << num(mat.kt * st.ambient * (1 - mu)) << " diffuse "
    << num(mat.kr * (1 - mu));
  if (mat.kz > 0) s << " phong " << num(mat.kz * (1 - mu) * (1 - kp)) << " phong_size " << num(mat.m);
  const double r0 = (1 - kp) * mu;
  if (refracting)
    s << " reflection { " << num(r0) << ", " << num(r0 + kp) << " fresnel on } conserve_energy";
  else if (r0 > 0)
    s << " reflection { " << num(r0) << " }";
  s << " } }";
  return s.str();
}

std::string interior(const Material& mat) {
  if (mat.kp > 0 && mat.refractive_index != 1) return " interior { ior " + num(mat.refractive_index) + " }";
  return "";
}

// Sum of the coefficients per exponent triple (a term list may repeat a monomial).
std::map<std::array<int, 3>, double> coefficients(const AlgebraicSurface& s) {
  std::map<std::array<int, 3>, double> c;
  for (const auto& t : s.terms) c[{t.i, t.j, t.k}] += t.c;
  return c;
}

double coef(const std::map<std::array<int, 3>, double>& c, int i, int j, int k) {
  const auto it = c.find({i, j, k});
  return it == c.end() ? 0.0 : it->second;
}

// A sphere preset a·|p|² + b·p + e: centre −b/(2a), radius² = |centre|² − e/a; false if the terms
// are not of that form (the writer then falls back to poly).
bool as_sphere(const AlgebraicSurface& s, V& centre, double& radius) {
  if (s.kind != "sphere" || s.degree() != 2) return false;
  const auto c = coefficients(s);
  const double a = coef(c, 2, 0, 0);
  if (a == 0 || coef(c, 0, 2, 0) != a || coef(c, 0, 0, 2) != a) return false;
  if (coef(c, 1, 1, 0) != 0 || coef(c, 1, 0, 1) != 0 || coef(c, 0, 1, 1) != 0) return false;
  centre = V(-coef(c, 1, 0, 0), -coef(c, 0, 1, 0), -coef(c, 0, 0, 1)) / (2 * a);
  const double r2 = centre.squaredNorm() - coef(c, 0, 0, 0) / a;
  if (!(r2 > 0)) return false;
  radius = std::sqrt(r2);
  return true;
}

// The part of surface s the tracer traces: its bound, else the scene's box (trace/tracer.cpp
// builds the SurfaceSet with that box, trace/surfaces.h).
std::string clip(const AlgebraicSurface& s, const Box& scene_box) {
  std::string shape;
  if (s.bound == AlgebraicSurface::Bound::Sphere)
    shape = "sphere { " + vec(s.centre) + ", " + num(s.radius) + " }";
  else if (s.bound == AlgebraicSurface::Bound::Box)
    shape = "box { " + vec(s.box_lo) + ", " + vec(s.box_hi) + " }";
  else
    shape = "box { " + vec(scene_box.lo) + ", " + vec(scene_box.hi) + " }";
  return " clipped_by { " + shape + " } bounded_by { clipped_by }";
}

void check_options(const TraceOptions& opt, const std::string& file) {
  if (opt.samples < 1) throw InputError(file, "samples", "must be at least 1");
  if (opt.max_depth < 0 || opt.max_depth > 255) throw InputError(file, "max_depth", "must be in 0..255 (POV's max_trace_level ≤ 256)");
  if (!(opt.min_weight >= 0)) throw InputError(file, "min_weight", "must be non-negative");
}

}  // namespace

std::vector<std::array<int, 3>> pov_poly_order(int n) {
  std::vector<std::array<int, 3>> out;
  for (int i = n; i >= 0; --i)
    for (int j = n - i; j >= 0; --j)
      for (int k = n - i - j; k >= 0; --k) out.push_back({i, j, k});
  return out;
}

void write_povray(const std::string& pov_path, const Scene& scene, const Camera& camera, const TraceOptions& opt) {
  check_options(opt, pov_path);
  Settings st;
  st.ambient = opt.ambient >= 0 ? opt.ambient : scene.ambient;
  const double d0 = opt.d0 >= 0 ? opt.d0 : scene.d0;

  // Triangles as the tracer sees them (trace/accel.h; in the calling thread: Epeck to doubles
  // once), grouped by mesh in face order, and the scene's box as the tracer's (faces and the
  // surfaces' own bounds).
  const TraceGeometry geometry = make_geometry(scene, nullptr);
  Box box;
  struct MeshTris {
    int mesh;
    std::vector<const TraceTriangle*> tris;
  };
  std::vector<MeshTris> meshes;
  std::vector<int> slot(scene.meshes.size(), -1);
  for (const TraceTriangle& t : geometry.triangles) {
    const int mi = scene.faces[static_cast<std::size_t>(t.face)].mesh_id;
    int& k = slot[static_cast<std::size_t>(mi)];
    if (k < 0) {
      k = static_cast<int>(meshes.size());
      meshes.push_back({mi, {}});
    }
    meshes[static_cast<std::size_t>(k)].tris.push_back(&t);
    for (const V& p : {t.a, t.b, t.c}) box.add(p);
  }
  for (const AlgebraicSurface& s : scene.surfaces) {
    if (s.bound == AlgebraicSurface::Bound::Box) {
      box.add(V(s.box_lo[0], s.box_lo[1], s.box_lo[2]));
      box.add(V(s.box_hi[0], s.box_hi[1], s.box_hi[2]));
    } else if (s.bound == AlgebraicSurface::Bound::Sphere) {
      box.add(V(s.centre[0], s.centre[1], s.centre[2]) - V::Constant(s.radius));
      box.add(V(s.centre[0], s.centre[1], s.centre[2]) + V::Constant(s.radius));
    }
  }
  if (box.empty()) {  // the tracer's box of an empty scene
    box.add(V::Constant(-1));
    box.add(V::Constant(1));
  }
  const shade::PixelCamera pc(camera, 1);
  const double diag = std::max(box.diagonal(), 1.0);
  const V centre = box.centre();

  std::ostringstream o;
  o << "// Written by sciagraph (trace/povray.h): the ray tracer's scene for POV-Ray 3.7.\n"
    << "#version 3.7;\n";
  {
    const auto lin = [&](int c) { return shade::srgb_decode(opt.background[static_cast<std::size_t>(c)] / 255.0); };
    o << "global_settings { assumed_gamma 1.0 ambient_light rgb <1, 1, 1> max_trace_level " << opt.max_depth + 1
      << " adc_bailout " << num(opt.min_weight) << " }\n";
    o << "background { rgb " << vec(V(lin(0), lin(1), lin(2))) << " }\n";
  }

  // Camera (see the contract: the pixel rays of shade/pixel_camera.h).
  {
    const double W = pc.width, H = pc.height;
    const V direction = pc.base + (W / 2) * pc.ex + (H / 2) * pc.ey;
    const V right = W * pc.ex, up = -H * pc.ey;
    o << "camera {\n";
    if (pc.perspective) {
      o << "  perspective\n  location " << vec(pc.eye) << "\n  direction " << vec(direction) << "\n";
    } else {
      const V d = pc.dir.normalized();
      // Back along the view direction past everything the scene holds.
      const double back = (direction - centre).dot(d) + 2 * diag;
      o << "  orthographic\n  location " << vec(V(direction - back * d)) << "\n  direction " << vec(pc.dir) << "\n";
    }
    o << "  right " << vec(right) << "\n  up " << vec(up) << "\n}\n";
  }

  // Lights.
  const double tiny = 1e-6 * diag;
  for (const Light& l : scene.lights) {
    const V c = l.intensity * V(l.color[0], l.color[1], l.color[2]);
    o << "// light " << l.name << "\n";
    if (l.is_sun()) {
      const V to_sun = V(CGAL::to_double(l.direction.x()), CGAL::to_double(l.direction.y()),
                         CGAL::to_double(l.direction.z()))
                           .normalized();
      o << "light_source { " << vec(V(centre + 100 * diag * to_sun)) << ", rgb " << vec(c) << " parallel point_at "
        << vec(centre) << " }\n";
    } else {
      const bool linear = opt.attenuation == shade::Attenuation::Linear;
      const int p = linear ? 1 : 2;
      const double f = linear && d0 > 0 ? d0 : tiny;
      o << "light_source { " << vec(to_v(l.position)) << ", rgb " << vec(V(c / (2 * std::pow(f, p))))
        << " fade_distance " << num(f) << " fade_power " << p << " }\n";
    }
  }

  // Meshes: one mesh2 each, one texture per distinct material of its faces.
  for (const MeshTris& mt : meshes) {
    const Mesh& m = scene.meshes[static_cast<std::size_t>(mt.mesh)];
    std::vector<const Material*> textures;
    std::map<int, int> index;
    std::vector<int> ti(mt.tris.size());
    for (std::size_t t = 0; t < mt.tris.size(); ++t) {
      const Face& f = scene.faces[static_cast<std::size_t>(mt.tris[t]->face)];
      auto [it, fresh] = index.emplace(f.material, static_cast<int>(textures.size()));
      if (fresh) textures.push_back(&scene.material_of(f));
      ti[t] = it->second;
    }
    o << "// mesh " << m.name << "\nmesh2 {\n  vertex_vectors { " << 3 * mt.tris.size();
    for (const TraceTriangle* t : mt.tris)
      for (const V& p : {t->a, t->b, t->c}) o << ",\n    " << vec(p);
    o << "\n  }\n  texture_list { " << textures.size();
    for (const Material* mat : textures) o << ",\n    " << texture(*mat, st);
    o << "\n  }\n  face_indices { " << mt.tris.size();
    for (std::size_t t = 0; t < mt.tris.size(); ++t)
      o << ",\n    <" << 3 * t << ", " << 3 * t + 1 << ", " << 3 * t + 2 << ">, " << ti[t];
    o << "\n  }\n";
    if (m.closed) o << "  inside_vector <0.36, 0.48, 0.8>\n";  // not parallel to the axis-aligned faces
    o << interior(m.material) << "\n}\n";
  }

  // Algebraic surfaces.
  for (const AlgebraicSurface& s : scene.surfaces) {
    o << "// surface " << s.name << " (" << s.kind << ")\n";
    V c;
    double r = 0;
    const bool sphere = as_sphere(s, c, r);
    if (sphere) {
      o << "sphere { " << vec(c) << ", " << num(r);
    } else {
      const int n = std::max(2, s.degree());
      const auto coefs = coefficients(s);
      o << "poly { " << n << ", <";
      bool first = true;
      for (const auto& e : pov_poly_order(n)) {
        o << (first ? "" : ", ") << num(coef(coefs, e[0], e[1], e[2]));
        first = false;
      }
      o << "> sturm";
    }
    o << clip(s, box) << "\n  " << texture(s.material, st) << interior(s.material) << "\n}\n";
  }

  std::ofstream pov(pov_path);
  if (!pov) throw InputError(pov_path, "", "cannot write the POV-Ray scene");
  pov << o.str();
  if (!pov.flush()) throw InputError(pov_path, "", "cannot write the POV-Ray scene");

  // The .ini next to it.
  const std::size_t dot = pov_path.find_last_of('.'), slash = pov_path.find_last_of('/');
  const std::string stem =
      dot != std::string::npos && (slash == std::string::npos || dot > slash) ? pov_path.substr(0, dot) : pov_path;
  const std::string ini_path = stem + ".ini";
  std::ofstream ini(ini_path);
  if (!ini) throw InputError(ini_path, "", "cannot write the POV-Ray options");
  ini << "; Written by sciagraph (trace/povray.h). Run: povray " << ini_path << " [+WT2]\n"
      << "; max_trace_level " << opt.max_depth + 1 << " and adc_bailout " << num(opt.min_weight)
      << " are in the scene's global_settings (POV-Ray has no .ini option for them).\n"
      << "Input_File_Name=" << pov_path << "\nOutput_File_Name=" << stem << ".png\n"
      << "Output_File_Type=N\nOutput_Alpha=Off\nBits_Per_Color=8\nFile_Gamma=sRGB\n"
      << "Width=" << pc.width << "\nHeight=" << pc.height << "\n"
      << "Version=3.7\nDisplay=Off\nPause_When_Done=Off\nVerbose=Off\n";
  if (opt.samples > 1)
    ini << "Antialias=On\nSampling_Method=1\nAntialias_Depth=" << opt.samples
        << "\nAntialias_Threshold=0.0\nJitter=Off\n";
  else
    ini << "Antialias=Off\n";
  if (!ini.flush()) throw InputError(ini_path, "", "cannot write the POV-Ray options");
}

}  // namespace sciagraph::trace
