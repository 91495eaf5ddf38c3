#include "core/texture/patterns/crackle_points.h"

#include <array>
#include <random>
#include <utility>

namespace pss::crackle {
namespace {

constexpr int kSize = 4096;
constexpr uint64_t kMask = kSize - 1;

struct Tables {
  std::array<uint16_t, kSize> permutation;
  std::array<uint32_t, kSize + 2> fractions;  // a point reads three in a row
  Tables() {
    for (int i = 0; i < kSize; ++i) permutation[size_t(i)] = uint16_t(i);
    uint32_t s = 0;
    for (int i = kSize - 1; i >= 0; --i) {
      s = s * 1812433253u + 12345u;
      const uint32_t r = (s >> 16) & 0x7fffu;
      std::swap(permutation[size_t(i)], permutation[r % kSize]);
    }
    std::mt19937 twister;  // default seed 5489, as measured
    for (uint32_t& f : fractions) f = uint32_t(twister());
  }
};

// Built once, on first use (thread-safe static initialisation); read-only afterwards.
const Tables& tables() {
  static const Tables t;
  return t;
}

// Index into fractions of cube (x, y, z). Two's complement & 4095 is the remainder mod 4096,
// so negative cubes continue the period.
size_t slot(int64_t x, int64_t y, int64_t z) {
  const auto& p = tables().permutation;
  const uint64_t hx = p[uint64_t(x) & kMask];
  const uint64_t hy = p[(uint64_t(y) & kMask) ^ hx];
  return p[(uint64_t(z) & kMask) ^ hy];
}

constexpr double kToUnit = 1.0 / 4294967296.0;  // 2^-32

}  // namespace

Vec3 feature_point(int64_t x, int64_t y, int64_t z) {
  const auto& f = tables().fractions;
  const size_t j = slot(x, y, z);
  return Vec3(double(x) + f[j] * kToUnit, double(y) + f[j + 1] * kToUnit, double(z) + f[j + 2] * kToUnit);
}

double cell_value(int64_t x, int64_t y, int64_t z) { return tables().fractions[slot(x, y, z)] * kToUnit; }

}  // namespace pss::crackle
