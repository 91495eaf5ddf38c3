// sphere { <center>, radius }: inside where |p - c|^2 < r^2 (POV-Ray, strict).
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Sphere final : public Shape {
 public:
  Sphere(const Vec3& c, double r) : c_(c), r_(r), r2_(r * r) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    const Vec3 w = ray.origin - c_;
    const double a = ray.dir.squaredNorm();
    if (!(a > 0)) return inside(ray.origin);  // degenerate direction: the ray is one point
    const double b = w.dot(ray.dir);  // half the linear coefficient
    // Discriminant / a = r^2 - |l|^2 with l the closest point of the line to the centre;
    // computing l directly avoids the cancellation of b^2 - a*c for rays from far away.
    const Vec3 l = w - (b / a) * ray.dir;
    const double disc = r2_ - l.squaredNorm();
    if (!(disc > 0)) return false;  // miss or tangent: the ray never gets strictly inside
    const double c = w.squaredNorm() - r2_;
    const double q = -(b + std::copysign(std::sqrt(a * disc), b));
    double t0 = q / a;
    double t1 = q != 0 ? c / q : -t0;
    if (t0 > t1) std::swap(t0, t1);
    auto normal_at = [&](double t, int) { return Vec3(ray.at(t) - c_); };
    return append_span(t0, t1, tmin, tmax, normal_at, 0, 0, out);
  }

  bool inside(const Vec3& p) const override { return (p - c_).squaredNorm() < r2_; }

  AABB bounds() const override { return {c_ - Vec3::Constant(r_), c_ + Vec3::Constant(r_)}; }

  const char* name() const override { return "sphere"; }

  // POV-Ray's spherical uv: v from the -y pole (0) to the +y pole (1), u around y from +x
  // towards +z.
  bool uv(const Vec3& p, int, double& u, double& v) const override {
    const Vec3 d = p - c_;
    const double len = d.norm();
    if (len == 0) return false;
    v = 0.5 + std::asin(std::clamp(d.y() / len, -1.0, 1.0)) / kPi;
    u = angle_around_y(d.x(), d.z());
    return true;
  }

 private:
  Vec3 c_;
  double r_, r2_;
};

}  // namespace

std::unique_ptr<Shape> make_sphere(const Vec3& center, double radius) {
  if (!finite(center)) fail("sphere", "center must be finite, got " + vec(center));
  if (!(radius > 0) || !std::isfinite(radius))
    fail("sphere", "radius must be positive, got " + num(radius));
  return std::make_unique<Sphere>(center, radius);
}

std::unique_ptr<Shape> make_sphere(const ShapeArgs& args) {
  return make_sphere(args.vector(0), args.number(1));
}

}  // namespace pss
