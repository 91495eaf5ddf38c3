// Parallel rays along direction from the image plane spanned by right and up.
#include "core/cameras/registry.h"

namespace pss {

bool orthographic_ray(const Camera& c, double x0, double y0, Ray& out) {
  out.origin = c.location + x0 * c.right + y0 * c.up;
  out.dir = c.direction;
  return true;
}

}  // namespace pss
