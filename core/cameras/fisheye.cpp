// fisheye: a circular image of `angle` degrees across (360: all around), the angle from the
// view axis growing linearly with the distance from the centre. The circle fits the shorter
// side when right and up differ in length; outside it there is no ray.
#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

bool fisheye_ray(const Camera& c, double x0, double y0, Ray& out) {
  double x = 2.0 * x0, y = 2.0 * y0;
  const double aspect = projection::aspect_ratio(c);
  if (aspect > 1.0) x *= aspect;
  else y /= aspect;
  const double rad = std::sqrt(x * x + y * y);
  if (rad > 1.0) return false;
  out.origin = c.location;
  out.dir = projection::polar_direction(c, projection::polar_angle(x, y, rad), rad * c.angle * kPi / 360.0);
  return true;
}

}  // namespace pss
