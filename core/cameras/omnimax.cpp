// omnimax: a 180 degree fisheye for dome theatres, its view axis lowered on wide images so
// that the dome's upper half fills the frame. The mapping below was measured from POV-Ray
// 3.7's renders (every pixel's ray direction decoded from a 16-bit render of a sphere coloured
// by direction, aspect ratios 0.75 to 2; docs/language.md); angle and the vectors' lengths
// play no part beyond |right| / |up|, as the documentation says.
//   - u, v: the image offsets in [-1, 1]; a = |right| / |up|.
//   - The polar centre is the image centre for a <= 1; for a > 1 it lies a - 1 below it, so
//     the top edge stays at 90 degrees, until a reaches kOmnimaxMaxLift + 1 (where the bottom
//     edge is 45 degrees below the axis); wider images keep that centre.
//   - r = |(u a, v - centre)| / radius with radius = min(a, kOmnimaxMaxLift + 1); no ray past
//     r = 1. The angle from the axis is a fifth degree odd polynomial in r (kOmnimaxTheta),
//     fitted to within 2.5e-5 rad, not the linear law of fisheye.
//   - No ray either below the plane 45 degrees under the axis (direction y < -z).
#include <algorithm>

#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

namespace {

// theta(r) = c1 r + c3 r^3 + c5 r^5 (radians); theta(1) = 90.16 degrees.
constexpr double kOmnimaxTheta[] = {1.4112674, -0.0943849, 0.2567363};
// The largest lift of the polar centre below the image centre, in half image heights:
// theta((1 - lift) / (1 + lift)) = 45 degrees (measured 0.28347; the polynomial gives 0.28346).
constexpr double kOmnimaxMaxLift = 0.28346;

double omnimax_theta(double r) {
  const double r2 = r * r;
  return r * (kOmnimaxTheta[0] + r2 * (kOmnimaxTheta[1] + r2 * kOmnimaxTheta[2]));
}

}  // namespace

bool omnimax_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double a = projection::aspect_ratio(c);
  const double radius = std::min(a, 1.0 + kOmnimaxMaxLift);
  const double centre = a > 1.0 ? 1.0 - radius : 0.0;  // v of the polar centre
  const double x = 2.0 * x0 * a, y = 2.0 * y0 - centre;
  const double rad = std::sqrt(x * x + y * y);
  if (rad > radius) return false;
  const double theta = omnimax_theta(rad / radius);
  const double phi = std::atan2(y, x);
  const double st = std::sin(theta);
  if (st * std::sin(phi) < -std::cos(theta)) return false;  // more than 45 degrees down
  out.origin = c.location;
  out.dir = projection::polar_direction(c, phi, theta);
  return true;
}

}  // namespace pss
