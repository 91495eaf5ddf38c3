#include "core/light.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace pss {

namespace {

// POV-Ray's smooth step between low and high.
double cubic_spline(double low, double high, double pos) {
  if (pos < low) return 0.0;
  if (pos >= high) return 1.0;
  pos = (pos - low) / (high - low);
  return (3 - 2 * pos) * pos * pos;
}

// SplitMix64's finaliser: every input bit changes about half the output bits.
uint64_t mix64(uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

}  // namespace

void Light::prepare() {
  const Vec3 d = point_at - position;
  axis = d.norm() > 0 ? Vec3(d.normalized()) : Vec3::UnitZ();
  cos_radius = std::cos(radius * kPi / 180.0);
  cos_falloff = std::cos(falloff * kPi / 180.0);
}

double Light::attenuation(double d) const {
  if (fade_power > 0 && fade_distance != 0) return 2.0 / (1.0 + std::pow(d / fade_distance, fade_power));
  return 1.0;
}

double Light::beam(const Vec3& p) const {
  switch (kind) {
    case Kind::Point:
      return 1.0;
    case Kind::Spot: {
      const Vec3 v = p - position;
      const double len = v.norm();
      const double cos_theta = len > 0 ? v.dot(axis) / len : 1.0;
      if (cos_theta <= 0) return 0.0;
      double a = tightness != 0 ? std::pow(cos_theta, tightness) : 1.0;
      if (cos_radius > 0) a *= cubic_spline(cos_falloff, cos_radius, cos_theta);
      return a;
    }
    case Kind::Cylinder: {
      const Vec3 v = p - position;
      const double k = v.dot(axis);
      if (k <= 0) return 0.0;
      const double len = (v - k * axis).norm();
      if (len >= falloff) return 0.0;
      const double dist = 1.0 - len / falloff;
      double a = tightness != 0 ? std::pow(dist, tightness) : 1.0;
      if (radius > 0 && len > radius) a *= cubic_spline(0.0, 1.0 - radius / falloff, dist);
      return a;
    }
  }
  return 1.0;
}

// orient, measured with a pinhole under the light (the image of each sample on the floor):
// axis2 becomes the world z axis projected onto the plane facing the lit point, axis1 the
// direction across both, both as long as axis1 (POV-Ray: "only the length of the first axis
// will be used"). Looking along z, x takes z's part (not measured: the rule has no answer).
Light::AreaAxes Light::area_axes(const Vec3& lit) const {
  if (!orient) return {axis1, axis2};
  const Vec3 n = (position - lit).normalized();
  Vec3 along = Vec3::UnitZ() - n.z() * n;
  if (along.squaredNorm() < 1e-12) along = Vec3::UnitX() - n.x() * n;
  along.normalize();
  const double length = axis1.norm();
  return {n.cross(along) * length, along * length};
}

uint64_t Light::jitter_seed(const Vec3& lit, int light_index) {
  uint64_t h = mix64(uint64_t(uint32_t(light_index)) + 0x9e3779b97f4a7c15ull);
  for (int k = 0; k < 3; ++k) h = mix64(h ^ std::bit_cast<uint64_t>(lit[k] + 0.0));  // -0 as +0
  return h;
}

double Light::sample_jitter(uint64_t seed, int u, int v, int along) const {
  const uint64_t sample = (uint64_t(uint32_t(v)) * uint64_t(size1) + uint64_t(uint32_t(u))) * 2 + uint64_t(along);
  return double(mix64(seed + sample * 0x9e3779b97f4a7c15ull) >> 11) * 0x1p-53 - 0.5;
}

Vec3 Light::grid_point(int u, int v, const AreaAxes& axes, double du, double dv) const {
  double fu = size1 > 1 ? (u + du) / (size1 - 1) - 0.5 : 0.0;
  double fv = size2 > 1 ? (v + dv) / (size2 - 1) - 0.5 : 0.0;
  if (circular && (fu != 0 || fv != 0)) {
    // The square ring through the sample onto the circle of the same half-width (measured:
    // the grid's corners land at 45 degrees, its edge middles stay).
    const double scale = std::max(std::abs(fu), std::abs(fv)) / std::hypot(fu, fv);
    fu *= scale;
    fv *= scale;
  }
  return position + fu * axes.axis1 + fv * axes.axis2;
}

}  // namespace pss
