// The pinhole camera, POV-Ray's default: rays from the location through the image plane
// spanned by right and up at the end of direction.
#include "core/cameras/registry.h"

namespace pss {

bool perspective_ray(const Camera& c, double x0, double y0, Ray& out) {
  out.origin = c.location;
  out.dir = c.direction + x0 * c.right + y0 * c.up;
  return true;
}

}  // namespace pss
