// shade/texture_noise.cpp — improved Perlin noise (Perlin 2002, "Improving noise", SIGGRAPH) and
// the procedural patterns built on it and on the plane's lattice (shade/texture.h,
// docs/textures.md "Procedural textures").
//
// The noise is the reference implementation's arithmetic, in the same order: the reference
// permutation table (the constant array, no random state: deterministic, nothing global that
// changes), the quintic fade 6t⁵ − 15t⁴ + 10t³, the 12 edge gradients (hash & 15, four repeated).
// At a lattice point every corner's contribution is grad·(0, 0, 0) = 0. The value is clamped
// to [−1, 1] (the sum of the corners' terms can exceed 1 by a few per cent at rare points).
#include "sciagraph/shade/texture.h"

#include <algorithm>
#include <cmath>

namespace sciagraph::shade {

namespace {

constexpr unsigned char kPermutation[256] = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103, 30,  69,  142,
    8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,  197, 62,  94,  252, 219, 203,
    117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174, 20,  125, 136, 171, 168, 68,  175, 74,  165,
    71,  134, 139, 48,  27,  166, 77,  146, 158, 231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,
    55,  46,  245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,
    18,  169, 200, 196, 135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250,
    124, 123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,  182, 189,
    28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,
    129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,
    242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,
    181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114,
    67,  29,  24,  72,  243, 141, 128, 195, 78,  66,  215, 61,  156, 180};

int perm(int i) { return kPermutation[i & 255]; }
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double t, double a, double b) { return a + t * (b - a); }
double grad(int hash, double x, double y, double z) {
  const int h = hash & 15;
  const double u = h < 8 ? x : y, v = h < 4 ? y : (h == 12 || h == 14) ? x : z;
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// ∫₀ˣ a(t) dt of the square wave a(t) = ⌊t⌋ mod 2 (pbrt's filtered checkerboard).
double square_wave_integral(double x) {
  const double h = std::floor(x / 2);
  return h + 2 * std::max(x / 2 - h - 0.5, 0.0);
}

// Mean of the square wave over [x − w/2, x + w/2] (a point sample when w is 0).
double square_wave_mean(double x, double w) {
  if (!(w > 1e-9)) return static_cast<double>(static_cast<long long>(std::floor(x)) & 1);
  return (square_wave_integral(x + w / 2) - square_wave_integral(x - w / 2)) / w;
}

}  // namespace

double perlin_noise(double x, double y, double z) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int X = static_cast<int>(static_cast<long long>(fx) & 255);
  const int Y = static_cast<int>(static_cast<long long>(fy) & 255);
  const int Z = static_cast<int>(static_cast<long long>(fz) & 255);
  x -= fx;
  y -= fy;
  z -= fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const int A = perm(X) + Y, AA = perm(A) + Z, AB = perm(A + 1) + Z;
  const int B = perm(X + 1) + Y, BA = perm(B) + Z, BB = perm(B + 1) + Z;
  const double n =
      lerp(w,
           lerp(v, lerp(u, grad(perm(AA), x, y, z), grad(perm(BA), x - 1, y, z)),
                lerp(u, grad(perm(AB), x, y - 1, z), grad(perm(BB), x - 1, y - 1, z))),
           lerp(v, lerp(u, grad(perm(AA + 1), x, y, z - 1), grad(perm(BA + 1), x - 1, y, z - 1)),
                lerp(u, grad(perm(AB + 1), x, y - 1, z - 1), grad(perm(BB + 1), x - 1, y - 1, z - 1))));
  return std::clamp(n, -1.0, 1.0);
}

double turbulence(const Vec3& p, int octaves) {
  double sum = 0, f = 1;
  for (int k = 0; k < octaves; ++k, f *= 2) sum += std::abs(perlin_noise(f * p.x(), f * p.y(), f * p.z())) / f;
  return sum;
}

double checker(double u, double v, double wu, double wv) {
  const double a = square_wave_mean(u, wu), b = square_wave_mean(v, wv);
  return a * (1 - b) + b * (1 - a);  // odd ⌊u⌋ + ⌊v⌋: exactly one of the two waves is 1
}

namespace {

// Distance of (u, v) to the nearest border of its brick cell (1 × 1/2, odd rows shifted by 1/2).
double brick_border_distance(double u, double v) {
  const double row = std::floor(2 * v);
  const double uu = u + 0.5 * (static_cast<long long>(row) & 1);
  const double fu = uu - std::floor(uu), fv = v - row / 2;
  return std::min({fu, 1 - fu, fv, 0.5 - fv});
}

}  // namespace

double bricks(double u, double v) { return brick_border_distance(u, v) < kMortar / 2 ? 1.0 : 0.0; }

double bricks_height(double u, double v) {
  return smoothstep(kMortar / 2, kMortar, brick_border_distance(u, v));
}

double wood(const Vec3& s) {
  const double t = std::hypot(s.x(), s.y()) + 0.25 * perlin_noise(s.x(), s.y(), s.z());
  return 0.5 - 0.5 * std::cos(2 * M_PI * t);
}

double marble(const Vec3& s) { return 0.5 + 0.5 * std::sin(2 * M_PI * s.x() + 4 * turbulence(s, 6)); }

double noise_pattern(const Vec3& s) { return 0.5 + 0.5 * perlin_noise(s.x(), s.y(), s.z()); }

}  // namespace sciagraph::shade
