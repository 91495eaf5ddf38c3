// cylinder 1-4: the image wrapped on a cylinder, `angle` degrees round it. 1: vertical axis,
// one viewpoint; 2: horizontal axis, one viewpoint; 3 and 4: the same with the viewpoint
// moving along the axis (parallel rays along it). The vectors the angle turns between are
// taken as unit vectors; the one along the axis keeps its length (it sets the height).
#include <cmath>

#include "core/cameras/registry.h"

namespace pss {

namespace {
double radians_of(const Camera& c, double t) { return t * c.angle * kPi / 180.0; }
}  // namespace

bool cylinder1_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double a = radians_of(c, x0);
  out.origin = c.location;
  out.dir = std::sin(a) * c.right.normalized() + y0 * c.up + std::cos(a) * c.direction.normalized();
  return true;
}

bool cylinder2_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double a = radians_of(c, y0);
  out.origin = c.location;
  out.dir = x0 * c.right + std::sin(a) * c.up.normalized() + std::cos(a) * c.direction.normalized();
  return true;
}

bool cylinder3_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double a = radians_of(c, x0);
  out.origin = c.location + y0 * c.up;
  out.dir = std::sin(a) * c.right.normalized() + std::cos(a) * c.direction.normalized();
  return true;
}

bool cylinder4_ray(const Camera& c, double x0, double y0, Ray& out) {
  const double a = radians_of(c, y0);
  out.origin = c.location + x0 * c.right;
  out.dir = std::sin(a) * c.up.normalized() + std::cos(a) * c.direction.normalized();
  return true;
}

}  // namespace pss
