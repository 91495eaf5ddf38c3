#include "core/camera.h"

#include "core/cameras/registry.h"

namespace pss {

bool Camera::make_ray(double x0, double y0, Ray& out) const {
  if (!camera_type(type).project(*this, x0, y0, out)) return false;
  out.dir.normalize();
  return true;
}

Ray Camera::ray(double x0, double y0) const {
  Ray r{location, direction};
  make_ray(x0, y0, r);
  return r;
}

}  // namespace pss
