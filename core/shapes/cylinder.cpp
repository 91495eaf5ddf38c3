// cylinder { <base>, <cap>, radius [open] }. Closed: the solid is bounded by the side wall and
// two end caps. open: only the side wall is a surface, but the inside test remains the finite
// solid, as in POV-Ray; so the crossings of an open cylinder need not alternate.
// surface_id: 0 = side, 1 = base cap, 2 = top cap.
#include <cmath>

#include "core/shapes/axis_frame.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Cylinder final : public Shape {
 public:
  Cylinder(const Vec3& base, const Vec3& cap, double r, bool open)
      : ax_(base, cap), r_(r), r2_(r * r), open_(open) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    double tz0, tz1;
    int id0, id1;
    if (!ax_.slab(ray, tz0, tz1, id0, id1)) return false;
    // Side wall: |wr + t dr|^2 < r^2 with the radial parts of origin and direction.
    const Vec3 wr = ax_.radial(ray.origin);
    const Vec3 dr = ray.dir - ray.dir.dot(ax_.u) * ax_.u;
    const double a = dr.squaredNorm();
    double ts0 = -kInfinity, ts1 = kInfinity;
    if (a > 0) {
      const double b = wr.dot(dr);
      const Vec3 l = wr - (b / a) * dr;  // closest approach to the axis (no cancellation)
      const double disc = r2_ - l.squaredNorm();
      if (!(disc > 0)) return false;
      const double q = -(b + std::copysign(std::sqrt(a * disc), b));
      ts0 = q / a;
      ts1 = q != 0 ? (wr.squaredNorm() - r2_) / q : -ts0;
      if (ts0 > ts1) std::swap(ts0, ts1);
    } else if (!(wr.squaredNorm() < r2_)) {
      return false;  // parallel to the axis, outside the wall
    }
    // The solid's span is the intersection of the wall's and the slab's spans.
    double t_in = ts0, t_out = ts1;
    int in_id = 0, out_id = 0;
    if (tz0 > t_in) t_in = tz0, in_id = id0;
    if (tz1 < t_out) t_out = tz1, out_id = id1;
    if (!(t_in < t_out)) return false;
    auto push = [&](double t, bool entering, int id) {
      if (!(t > tmin && t < tmax) || (open_ && id != 0)) return;
      const Vec3 n = id == 0 ? ax_.radial(ray.at(t)) : id == 1 ? Vec3(-ax_.u) : ax_.u;
      out.push_back({t, n, entering, id});
    };
    push(t_in, true, in_id);
    push(t_out, false, out_id);
    return t_in < tmin && tmin < t_out;
  }

  bool inside(const Vec3& p) const override {
    const double z = ax_.axial(p);
    return z > 0 && z < ax_.h && ax_.radial(p).squaredNorm() < r2_;
  }

  AABB bounds() const override { return ax_.frustum_bounds(r_, r_); }

  const char* name() const override { return "cylinder"; }

 private:
  AxisFrame ax_;
  double r_, r2_;
  bool open_;
};

}  // namespace

std::unique_ptr<Shape> make_cylinder(const Vec3& base, const Vec3& cap, double radius, bool open) {
  if (!finite(base) || !finite(cap))
    fail("cylinder", "end points must be finite, got " + vec(base) + " and " + vec(cap));
  if (!((cap - base).norm() > 0)) fail("cylinder", "base and cap are the same point " + vec(base));
  if (!(radius > 0) || !std::isfinite(radius))
    fail("cylinder", "radius must be positive, got " + num(radius));
  return std::make_unique<Cylinder>(base, cap, radius, open);
}

std::unique_ptr<Shape> make_cylinder(const ShapeArgs& args) {
  return make_cylinder(args.vector(0), args.vector(1), args.number(2), args.flag("open"));
}

}  // namespace pss
