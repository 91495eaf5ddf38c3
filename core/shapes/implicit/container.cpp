#include "core/shapes/implicit/container.h"

#include <cmath>
#include <utility>

#include "core/shapes/shape_util.h"

namespace pss {

Container Container::box(const Vec3& corner1, const Vec3& corner2) {
  Container c;
  c.lo_ = corner1.cwiseMin(corner2);
  c.hi_ = corner1.cwiseMax(corner2);
  return c;
}

Container Container::sphere(const Vec3& center, double radius) {
  Container c;
  c.sphere_ = true;
  c.center_ = center;
  c.radius_ = radius;
  return c;
}

bool Container::span(const Ray& ray, double& t_in, double& t_out, int& side_in, int& side_out) const {
  if (sphere_) {
    const Vec3 oc = ray.origin - center_;
    const double a = ray.dir.squaredNorm(), b = oc.dot(ray.dir), c = oc.squaredNorm() - radius_ * radius_;
    const double disc = b * b - a * c;
    if (!(disc > 0) || !(a > 0)) return false;
    const double root = std::sqrt(disc);
    t_in = (-b - root) / a, t_out = (-b + root) / a;
    side_in = side_out = 7;
    return true;
  }
  t_in = -kInfinity, t_out = kInfinity;
  for (int axis = 0; axis < 3; ++axis) {
    const double o = ray.origin[axis], d = ray.dir[axis];
    if (d == 0) {
      if (!(lo_[axis] <= o && o <= hi_[axis])) return false;
      continue;
    }
    double t0 = (lo_[axis] - o) / d, t1 = (hi_[axis] - o) / d;
    int s0 = 2 * axis + 1, s1 = 2 * axis + 2;
    if (d < 0) std::swap(t0, t1), std::swap(s0, s1);
    if (t0 > t_in) t_in = t0, side_in = s0;
    if (t1 < t_out) t_out = t1, side_out = s1;
  }
  return t_in < t_out;
}

bool Container::inside(const Vec3& p) const {
  if (sphere_) return (p - center_).squaredNorm() < radius_ * radius_;
  return (p.array() > lo_.array()).all() && (p.array() < hi_.array()).all();
}

Vec3 Container::normal(const Vec3& p, int side) const {
  if (sphere_) {
    const Vec3 n = p - center_;
    return n.squaredNorm() > 0 ? Vec3(n.normalized()) : Vec3(0, 1, 0);
  }
  Vec3 n = Vec3::Zero();
  const int face = side - 1;
  n[face / 2] = (face & 1) ? 1.0 : -1.0;
  return n;
}

AABB Container::bounds() const {
  if (sphere_) return {center_ - Vec3::Constant(radius_), center_ + Vec3::Constant(radius_)};
  return {lo_, hi_};
}

// contained_by { box { c1, c2 } | sphere { c, r } }
Container container_of(const NestedShapeArgs& n, const char* shape) {
  using shapes_detail::fail;
  if (n.transformed) fail(shape, "the contained_by object takes no transforms or other modifiers");
  const auto vec3 = [&](size_t i) {
    const std::vector<double>& v = n.values.at(i);
    return Vec3(v.at(0), v.at(1), v.at(2));
  };
  if (n.keyword == "box" && n.values.size() == 2) {
    const Vec3 a = vec3(0), b = vec3(1);
    if (!a.allFinite() || !b.allFinite() || !((a - b).array() != 0).all())
      fail(shape, "the contained_by box must have finite corners and a positive size");
    return Container::box(a, b);
  }
  if (n.keyword == "sphere" && n.values.size() == 2) {
    const Vec3 c = vec3(0);
    const double r = n.values[1].at(0);
    if (!c.allFinite() || !(r > 0) || !std::isfinite(r))
      fail(shape, "the contained_by sphere must have a finite centre and a positive radius");
    return Container::sphere(c, r);
  }
  fail(shape, "contained_by takes a box or a sphere, found '" + n.keyword + "'");
}

double Container::diagonal() const { return sphere_ ? 2 * radius_ : (hi_ - lo_).norm(); }

}  // namespace pss
