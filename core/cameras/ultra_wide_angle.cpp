// ultra_wide_angle: `angle` degrees across, the vertical angle in proportion to |up| / |right|;
// angles past 180 wrap the image round (a full view at 360).
#include "core/cameras/projection_util.h"
#include "core/cameras/registry.h"

namespace pss {

bool ultra_wide_angle_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double ax = x0 * c.angle / 180.0 * kPi;
  const double ay = y0 * c.angle / projection::aspect_ratio(c) / 180.0 * kPi;
  out.origin = c.location;
  out.dir = std::sin(ax) * c.right.normalized() + std::sin(ay) * c.up.normalized() +
            std::cos(ax) * std::cos(ay) * c.direction.normalized();
  return true;
}

}  // namespace pss
