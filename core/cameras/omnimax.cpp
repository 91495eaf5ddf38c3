// omnimax: a 180 degree fisheye for dome theatres, the circle filling the image (an ellipse
// on a wide one). Open: POV-Ray 3.7 moves the view centre below the image centre and
// stretches the frame in a way not reproduced here (camera/omnimax.pov: 12 dB).
#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

bool omnimax_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double x = 2.0 * x0, y = 2.0 * y0;
  const double rad = std::sqrt(x * x + y * y);
  if (rad > 1.0) return false;
  out.origin = c.location;
  out.dir = projection::polar_direction(c, projection::polar_angle(x, y, rad), rad * kPi / 2.0);
  return true;
}

}  // namespace pss
