// plane { <normal>, distance }: the surface n.p = d with n normalised (POV-Ray normalises the
// normal but not the distance: plane { <0,2,0>, 1 } lies at y = 1, checked against POV-Ray
// 3.7). The inside is the half-space opposite the normal, n.p < d.
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Plane final : public Shape {
 public:
  Plane(const Vec3& n, double d) : n_(n), d_(d) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    const double f0 = n_.dot(ray.origin) - d_;  // signed distance of the origin, < 0 inside
    const double fd = n_.dot(ray.dir);
    if (fd == 0) return f0 < 0;  // parallel: the whole ray is on one side
    const double t = -f0 / fd;
    // Going against the normal the ray is inside on (t, inf), going along it on (-inf, t).
    auto normal_at = [&](double, int) { return n_; };
    if (fd < 0) return append_span(t, kInfinity, tmin, tmax, normal_at, 0, 0, out);
    return append_span(-kInfinity, t, tmin, tmax, normal_at, 0, 0, out);
  }

  bool inside(const Vec3& p) const override { return n_.dot(p) < d_; }

  AABB bounds() const override { return AABB::infinite(); }

  const char* name() const override { return "plane"; }

 private:
  Vec3 n_;  // unit length
  double d_;
};

}  // namespace

std::unique_ptr<Shape> make_plane(const Vec3& normal, double distance) {
  if (!finite(normal)) fail("plane", "normal must be finite, got " + vec(normal));
  if (!std::isfinite(distance)) fail("plane", "distance must be finite, got " + num(distance));
  const double len = normal.norm();
  if (!(len > 0)) fail("plane", "normal must not be zero");
  return std::make_unique<Plane>(normal / len, distance);
}

std::unique_ptr<Shape> make_plane(const ShapeArgs& args) {
  return make_plane(args.vector(0), args.number(1));
}

}  // namespace pss
