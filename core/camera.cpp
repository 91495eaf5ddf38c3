#include "core/camera.h"

namespace pss {

Ray Camera::ray(double x0, double y0) const {
  if (type == Type::Orthographic)
    return {location + x0 * right + y0 * up, direction.normalized()};
  return {location, (direction + x0 * right + y0 * up).normalized()};
}

}  // namespace pss
