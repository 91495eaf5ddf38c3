#include "core/texture/noise.h"

#include <array>
#include <cmath>
#include <cstdint>

namespace pss::noise {
namespace {

// A fixed shuffle of 0..255 (so images do not depend on any library's random numbers) and a
// table of random unit gradients for the classic noise; both built once, then read only.
struct Tables {
  std::array<uint8_t, 512> perm{};
  std::array<Vec3, 256> grad{};
  Tables() {
    uint64_t s = 0x9e3779b97f4a7c15ull;
    auto next = [&s]() {  // splitmix64
      uint64_t z = (s += 0x9e3779b97f4a7c15ull);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return z ^ (z >> 31);
    };
    std::array<uint8_t, 256> p{};
    for (int i = 0; i < 256; ++i) p[i] = static_cast<uint8_t>(i);
    for (int i = 255; i > 0; --i) std::swap(p[i], p[next() % uint64_t(i + 1)]);
    for (int i = 0; i < 512; ++i) perm[i] = p[i & 255];
    for (auto& g : grad) {  // uniform on the sphere: rejection from the cube
      Vec3 v;
      do {
        for (int k = 0; k < 3; ++k) v[k] = double(next() >> 11) / double(1ull << 53) * 2 - 1;
      } while (v.squaredNorm() > 1 || v.squaredNorm() < 1e-4);
      g = v.normalized();
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

// The lattice cell of a coordinate, wrapped to the table size; far coordinates keep working
// because the floor is taken in double and only its low bits are used.
struct Axis {
  int i;     // cell index & 255
  double f;  // position inside the cell, [0,1)
  explicit Axis(double x) {
    const double fl = std::floor(x);
    f = x - fl;
    i = static_cast<int>(static_cast<int64_t>(std::fmod(fl, 256.0) + 256.0) & 255);
  }
};

double lerp(double t, double a, double b) { return a + t * (b - a); }
double fade_cubic(double t) { return t * t * (3 - 2 * t); }
double fade_quintic(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

// Perlin's improved noise gradients: the 12 cube edges (16 with 4 repeated).
double edge_grad(int h, double x, double y, double z) {
  h &= 15;
  const double u = h < 8 ? x : y;
  const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

// Gradient noise, in about [-1,1]: classic (random unit gradients, cubic fade) when
// `improved` is false, Perlin's improved noise otherwise.
double raw(const Vec3& p, bool improved) {
  const Tables& t = tables();
  const Axis ax(p.x()), ay(p.y()), az(p.z());
  const double x = ax.f, y = ay.f, z = az.f;
  auto corner = [&](int dx, int dy, int dz) {
    const int h = t.perm[t.perm[t.perm[ax.i + dx] + ay.i + dy] + az.i + dz];
    if (improved) return edge_grad(h, x - dx, y - dy, z - dz);
    return t.grad[h].dot(Vec3(x - dx, y - dy, z - dz));
  };
  const double u = improved ? fade_quintic(x) : fade_cubic(x);
  const double v = improved ? fade_quintic(y) : fade_cubic(y);
  const double w = improved ? fade_quintic(z) : fade_cubic(z);
  const double x00 = lerp(u, corner(0, 0, 0), corner(1, 0, 0));
  const double x10 = lerp(u, corner(0, 1, 0), corner(1, 1, 0));
  const double x01 = lerp(u, corner(0, 0, 1), corner(1, 0, 1));
  const double x11 = lerp(u, corner(0, 1, 1), corner(1, 1, 1));
  return lerp(w, lerp(v, x00, x10), lerp(v, x01, x11));
}

// Gains from raw noise to POV-Ray's spread, measured on bozo over a 64x64 plane (the
// standard deviation of the 8-bit values: generator 1 about 67 after clipping, 2 about 33,
// 3 about 37; see docs/patterns figures in the report of issue 8).
constexpr double kGainClassicClipped = 2.6;  // generator 1: clipped to [0,1]
constexpr double kGainClassic = 1.25;        // generator 2: stays inside [0,1]
constexpr double kGainImproved = 0.62;       // generator 3
constexpr double kGainVector = 2.0;          // dnoise components

// Decorrelates the three components of dnoise() (any fixed, far apart offsets do).
const Vec3 kOffsetY(31.416, -47.853, 12.917);
const Vec3 kOffsetZ(-23.719, 17.341, 53.127);

}  // namespace

double noise(const Vec3& p, int generator) {
  double v;
  if (generator == 3)
    v = 0.5 + kGainImproved * raw(p, true);
  else if (generator == 1)
    v = 0.5 + kGainClassicClipped * raw(p, false);
  else
    v = 0.5 + kGainClassic * raw(p, false);
  return std::clamp(v, 0.0, 1.0);
}

Vec3 dnoise(const Vec3& p, int generator) {
  const bool improved = generator == 3;
  return kGainVector * Vec3(raw(p, improved), raw(p + kOffsetY, improved), raw(p + kOffsetZ, improved));
}

Vec3 noise_gradient(const Vec3& p, int generator) {
  const bool improved = generator == 3;
  const double gain = improved ? kGainImproved : (generator == 1 ? kGainClassicClipped : kGainClassic);
  constexpr double h = 1e-4;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 a = p, b = p;
    a[k] += h;
    b[k] -= h;
    g[k] = gain * (raw(a, improved) - raw(b, improved)) / (2 * h);
  }
  return g;
}

double turbulence(const Vec3& p, const Turbulence& t, int generator) {
  double sum = noise(p, generator);
  double scale = t.lambda, weight = t.omega;
  for (int i = 1; i < t.octaves; ++i) {
    sum += weight * noise(p * scale, generator);
    scale *= t.lambda;
    weight *= t.omega;
  }
  return sum;
}

Vec3 dturbulence(const Vec3& p, const Turbulence& t, int generator) {
  Vec3 sum = dnoise(p, generator);
  double scale = t.lambda, weight = t.omega;
  for (int i = 1; i < t.octaves; ++i) {
    sum += weight * dnoise(p * scale, generator);
    scale *= t.lambda;
    weight *= t.omega;
  }
  return sum;
}

Vec3 turbulate(const Vec3& p, const Turbulence& t, int generator) {
  if (!t.active()) return p;
  return p + dturbulence(p, t, generator).cwiseProduct(t.amount);
}

}  // namespace pss::noise
