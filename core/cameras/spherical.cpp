// spherical: longitude across the image (`angle` degrees), latitude up it (v_angle degrees),
// as spherical map_type 1 reads an image; the vectors' lengths do not matter.
#include <cmath>

#include "core/cameras/registry.h"

namespace pss {

namespace {
// v rotated by angle (radians) about unit axis a, POV-Ray's axis rotation (left-handed).
Vec3 rotated(const Vec3& v, const Vec3& a, double angle) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  return v * cs + a.cross(v) * -sn + a * a.dot(v) * (1 - cs);
}
}  // namespace

bool spherical_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double lat = y0 * c.v_angle * kPi / 180.0, lon = x0 * c.angle * kPi / 180.0;
  const Vec3 v = rotated(c.direction.normalized(), c.right.normalized(), lat);
  out.origin = c.location;
  out.dir = rotated(v, c.up.normalized(), -lon);
  return true;
}

}  // namespace pss
