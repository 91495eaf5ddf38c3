// omnimax: a 180 degree fisheye for dome theatres, its view centre moved down so that the
// image shows more above the horizon than below (POV-Ray's fixed 1.2 x 1.0 frame).
#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

bool omnimax_ray(const Camera& c, double x0, double y0, Ray& out) {
  double x = 2.4 * x0, y = 2.0 * y0 + 0.29;
  const double aspect = projection::aspect_ratio(c);
  if (aspect > 1.0) x *= aspect;
  else y /= aspect;
  const double rad = std::sqrt(x * x + y * y);
  if (rad > 1.0) return false;
  out.origin = c.location;
  out.dir = projection::polar_direction(c, projection::polar_angle(x, y, rad), rad * kPi / 2.0);
  return true;
}

}  // namespace pss
