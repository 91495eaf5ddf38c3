#include "core/cameras/focal_blur.h"

#include <cmath>

namespace pss {

namespace {

uint32_t mix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

double unit_hash(uint32_t a, uint32_t b, uint32_t c) {
  return double(mix(a * 0x8da6b343u ^ b * 0xd8163841u ^ c * 0xcb1ab31fu)) / 4294967296.0;
}

// The standard normal quantile, by Newton steps on erfc (converges in a few steps from 0).
double normal_quantile(double p) {
  double z = 0;
  for (int i = 0; i < 40; ++i) {
    const double f = 0.5 * std::erfc(-z / std::sqrt(2.0)) - p;
    const double d = std::exp(-0.5 * z * z) / std::sqrt(2 * kPi);
    const double step = f / d;
    z -= step;
    if (std::abs(step) < 1e-12) break;
  }
  return z;
}

}  // namespace

LensSample lens_sample(uint32_t hx, uint32_t hy, int i, int count) {
  LensSample s;
  const auto k = static_cast<uint32_t>(i);
  s.dx = unit_hash(hx, hy, 2 * k) - 0.5;
  s.dy = unit_hash(hx, hy, 2 * k + 1) - 0.5;
  // Vogel's spiral covers the disc evenly for any count; the per-pixel turn keeps
  // neighbouring pixels from sharing one pattern.
  constexpr double kGoldenAngle = 2.399963229728653;
  const double turn = 2 * kPi * unit_hash(hx, hy, 0xffffffffu);
  const double r = std::sqrt((i + 0.5) / count);
  const double a = turn + i * kGoldenAngle;
  s.u = r * std::cos(a);
  s.v = r * std::sin(a);
  return s;
}

Ray through_lens(const Camera& c, const Ray& ray, double u, double v) {
  const Vec3 view = c.direction.normalized();
  const double focal_distance = (c.focal_point - c.location).dot(view);
  const double radius = 0.5 * c.aperture;
  const Vec3 offset = radius * (u * c.right.normalized() + v * c.up.normalized());
  // As POV-Ray: the focal distance along the ray itself, so sharp points lie on a sphere.
  Ray out{ray.origin + offset, (ray.dir * focal_distance - offset).normalized()};
  return out;
}

double blur_threshold(const Camera& c, int n) {
  // Wilson-Hilferty: the chi-square quantile of n degrees of freedom at 1 - confidence.
  const double k = n;
  const double z = normal_quantile(1.0 - c.confidence);
  const double t = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
  return c.variance * k * std::max(0.0, t * t * t);
}

}  // namespace pss
