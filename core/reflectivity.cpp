#include "core/reflectivity.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace pss {

double metallic_fresnel(double cos_angle) {
  const double x = std::abs(std::acos(std::clamp(cos_angle, -1.0, 1.0))) / (0.5 * kPi);
  return std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
}

bool has_reflection(const Finish& f) {
  return (f.reflection != 0).any() || (f.reflection_variable && (f.reflection_min != 0).any());
}

// The unpolarised Fresnel reflectance for relative ior n:
// R = 1/2 ((g-c)/(g+c))^2 (1 + ((c(g+c)-1)/(c(g-c)+1))^2), g = sqrt(n^2 + c^2 - 1);
// total internal reflection (no g) reflects fully.
static double fresnel(double c, double n) {
  const double sqx = n * n + c * c - 1.0;
  if (sqx <= 0) return 1.0;
  const double g = std::sqrt(sqx);
  double f = 0.5 * (g - c) * (g - c) / ((g + c) * (g + c));
  const double a = c * (g + c) - 1.0, b = c * (g - c) + 1.0;
  f *= 1.0 + a * a / (b * b);
  return std::clamp(f, 0.0, 1.0);
}

RGB reflectivity(const Finish& f, double cos_i, double ior_ratio, const RGB& pigment) {
  const RGB& max = f.reflection;
  const RGB& min = f.reflection_variable ? f.reflection_min : f.reflection;
  RGB r;
  if (f.reflection_fresnel) {
    r = fresnel(cos_i, ior_ratio) * (max - min) + min;
  } else {
    const double frac = f.reflection_falloff != 1.0 ? std::pow(1.0 - cos_i, f.reflection_falloff) : 1.0 - cos_i;
    if (std::abs(frac) < kPovrayEpsilon) r = min;
    else if (std::abs(frac - 1.0) < kPovrayEpsilon) r = max;
    else r = frac * (max - min) + min;
  }
  if (f.reflection_metallic != 0) {
    const double fr = metallic_fresnel(cos_i);
    r *= RGB::Ones() + f.reflection_metallic * (1.0 - fr) * (pigment - RGB::Ones());
  }
  return r;
}

double reflection_weight(const Finish& f, const RGB& reflectivity) {
  if (f.reflection_fresnel) return reflectivity.maxCoeff();
  const double lo = f.reflection_variable ? f.reflection_min.maxCoeff() : f.reflection.maxCoeff();
  return std::max(f.reflection.maxCoeff(), lo);
}

RGB interior_fade(const Interior& in, double distance) {
  if (!(in.fade_power > 0) || std::abs(in.fade_distance) <= kPovrayEpsilon) return RGB::Ones();
  const double depth = distance / in.fade_distance;
  if (in.fade_power >= 1000)  // POV-Ray's exponential (physically based) fading
    return (-(RGB::Ones() - in.fade_color) * depth).exp();
  const double w = 1.0 + std::pow(depth, in.fade_power);
  return in.fade_color + (RGB::Ones() - in.fade_color) / w;
}

double crand_noise(const Vec3& p, int light_index) {
  uint64_t h = 0x9e3779b97f4a7c15ull ^ static_cast<uint64_t>(light_index);
  for (int k = 0; k < 3; ++k) {  // splitmix64 over the coordinates' bits
    h ^= std::bit_cast<uint64_t>(p[k] + 0.0);  // + 0.0: -0 and 0 hash alike
    h += 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
  }
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace pss
