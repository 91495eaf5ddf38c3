#include "core/light.h"

namespace pss {

double Light::attenuation(double d) const {
  if (fade_power > 0 && fade_distance != 0) return 2.0 / (1.0 + std::pow(d / fade_distance, fade_power));
  return 1.0;
}

Vec3 Light::grid_point(int u, int v) const {
  const double fu = size1 > 1 ? double(u) / (size1 - 1) - 0.5 : 0.0;
  const double fv = size2 > 1 ? double(v) / (size2 - 1) - 0.5 : 0.0;
  return position + fu * axis1 + fv * axis2;
}

}  // namespace pss
