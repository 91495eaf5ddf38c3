// Known rays with known answers for every analytic primitive, and the factories' checks.
#include <doctest/doctest.h>

#include <cmath>

#include "core/shapes/shapes.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

Vec3 unit(const LocalCrossing& c) { return c.normal.normalized(); }

bool near(const Vec3& a, const Vec3& b, double eps = 1e-12) { return (a - b).norm() < eps; }

}  // namespace

TEST_CASE("sphere: known roots, clipping, tangent, far away") {
  auto s = make_sphere(Vec3(0, 0, 0), 1);
  CHECK(std::string(s->name()) == "sphere");
  Hits h = run(*s, ray({0, 0, -5}, {0, 0, 2}));  // non-unit direction: t in units of |dir|
  CHECK(!h.inside);
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(2));
  CHECK(h.x[1].t == doctest::Approx(3));
  CHECK(h.x[0].entering);
  CHECK(!h.x[1].entering);
  CHECK(near(unit(h.x[0]), {0, 0, -1}));
  CHECK(near(unit(h.x[1]), {0, 0, 1}));

  h = run(*s, ray({0, 0, -5}, {0, 0, 2}), 2.5);
  CHECK(h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(3));
  h = run(*s, ray({0, 0, -5}, {0, 0, 2}), 0, 2.5);
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(2));

  h = run(*s, ray({0, 0, 0}, {1, 0, 0}));
  CHECK(h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(!h.x[0].entering);

  CHECK(run(*s, ray({0, 1, -5}, {0, 0, 1})).x.empty());  // tangent: never strictly inside
  CHECK(run(*s, ray({0, 0, -5}, {0, 0, -1})).x.size() == 0);  // pointing away (t < 0 only)

  h = run(*s, ray({0, 0, -1e8}, {0, 0, 1}));
  REQUIRE(h.x.size() == 2);
  CHECK(std::abs(h.x[0].t - (1e8 - 1)) < 1e-6);
  CHECK(std::abs(h.x[1].t - (1e8 + 1)) < 1e-6);

  CHECK(s->inside({0.5, 0.5, 0.5}));
  CHECK(!s->inside({1, 0, 0}));  // strict: the surface is outside
  CHECK(s->bounds().lo == Vec3(-1, -1, -1));
  CHECK(s->bounds().hi == Vec3(1, 1, 1));
}

TEST_CASE("box: corners in any order, faces, parallel rays") {
  auto b = make_box(Vec3(1, 1, 1), Vec3(-1, -1, -1));
  CHECK(b->bounds().lo == Vec3(-1, -1, -1));
  Hits h = run(*b, ray({-3, 0.5, 0}, {2, 0, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(1));
  CHECK(h.x[1].t == doctest::Approx(2));
  CHECK(h.x[0].surface_id == 0);
  CHECK(h.x[1].surface_id == 1);
  CHECK(near(unit(h.x[0]), {-1, 0, 0}));
  CHECK(near(unit(h.x[1]), {1, 0, 0}));

  h = run(*b, ray({0.2, 5, 0.3}, {0, -1, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].surface_id == 3);  // +y face first
  CHECK(h.x[1].surface_id == 2);

  CHECK(run(*b, ray({-3, 1, 0}, {1, 0, 0})).x.empty());  // along the y = 1 face: outside
  h = run(*b, ray({0, 0, 0}, {0, 0, 1}));
  CHECK(h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].surface_id == 5);
  CHECK(b->inside({0.99, -0.99, 0}));
  CHECK(!b->inside({1, 0, 0}));
}

TEST_CASE("plane: normalised normal, unscaled distance, inside opposite the normal") {
  auto p = make_plane(Vec3(0, 2, 0), 1);  // POV-Ray: the plane y = 1
  CHECK(p->inside({0, 0.5, 0}));
  CHECK(!p->inside({0, 1, 0}));
  CHECK(!p->inside({0, 1.5, 0}));
  CHECK(!p->bounds().is_finite());
  Hits h = run(*p, ray({0, 3, 0}, {0, -2, 0}));
  CHECK(!h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(1));
  CHECK(h.x[0].entering);
  CHECK(near(unit(h.x[0]), {0, 1, 0}));
  h = run(*p, ray({0, 0, 0}, {0, 1, 0}));
  CHECK(h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(!h.x[0].entering);
  h = run(*p, ray({0, 0, 0}, {1, 0, 0}));  // parallel, below
  CHECK(h.inside);
  CHECK(h.x.empty());
}

TEST_CASE("cylinder: side and caps, open") {
  auto c = make_cylinder(Vec3(0, 0, 0), Vec3(0, 2, 0), 1, false);
  CHECK(c->bounds().lo.isApprox(Vec3(-1, 0, -1)));
  CHECK(c->bounds().hi.isApprox(Vec3(1, 2, 1)));
  Hits h = run(*c, ray({-3, 1, 0}, {1, 0, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(2));
  CHECK(h.x[1].t == doctest::Approx(4));
  CHECK(h.x[0].surface_id == 0);
  CHECK(near(unit(h.x[0]), {-1, 0, 0}));
  h = run(*c, ray({0.3, -1, 0}, {0, 0.5, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(2));
  CHECK(h.x[1].t == doctest::Approx(6));
  CHECK(h.x[0].surface_id == 1);
  CHECK(h.x[1].surface_id == 2);
  CHECK(near(unit(h.x[0]), {0, -1, 0}));
  CHECK(near(unit(h.x[1]), {0, 1, 0}));
  h = run(*c, ray({0.3, -1, 0}, {0.5, 1, 0}));  // in through the base cap, out through the side
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(1));
  CHECK(h.x[1].t == doctest::Approx(1.4));
  CHECK(h.x[0].surface_id == 1);
  CHECK(h.x[1].surface_id == 0);

  auto o = make_cylinder(Vec3(0, 0, 0), Vec3(0, 2, 0), 1, true);
  CHECK(run(*o, ray({0.3, -1, 0}, {0, 1, 0})).x.empty());  // through both open ends
  CHECK(run(*o, ray({-3, 1, 0}, {1, 0, 0})).x.size() == 2);
  h = run(*o, ray({0, 1, 0}, {0, 1, 0}));
  CHECK(h.inside);  // the inside test stays the finite solid
  CHECK(h.x.empty());
  CHECK(o->inside({0, 1, 0}));
  CHECK(!o->inside({0, 3, 0}));
}

TEST_CASE("cone: side normal, caps, pointed and open") {
  auto c = make_cone(Vec3(0, 0, 0), 1, Vec3(0, 1, 0), 0, false);
  Hits h = run(*c, ray({-3, 0.5, 0}, {1, 0, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(2.5));
  CHECK(h.x[1].t == doctest::Approx(3.5));
  CHECK(near(unit(h.x[0]), Vec3(-1, 1, 0).normalized()));
  CHECK(near(unit(h.x[1]), Vec3(1, 1, 0).normalized()));
  h = run(*c, ray({0.25, -1, 0}, {0, 1, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(1));
  CHECK(h.x[0].surface_id == 1);
  CHECK(h.x[1].t == doctest::Approx(1.75));
  CHECK(h.x[1].surface_id == 0);
  CHECK(c->inside({0, 0.9, 0}));
  CHECK(!c->inside({0.2, 0.9, 0}));

  auto o = make_cone(Vec3(0, 0, 0), 1, Vec3(0, 1, 0), 0.5, true);
  h = run(*o, ray({0.25, -1, 0}, {0, 1, 0}));
  CHECK(h.x.empty());
  h = run(*o, ray({0.75, -1, 0}, {0, 1, 0}));  // through the base opening, out the side
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(1.5));
  CHECK(!h.x[0].entering);
}

TEST_CASE("disc: annulus crossings, half-space inside") {
  auto d = make_disc(Vec3(0, 1, 0), Vec3(0, 3, 0), 2, 0.5);
  Hits h = run(*d, ray({1, 4, 0}, {0, -1, 0}));
  CHECK(!h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(3));
  CHECK(h.x[0].entering);
  CHECK(near(unit(h.x[0]), {0, 1, 0}));
  h = run(*d, ray({1, -4, 0}, {0, 1, 0}));
  CHECK(h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(!h.x[0].entering);
  CHECK(run(*d, ray({0.2, 4, 0}, {0, -1, 0})).x.empty());  // through the hole
  CHECK(run(*d, ray({2.5, 4, 0}, {0, -1, 0})).x.empty());  // beside the disc
  CHECK(d->inside({5, 0, 0}));
  CHECK(!d->inside({0, 1, 0}));
  CHECK(d->bounds().lo.isApprox(Vec3(-2, 1, -2)));
  CHECK(d->bounds().hi.isApprox(Vec3(2, 1, 2)));
}

TEST_CASE("torus: four roots along x, far away, spindle") {
  auto t = make_torus(2, 0.5);
  Hits h = run(*t, ray({-5, 0, 0}, {1, 0, 0}));
  CHECK(!h.inside);
  REQUIRE(h.x.size() == 4);
  const double want[4] = {2.5, 3.5, 6.5, 7.5};
  for (int i = 0; i < 4; ++i) {
    CHECK(h.x[i].t == doctest::Approx(want[i]).epsilon(1e-12));
    CHECK(h.x[i].entering == (i % 2 == 0));
  }
  CHECK(near(unit(h.x[0]), {-1, 0, 0}));
  CHECK(near(unit(h.x[1]), {1, 0, 0}));
  h = run(*t, ray({2, 5, 0}, {0, -2, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(2.25));
  CHECK(h.x[1].t == doctest::Approx(2.75));
  CHECK(near(unit(h.x[0]), {0, 1, 0}));

  h = run(*t, ray({-1e6, 0, 0}, {1, 0, 0}));
  REQUIRE(h.x.size() == 4);
  for (int i = 0; i < 4; ++i) CHECK(std::abs(h.x[i].t - (1e6 - 5 + want[i])) < 1e-8);
  h = run(*t, ray({-1e6, 0, 1e6}, {2, 0, -2}));  // diagonal, from far, through the tube at 45 deg
  REQUIRE(h.x.size() == 4);
  const double dlen = 2 * std::sqrt(2.0);  // the line passes the centre at t = 5e5
  for (int i = 0; i < 4; ++i) CHECK(std::abs(h.x[i].t - (5e5 + (want[i] - 5) / dlen)) < 1e-8);

  h = run(*t, ray({-2, 0, 0}, {0, 0, 1}));  // starts on the centre circle
  CHECK(h.inside);
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(1.5).epsilon(1e-12));  // sqrt(4 + z^2) = 2.5
  CHECK(t->inside({2, 0.4, 0}));
  CHECK(!t->inside({2, 0.5, 0}));
  CHECK(!t->inside({0, 0, 0}));
  CHECK(t->bounds().lo == Vec3(-2.5, -0.5, -2.5));

  auto spindle = make_torus(0.5, 1);
  h = run(*spindle, ray({-3, 0, 0}, {1, 0, 0}));
  REQUIRE(h.x.size() == 2);  // the inner surfaces at x = +-0.5 lie inside the tube
  CHECK(h.x[0].t == doctest::Approx(1.5));
  CHECK(h.x[1].t == doctest::Approx(4.5));
  CHECK(spindle->inside({0, 0, 0}));
}

TEST_CASE("factories read ShapeArgs by position") {
  TestArgs a;
  a.vectors[0] = {1, 2, 3};
  a.numbers[1] = 0.5;
  auto s = make_sphere(a);
  CHECK(s->inside({1, 2, 3.4}));
  CHECK(!s->inside({1, 2, 3.6}));

  TestArgs c;
  c.vectors[0] = {0, 0, 0};
  c.vectors[1] = {0, 2, 0};
  c.numbers[2] = 1;
  CHECK(run(*make_cylinder(c), ray({0.3, -1, 0}, {0, 1, 0})).x.size() == 2);
  c.flags = {"open"};
  CHECK(run(*make_cylinder(c), ray({0.3, -1, 0}, {0, 1, 0})).x.empty());

  TestArgs k;
  k.vectors[0] = {0, 0, 0};
  k.numbers[1] = 1;
  k.vectors[2] = {0, 1, 0};
  k.numbers[3] = 0;
  CHECK(make_cone(k)->inside({0, 0.5, 0}));
  CHECK(!make_cone(k)->inside({0.6, 0.5, 0}));

  TestArgs d;
  d.vectors[0] = {0, 0, 0};
  d.vectors[1] = {0, 1, 0};
  d.numbers[2] = 2;
  CHECK(run(*make_disc(d), ray({0.2, 1, 0}, {0, -1, 0})).x.size() == 1);
  d.keywords["hole_radius"] = 0.5;
  CHECK(run(*make_disc(d), ray({0.2, 1, 0}, {0, -1, 0})).x.empty());

  TestArgs t;
  t.numbers[0] = 2;
  t.numbers[1] = 0.5;
  CHECK(make_torus(t)->inside({0, 0, 2}));

  TestArgs b;
  b.vectors[0] = {0, 0, 0};
  b.vectors[1] = {1, 1, 1};
  CHECK(make_box(b)->inside({0.5, 0.5, 0.5}));

  TestArgs p;
  p.vectors[0] = {0, 1, 0};
  p.numbers[1] = 2;
  CHECK(make_plane(p)->inside({0, 1.9, 0}));
}

TEST_CASE("box: a flat box (zero size along an axis) is hit once, in and out, from either side") {
  auto b = make_box(Vec3(-1, -1, 0), Vec3(1, 1, 0));  // POV-Ray draws it (Orthographic_scene.pov)
  for (double dir : {1.0, -1.0}) {
    Hits h = run(*b, ray({0.5, 0.5, -2 * dir}, {0, 0, dir}));
    CHECK(!h.inside);
    REQUIRE(h.x.size() == 2);
    CHECK(h.x[0].t == doctest::Approx(2));
    CHECK(h.x[1].t == doctest::Approx(2));
    CHECK(h.x[0].entering);
    CHECK(!h.x[1].entering);
    CHECK(near(unit(h.x[0]), {0, 0, -dir}));
  }
  CHECK(run(*b, ray({1.5, 0.5, -2}, {0, 0, 1})).x.empty());  // beside it
  CHECK(run(*b, ray({-5, 0.5, 0}, {1, 0, 0})).x.empty());    // in its plane
  CHECK(!b->inside({0, 0, 0}));
}

TEST_CASE("degenerate input throws ShapeError with a clear message") {
  CHECK_THROWS_WITH_AS(make_sphere(Vec3(0, 0, 0), -1), "sphere: radius must be positive, got -1",
                       ShapeError);
  CHECK_THROWS_WITH_AS(make_sphere(Vec3(0, 0, 0), 0), "sphere: radius must be positive, got 0",
                       ShapeError);
  CHECK_THROWS_WITH_AS(make_plane(Vec3(0, 0, 0), 1), "plane: normal must not be zero", ShapeError);
  CHECK_THROWS_WITH_AS(make_quadric(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0), 1),
                       "quadric: the quadratic and linear coefficients are all zero (no surface)", ShapeError);
  CHECK_THROWS_WITH_AS(make_quadric(Vec3(1, NAN, 0), Vec3(0, 0, 0), Vec3(0, 0, 0), 1),
                       "quadric: coefficients must be finite", ShapeError);
  CHECK_THROWS_WITH_AS(make_cylinder(Vec3(1, 2, 3), Vec3(1, 2, 3), 1, false),
                       "cylinder: base and cap are the same point <1, 2, 3>", ShapeError);
  CHECK_THROWS_WITH_AS(make_cylinder(Vec3(0, 0, 0), Vec3(0, 1, 0), -0.5, false),
                       "cylinder: radius must be positive, got -0.5", ShapeError);
  CHECK_THROWS_WITH_AS(make_cone(Vec3(0, 0, 0), 0, Vec3(0, 1, 0), 0, false),
                       "cone: base and cap radius are both 0", ShapeError);
  CHECK_THROWS_WITH_AS(make_cone(Vec3(0, 0, 0), -1, Vec3(0, 1, 0), 1, false),
                       "cone: base radius must not be negative, got -1", ShapeError);
  CHECK_THROWS_WITH_AS(make_cone(Vec3(0, 0, 0), 1, Vec3(0, 0, 0), 1, false),
                       "cone: base and cap are the same point <0, 0, 0>", ShapeError);
  CHECK_THROWS_WITH_AS(make_torus(1, 0), "torus: minor radius must be positive, got 0", ShapeError);
  CHECK_THROWS_WITH_AS(make_torus(0, 1), "torus: major radius must be positive, got 0", ShapeError);
  CHECK_NOTHROW(make_torus(1, 2));  // spindle torus, as POV-Ray allows
  CHECK_THROWS_WITH_AS(make_disc(Vec3(0, 0, 0), Vec3(0, 0, 0), 1, 0), "disc: normal must not be zero",
                       ShapeError);
  CHECK_THROWS_WITH_AS(make_disc(Vec3(0, 0, 0), Vec3(0, 1, 0), 0, 0),
                       "disc: radius must be positive, got 0", ShapeError);
  CHECK_THROWS_WITH_AS(make_disc(Vec3(0, 0, 0), Vec3(0, 1, 0), 1, 1),
                       "disc: hole radius must be at least 0 and less than the radius 1, got 1",
                       ShapeError);
  TestArgs a;
  a.vectors[0] = {0, 0, 0};
  a.numbers[1] = -2;
  CHECK_THROWS_WITH_AS(make_sphere(a), "sphere: radius must be positive, got -2", ShapeError);
}

TEST_CASE("quadric: sphere, hyperboloid and cone roots, both signs of the leading coefficient") {
  // x^2 + y^2 + z^2 - 4: the sphere of radius 2
  auto s = make_quadric(Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(0, 0, 0), -4);
  CHECK(std::string(s->name()) == "quadric");
  Hits h = run(*s, ray({0, 0, -5}, {0, 0, 1}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(3));
  CHECK(h.x[1].t == doctest::Approx(7));
  CHECK(near(unit(h.x[0]), {0, 0, -1}));
  CHECK(s->inside(Vec3(1.9, 0, 0)));
  CHECK_FALSE(s->inside(Vec3(2.1, 0, 0)));

  // x^2 + y^2 - z^2 - 1 (one sheet): along z through the axis the ray is inside throughout
  // (leading coefficient < 0, no root); across it at z = 2 inside for |x| < sqrt 5.
  auto hyp = make_quadric(Vec3(1, 1, -1), Vec3(0, 0, 0), Vec3(0, 0, 0), -1);
  h = run(*hyp, ray({0, 0, -5}, {0, 0, 1}));
  CHECK(h.inside);
  CHECK(h.x.empty());
  h = run(*hyp, ray({-5, 0, 2}, {1, 0, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(5 - std::sqrt(5.0)));
  CHECK(h.x[1].t == doctest::Approx(5 + std::sqrt(5.0)));
  // Along the asymptote direction (1, 0, 1) the equation is linear: f = -1 everywhere.
  h = run(*hyp, ray({0, 0, 0}, {1, 0, 1}));
  CHECK(h.inside);
  CHECK(h.x.empty());

  // x^2 + y^2 - z^2 (the double cone) on the line x = 1 along z: f = 1 - z^2, inside for
  // |z| > 1, two half-lines.
  auto cone = make_quadric(Vec3(1, 1, -1), Vec3(0, 0, 0), Vec3(0, 0, 0), 0);
  h = run(*cone, ray({1, 0, -5}, {0, 0, 1}));
  CHECK(h.inside);
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(4));
  CHECK_FALSE(h.x[0].entering);
  CHECK(h.x[1].t == doctest::Approx(6));
  CHECK(h.x[1].entering);

  // Mixed terms: D xy: x y - 1 < 0 between the hyperbola's branches; the ray y = x meets
  // it at x = +-1.
  auto xy = make_quadric(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0), -1);
  h = run(*xy, ray({-3, -3, 0}, {1, 1, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(2));
  CHECK(h.x[1].t == doctest::Approx(4));
  CHECK_FALSE(h.inside);
  CHECK(near(unit(h.x[1]), Vec3(1, 1, 0).normalized()));
}
