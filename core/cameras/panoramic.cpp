// panoramic: a cylindrical equirectangular view, 180 degrees across, the height going to the
// poles; right, up and direction are the ellipsoid's axes (their lengths matter).
#include <cmath>

#include "core/cameras/registry.h"

namespace pss {

bool panoramic_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double ax = (0.5 - x0) * kPi;
  const double ay = y0 * kPi;
  constexpr double kEpsilon = 1e-10, kHuge = 2.0e10;  // POV-Ray's EPSILON and BOUND_HUGE
  double ty;
  if (std::abs(kPi / 2 - std::abs(ay)) < kEpsilon) ty = ay > 0 ? kHuge : -kHuge;
  else ty = std::tan(ay);
  out.origin = c.location;
  out.dir = std::cos(ax) * c.right + ty * c.up + std::sin(ax) * c.direction;
  return true;
}

}  // namespace pss
