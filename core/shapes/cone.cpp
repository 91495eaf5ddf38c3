// cone { <base>, base_radius, <cap>, cap_radius [open] }: a truncated cone whose radius varies
// linearly along the axis; one radius may be 0 (a pointed cone). Closed with end caps unless
// open; as for the cylinder, an open cone keeps the finite solid as its inside test (POV-Ray),
// so its crossings need not alternate. surface_id: 0 = side, 1 = base cap, 2 = top cap.
#include <cmath>

#include "core/shapes/axis_frame.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Cone final : public Shape {
 public:
  Cone(const Vec3& base, double r0, const Vec3& cap, double r1, bool open)
      : ax_(base, cap), r0_(r0), r1_(r1), k_((r1 - r0) / ax_.h), open_(open) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    double tz0, tz1;
    int id0, id1;
    if (!ax_.slab(ray, tz0, tz1, id0, id1)) return false;
    // Within the slab the solid is g(t) = |wr + t dr|^2 - (r0 + k z(t))^2 < 0. g's quadric is a
    // double cone, but its apex lies outside the open slab, so only the wanted nappe remains.
    const double oz = ax_.axial(ray.origin), dz = ray.dir.dot(ax_.u);
    const Vec3 wr = ax_.radial(ray.origin);
    const Vec3 dr = ray.dir - dz * ax_.u;
    const double ro = r0_ + k_ * oz;  // the cone's radius at the origin's height
    const double a = dr.squaredNorm() - k_ * k_ * dz * dz;
    const double b = wr.dot(dr) - ro * k_ * dz;  // half the linear coefficient
    const double c = wr.squaredNorm() - ro * ro;
    // Where g < 0: up to two intervals (a < 0: the ray is steeper than the wall and the
    // quadric's inside is two half-lines, of which the slab keeps at most one in exact
    // arithmetic; both are clipped and reported so rounding cannot break alternation).
    double lo[2], hi[2];
    int n = 0;
    const double disc = b * b - a * c;
    if (a == 0) {
      if (b != 0) {
        const double t = -c / (2 * b);
        if (b > 0) lo[n] = -kInfinity, hi[n++] = t;
        else lo[n] = t, hi[n++] = kInfinity;
      } else if (c < 0) {
        lo[n] = -kInfinity, hi[n++] = kInfinity;
      }
    } else if (disc > 0) {
      const double q = -(b + std::copysign(std::sqrt(disc), b));
      double t0 = q / a, t1 = q != 0 ? c / q : -t0;
      if (t0 > t1) std::swap(t0, t1);
      if (a > 0) {
        lo[n] = t0, hi[n++] = t1;
      } else {
        lo[n] = -kInfinity, hi[n++] = t0;
        lo[n] = t1, hi[n++] = kInfinity;
      }
    } else if (a < 0) {
      lo[n] = -kInfinity, hi[n++] = kInfinity;  // g < 0 everywhere
    }
    bool inside_start = false;
    for (int i = 0; i < n; ++i) {
      double t_in = lo[i], t_out = hi[i];
      int in_id = 0, out_id = 0;
      if (tz0 > t_in) t_in = tz0, in_id = id0;
      if (tz1 < t_out) t_out = tz1, out_id = id1;
      if (!(t_in < t_out)) continue;
      push(ray, t_in, true, in_id, tmin, tmax, out);
      push(ray, t_out, false, out_id, tmin, tmax, out);
      inside_start |= t_in < tmin && tmin < t_out;
    }
    return inside_start;
  }

  bool inside(const Vec3& p) const override {
    const double z = ax_.axial(p);
    if (!(z > 0 && z < ax_.h)) return false;
    const double r = r0_ + k_ * z;
    return ax_.radial(p).squaredNorm() < r * r;
  }

  AABB bounds() const override { return ax_.frustum_bounds(r0_, r1_); }

  const char* name() const override { return "cone"; }

 private:
  AxisFrame ax_;
  double r0_, r1_, k_;  // k: radius change per unit of axis length
  bool open_;

  void push(const Ray& ray, double t, bool entering, int id, double tmin, double tmax,
            std::vector<LocalCrossing>& out) const {
    if (!(t > tmin && t < tmax) || (open_ && id != 0)) return;
    out.push_back({t, normal(ray.at(t), id), entering, id});
  }

  Vec3 normal(const Vec3& p, int id) const {
    if (id == 1) return -ax_.u;
    if (id == 2) return ax_.u;
    // Gradient of |radial|^2 - r(z)^2, halved.
    const double z = ax_.axial(p);
    const Vec3 n = ax_.radial(p) - (r0_ + k_ * z) * k_ * ax_.u;
    if (n.squaredNorm() > 0) return n;
    return r1_ == 0 ? ax_.u : Vec3(-ax_.u);  // exactly at the apex: point along the axis
  }
};

}  // namespace

std::unique_ptr<Shape> make_cone(const Vec3& base, double base_radius, const Vec3& cap,
                                 double cap_radius, bool open) {
  if (!finite(base) || !finite(cap))
    fail("cone", "end points must be finite, got " + vec(base) + " and " + vec(cap));
  if (!((cap - base).norm() > 0)) fail("cone", "base and cap are the same point " + vec(base));
  if (!(base_radius >= 0) || !std::isfinite(base_radius))
    fail("cone", "base radius must not be negative, got " + num(base_radius));
  if (!(cap_radius >= 0) || !std::isfinite(cap_radius))
    fail("cone", "cap radius must not be negative, got " + num(cap_radius));
  if (base_radius == 0 && cap_radius == 0) fail("cone", "base and cap radius are both 0");
  return std::make_unique<Cone>(base, base_radius, cap, cap_radius, open);
}

std::unique_ptr<Shape> make_cone(const ShapeArgs& args) {
  return make_cone(args.vector(0), args.number(1), args.vector(2), args.number(3), args.flag("open"));
}

}  // namespace pss
