// disc { <center>, <normal>, radius [, hole_radius] }: a flat annulus in the plane through
// center perpendicular to normal. A ray crossing the annulus gives one crossing, entering when
// the ray goes against the normal.
//
// An infinitely thin disc is not a closed solid. Its inside test is POV-Ray's: the whole
// half-space opposite the normal, like a plane (checked against POV-Ray 3.7: intersection
// { box disc } keeps the disc face and drops the box's faces on the normal's side). So its
// crossings do not alternate and need not agree with inside(): CSG with a disc behaves like
// POV-Ray's point-inside filtering, which is what scenes expect.
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Disc final : public Shape {
 public:
  Disc(const Vec3& c, const Vec3& n, double r, double hole)
      : c_(c), n_(n), r_(r), r2_(r * r), hole2_(hole * hole) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    const Vec3 w = ray.origin - c_;
    const double f0 = n_.dot(w), fd = n_.dot(ray.dir);
    if (fd == 0) return f0 < 0;
    const double t = -f0 / fd;
    if (t > tmin && t < tmax) {
      const double d2 = (w + t * ray.dir).squaredNorm();  // in the plane: squared radius
      if (d2 <= r2_ && d2 >= hole2_) out.push_back({t, n_, fd < 0, 0});
    }
    // The start state from the same root, as for a plane.
    return fd < 0 ? t < tmin : tmin < t;
  }

  bool inside(const Vec3& p) const override { return n_.dot(p - c_) < 0; }

  AABB bounds() const override {
    const Vec3 e = r_ * (Vec3::Ones() - n_.cwiseAbs2()).cwiseMax(0).cwiseSqrt();
    return {c_ - e, c_ + e};
  }

  const char* name() const override { return "disc"; }

 private:
  Vec3 c_, n_;  // n_ unit length
  double r_, r2_, hole2_;
};

}  // namespace

std::unique_ptr<Shape> make_disc(const Vec3& center, const Vec3& normal, double radius,
                                 double hole_radius) {
  if (!finite(center) || !finite(normal))
    fail("disc", "center and normal must be finite, got " + vec(center) + " and " + vec(normal));
  const double len = normal.norm();
  if (!(len > 0)) fail("disc", "normal must not be zero");
  if (!(radius > 0) || !std::isfinite(radius))
    fail("disc", "radius must be positive, got " + num(radius));
  if (!(hole_radius >= 0) || !(hole_radius < radius))
    fail("disc", "hole radius must be at least 0 and less than the radius " + num(radius) +
                     ", got " + num(hole_radius));
  return std::make_unique<Disc>(center, normal / len, radius, hole_radius);
}

std::unique_ptr<Shape> make_disc(const ShapeArgs& args) {
  // The parser maps the optional fourth positional value to the keyword "hole_radius".
  return make_disc(args.vector(0), args.vector(1), args.number(2),
                   args.keyword_number("hole_radius").value_or(0.0));
}

}  // namespace pss
