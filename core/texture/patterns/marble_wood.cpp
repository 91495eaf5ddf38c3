// The banded patterns whose classic turbulence POV-Ray applies in a way of its own (r3_4
// "Turbulence": agate, marble, spiral1, spiral2, wood): marble and the spirals add scalar
// turbulence to the band position, wood bends x and y by a sine of the vector turbulence
// (measured, see Wood), agate has its own turbulence (agate_turb, measured). All but agate use the
// triangle wave by default.
#include <algorithm>
#include <cmath>

#include "core/texture/noise.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

// The band position of marble, wood and the spirals wrapped into [0,1) as POV-Ray wraps it
// (measured with ramp_wave: 5.3 gives 0.29995, 2549.3 gives 0.27451, -5.3 gives 0.70005; spiral1
// drifts the same 0.01 over 1000 bands): the remainder of a division by 1.00001, so far bands
// drift by 1e-5 per band, then 1 added below 0.
double band_position(double v) {
  const double m = std::fmod(v, 1.00001);
  return m < 0 ? m + 1 : m;
}

// The spirals' band offset (not measured yet): the scalar turbulence centred on its mean,
// W / 2 (W the sum of the octave weights), and scaled by the amount's x component.
double band_turbulence(const Vec3& p, const PatternModifiers& m) {
  const Turbulence& t = m.turbulence;
  if (!t.active()) return 0;
  double weights = 1, w = 1;
  for (int i = 1; i < t.octaves; ++i) weights += (w *= t.omega);
  return t.amount.x() * (noise::turbulence(p, t, m.noise_generator) - weights / 2);
}

// Marble's band offset: the amount times POV-Ray's scalar turbulence (measured exact through
// marble turbulence a ramp_wave, see noise::turbulence).
double marble_turbulence(const Vec3& p, const PatternModifiers& m) {
  const Turbulence& t = m.turbulence;
  return t.active() ? t.amount.x() * noise::turbulence(p, t, m.noise_generator) : 0;
}

class Marble final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    return band_position(p.x() + marble_turbulence(p, m));
  }
  bool handles_turbulence() const override { return true; }
  WaveType default_wave() const override { return WaveType::Triangle; }
};

// Wood's classic turbulence, measured through wood ramp_wave at single points (slope of the
// value in the amount, then whole grids up to turbulence 0.3, octaves 1 to 6; to 1e-7 at the
// points of tests/data/noise/povray_samples.tsv): x and y each move by sin(2 pi a (coordinate + D)), a the amount's component
// and D that component of the vector turbulence, so the rings wander by up to one unit
// however small the amount.
class Wood final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    const Turbulence& t = m.turbulence;
    if (!t.active()) return band_position(std::hypot(p.x(), p.y()));
    const Vec3 d = noise::dturbulence(p, t, m.noise_generator);
    const double x = p.x() + std::sin(2 * kPi * t.amount.x() * (p.x() + d.x()));
    const double y = p.y() + std::sin(2 * kPi * t.amount.y() * (p.y() + d.y()));
    return band_position(std::hypot(x, y));
  }
  bool handles_turbulence() const override { return true; }
  WaveType default_wave() const override { return WaveType::Triangle; }
};

// spiral1: arms winding around z like a screw thread, the band at z + r + arms * phi / 2 pi,
// phi the angle from -y in [0, 2 pi) (r3_4; measured pixel-exact for 1, 2, 3, 5 arms: the angle
// starts a quarter turn before atan2's, so the offset is arms / 4).
// spiral2: fract(T(r) + T(z + r + arms * phi / 2 pi)), T the triangle wave of period 1 (0 at
// whole numbers, 1 at halves): the rings T(r) and the spiral's own triangle added, so the arms
// read as two sets winding in opposite directions. Found by reading back `spiral2 N ramp_wave`
// on planes z = 0 and z = 0.3 for 1 to 7 arms, where it matches to POV-Ray's 16-bit step.
double triangle_of(double v) {
  const double f = fract(v);
  return f < 0.5 ? 2 * f : 2 - 2 * f;
}

class Spiral final : public PatternFunction {
 public:
  Spiral(double arms, bool crossed) : arms_(arms), crossed_(crossed) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    const double r = std::hypot(p.x(), p.y());
    const double phi = r == 0 ? 0 : p.x() < 0 ? 1.5 * kPi - std::asin(p.y() / r) : 0.5 * kPi + std::asin(p.y() / r);
    const double band = p.z() + r + arms_ * phi / (2 * kPi) + band_turbulence(p, m);
    if (!crossed_) return band_position(band);
    return fract(triangle_of(r) + triangle_of(band));
  }
  bool handles_turbulence() const override { return true; }
  WaveType default_wave() const override { return WaveType::Triangle; }

 private:
  double arms_;
  bool crossed_;
};

// agate: bands along z bent by its own turbulence, measured (through agate_turb 0, then the
// slope in agate_turb at single points, then whole grids to 9e-7):
// (1/2 + sin(2 pi (1.1 z + 1.3 agate_turb T(p))) / 2)^0.77, T the scalar turbulence of 6
// octaves, omega 1/2, lambda 2 (noise::turbulence) under the pattern's noise generator.
class Agate final : public PatternFunction {
 public:
  explicit Agate(double turb) : turb_(turb) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    static const Turbulence kAgateTurb{Vec3::Ones(), 6, 0.5, 2.0};
    const double t = turb_ * noise::turbulence(p, kAgateTurb, m.noise_generator);
    const double s = 0.5 + 0.5 * std::sin(2 * kPi * (1.1 * p.z() + 1.3 * t));
    return std::pow(std::clamp(s, 0.0, 1.0), 0.77);
  }

 private:
  double turb_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_marble(const PatternArgs&) { return std::make_shared<Marble>(); }
std::shared_ptr<const PatternFunction> make_wood(const PatternArgs&) { return std::make_shared<Wood>(); }
std::shared_ptr<const PatternFunction> make_agate(const PatternArgs& a) {
  return std::make_shared<Agate>(a.number("agate_turb", 1.0));
}
std::shared_ptr<const PatternFunction> make_spiral1(const PatternArgs& a) {
  // POV-Ray keeps the number of arms as an integer (measured: spiral1 2.5 draws 2 arms).
  return std::make_shared<Spiral>(std::trunc(a.number("arms", 1)), false);
}
std::shared_ptr<const PatternFunction> make_spiral2(const PatternArgs& a) {
  return std::make_shared<Spiral>(std::trunc(a.number("arms", 1)), true);
}

}  // namespace pss
