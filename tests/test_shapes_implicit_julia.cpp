// julia_fractal (core/shapes/implicit/julia_fractal.h): POV-Ray's hit points and normals as
// its trace() gives them, its escape radii and slices as its inside() gives them, the
// 1 / precision sampling, and the standard property checks on a ball-shaped set and a real
// fractal against a brute-force march.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/shapes/implicit/julia_fractal.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

JuliaFractalParams julia(Quat p, int iterations, JuliaAlgebra algebra = JuliaAlgebra::Quaternion,
                         JuliaFunction f = JuliaFunction::Sqr) {
  JuliaFractalParams jp;
  jp.iteration.p = p;
  jp.iteration.max_iteration = iterations;
  jp.iteration.algebra = algebra;
  jp.iteration.function = f;
  return jp;
}

// The first hit of a ray from <-10, 0.3, 0.2> along +x, as POV-Ray's trace() was asked.
LocalCrossing first_along_x(const Shape& s) {
  const Hits h = run(s, ray(Vec3(-10, 0.3, 0.2), Vec3(1, 0, 0)));
  REQUIRE(!h.x.empty());
  CHECK(h.x.front().entering);
  return h.x.front();
}

void check_povray_hit(const Shape& s, double x, const Vec3& normal) {
  const LocalCrossing c = first_along_x(s);
  CHECK(std::abs(-10 + c.t - x) < 2e-7);
  CHECK((c.normal.normalized() - normal).norm() < 5e-7);  // the hit lies within 1e-7 of POV-Ray's
}

}  // namespace

// Figures printed by POV-Ray 3.7 (trace() of these julia_fractals, precision 20).
TEST_CASE("julia_fractal: hit points and normals are POV-Ray's") {
  check_povray_hit(*make_julia_fractal(julia({0.3, 0, 0, 0}, 2)), -0.963678280577,
                   Vec3(-0.998318850478, 0.048226433077, 0.032150955385));
  check_povray_hit(*make_julia_fractal(julia({0.3, 0, 0, 0}, 4)), -0.815261356103,
                   Vec3(-0.983410052418, -0.150930962116, -0.100620641411));
  check_povray_hit(*make_julia_fractal(julia({0.3, 0, 0, 0}, 4, JuliaAlgebra::Quaternion, JuliaFunction::Cube)),
                   -0.959714605312, Vec3(-0.959804854103, 0.233530063682, 0.155686709121));
  check_povray_hit(*make_julia_fractal(julia({0, 0, 0, 0}, 3, JuliaAlgebra::Hypercomplex)), -1.363533135076,
                   Vec3(-0.939636350290, 0.261765548133, 0.220368616243));
  check_povray_hit(*make_julia_fractal(julia({0, 0, 0, 0}, 4, JuliaAlgebra::Hypercomplex)), -1.118080192472,
                   Vec3(-0.861503651522, 0.364248854711, 0.353743169906));
}

TEST_CASE("julia_fractal: the escape radius is 1 + |p| up to 2 for quaternions, 4 for hypercomplex") {
  for (double p : {0.25, 0.5, 0.75, 1.5}) {
    const auto s = make_julia_fractal(julia({0, p * 0.6, 0, p * 0.8}, 1));
    const double r = std::min(2.0, 1 + p);
    CHECK(s->inside(Vec3(r - 1e-6, 0, 0)));
    CHECK(!s->inside(Vec3(r + 1e-6, 0, 0)));
    CHECK(s->bounds().hi.x() == doctest::Approx(r));
  }
  const auto h = make_julia_fractal(julia({0.5, 0, 0, 0}, 1, JuliaAlgebra::Hypercomplex, JuliaFunction::Exp));
  CHECK(h->inside(Vec3(0, 0, 4 - 1e-6)));
  CHECK(!h->inside(Vec3(0, 0, 4 + 1e-6)));
  // max_iteration 3 of p = 0: h(2) = h(0)^4 reaches 4 at |h(0)| = sqrt(2) (POV-Ray: 1.414).
  const auto h3 = make_julia_fractal(julia({0, 0, 0, 0}, 3, JuliaAlgebra::Hypercomplex));
  CHECK(h3->inside(Vec3(std::sqrt(2.0) - 1e-6, 0, 0)));
  CHECK(!h3->inside(Vec3(std::sqrt(2.0) + 1e-6, 0, 0)));
}

TEST_CASE("julia_fractal: a slice is the hyperplane n.h = d seen along w") {
  // The unit 4-D ball (p = 0, max_iteration 2) sliced by <0, 0, 1, 1>, 0.5: POV-Ray's
  // extents along +z and -z are 0.965925888 and 0.258819106, along x 0.707106887.
  JuliaFractalParams p = julia({0, 0, 0, 0}, 2);
  p.slice_normal = {0, 0, 1, 1};
  p.slice_distance = 0.5;
  const auto s = make_julia_fractal(p);
  for (const auto& [dir, r] : {std::pair{Vec3(0, 0, 1), 0.965925888}, {Vec3(0, 0, -1), 0.258819106},
                               {Vec3(1, 0, 0), 0.707106887}}) {
    CHECK(s->inside((r - 1e-6) * dir));
    CHECK(!s->inside((r + 1e-6) * dir));
  }
}

TEST_CASE("julia_fractal: a stretch inside is seen when it is at least 1 / precision long") {
  for (double precision : {2.0, 5.0, 20.0}) {
    JuliaFractalParams p = julia({0, 0, 0, 0}, 2);  // the unit ball
    p.precision = precision;
    const auto s = make_julia_fractal(p);
    for (double chord : {0.9 / precision, 1.1 / precision}) {
      const double b = std::sqrt(1 - 0.25 * chord * chord);
      const bool hit = !run(*s, ray(Vec3(-3, b, 0), Vec3(1, 0, 0))).x.empty();
      INFO("precision ", precision, " chord ", chord);
      CHECK(hit == (chord > 1 / precision));
    }
  }
}

TEST_CASE("julia_fractal: random rays agree with inside() and do not re-find their hits") {
  JuliaFractalParams p = julia({0, 0, 0, 0}, 3);  // the unit ball, exactly
  p.precision = 2000;
  const auto s = make_julia_fractal(p);
  PropertyOptions opt;
  opt.rays = 1500;
  const PropertyStats st = check_random_rays(*s, opt);
  CHECK(st.crossings > 300);
  CHECK(st.starts_inside > 30);
  CHECK(check_reintersection(*s, opt) > 300);
}

TEST_CASE("julia_fractal: crossings are the changes a brute-force march finds") {
  JuliaFractalParams p = julia({-0.083, 0, -0.83, -0.025}, 8);
  p.precision = 200;
  const auto s = make_julia_fractal(p);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  int compared = 0;
  for (int i = 0; i < 150; ++i) {
    const Ray r{Vec3(u(rng), u(rng), -3), Vec3(0.2 * u(rng), 0.2 * u(rng), 1)};
    const Hits h = run(*s, r);
    // Every crossing separates an outside from an inside point.
    bool state = h.inside;
    for (const LocalCrossing& c : h.x) {
      REQUIRE(c.entering == !state);
      state = c.entering;
      CHECK(s->inside(r.at(c.t)));
      CHECK(!s->inside(r.at(c.t + (c.entering ? -1e-7 : 1e-7))));
    }
    // Every stretch inside at least two samples long is found, within 1e-6.
    const double dt = 1e-3;
    bool prev = s->inside(r.at(0));
    double since = 0;
    for (double t = dt; t < 6; t += dt) {
      const bool in = s->inside(r.at(t));
      if (in != prev && !in && t - since > 2.0 / p.precision) {
        bool found = false;
        for (size_t k = 0; k + 1 < h.x.size(); ++k)
          found = found || (h.x[k].t < since + 1e-6 && h.x[k + 1].t > t - dt - 1e-6);
        INFO("ray ", i, " stretch ", since, " .. ", t);
        CHECK(found);
        ++compared;
      }
      if (in != prev) since = t;
      prev = in;
    }
  }
  CHECK(compared > 50);
}

TEST_CASE("julia_fractal: first_hit is intersect's first crossing") {
  const auto s = make_julia_fractal(julia({-0.083, 0, -0.83, -0.025}, 8));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  ThreadContext ctx;
  for (int i = 0; i < 200; ++i) {
    const Ray r{Vec3(u(rng), u(rng), -3), Vec3(0.3 * u(rng), 0.3 * u(rng), 1)};
    const Hits h = run(*s, r);
    LocalCrossing c;
    const bool hit = s->first_hit(r, 0, kInfinity, c, ctx);
    REQUIRE(hit == !h.x.empty());
    if (hit) CHECK(c.t == h.x.front().t);
  }
}

TEST_CASE("julia_fractal: bad parameters are errors") {
  JuliaFractalParams p = julia({0, 0, 0, 0}, 8);
  p.slice_normal = {1, 0, 0, 0};
  CHECK_THROWS_WITH(make_julia_fractal(p), "julia_fractal: the slice normal must not be zero nor have a zero fourth "
                                           "component, and its distance must be finite");
  p = julia({0, 0, 0, 0}, 8, JuliaAlgebra::Quaternion, JuliaFunction::Sin);
  CHECK_THROWS_WITH(make_julia_fractal(p), "julia_fractal: quaternion has only sqr and cube, not sin (use hypercomplex)");
  p = julia({0, 0, 0, 0}, 0);
  CHECK_THROWS_WITH(make_julia_fractal(p), "julia_fractal: max_iteration must be from 1 to 100000, got 0");
  p = julia({0, 0, 0, 0}, 8);
  p.precision = 0;
  CHECK_THROWS_WITH(make_julia_fractal(p), "julia_fractal: precision must be positive, got 0");
  p.precision = 1e9;
  CHECK_THROWS_WITH(make_julia_fractal(p),
                    "julia_fractal: precision 1e+09 with max_iteration 8 would take over 1e+07 iterations per ray");
}
