// parametric (core/shapes/implicit/parametric.h): a parametric sphere is hit at radius 1,
// within its accuracy, with radial normals, only its nearest hit reported (as POV-Ray); a ray
// leaving that hit finds the far side; precompute changes nothing but speed; the container
// clips the surface; nothing is inside.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/function/builder.h"
#include "core/shapes/implicit/parametric.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;
using fn::Op;

namespace {

// The manual's unit sphere: sin(u) cos(v), sin(u) sin(v), cos(u) over <0, 0>, <pi, 2 pi>.
std::shared_ptr<const Function> sphere_coordinate(int axis) {
  ThreadContext ctx;
  FunctionBuilder b(3, ctx);
  if (axis == 2) {
    b.load(0);
    b.op(Op::Cos);
    return b.finish();
  }
  b.load(0);
  b.op(Op::Sin);
  b.load(1);
  b.op(axis == 0 ? Op::Cos : Op::Sin);
  b.op(Op::Mul);
  return b.finish();
}

ParametricParams sphere(int depth = 0) {
  ParametricParams p;
  for (int k = 0; k < 3; ++k) p.f[k] = sphere_coordinate(k);
  p.u1 = 0, p.v1 = 0, p.u2 = kPi, p.v2 = 2 * kPi;
  p.container = Container::sphere(Vec3::Zero(), 1.1);
  p.max_gradient = 1.5;
  p.accuracy = 0.001;
  p.precompute_depth = depth;
  for (bool& a : p.precompute_axis) a = depth > 0;
  return p;
}

}  // namespace

TEST_CASE("parametric: a parametric sphere is hit at radius 1, its nearest hit only, normals radial") {
  const auto s = make_parametric(sphere());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 100; ++i) {
    const Ray r{Vec3(u(rng), u(rng), -3), Vec3(0, 0, 1)};
    const Hits h = run(*s, r);
    INFO("ray ", i);
    CHECK(!h.inside);
    REQUIRE(h.x.size() == 1);
    const double b2 = r.origin.x() * r.origin.x() + r.origin.y() * r.origin.y(), half = std::sqrt(1 - b2);
    CHECK(std::abs(h.x[0].t - (3 - half)) < 0.01);
    for (const LocalCrossing& c : h.x) {
      CHECK(!c.entering);  // a surface: the inside state never changes
      CHECK(std::abs(std::abs(c.normal.normalized().dot(r.at(c.t).normalized())) - 1) < 0.01);
    }
  }
  CHECK(!s->inside(Vec3::Zero()));
}

TEST_CASE("parametric: precompute finds the same hits as the gradient bound alone") {
  const auto plain = make_parametric(sphere()), pre = make_parametric(sphere(12));
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Ray r{Vec3(u(rng), u(rng), -3), Vec3(0.3 * u(rng), 0.3 * u(rng), 1)};
    const Hits a = run(*plain, r), b = run(*pre, r);
    INFO("ray ", i);
    REQUIRE(a.x.size() == b.x.size());
    for (size_t k = 0; k < a.x.size(); ++k) CHECK(std::abs(a.x[k].t - b.x[k].t) < 0.005);
  }
}

TEST_CASE("parametric: the container clips the surface") {
  ParametricParams p = sphere();
  p.container = Container::box(Vec3(-2, -2, 0), Vec3(2, 2, 2));  // only the back half
  const auto s = make_parametric(p);
  const Hits h = run(*s, ray(Vec3(0.2, 0.1, -3), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 1);
  CHECK(-3 + h.x[0].t > 0);
}

TEST_CASE("parametric: first_hit is the crossing, and a ray leaving it finds the far side") {
  const auto s = make_parametric(sphere(8));
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  ThreadContext ctx;
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    const Ray r{Vec3(u(rng), u(rng), -3), Vec3(0.3 * u(rng), 0.3 * u(rng), 1)};
    const Hits h = run(*s, r);
    LocalCrossing c;
    REQUIRE(s->first_hit(r, 0, kInfinity, c, ctx) == !h.x.empty());
    if (h.x.empty()) continue;
    CHECK(std::abs(c.t - h.x.front().t) < 1e-12);
    Crossing left;
    left.local_normal = c.normal;
    Ray r2{r.at(c.t), r.dir};
    r2.leaves = &left;
    const Hits h2 = run(*s, r2, 0);
    const Vec3 o = r.origin, d = r.dir.normalized();  // the chord of the unit sphere
    const double b = o.dot(d), disc = b * b - (o.squaredNorm() - 1);
    if (disc > 0.01) {
      REQUIRE(h2.x.size() == 1);
      CHECK(std::abs((c.t + h2.x[0].t) * r.dir.norm() - (-b + std::sqrt(disc))) < 0.01);
    }
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("parametric: bad parameters are errors") {
  ParametricParams p = sphere();
  p.accuracy = 0;
  CHECK_THROWS_WITH(make_parametric(p), "parametric: accuracy must be positive, got 0");
  p = sphere();
  p.u2 = std::nan("");
  CHECK_THROWS_WITH(make_parametric(p), "parametric: the (u, v) range must be finite");
  p = sphere();
  p.precompute_depth = 21;
  CHECK_THROWS_WITH(make_parametric(p), "parametric: precompute's depth must be from 0 to 20, got 21");
  p = sphere();
  p.accuracy = 1e-13;
  CHECK_THROWS_WITH(make_parametric(p), "parametric: accuracy 1e-13 is too fine for the (u, v) range");
}
