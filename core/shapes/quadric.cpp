// quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }: the surface
//   A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0,
// inside where the left side is negative (POV-Ray's reference, "Quadric"). Unbounded unless the
// scene bounds it (shapes.inc declares its ellipsoids, cylinders, cones and paraboloids so).
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Quadric final : public Shape {
 public:
  // f(p) = p.Q p + g.p + j with Q symmetric.
  Quadric(const Mat3& q, const Vec3& g, double j) : q_(q), g_(g), j_(j) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    // f(o + t d) = a t^2 + b t + c
    const Vec3 qd = q_ * ray.dir;
    const double a = ray.dir.dot(qd);
    const double b = 2 * ray.origin.dot(qd) + g_.dot(ray.dir);
    const double c = value(ray.origin);
    auto normal_at = [&](double t, int) { return gradient(ray.at(t)); };
    const double scale = std::abs(b) + std::abs(c) + std::abs(a);
    if (std::abs(a) <= 1e-15 * scale) {  // linear along this ray: one half-line inside
      if (b == 0) return c < 0;
      const double t = -c / b;
      if (b < 0) return append_span(t, kInfinity, tmin, tmax, normal_at, 0, 0, out);
      return append_span(-kInfinity, t, tmin, tmax, normal_at, 0, 0, out);
    }
    const double disc = b * b - 4 * a * c;
    if (!(disc > 0)) return a < 0;  // no crossing: inside everywhere when a < 0 (c < 0 too)
    const double qr = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
    double t0 = qr / a, t1 = c / qr;
    if (t0 > t1) std::swap(t0, t1);
    if (a > 0) return append_span(t0, t1, tmin, tmax, normal_at, 0, 0, out);
    // a < 0: inside before the first root and after the second.
    const bool before = append_span(-kInfinity, t0, tmin, tmax, normal_at, 0, 0, out);
    const bool after = append_span(t1, kInfinity, tmin, tmax, normal_at, 0, 0, out);
    return before || after;
  }

  bool inside(const Vec3& p) const override { return value(p) < 0; }
  AABB bounds() const override { return AABB::infinite(); }
  const char* name() const override { return "quadric"; }

 private:
  double value(const Vec3& p) const { return p.dot(q_ * p) + g_.dot(p) + j_; }
  Vec3 gradient(const Vec3& p) const { return 2 * (q_ * p) + g_; }

  Mat3 q_;
  Vec3 g_;
  double j_;
};

}  // namespace

std::unique_ptr<Shape> make_quadric(const Vec3& abc, const Vec3& def, const Vec3& ghi, double j) {
  if (!finite(abc) || !finite(def) || !finite(ghi) || !std::isfinite(j))
    fail("quadric", "coefficients must be finite");
  if (abc.isZero(0) && def.isZero(0) && ghi.isZero(0))
    fail("quadric", "the quadratic and linear coefficients are all zero (no surface)");
  Mat3 q;
  q << abc.x(), 0.5 * def.x(), 0.5 * def.y(),  //
      0.5 * def.x(), abc.y(), 0.5 * def.z(),     //
      0.5 * def.y(), 0.5 * def.z(), abc.z();
  return std::make_unique<Quadric>(q, ghi, j);
}

std::unique_ptr<Shape> make_quadric(const ShapeArgs& args) {
  return make_quadric(args.vector(0), args.vector(1), args.vector(2), args.number(3));
}

}  // namespace pss
