// The internal functions made of noise: f_noise3d, f_noise_generator and the multifractals
// f_ridged_mf and f_hetero_mf (functions.inc documents their parameters). The noise is POV-Ray's,
// measured (core/texture/noise.h); f_noise3d's values are tested against POV-Ray's
// (tests/test_texture_noise_samples.cpp), the multifractals' formulas are from the docs only.
#include <algorithm>
#include <cmath>

#include "core/function/internal.h"
#include "core/texture/noise.h"

namespace pss::fn {

namespace {

Vec3 point(const double* p) { return {p[0], p[1], p[2]}; }

// functions.inc's generator parameter: POV-Ray keeps its two low bits (0 behaves as its
// default here, 2).
int generator(double g) {
  const int n = whole(g, 0, 1 << 30) & 3;
  return n == 0 ? 2 : n;
}

double f_noise3d(const double* p, const InternalEnv& env) { return noise::noise(point(p), env.noise_generator); }

double f_noise_generator(const double* p, const InternalEnv&) { return noise::noise(point(p), generator(p[3])); }

// Signed noise in [-1, 1].
double signed_noise(const Vec3& v, int gen) { return noise::noise(v, gen) * 2 - 1; }

// Ridged multifractal: p3 H, p4 lacunarity, p5 octaves, p6 offset, p7 gain, p8 generator.
double f_ridged_mf(const double* p, const InternalEnv&) {
  const int gen = generator(p[8]);
  const double step = std::pow(p[4], -p[3]);  // each octave's weight factor: lacunarity^-H
  Vec3 v = point(p);
  auto ridge = [&](const Vec3& at) {
    const double s = p[6] - std::fabs(signed_noise(at, gen));
    return s * s;
  };
  double signal = ridge(v);
  double result = signal, weight_of_octave = 1;
  const int octaves = whole(std::ceil(p[5]), 1, 64);  // POV-Ray: i < octaves, its fraction counting as one more
  for (int i = 1; i < octaves; ++i) {
    v *= p[4];
    weight_of_octave *= step;
    const double weight = std::clamp(signal * p[7], 0.0, 1.0);
    signal = ridge(v) * weight;
    result += signal * weight_of_octave;
  }
  return result;
}

// Heterogeneous multifractal: p3 H, p4 lacunarity, p5 octaves (a fraction adds a partial
// octave), p6 offset, p7 scaling exponent (whole), p8 generator.
double f_hetero_mf(const double* p, const InternalEnv&) {
  const int gen = generator(p[8]);
  const double step = std::pow(p[4], -p[3]);
  Vec3 v = point(p);
  double signal = signed_noise(v, gen) + p[6];
  double weight = step;
  v *= p[4];
  const int octaves = whole(std::ceil(p[5]), 1, 64), power = whole(p[7], 0, 64);
  for (int i = 1; i < octaves; ++i) {
    double inc = (signed_noise(v, gen) + p[6]) * weight;
    for (int k = power; k > 0; --k) inc *= signal;
    signal += inc;
    v *= p[4];
    weight *= step;
  }
  const double fraction = octaves < 64 ? p[5] - std::trunc(p[5]) : 0;
  if (fraction != 0) signal += fraction * (signed_noise(v, gen) + p[6]) * weight * signal;
  return signal;
}

// Ridged noise: p3 lambda, p4 octaves (a fraction adds a partial octave), p5 omega, p6 offset,
// p7 ridge, p8 generator; normalised by the octaves' total weight.
double f_ridge(const double* p, const InternalEnv&) {
  const int gen = generator(p[8]);
  const Vec3 e = point(p);
  const double ridge = p[7], off = p[6];
  const double rscale = 1 / std::max(ridge, 1 - ridge), scale = 1 / std::max(off, 1 - off);
  auto octave = [&](const Vec3& v) { return std::fabs(noise::noise(v, gen) - ridge) * rscale - off; };
  const int octaves = whole(p[4], 0, 64);
  double value = octave(e), total = 1, l = p[3], o = p[5];
  for (int i = 2; i <= octaves; ++i) {
    value += o * octave(e * l);
    total += o;
    l *= p[3];
    o *= p[5];
  }
  const double fraction = octaves < 64 ? p[4] - octaves : 0;
  if (fraction != 0) {
    value += o * octave(e * l) * fraction;
    total += o * fraction;
  }
  return value * scale / total;
}

}  // namespace

InternalFn internal_noise(int index) {
  switch (index) {
    case 29: return f_hetero_mf;
    case 58: return f_ridge;
    case 59: return f_ridged_mf;
    case 76: return f_noise3d;
    case 78: return f_noise_generator;
    default: return nullptr;
  }
}

}  // namespace pss::fn
