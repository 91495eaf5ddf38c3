// What several projections share: POV-Ray's polar image coordinates and the ratio of the
// right and up lengths.
#pragma once

#include <cmath>

#include "core/camera.h"

namespace pss::projection {

// |right| / |up|: the projections that ignore the vectors' lengths still take their ratio.
inline double aspect_ratio(const Camera& c) { return c.right.norm() / c.up.norm(); }

// The direction at polar image angle phi and angle theta from the view axis, in the camera's
// unit basis.
inline Vec3 polar_direction(const Camera& c, double phi, double theta) {
  const double st = std::sin(theta);
  return std::cos(phi) * st * c.right.normalized() + std::sin(phi) * st * c.up.normalized() +
         std::cos(theta) * c.direction.normalized();
}

// The polar angle of image point (x, y), as POV-Ray computes it (asin, not atan2).
inline double polar_angle(double x, double y, double rad) {
  if (rad == 0.0) return 0.0;
  return x < 0.0 ? kPi - std::asin(y / rad) : std::asin(y / rad);
}

}  // namespace pss::projection
