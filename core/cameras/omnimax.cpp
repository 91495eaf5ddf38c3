// omnimax: POV-Ray's dome-theatre fisheye. The image is polar about a centre that sits on the
// image centre for |right|/|up| <= 1 and moves down on wider frames; the angle from the view
// axis is an odd polynomial of the distance r from that centre (slope 1.411269 at r = 0, about
// 90 degrees at r = 1), and nothing below 45 degrees under the view axis is seen. Measured
// against POV-Ray 3.7 (tests/reference/scenes/66_camera_omnimax.pov, camera/omnimax.pov); the
// constants are POV-Ray's.
#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

namespace {

// The widest frame whose polar centre still moves with the aspect ratio; wider frames are
// stretched sideways instead and keep the centre where this one has it.
constexpr double kOmnimaxMaxAspect = 1.283458;

// The angle from the view axis at distance r from the polar centre (r = 1: the rim).
double omnimax_theta(double r) {
  const double r3 = r * r * r;
  return 1.411269 * r - 0.09439 * r3 + 0.25674 * r3 * r * r;
}

}  // namespace

bool omnimax_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double aspect = projection::aspect_ratio(c);
  double x = 2.0 * x0, y = 2.0 * y0;
  if (aspect > kOmnimaxMaxAspect) {
    x *= aspect / kOmnimaxMaxAspect;
    y = (y - 1.0) / kOmnimaxMaxAspect + 1.0;
  } else if (aspect > 1.0) {
    y = (y - 1.0) / aspect + 1.0;
  } else {
    y /= aspect;
  }
  const double rad = std::sqrt(x * x + y * y);
  if (rad > 1.0) return false;
  const double phi = projection::polar_angle(x, y, rad), theta = omnimax_theta(rad);
  // The dome's lower edge: sin(phi) sin(theta) < -cos(theta) is more than 45 degrees below.
  if (std::sin(phi) * std::sin(theta) < -std::cos(theta)) return false;
  out.origin = c.location;
  out.dir = projection::polar_direction(c, phi, theta);
  return true;
}

}  // namespace pss
