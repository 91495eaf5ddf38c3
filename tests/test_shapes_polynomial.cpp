// The derivative-cascade root finder behind the torus.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/shapes/polynomial.h"

using namespace pss::shapes_detail;

namespace {

// Ascending coefficients of prod (x - r_i), times `lead`.
std::vector<double> from_roots(const std::vector<double>& roots, double lead = 1) {
  std::vector<double> c{lead};
  for (double r : roots) {
    std::vector<double> n(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      n[i + 1] += c[i];
      n[i] -= r * c[i];
    }
    c = n;
  }
  return c;
}

std::vector<double> solve(const std::vector<double>& c, double lo, double hi) {
  double r[kMaxDegree];
  const int n = real_roots(c.data(), static_cast<int>(c.size()) - 1, lo, hi, r);
  return {r, r + n};
}

}  // namespace

TEST_CASE("polynomial: simple roots of quartics and cubics, ascending") {
  auto r = solve(from_roots({3, -1, 2, 0.5}), -10, 10);
  REQUIRE(r.size() == 4);
  CHECK(r[0] == doctest::Approx(-1).epsilon(1e-14));
  CHECK(r[1] == doctest::Approx(0.5).epsilon(1e-14));
  CHECK(r[2] == doctest::Approx(2).epsilon(1e-14));
  CHECK(r[3] == doctest::Approx(3).epsilon(1e-14));
  r = solve(from_roots({1, 2, 3}, -2), -10, 10);
  REQUIRE(r.size() == 3);
  CHECK(r[1] == doctest::Approx(2).epsilon(1e-14));
  // Only the roots inside the interval.
  r = solve(from_roots({3, -1, 2, 0.5}), 0, 2.5);
  REQUIRE(r.size() == 2);
  CHECK(r[0] == doctest::Approx(0.5));
  // Leading zeros drop the degree.
  r = solve({-2, 1, 0, 0, 0}, -10, 10);
  REQUIRE(r.size() == 1);
  CHECK(r[0] == doctest::Approx(2));
}

TEST_CASE("polynomial: complex pairs, close roots, double roots keep an even count") {
  // (x^2 + 1)(x - 0.5)(x + 0.5) = x^4 + 0.75 x^2 - 0.25
  auto r = solve({-0.25, 0, 0.75, 0, 1}, -10, 10);
  REQUIRE(r.size() == 2);
  CHECK(r[0] == doctest::Approx(-0.5).epsilon(1e-14));
  CHECK(r[1] == doctest::Approx(0.5).epsilon(1e-14));
  r = solve(from_roots({1, 1 + 1e-6, -2, -3}), -10, 10);
  REQUIRE(r.size() == 4);
  // Coefficient rounding alone moves roots 1e-6 apart by ~eps / 1e-6.
  CHECK(std::abs(r[2] - 1) < 1e-9);
  CHECK(std::abs(r[3] - (1 + 1e-6)) < 1e-9);
  // A double root is a touch, not a sign change: reported twice or not at all.
  r = solve(from_roots({1, 1, -1, -2}), -10, 10);
  CHECK(r.size() % 2 == 0);
  REQUIRE(r.size() >= 2);
  CHECK(r[0] == doctest::Approx(-2));
  CHECK(r[1] == doctest::Approx(-1));
  CHECK(solve({1, 0, 0, 0, 1}, -10, 10).empty());  // x^4 + 1
}

TEST_CASE("polynomial: random quartics with known roots") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int i = 0; i < 2000; ++i) {
    std::vector<double> roots{u(rng), u(rng), u(rng), u(rng)};
    std::sort(roots.begin(), roots.end());
    bool close = false;
    for (int k = 1; k < 4; ++k) close |= roots[k] - roots[k - 1] < 1e-3;
    if (close) continue;
    const auto r = solve(from_roots(roots, u(rng)), -6, 6);
    REQUIRE(r.size() == 4);
    for (int k = 0; k < 4; ++k) CHECK(std::abs(r[k] - roots[k]) < 1e-9);
  }
}
