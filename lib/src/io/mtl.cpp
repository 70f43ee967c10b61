// io/mtl.cpp — Wavefront material libraries (.mtl) into Materials (see io/mesh_readers.h; the
// mapping table is in docs/formats.md, "Materials of OBJ files").
//
// Statements read (keywords ASCII case-insensitive): newmtl, Kd, Ka, Ks, Ns, d, Tr, Ni, illum,
// map_Kd, map_Ks, map_d, map_bump / bump; every other statement (Ke, Tf, sharpness, map_Ka,
// map_Ns, disp, decal, refl, the PBR extensions Pr / Pm / …) is skipped, as the OBJ reader skips
// records it does not use. The mapping onto the lecture's coefficients:
//   Kd r g b  -> color = Kd, kr = 1 (Kd is the whole diffuse reflectance; the colour carries it)
//   Ka r g b  -> kt = mean(Ka)
//   Ks r g b  -> kz = max(Ks), specular_color = Ks / max(Ks) (so that kz·specular_color = Ks)
//   Ns e      -> m = e clamped to [1, 200] (the lecture's range; .mtl allows 0..1000)
//   d a       -> kp = 1 − a;  Tr t -> kp = t (Tr = 1 − d)
//   Ni n      -> refractive_index = n (> 0)
//   illum k   -> k in 0..10; 0 and 1 (no highlight) set kz = 0; 3, 5 and 7 (ray-traced
//             reflection on) set mirror = max(Ks) (= kz; the ray tracer's reflected ray)
//   map_Kd / map_Ks / map_d / map_bump, bump -> a texture of target color / kz / opacity / bump,
//             mapping "uv"; options -s u [v [w]] (scale), -o u [v [w]] (offset), -bm b (bump
//             strength) are read; -clamp, -blendu, -blendv, -cc, -mm, -t, -texres, -imfchan,
//             -boost, -type are skipped with their arguments; any other option is an error.
// Colour values must be in [0, 1] (`Kd r` alone means r r r). A value given twice keeps the last,
// order within a block does not matter. Texture files are relative to the .mtl file, checked to
// exist and stored absolute. Errors: InputError(mtl file, "line N", reason).
#include "io/file_text.h"
#include "io/mesh_readers.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

namespace sciagraph::io::meshr {

namespace {

namespace fs = std::filesystem;

// One statement being read: its file, line and tokens (keyword first).
struct Statement {
  const std::string& file;
  int line;
  std::vector<std::string_view> toks;
  std::string el() const { return line_el(line); }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(file, el(), what); }
  std::string keyword() const { return std::string(toks[0]); }
  // Tokens from k on, joined by single spaces (names and file names).
  std::string rest(std::size_t k) const {
    std::string s;
    for (std::size_t i = k; i < toks.size(); ++i) s += (i > k ? " " : "") + std::string(toks[i]);
    return s;
  }
  double number(std::size_t k, const char* what) const { return parse_coord(toks[k], file, el(), what); }
  // The only value of the statement, in [lo, hi].
  double value_in(double lo, double hi) const {
    if (toks.size() != 2) fail(keyword() + " needs one value, got " + std::to_string(toks.size() - 1));
    const double x = number(1, "value");
    if (x < lo || x > hi)
      fail(keyword() + " value " + std::string(toks[1]) + " out of range [" + shortest(lo) + ", " + shortest(hi) + "]");
    return x;
  }
  static std::string shortest(double x) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
  }
};

// `K? r [g b]`: an RGB colour, each value in [0, 1].
Vec3d colour(const Statement& s) {
  if (s.toks.size() >= 2 && (lower(std::string(s.toks[1])) == "spectral" || lower(std::string(s.toks[1])) == "xyz"))
    s.fail(s.keyword() + " " + std::string(s.toks[1]) + " colours are not supported (give r g b)");
  if (s.toks.size() != 2 && s.toks.size() != 4)
    s.fail(s.keyword() + " needs 1 or 3 values (r [g b]), got " + std::to_string(s.toks.size() - 1));
  Vec3d c{};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t t = s.toks.size() == 2 ? 1 : 1 + k;
    c[k] = s.number(t, "colour value");
    if (c[k] < 0 || c[k] > 1)
      s.fail(s.keyword() + " value " + std::string(s.toks[t]) + " out of range [0, 1]");
  }
  return c;
}

bool number_token(std::string_view t, double& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v);
}

// `map_X [options] file`: the texture (target set by the caller).
TextureSpec texture_map(const Statement& s, const fs::path& dir) {
  TextureSpec t;
  t.mapping = "uv";
  t.where = s.file + ": " + s.el();
  std::size_t k = 1;
  // Up to `most` numbers after option k (at least one), into out (missing ones keep their value).
  auto numbers = [&](std::size_t most, double* out) {
    std::size_t n = 0;
    double v = 0;
    while (n < most && k + 1 < s.toks.size() && number_token(s.toks[k + 1], v)) {
      if (out) out[n] = v;
      ++n, ++k;
    }
    if (n == 0) s.fail("texture option " + std::string(s.toks[k]) + " needs a number");
  };
  auto skip = [&](std::size_t count) {
    if (k + count >= s.toks.size()) s.fail("texture option " + std::string(s.toks[k]) + " needs " + std::to_string(count) + " argument(s)");
    k += count;
  };
  for (; k < s.toks.size() && s.toks[k].size() > 1 && s.toks[k][0] == '-'; ++k) {
    const std::string o = lower(std::string(s.toks[k]));
    double uvw[3] = {1, 1, 1};
    if (o == "-s") {
      numbers(3, uvw);
      t.scale = {uvw[0], uvw[1]};
      if (uvw[0] == 0 || uvw[1] == 0) s.fail("zero texture scale (-s)");
    } else if (o == "-o") {
      uvw[0] = uvw[1] = 0;
      numbers(3, uvw);
      t.offset = {uvw[0], uvw[1]};
    } else if (o == "-bm") {
      numbers(1, uvw);
      t.strength = uvw[0];
    } else if (o == "-t") {
      numbers(3, nullptr);
    } else if (o == "-mm") {
      skip(2);
    } else if (o == "-clamp" || o == "-blendu" || o == "-blendv" || o == "-cc" || o == "-texres" || o == "-imfchan" ||
               o == "-boost" || o == "-type") {
      skip(1);
    } else {
      s.fail("unknown texture option '" + std::string(s.toks[k]) +
             "' (read: -s, -o, -bm; skipped: -clamp, -blendu, -blendv, -cc, -mm, -t, -texres, -imfchan, -boost, -type)");
    }
  }
  const std::string name = s.rest(k);
  if (name.empty()) s.fail(s.keyword() + " without a file name");
  fs::path p(name);
  if (p.is_relative()) p = dir / p;
  std::error_code ec;
  p = fs::absolute(p, ec).lexically_normal();
  if (!fs::is_regular_file(p, ec)) s.fail("texture file '" + p.string() + "' not found");
  t.source = p.string();
  return t;
}

// A material being read, with what is resolved at its end (illum after Ks, in any order).
struct Pending {
  Material m;
  int illum = 2;
  void finish() {
    if (illum == 0 || illum == 1) m.kz = 0;
    // The .mtl illumination models with "reflection: ray trace on" weigh the reflection by Ks.
    if (illum == 3 || illum == 5 || illum == 7) m.mirror = m.kz;
  }
};

}  // namespace

std::vector<Material> parse_mtl(const std::string& path, const std::string& text) {
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  std::vector<Pending> out;
  std::map<std::string, int> lines;  // name -> line of its newmtl
  for (const Line& ln : lines_of(text)) {
    Statement s{path, ln.number, split_ws(strip_comment(ln.text))};
    if (s.toks.empty()) continue;
    const std::string kw = lower(s.keyword());
    if (kw == "newmtl") {
      const std::string name = s.rest(1);
      if (name.empty()) s.fail("newmtl without a material name");
      if (auto it = lines.find(name); it != lines.end())
        s.fail("material '" + name + "' defined twice (first at line " + std::to_string(it->second) + ")");
      lines[name] = ln.number;
      Pending p;
      p.m.name = name;
      out.push_back(std::move(p));
      continue;
    }
    static const char* read[] = {"kd", "ka", "ks", "ns", "d", "tr", "ni", "illum", "map_kd", "map_ks", "map_d",
                                 "map_bump", "bump"};
    if (std::find(std::begin(read), std::end(read), kw) == std::end(read)) continue;  // not used here
    if (out.empty()) s.fail("'" + s.keyword() + "' before the first newmtl");
    Pending& p = out.back();
    Material& m = p.m;
    if (kw == "kd") {
      m.color = colour(s);
      m.kr = 1;
    } else if (kw == "ka") {
      const Vec3d a = colour(s);
      m.kt = (a[0] + a[1] + a[2]) / 3;
    } else if (kw == "ks") {
      const Vec3d c = colour(s);
      const double mx = std::max({c[0], c[1], c[2]});
      m.kz = mx;
      if (mx > 0) m.specular_color = {c[0] / mx, c[1] / mx, c[2] / mx};
    } else if (kw == "ns") {
      m.m = std::clamp(s.value_in(0, 1e300), 1.0, 200.0);
    } else if (kw == "d") {
      if (s.toks.size() == 3 && lower(std::string(s.toks[1])) == "-halo") s.toks.erase(s.toks.begin() + 1);
      m.kp = 1 - s.value_in(0, 1);
    } else if (kw == "tr") {
      m.kp = s.value_in(0, 1);
    } else if (kw == "ni") {
      const double n = s.value_in(0, 1e300);
      if (!(n > 0)) s.fail("Ni value " + std::string(s.toks[1]) + " out of range: must be > 0");
      m.refractive_index = n;
    } else if (kw == "illum") {
      long long k = 0;
      if (s.toks.size() != 2 || !parse_int(s.toks[1], k) || k < 0 || k > 10)
        s.fail("illum needs one integer in [0, 10], got '" + s.rest(1) + "'");
      p.illum = static_cast<int>(k);
    } else {
      TextureSpec t = texture_map(s, dir);
      t.target = kw == "map_kd" ? "color" : kw == "map_ks" ? "kz" : kw == "map_d" ? "opacity" : "bump";
      m.textures.push_back(std::move(t));
    }
  }
  std::vector<Material> mats;
  mats.reserve(out.size());
  for (auto& p : out) {
    p.finish();
    mats.push_back(std::move(p.m));
  }
  return mats;
}

std::vector<Material> read_mtl(const std::string& path) { return parse_mtl(path, read_file_text(path, "material library")); }

}  // namespace sciagraph::io::meshr
