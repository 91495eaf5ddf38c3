// fisheye: a circular image of `angle` degrees across (360: all around), the angle from the
// view axis growing linearly with the distance from the centre; outside the circle there is
// no ray.
#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

bool fisheye_ray(const Camera& c, double x0, double y0, Ray& out) {
  // The image plane is measured in the lengths of right and up (measured: right 1.6, up 1.2
  // on a 4:3 image gives a circle 1/1.2 of the height across).
  const double x = 2.0 * x0 * c.right.norm(), y = 2.0 * y0 * c.up.norm();
  const double rad = std::sqrt(x * x + y * y);
  if (rad > 1.0) return false;
  out.origin = c.location;
  out.dir = projection::polar_direction(c, projection::polar_angle(x, y, rad), rad * c.angle * kPi / 360.0);
  return true;
}

}  // namespace pss
