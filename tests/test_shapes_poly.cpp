// poly / cubic / quartic against analytic answers and brute force: the coefficient order of
// POV-Ray's reference (the quartic torus of its manual is the torus primitive), crossings of a
// cubic found by fine sampling of the polynomial itself, the random-ray properties, and the
// factory's errors.
#include <doctest/doctest.h>

#include <random>

#include "core/shapes/shapes.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

// Coefficients in POV-Ray's term order for the polynomial sum c * x^i y^j z^k of `terms`.
std::vector<double> coefficients(int order, const std::vector<std::array<double, 4>>& terms) {
  std::vector<double> c;
  for (int x = order; x >= 0; --x)
    for (int y = order - x; y >= 0; --y)
      for (int z = order - x - y; z >= 0; --z) {
        double v = 0;
        for (const auto& t : terms)
          if (t[0] == x && t[1] == y && t[2] == z) v += t[3];
        c.push_back(v);
      }
  return c;
}

// x^3 + y^3 + z^3 - 3 x y z - 1 written out independently of the kernel, in long double.
long double cubic_value(const Ray& r, long double t) {
  const long double x = r.origin.x() + t * r.dir.x(), y = r.origin.y() + t * r.dir.y(),
                    z = r.origin.z() + t * r.dir.z();
  return x * x * x + y * y * y + z * z * z - 3 * x * y * z - 1;
}

}  // namespace

TEST_CASE("poly: the term order is POV-Ray's (order 2: x2 xy xz x y2 yz y z2 z 1)") {
  // x^2 + y^2 + z^2 - 1 as A1, A5, A8, A10 - the unit sphere.
  const std::vector<double> c = {1, 0, 0, 0, 1, 0, 0, 1, 0, -1};
  auto s = make_poly(2, c, "poly");
  const Hits h = run(*s, ray({-3, 0.6, 0}, {1, 0, 0}));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(3 - 0.8).epsilon(1e-12));
  CHECK(h.x[1].t == doctest::Approx(3 + 0.8).epsilon(1e-12));
  CHECK(h.x[0].entering);
  CHECK(h.x[0].normal.normalized().dot(Vec3(-0.8, 0.6, 0)) == doctest::Approx(1));
  CHECK(s->inside({0.1, 0.2, 0.3}));
  CHECK_FALSE(s->inside({1, 1, 0}));
  // Shifting a coefficient by one place (A2 instead of A1) is a different surface.
  const std::vector<double> shifted = {0, 1, 0, 0, 1, 0, 0, 1, 0, -1};
  CHECK(run(*make_poly(2, shifted, "poly"), ray({-3, 0.6, 0}, {1, 0, 0})).x.size() != 2);
}

TEST_CASE("quartic: the manual's torus (R^2 = 40, r^2 = 12) crosses where the torus primitive does") {
  const std::vector<double> manual = {1, 0, 0, 0, 2, 0, 0, 2, 0, -104, 0, 0, 0, 0, 0, 0, 0, 0,
                                      0, 0, 1, 0, 0, 2, 0, 56, 0, 0, 0, 0, 1, 0, -104, 0, 784};
  auto quartic = make_poly(4, manual, "quartic");
  auto torus = make_torus(std::sqrt(40.0), std::sqrt(12.0));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-12, 12);
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    const Ray r = ray({u(rng), u(rng), u(rng)}, Vec3(u(rng), u(rng), u(rng)).normalized());
    const Hits a = run(*quartic, r, -30, 30), b = run(*torus, r, -30, 30);
    REQUIRE(a.x.size() == b.x.size());
    CHECK(a.inside == b.inside);
    for (size_t k = 0; k < a.x.size(); ++k) {
      CHECK(a.x[k].t == doctest::Approx(b.x[k].t).epsilon(1e-9));
      CHECK(a.x[k].entering == b.x[k].entering);
      CHECK(a.x[k].normal.normalized().dot(b.x[k].normal.normalized()) > 1 - 1e-9);
      ++compared;
    }
  }
  CHECK(compared > 1000);
}

TEST_CASE("cubic: crossings agree with brute-force sampling of the polynomial") {
  auto s = make_poly(3, coefficients(3, {{3, 0, 0, 1}, {0, 3, 0, 1}, {0, 0, 3, 1}, {1, 1, 1, -3}, {0, 0, 0, -1}}),
                     "cubic");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  int roots = 0;
  for (int i = 0; i < 500; ++i) {
    const Ray r = ray({u(rng), u(rng), u(rng)}, Vec3(u(rng), u(rng), u(rng)).normalized());
    const double t0 = -10, t1 = 10;
    std::vector<double> expect;
    const int steps = 40000;
    bool prev = cubic_value(r, t0) < 0;
    for (int k = 1; k <= steps; ++k) {
      const long double t = t0 + (t1 - t0) * static_cast<long double>(k) / steps;
      const bool cur = cubic_value(r, t) < 0;
      if (cur != prev) {
        long double a = t - (t1 - t0) / static_cast<long double>(steps), b = t;
        for (int it = 0; it < 100; ++it) ((cubic_value(r, 0.5L * (a + b)) < 0) == prev ? a : b) = 0.5L * (a + b);
        expect.push_back(static_cast<double>(a));
      }
      prev = cur;
    }
    const Hits h = run(*s, r, t0, t1);
    CHECK(h.inside == (cubic_value(r, t0) < 0));
    REQUIRE(h.x.size() == expect.size());
    for (size_t k = 0; k < expect.size(); ++k) CHECK(h.x[k].t == doctest::Approx(expect[k]).epsilon(1e-9));
    roots += static_cast<int>(expect.size());
  }
  CHECK(roots > 300);
}

TEST_CASE("poly: random-ray properties (order 2, 4 and 6)") {
  PropertyOptions opt;
  opt.region = {Vec3(-2, -2, -2), Vec3(2, 2, 2)};
  opt.rays = 5000;
  const auto sphere = make_poly(2, coefficients(2, {{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {0, 0, 0, -1}}), "poly");
  // Order 4 and 6: x^4 + y^4 + z^4 = 1 and x^6 + y^6 + z^6 = 1 (rounded cubes).
  const auto quartic = make_poly(4, coefficients(4, {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {0, 0, 0, -1}}), "quartic");
  const auto sextic = make_poly(6, coefficients(6, {{6, 0, 0, 1}, {0, 6, 0, 1}, {0, 0, 6, 1}, {0, 0, 0, -1}}), "poly");
  for (const Shape* s : {sphere.get(), quartic.get(), sextic.get()}) {
    const PropertyStats st = check_random_rays(*s, opt);
    CHECK(st.crossings > opt.rays / 20);
    CHECK(st.starts_inside > 0);
    CHECK(check_reintersection(*s, opt) > opt.rays / 20);
  }
}

TEST_CASE("poly: factory errors") {
  CHECK_THROWS_WITH_AS(make_poly(4, std::vector<double>(34, 1.0), "quartic"),
                       "quartic: order 4 needs 35 coefficients, got 34", ShapeError);
  CHECK_THROWS_WITH_AS(make_poly(1, std::vector<double>(4, 1.0), "poly"), "poly: order must be 2 to 35, got 1",
                       ShapeError);
  CHECK_THROWS_WITH_AS(make_poly(3, std::vector<double>(20, 0.0), "cubic"),
                       "cubic: every coefficient of x, y and z is zero (no surface)", ShapeError);
  std::vector<double> nan(10, 1.0);
  nan[3] = std::nan("");
  CHECK_THROWS_WITH_AS(make_poly(2, nan, "poly"), "poly: coefficient 4 is not finite", ShapeError);
  CHECK(poly_term_count(35) == 8436);
  TestArgs args;
  args.numbers[0] = 2.5;
  args.lists[1] = std::vector<double>(10, 1.0);
  CHECK_THROWS_WITH_AS(make_poly(args), "poly: order must be a whole number from 2 to 35, got 2.5", ShapeError);
  args.numbers[0] = 1e300;
  CHECK_THROWS_WITH_AS(make_poly(args), "poly: order must be a whole number from 2 to 35, got 1e+300", ShapeError);
}
