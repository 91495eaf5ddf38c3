// ripples and waves (circular waves from ten fixed centres in the unit cube, r3_4
// "Ripples Pattern") and quilted (cushions over unit cubes, control0/control1).
#include <array>
#include <cmath>
#include <vector>

#include "core/texture/patterns/cell_hash.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

constexpr int kWaveCentres = 10;
// Normal tilt per unit of bump amount (pattern space), fitted to the spread of POV-Ray's
// lit-plane renders (tests/test_texture_patterns_normals.cpp, patterns scaled 0.5). Twice the
// first fit, which was made while the tilt was wrongly carried by the pattern's normal
// transform (x2 at scale 0.5) before Normal::perturb carried it again.
constexpr double kRipplesGain = 1.18;
constexpr double kWavesGain = 8.6;

const std::array<Vec3, kWaveCentres>& wave_centres() {
  static const std::array<Vec3, kWaveCentres> c = [] {
    std::array<Vec3, kWaveCentres> v;
    for (int i = 0; i < kWaveCentres; ++i) v[i] = Vec3(cell_random(i, 7, 0, 0), cell_random(i, 7, 0, 1), cell_random(i, 7, 0, 2));
    return v;
  }();
  return c;
}

// The i-th wave centre: the fixed ten, then more of the same sequence (number_of_waves).
Vec3 wave_centre(int i) {
  if (i < kWaveCentres) return wave_centres()[size_t(i)];
  return Vec3(cell_random(i, 7, 0, 0), cell_random(i, 7, 0, 1), cell_random(i, 7, 0, 2));
}

class Ripples final : public PatternFunction {
 public:
  // count: global_settings { number_of_waves }.
  Ripples(bool waves, int count) : waves_(waves) {
    for (int i = 0; i < count; ++i) centres_.push_back(wave_centre(i));
  }
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    double sum = 0;
    for (const Vec3& c : centres_) {
      const double d = (p - c).norm();
      sum += waves_ ? std::cos(2 * kPi * d) : std::sin(2 * kPi * d);
    }
    return 0.5 + 0.5 * sum / double(centres_.size());
  }
  // Each centre tilts the normal along its radial direction by the slope of its wave; waves
  // fade with distance (1 / (1 + d)).
  // n and the tilt are in pattern space; Normal::perturb carries the result to world space.
  bool perturb_normal(const Vec3& p, const PatternModifiers& m, double amount, Vec3& n,
                      ThreadContext&) const override {
    Vec3 g = Vec3::Zero();
    for (const Vec3& c : centres_) {
      const Vec3 r = p - c;
      const double d = r.norm();
      if (d == 0) continue;
      const double phase = 2 * kPi * (d * m.frequency + m.phase);
      const double slope = waves_ ? -std::sin(phase) / (1 + d) : std::cos(phase);
      g += r / d * slope;
    }
    const Vec3 out = n + amount * (waves_ ? kWavesGain : kRipplesGain) * (g / double(centres_.size()));
    if (out.squaredNorm() > 0) n = out.normalized();
    return true;
  }

 private:
  bool waves_;
  std::vector<Vec3> centres_;
};

// quilted (r3_4 "Quilted Pattern"): the offset d of the point from the centre of its unit
// cube is scaled by a cubic Bezier of its length, 0 at the centre and 1 at length 1, with
// control0 and control1 its inner control points; the value is the sum of the scaled offset's
// absolute components over 1.5 sqrt(3) (measured pixel-exact on POV-Ray 3.7 renders; a mean,
// sum / 3, reads 2 / sqrt(3) too dark everywhere).
double quilt_cubic(double t, double c0, double c1) {
  const double s = 1 - t;
  return t * t * t + 3 * t * s * s * c0 + 3 * t * t * s * c1;
}

class Quilted final : public PatternFunction {
 public:
  Quilted(double c0, double c1) : c0_(c0), c1_(c1) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return offset(p).cwiseAbs().sum() / (1.5 * std::sqrt(3.0));
  }
  // As a normal, POV-Ray adds the scaled offset times the amount to the normal (r3_4: quilted
  // has its own normal, not the pattern's slope).
  bool perturb_normal(const Vec3& p, const PatternModifiers&, double amount, Vec3& n, ThreadContext&) const override {
    const Vec3 out = n + amount * offset(p);
    if (out.squaredNorm() > 0) n = out.normalized();
    return true;
  }

 private:
  // The point's offset d from the centre of its unit cube, scaled by the cubic of its length.
  Vec3 offset(const Vec3& p) const {
    Vec3 d;
    for (int k = 0; k < 3; ++k) d[k] = p[k] - std::floor(p[k]) - 0.5;
    return quilt_cubic(d.norm(), c0_, c1_) * d;
  }
  double c0_, c1_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_ripples(const PatternArgs& a) {
  return std::make_shared<Ripples>(false, a.number_of_waves());
}
std::shared_ptr<const PatternFunction> make_waves(const PatternArgs& a) {
  return std::make_shared<Ripples>(true, a.number_of_waves());
}
std::shared_ptr<const PatternFunction> make_quilted(const PatternArgs& a) {
  return std::make_shared<Quilted>(a.number("control0", 1), a.number("control1", 1));
}

}  // namespace pss
