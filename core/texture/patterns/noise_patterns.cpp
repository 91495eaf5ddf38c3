// The noise patterns: bozo, spotted, bumps, dents, granite, wrinkles, on POV-Ray's measured
// noise (core/texture/noise.h); their values are POV-Ray's (measured, docs/language.md 5.7.1).
// bumps, dents and wrinkles perturb normals by a formula of their own.
#include <algorithm>
#include <cmath>

#include "core/texture/noise.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

enum class NoiseKind { Bozo, Bumps, Dents, Granite, Wrinkles };

// Normal tilt per unit of bump amount. bumps adds amount * dnoise (measured exact on POV-Ray's
// lit-plane render, tests/test_texture_patterns_normals.cpp); wrinkles' gain is fitted to the
// spread of that render. POV-Ray's wrinkles tilts normals on average toward +x+y+z
// (measured: a plane lit from +x renders 30 levels brighter); kWrinklesBias reproduces that.
constexpr double kBumpsGain = 1.0;
constexpr double kWrinklesGain = 0.83;
constexpr double kWrinklesBias = 0.36;

// The noise as granite and wrinkles use it: the first octave of the scalar turbulence,
// clamp(2 n - 1/2, 0, 1) (generator 1: n itself; noise::octave_noise).
double clipped_noise(const Vec3& p, int gen) { return noise::octave_noise(p, gen, true); }

// Wrinkles: ten octaves, sum_i clipped(2^i p) / 2^(i+1) (measured exact: a fit of POV-Ray's
// values on the octaves returns these weights with no residual).
double wrinkles_value(const Vec3& p, int gen) {
  double sum = 0, scale = 1, weight = 0.5;
  for (int i = 0; i < 10; ++i) {
    sum += weight * clipped_noise(p * scale, gen);
    scale *= 2;
    weight *= 0.5;
  }
  return sum;
}

// Granite: six octaves from four times the pattern's scale, sum_i |clipped(4 2^i p) - 1/2| / 2^i
// (measured exact as wrinkles).
double granite_value(const Vec3& p, int gen) {
  double sum = 0, freq = 1;
  for (int i = 0; i < 6; ++i) {
    sum += std::fabs(clipped_noise(p * (4 * freq), gen) - 0.5) / freq;
    freq *= 2;
  }
  return sum;
}

Vec3 wrinkles_gradient(const Vec3& p, int gen) {
  Vec3 g = Vec3::Zero();
  double scale = 1, weight = 1;
  for (int i = 0; i < 10; ++i) {
    g += weight * noise::dnoise(p * scale, gen);
    scale *= 2;
    weight *= 0.5;
  }
  return g;
}

class NoisePattern final : public PatternFunction {
 public:
  explicit NoisePattern(NoiseKind k) : kind_(k) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    const int gen = m.noise_generator;
    switch (kind_) {
      case NoiseKind::Dents: {
        const double n = noise::noise(p, gen);
        return n * n * n;
      }
      case NoiseKind::Granite: return std::min(1.0, granite_value(p, gen));
      case NoiseKind::Wrinkles: return std::clamp(wrinkles_value(p, gen), 0.0, 1.0);
      case NoiseKind::Bozo:
      case NoiseKind::Bumps: break;
    }
    return noise::noise(p, gen);
  }
  // bumps: the normal tilted along the vector noise; dents: along the noise gradient,
  // weighted by noise^3 (deep dents where noise is high); wrinkles: the octave sum.
  // n and the tilt are in pattern space; Normal::perturb carries the result to world space.
  bool perturb_normal(const Vec3& p, const PatternModifiers& m, double amount, Vec3& n,
                      ThreadContext&) const override {
    const int gen = m.noise_generator;
    Vec3 d;
    switch (kind_) {
      case NoiseKind::Bumps: d = kBumpsGain * noise::dnoise(p, gen); break;
      case NoiseKind::Dents: {
        const double v = noise::noise(p, gen);
        d = noise::dnoise(p, gen) * (v * v * v);
        break;
      }
      case NoiseKind::Wrinkles: d = kWrinklesGain * wrinkles_gradient(p, gen) + Vec3::Constant(kWrinklesBias); break;
      default: return false;
    }
    const Vec3 out = n + amount * d;
    if (out.squaredNorm() > 0) n = out.normalized();
    return true;
  }

 private:
  NoiseKind kind_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_bozo(const PatternArgs&) {
  return std::make_shared<NoisePattern>(NoiseKind::Bozo);
}
std::shared_ptr<const PatternFunction> make_bumps(const PatternArgs&) {
  return std::make_shared<NoisePattern>(NoiseKind::Bumps);
}
std::shared_ptr<const PatternFunction> make_dents(const PatternArgs&) {
  return std::make_shared<NoisePattern>(NoiseKind::Dents);
}
std::shared_ptr<const PatternFunction> make_granite(const PatternArgs&) {
  return std::make_shared<NoisePattern>(NoiseKind::Granite);
}
std::shared_ptr<const PatternFunction> make_wrinkles(const PatternArgs&) {
  return std::make_shared<NoisePattern>(NoiseKind::Wrinkles);
}

}  // namespace pss
