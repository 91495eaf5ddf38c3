// The torus kernel against brute force: fine sampling of the tube's implicit function along
// random rays (near and from far away) must find the same crossings.
#include <doctest/doctest.h>

#include <random>

#include "core/shapes/shapes.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

// (rho - R)^2 + y^2 - r^2 at ray.at(t): negative inside the tube. Independent of the kernel's
// quartic, and in long double (x87: 64-bit mantissa) so the reference is more precise than the
// kernel under test.
long double tube(const Ray& ray, long double t, long double R, long double r) {
  long double p[3];
  for (int a = 0; a < 3; ++a) p[a] = static_cast<long double>(ray.origin[a]) + t * ray.dir[a];
  const long double rho = std::sqrt(p[0] * p[0] + p[2] * p[2]);
  return (rho - R) * (rho - R) + p[1] * p[1] - r * r;
}

// Sign changes of tube() along the ray for t in [t0, t1], sampled in `steps` and bisected.
std::vector<double> brute_force(const Ray& ray, double R, double r, double t0, double t1, int steps) {
  std::vector<double> roots;
  const long double dt = (static_cast<long double>(t1) - t0) / steps;
  bool prev = tube(ray, t0, R, r) < 0;
  for (int i = 1; i <= steps; ++i) {
    const long double t = t0 + i * dt;
    const bool cur = tube(ray, t, R, r) < 0;
    if (cur != prev) {
      long double a = t - dt, b = t;
      for (int k = 0; k < 200 && b - a > 1e-19L * std::abs(a); ++k) {
        const long double m = 0.5L * (a + b);
        ((tube(ray, m, R, r) < 0) == prev ? a : b) = m;
      }
      roots.push_back(static_cast<double>(0.5L * (a + b)));
    }
    prev = cur;
  }
  return roots;
}

struct Case {
  double R, r;
};

}  // namespace

TEST_CASE("torus: roots agree with brute-force sampling of the implicit function") {
  const Case cases[] = {{1, 0.25}, {2, 1.5}, {1, 1}, {0.5, 1}, {3, 0.02}};
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  int compared = 0, roots_compared = 0;
  for (const Case& tc : cases) {
    auto torus = make_torus(tc.R, tc.r);
    const double L = tc.R + tc.r;
    for (int i = 0; i < 600; ++i) {
      const bool far = i % 3 == 0;
      Vec3 dir(gauss(rng), gauss(rng), gauss(rng));
      dir *= std::pow(10.0, 2 * u01(rng) - 1) / dir.norm();
      Vec3 target(L * (2 * u01(rng) - 1), tc.r * (2 * u01(rng) - 1), L * (2 * u01(rng) - 1));
      Ray ray;
      if (far) {  // from 1e3 .. 1e6 away, aimed near the torus
        const double dist = std::pow(10.0, 3 + 3 * u01(rng));
        ray = {target - dist * dir.normalized(), dir};
      } else {
        ray = {Vec3(2 * L * (2 * u01(rng) - 1), 2 * L * (2 * u01(rng) - 1), 2 * L * (2 * u01(rng) - 1)), dir};
      }
      // t range covering the bounding sphere.
      const double tc0 = -ray.origin.dot(ray.dir) / ray.dir.squaredNorm();
      const double half = 1.01 * L / ray.dir.norm();
      const double t0 = tc0 - half, t1 = tc0 + half;
      const Hits h = run(*torus, ray, t0, t1);
      CHECK(!h.inside);
      const int steps = 20000;
      const std::vector<double> want = brute_force(ray, tc.R, tc.r, t0, t1, steps);
      // Near-tangent rays whose roots are closer than the sampling can tell apart are skipped.
      const double step = (t1 - t0) / steps;
      bool close = false;
      for (size_t k = 1; k < want.size(); ++k) close |= want[k] - want[k - 1] < 4 * step;
      for (size_t k = 1; k < h.x.size(); ++k) close |= h.x[k].t - h.x[k - 1].t < 4 * step;
      if (close) continue;
      INFO("R ", tc.R, " r ", tc.r, " ray ", i, " far ", far);
      REQUIRE(h.x.size() == want.size());
      for (size_t k = 0; k < want.size(); ++k) {
        // Rounding moves the ray by about eps * |origin| (the shift toward the torus; the
        // input itself is no better), and a ray crossing the surface at a grazing angle turns
        // that into a larger error along it.
        const double cos_angle = std::abs(h.x[k].normal.normalized().dot(ray.dir.normalized()));
        const double tol = (8e-16 * ray.origin.norm() + 1e-10 * L) /
                           (ray.dir.norm() * std::max(cos_angle, 1e-3));
        CHECK(std::abs(h.x[k].t - want[k]) <= tol);
        CHECK(h.x[k].entering == (k % 2 == 0));
        ++roots_compared;
      }
      ++compared;
    }
  }
  CHECK(compared > 2500);
  CHECK(roots_compared > 1500);
}
