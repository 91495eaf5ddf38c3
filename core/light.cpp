#include "core/light.h"

namespace pss {

namespace {

// POV-Ray's smooth step between low and high.
double cubic_spline(double low, double high, double pos) {
  if (pos < low) return 0.0;
  if (pos >= high) return 1.0;
  pos = (pos - low) / (high - low);
  return (3 - 2 * pos) * pos * pos;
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

Vec3 Light::grid_point(int u, int v) const {
  const double fu = size1 > 1 ? double(u) / (size1 - 1) - 0.5 : 0.0;
  const double fv = size2 > 1 ? double(v) / (size2 - 1) - 0.5 : 0.0;
  return position + fu * axis1 + fv * axis2;
}

}  // namespace pss
