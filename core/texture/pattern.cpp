#include "core/texture/pattern.h"

#include <algorithm>
#include <cmath>

#include "core/texture/noise.h"
#include "core/texture/warp.h"

namespace pss {

namespace {

// r3_4 "Waveforms", each checked against POV-Ray on gradient x (tests/test_texture_patterns_waves.cpp).
double shape_wave(double v, WaveType wave, double exponent) {
  switch (wave) {
    case WaveType::Triangle: return v < 0.5 ? 2 * v : 2 - 2 * v;
    case WaveType::Sine: return 0.5 + 0.5 * std::sin(2 * kPi * v);
    case WaveType::Scallop: return std::fabs(std::sin(kPi * v));
    case WaveType::Cubic: return v * v * (3 - 2 * v);
    case WaveType::Poly: return std::pow(std::max(v, 0.0), exponent);
    case WaveType::Ramp:
    case WaveType::Default: break;
  }
  return v;
}

}  // namespace

Vec3 Pattern::pattern_point(const PatternPoint& at, ThreadContext&) const {
  Vec3 p = mods_.uv_mapping && at.has_uv ? Vec3(at.u, at.v, 0) : at.p;
  p = mods_.space.inv_point(p);
  for (auto w = mods_.warps.rbegin(); w != mods_.warps.rend(); ++w) p = apply_warp(*w, p, mods_.noise_generator);
  if (fn_ && !fn_->handles_turbulence()) p = noise::turbulate(p, mods_.turbulence, mods_.noise_generator);
  return p;
}

int Pattern::index(const PatternPoint& at, ThreadContext& ctx) const {
  const Vec3 p = pattern_point(at, ctx);
  const double v = fn_->value(p, at, mods_, ctx);
  const int i = std::isfinite(v) ? static_cast<int>(v) : 0;
  return std::clamp(i, 0, fn_->list_size() - 1);
}

double Pattern::value(const PatternPoint& at, ThreadContext& ctx) const {
  return value_at(pattern_point(at, ctx), at, ctx);
}

double Pattern::value_at(const Vec3& p, const PatternPoint& at, ThreadContext& ctx) const {
  double v = fn_->value(p, at, mods_, ctx);
  if (!std::isfinite(v)) v = 0;
  if (fn_->list_size() > 0) return v;
  // New = fmod(Old * frequency + phase, 1) (r3_4 "Frequency and Phase"), only when either is
  // given, so that a pattern's value 1 stays 1.
  if (mods_.frequency != 1 || mods_.phase != 0) {
    v = v * mods_.frequency + mods_.phase;
    v -= std::floor(v);
  } else if (v < 0 || v > 1) {
    v -= std::floor(v);  // a pattern that leaves the wrap to frequency (gradient below 0)
  }
  const WaveType wave = mods_.wave == WaveType::Default ? fn_->default_wave() : mods_.wave;
  return std::clamp(shape_wave(v, wave, mods_.wave_exponent), 0.0, 1.0);
}

}  // namespace pss
