// Random-ray properties of every analytic primitive: crossing lists agree with inside(),
// alternate, stay within (tmin, tmax) and the bounds, normals face out, and re-intersecting
// from a hit point does not find the same hit again.
#include <doctest/doctest.h>

#include "core/shapes/shapes.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

PropertyOptions opts(double scale) {
  PropertyOptions o;
  o.scale = scale;
  return o;
}

void check_all(const Shape& s, PropertyOptions opt) {
  const PropertyStats st = check_random_rays(s, opt);
  CHECK(st.crossings > opt.rays / 20);  // the rays did hit the shape
  if (opt.closed) {
    CHECK(st.starts_inside > 0);
    CHECK(st.samples_checked > opt.rays);
  }
  CHECK(check_reintersection(s, opt) > opt.rays / 20);
}

}  // namespace

TEST_CASE("sphere: random rays") {
  check_all(*make_sphere(Vec3(1, -2, 0.5), 1.5), opts(1.5));
  check_all(*make_sphere(Vec3(0, 0, 0), 1e-3), opts(1e-3));
  check_all(*make_sphere(Vec3(100, 200, -300), 50), opts(50));
}

TEST_CASE("box: random rays") {
  check_all(*make_box(Vec3(1, 2, 3), Vec3(-1, -0.5, 2)), opts(1));
  check_all(*make_box(Vec3(0, 0, 0), Vec3(10, 0.1, 3)), opts(0.1));
}

TEST_CASE("plane: random rays") {
  PropertyOptions opt = opts(1);
  opt.region = {Vec3(-3, -3, -3), Vec3(3, 3, 3)};
  check_all(*make_plane(Vec3(0, 1, 0), 0.5), opt);
  check_all(*make_plane(Vec3(1, -2, 3), -1), opt);
}

TEST_CASE("cylinder: random rays") {
  check_all(*make_cylinder(Vec3(0, 0, 0), Vec3(0, 2, 0), 0.5, false), opts(0.5));
  check_all(*make_cylinder(Vec3(1, -1, 2), Vec3(-2, 3, 0.5), 1.2, false), opts(1));
}

TEST_CASE("cone: random rays") {
  check_all(*make_cone(Vec3(0, 0, 0), 1, Vec3(0, 2, 0), 0.3, false), opts(1));
  check_all(*make_cone(Vec3(0, 0, 0), 0, Vec3(1, 1, 1), 1, false), opts(1));   // apex at base
  check_all(*make_cone(Vec3(1, 2, 3), 0.7, Vec3(1, 2, 1), 0, false), opts(0.7));  // apex at cap
  check_all(*make_cone(Vec3(0, 0, 0), 0.5, Vec3(0, 0, 3), 0.5, false), opts(0.5));  // cylinder
}

TEST_CASE("torus: random rays") {
  check_all(*make_torus(1, 0.25), opts(0.25));
  check_all(*make_torus(2, 1.5), opts(1));
  check_all(*make_torus(1, 1), opts(1));        // horn torus
  check_all(*make_torus(0.5, 1), opts(0.5));    // spindle torus: the whole tube is inside
}

TEST_CASE("open cylinder, open cone and disc: crossings lie on the surface, normals out") {
  PropertyOptions o = opts(1);
  o.closed = false;
  check_all(*make_cylinder(Vec3(0, 0, 0), Vec3(0, 0, 2), 0.7, true), o);
  check_all(*make_cone(Vec3(0, 0, 0), 1, Vec3(0, 0, 2), 0.2, true), o);
  check_all(*make_disc(Vec3(0, 1, 0), Vec3(1, 1, 0), 1.5, 0.5), o);
}

TEST_CASE("quadric: random rays") {
  PropertyOptions o = opts(1);
  o.region = {Vec3(-3, -3, -3), Vec3(3, 3, 3)};
  check_all(*make_quadric(Vec3(1, 2, 0.5), Vec3(0.3, 0, -0.2), Vec3(0.1, 0, 0), -1), o);  // ellipsoid
  check_all(*make_quadric(Vec3(1, 1, -1), Vec3(0, 0, 0), Vec3(0, 0, 0), -1), o);         // hyperboloid
  check_all(*make_quadric(Vec3(1, 0, 1), Vec3(0, 0, 0), Vec3(0, -1, 0), 0), o);           // paraboloid
}
