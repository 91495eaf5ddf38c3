#include "core/texture/noise.h"

#include "core/texture/noise_gen3_tables.h"
#include "core/texture/noise_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pss::noise {
namespace {

// noise_generator 3: gradient noise through the cubic s-curve on its own shifted lattice, all
// measured from POV-Ray's renders (core/texture/noise_gen3_tables.h). Agrees with POV-Ray to
// 1e-6 (bozo's 16-bit values).
double gradient_noise(const Vec3& p) {
  using namespace gen3;
  int64_t i[3];
  double f[3], s[3];
  for (int k = 0; k < 3; ++k) {
    const double q = p[k] + kLatticeShift;
    const double fl = std::floor(q);
    // The lattice repeats every 2048: the remainder keeps far (or non-finite) coordinates
    // inside int64_t; its sign does not matter to the & 2047 below.
    const double wrapped = std::fmod(fl, 2048.0);
    i[k] = std::isfinite(wrapped) ? static_cast<int64_t>(wrapped) : 0;
    f[k] = q - fl;
    s[k] = f[k] * f[k] * (3 - 2 * f[k]);
  }
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int d[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    const int hx = kHash[(i[0] + d[0]) & 2047];
    const int hy = kHash[(hx + i[1] + d[1]) & 2047];
    const double* g = kGradient[(hy + i[2] + d[2]) & 2047];
    double w = 1, dot = 0;
    for (int k = 0; k < 3; ++k) {
      w *= d[k] ? s[k] : 1 - s[k];
      dot += g[k] * (f[k] - d[k]);
    }
    sum += w * dot;
  }
  return kLatticeValue + kGradientLength * sum;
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
double scalar(const Vec3& p, int generator) {
  if (generator == 3) return gradient_noise(p);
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

double octave_noise(const Vec3& p, int generator, bool first) {
  const double n = noise(p, generator);
  if (generator == 1) return n;
  return first ? std::clamp(2 * n - 0.5, 0.0, 1.0) : 2 * n - 0.5;
}

double turbulence(const Vec3& p, const Turbulence& t, int generator) {
  double sum = octave_noise(p, generator, true);
  double scale = t.lambda, weight = t.omega;
  for (int i = 1; i < t.octaves; ++i) {
    sum += weight * octave_noise(p * scale, generator, false);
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
