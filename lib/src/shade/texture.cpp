// shade/texture.cpp — the scene's textures: specs resolved and images loaded once (constructor),
// then per shaded point the values multiplied into the SurfacePoint and bumps applied
// (shade/texture.h, docs/textures.md).
//
// Everything apply() reads is built in the constructor and never changed after: apply() is const
// and safe to call from several threads. Specs are found by address (the scene's materials); a
// copy of a material is resolved again on the fly (string compares, no file access).
#include "sciagraph/shade/texture.h"

#include "sciagraph/io/png.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>

namespace sciagraph::shade {

namespace {

enum class Target { Color, Kr, Kz, Kp, Opacity, Bump };
enum class Source { Image, Checker, Bricks, Wood, Marble, Noise };

bool is_solid(Source s) { return s == Source::Wood || s == Source::Marble || s == Source::Noise; }

Target parse_target(const std::string& t, const std::string& where) {
  if (t == "color") return Target::Color;
  if (t == "kr") return Target::Kr;
  if (t == "kz") return Target::Kz;
  if (t == "kp") return Target::Kp;
  if (t == "opacity") return Target::Opacity;
  if (t == "bump") return Target::Bump;
  throw InputError("", where, "unknown texture target '" + t + "' (expected color, kr, kz, kp, opacity or bump)");
}

Source parse_source(const std::string& s, const std::string& where) {
  if (s.empty()) throw InputError("", where, "texture without a source (an image file, or checker, bricks, wood, marble, noise)");
  if (s == "checker") return Source::Checker;
  if (s == "bricks") return Source::Bricks;
  if (s == "wood") return Source::Wood;
  if (s == "marble") return Source::Marble;
  if (s == "noise") return Source::Noise;
  return Source::Image;
}

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : static_cast<float>(std::pow((c + 0.055) / 1.055, 2.4));
}

double luminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

Rgb blend(const TextureSpec& spec, double w) {
  const Rgb a(spec.color_a[0], spec.color_a[1], spec.color_a[2]);
  const Rgb b(spec.color_b[0], spec.color_b[1], spec.color_b[2]);
  return (1 - w) * a + w * b;
}

// The linear-value texture image of a loaded PNG: grey (+alpha) → 1 channel, RGB(A) → 3; alpha
// dropped; sRGB-decoded when `decode` (colour targets of 8-bit files).
TextureImage to_texture(const io::LoadedImage& in, bool decode) {
  TextureImage t;
  t.channels = in.channels >= 3 ? 3 : 1;
  TextureImage::Level L;
  L.width = in.width;
  L.height = in.height;
  L.texels.resize(static_cast<std::size_t>(in.width) * in.height * t.channels);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < t.channels; ++c) {
        const float v = in.at(x, y, c);
        L.texels[(static_cast<std::size_t>(y) * in.width + x) * t.channels + c] = decode ? srgb_to_linear(v) : v;
      }
  t.levels.push_back(std::move(L));
  build_mipmaps(t);
  return t;
}

}  // namespace

struct Textures::Impl {
  struct Resolved {
    Target target = Target::Color;
    Source source = Source::Image;
    Mapping mapping = Mapping::Uv;
    int image = -1;
  };
  std::vector<TextureImage> images;
  std::map<std::pair<std::string, bool>, int> image_index;  // (file, sRGB-decoded)
  std::map<std::string, bool> file_linear;                  // files read: linear values?
  std::unordered_map<const TextureSpec*, Resolved> by_spec;

  static std::string element(const TextureSpec& t, const Material& m, std::size_t k) {
    return t.where.empty() ? "material " + m.name + " texture " + std::to_string(k) : t.where;
  }

  static Resolved parse(const TextureSpec& t, const std::string& where) {
    Resolved r;
    r.target = parse_target(t.target, where);
    r.source = parse_source(t.source, where);
    r.mapping = parse_mapping(t.mapping, where);
    return r;
  }

  // The image's key: colour targets of sRGB-encoded (8-bit) files are decoded.
  std::pair<std::string, bool> key(const TextureSpec& t, Target target) const {
    auto f = file_linear.find(t.source);
    return {t.source, target == Target::Color && (f == file_linear.end() || !f->second)};
  }

  // Constructor: parse, and read the image once per file (decoded once per key).
  Resolved load(const TextureSpec& t, const std::string& where, std::map<std::string, io::LoadedImage>& files) {
    Resolved r = parse(t, where);
    if (r.source != Source::Image) return r;
    auto f = files.find(t.source);
    if (f == files.end()) {
      try {
        f = files.emplace(t.source, io::read_png(t.source)).first;
      } catch (const InputError& e) {
        std::string what = e.what();
        if (what.rfind(t.source + ": ", 0) == 0) what = what.substr(t.source.size() + 2);
        throw InputError(t.source, where, what);
      }
      file_linear[t.source] = f->second.linear;
    }
    const auto k = key(t, r.target);
    auto it = image_index.find(k);
    if (it == image_index.end()) {
      it = image_index.emplace(k, static_cast<int>(images.size())).first;
      images.push_back(to_texture(f->second, k.second));
    }
    r.image = it->second;
    return r;
  }

  // apply(): the spec's resolution, by address, else parsed again (a copied material).
  Resolved lookup(const TextureSpec& t) const {
    auto it = by_spec.find(&t);
    if (it != by_spec.end()) return it->second;
    Resolved r = parse(t, t.where);
    if (r.source == Source::Image) {
      auto im = image_index.find(key(t, r.target));
      if (im == image_index.end())
        throw InputError(t.source, t.where, "texture image not loaded (its material was not in the scene given to Textures)");
      r.image = im->second;
    }
    return r;
  }
};

Textures::Textures(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  std::map<std::string, io::LoadedImage> files;  // each file read once
  auto visit = [&](const Material& m) {
    for (std::size_t k = 0; k < m.textures.size(); ++k) {
      const TextureSpec& t = m.textures[k];
      impl_->by_spec.emplace(&t, impl_->load(t, Impl::element(t, m, k), files));
    }
  };
  for (const Mesh& mesh : scene.meshes) visit(mesh.material);
  for (const Material& m : scene.materials) visit(m);
}

Textures::~Textures() = default;

int Textures::images() const { return static_cast<int>(impl_->images.size()); }

long long Textures::texels() const {
  long long n = 0;
  for (const TextureImage& img : impl_->images)
    for (const TextureImage::Level& L : img.levels) n += static_cast<long long>(L.width) * L.height;
  return n;
}

namespace {

// The surface gradient tilt n − P g (g a gradient in space), normalized; n when g is zero.
Vec3 tilt(const Vec3& n, const Vec3& g) {
  Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Zero();
  J.row(0) = g.transpose();
  return bump_normal(n, J, 1.0, 0.0);
}

double solid_weight(Source src, const Vec3& p) {
  return src == Source::Wood ? wood(p) : src == Source::Marble ? marble(p) : noise_pattern(p);
}

// A 2D lookup: the image (trilinear at `fp` texels) or the procedural pattern's colour / height
// at (u, v); (wu, wv) the footprint's extent in (u, v) for the filtered checker.
struct Lookup2d {
  Source source;
  const TextureSpec& spec;
  const TextureImage* img;
  double fp, wu, wv;

  Rgb image(double u, double v) const {
    float t[3];
    img->sample(u, v, fp, t);
    return img->channels == 1 ? Rgb(t[0], t[0], t[0]) : Rgb(t[0], t[1], t[2]);
  }
  double weight(double u, double v) const {
    switch (source) {
      case Source::Checker: return checker(u, v, wu, wv);
      case Source::Bricks: return bricks(u, v);
      default: return solid_weight(source, Vec3(u, v, 0));
    }
  }
  Rgb value(double u, double v) const { return source == Source::Image ? image(u, v) : blend(spec, weight(u, v)); }
  double height(double u, double v) const {
    if (source == Source::Image) return luminance(image(u, v));
    return source == Source::Bricks ? bricks_height(u, v) : weight(u, v);
  }
};

}  // namespace

void Textures::apply(const Material& mat, const TextureQuery& q, SurfacePoint& s) const {
  Vec3 n = q.n;
  bool bumped = false;
  for (const TextureSpec& spec : mat.textures) {
    const Impl::Resolved r = impl_->lookup(spec);
    const bool bump = r.target == Target::Bump;
    Rgb value(1, 1, 1);
    if (is_solid(r.source) && r.mapping == Mapping::Solid) {
      // χ(x, y, z): no (u, v), no footprint filtering.
      const Vec3 sc = solid_coordinates(spec, q.p);
      if (!bump) {
        value = blend(spec, solid_weight(r.source, sc));
      } else {
        constexpr double d = 1e-3;  // solid units: far below the patterns' features
        Vec3 g;
        for (int k = 0; k < 3; ++k)
          g[k] = (solid_weight(r.source, sc + d * Vec3::Unit(k)) - solid_weight(r.source, sc - d * Vec3::Unit(k))) / (2 * d);
        n = tilt(n, spec.strength * spec.scale[0] * g);
        bumped = true;
      }
    } else {
      const MappedUv m = map_uv(r.mapping, spec, q);
      const Eigen::Vector2d ax = m.J * q.dpdx, ay = m.J * q.dpdy;  // one pixel's steps in (u, v)
      const double u = m.uv.x(), v = m.uv.y();
      Lookup2d look{r.source, spec, nullptr, 0, std::max(std::abs(ax.x()), std::abs(ay.x())),
                    std::max(std::abs(ax.y()), std::abs(ay.y()))};
      double du = 0, dv = 0;  // central-difference steps of bumps: a texel, or the footprint
      if (r.source == Source::Image) {
        look.img = &impl_->images[static_cast<std::size_t>(r.image)];
        const int W = look.img->levels[0].width, H = look.img->levels[0].height;
        const Eigen::Vector2d sx(ax.x() * W, ax.y() * H), sy(ay.x() * W, ay.y() * H);
        look.fp = std::sqrt(std::max(sx.squaredNorm(), sy.squaredNorm()));
        du = std::max(1.0, look.fp) / W;
        dv = std::max(1.0, look.fp) / H;
      } else if (bump) {
        du = dv = std::clamp(0.5 * std::sqrt(std::max(ax.squaredNorm(), ay.squaredNorm())), 1e-4, 0.25);
      }
      if (!bump) {
        value = look.value(u, v);
      } else {
        const double Hu = spec.strength * (look.height(u + du, v) - look.height(u - du, v)) / (2 * du);
        const double Hv = spec.strength * (look.height(u, v + dv) - look.height(u, v - dv)) / (2 * dv);
        n = bump_normal(n, m.J, Hu, Hv);
        bumped = true;
      }
    }
    switch (r.target) {
      case Target::Color: s.color *= value; break;
      case Target::Kr: s.kr *= luminance(value); break;
      case Target::Kz: s.kz *= luminance(value); break;
      case Target::Kp: s.kp *= luminance(value); break;
      // An opacity map (.mtl map_d): the opacity 1 − kp is multiplied, so 0 is clear, 1 leaves it.
      case Target::Opacity: s.kp = 1 - (1 - s.kp) * luminance(value); break;
      case Target::Bump: break;
    }
  }
  if (bumped) s.n = n;
}

}  // namespace sciagraph::shade
