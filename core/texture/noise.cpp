#include "core/texture/noise.h"

#include "core/texture/noise_tables.h"

#include <array>
#include <cmath>
#include <cstdint>

namespace pss::noise {
namespace {

// noise_generator 3 only: a fixed shuffle of 0..255 (so images do not depend on any library's
// random numbers), built once, then read only.
struct Permutation {
  std::array<uint8_t, 512> perm{};
  Permutation() {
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
  }
};

const Permutation& permutation() {
  static const Permutation t;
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
double fade_quintic(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

// Perlin's improved noise gradients: the 12 cube edges (16 with 4 repeated).
double edge_grad(int h, double x, double y, double z) {
  h &= 15;
  const double u = h < 8 ? x : y;
  const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

// Perlin's improved noise, in about [-1,1].
double improved(const Vec3& p) {
  const Permutation& t = permutation();
  const Axis ax(p.x()), ay(p.y()), az(p.z());
  const double x = ax.f, y = ay.f, z = az.f;
  auto corner = [&](int dx, int dy, int dz) {
    const int h = t.perm[t.perm[t.perm[ax.i + dx] + ay.i + dy] + az.i + dz];
    return edge_grad(h, x - dx, y - dy, z - dz);
  };
  const double u = fade_quintic(x), v = fade_quintic(y), w = fade_quintic(z);
  const double x00 = lerp(u, corner(0, 0, 0), corner(1, 0, 0));
  const double x10 = lerp(u, corner(0, 1, 0), corner(1, 1, 0));
  const double x01 = lerp(u, corner(0, 0, 1), corner(1, 0, 1));
  const double x11 = lerp(u, corner(0, 1, 1), corner(1, 1, 1));
  return lerp(w, lerp(v, x00, x10), lerp(v, x01, x11));
}

// POV-Ray's lattice noise (noise_generator 1 and 2, and the vector noise of every generator):
// value-plus-gradient noise on the measured lattice of core/texture/noise_tables.h, blended
// with the cubic s-curve. Measured against POV-Ray to its 16-bit output step (1.5e-5).
struct Lattice {
  int entry[8];  // data entry of each corner, corner c at offset (c & 1, c >> 1 & 1, c >> 2)
  double f[3];  // position inside the cell, [0,1)
  double s[3];  // the s-curve of f
  explicit Lattice(const Vec3& p) {
    int64_t i[3];
    for (int k = 0; k < 3; ++k) {
      const double fl = std::floor(p[k]);
      // The lattice repeats every 4096: the remainder keeps far (or non-finite) coordinates
      // inside int64_t; its sign does not matter to the & 4095 below.
      const double wrapped = std::fmod(fl, 4096.0);
      i[k] = std::isfinite(wrapped) ? static_cast<int64_t>(wrapped) : 0;
      f[k] = p[k] - fl;
      s[k] = f[k] * f[k] * (3 - 2 * f[k]);
    }
    for (int c = 0; c < 8; ++c)
      entry[c] = corner_entry(i[0] + (c & 1), i[1] + ((c >> 1) & 1), i[2] + ((c >> 2) & 1));
  }
  static int corner_entry(int64_t x, int64_t y, int64_t z) {
    using namespace tables;
    const unsigned hx = kHashX[x & 4095];
    const unsigned hy = kHashY[((y + kOffsetY) & 4095) ^ hx];
    return kEntryZ[((z + kOffsetZ) & 4095) ^ hy];
  }
  // Sum over the corners of weight * (value + gradient . offset from the corner).
  double blend(const tables::Entry* table) const {
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
      const tables::Entry& e = table[entry[c]];
      double w = 1, v = e.value;
      for (int k = 0; k < 3; ++k) {
        const int d = (c >> k) & 1;
        w *= d ? s[k] : 1 - s[k];
        v += e.grad[k] * (f[k] - d);
      }
      sum += w * v;
    }
    return sum;
  }
};

// noise_generator 1 is generator 2 stretched (measured: n1 = 2.041417 n2 - 0.552420 to 1e-7,
// tables::kGenerator1Gain and Offset) and clipped to [0,1], which makes its plateaus.
// Generator 3 (Perlin noise) is not measured yet: our improved noise with its statistics
// (standard deviation of bozo's 8-bit values, POV-Ray 30.4, ours 30.2).
constexpr double kGainImproved = 0.55;

double scalar(const Vec3& p, int generator) {
  if (generator == 3) return 0.5 + kGainImproved * improved(p);
  const double n = Lattice(p).blend(tables::kNoise);
  return generator == 1 ? tables::kGenerator1Gain * n + tables::kGenerator1Offset : n;
}

}  // namespace

double noise(const Vec3& p, int generator) { return std::clamp(scalar(p, generator), 0.0, 1.0); }

// Measured the same for every noise_generator (turbulence displacements of a function pattern).
Vec3 dnoise(const Vec3& p, int) {
  const Lattice l(p);
  return Vec3(l.blend(tables::kVectorNoise[0]), l.blend(tables::kVectorNoise[1]),
              l.blend(tables::kVectorNoise[2]));
}

Vec3 noise_gradient(const Vec3& p, int generator) {
  constexpr double h = 1e-4;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 a = p, b = p;
    a[k] += h;
    b[k] -= h;
    g[k] = (scalar(a, generator) - scalar(b, generator)) / (2 * h);
  }
  return g;
}

double turbulence(const Vec3& p, const Turbulence& t, int generator) {
  double sum = std::clamp(2 * noise(p, generator) - 0.5, 0.0, 1.0);
  double scale = t.lambda, weight = t.omega;
  for (int i = 1; i < t.octaves; ++i) {
    sum += weight * (2 * noise(p * scale, generator) - 0.5);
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
