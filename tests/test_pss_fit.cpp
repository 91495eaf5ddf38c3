// Projection operators against analytic surfaces: planes, paraboloids, spheres.
#include <doctest/doctest.h>

#include <random>

#include "core/pss/ball_cache.h"
#include "core/ray.h"
#include "core/pss/kd_tree.h"
#include "core/pss/local_surface.h"
#include "core/pss/projector.h"
#include "tests/pss_test_clouds.h"

using namespace pss;

namespace {

struct Fixture {
  PointCloud cloud;
  PssParams params;
  PointKdTree tree;
  std::unique_ptr<Projector> proj;
  Fixture(PointCloud c, PssParams p)
      : cloud(std::move(c)), params(p), tree(cloud.points), proj(make_projector(cloud.points, cloud.normals, tree, params)) {}
};

PssParams make_params(double h, ProjectionKind kind, WeightKind w = WeightKind::gaussian) {
  PssParams p;
  p.h = h;
  p.projection = kind;
  p.weight = w;
  p.epsilon = 1e-13;
  return p;
}

// Height of the fit's quadric above (x, y): a vertical ray cut with it.
double fit_height(const LocalSurface& fit, double x, double y) {
  double a, b, c, roots[2];
  fit.ray_quadratic(Vec3(x, y, -1), Vec3::UnitZ(), a, b, c);
  const int n = quadratic_roots_in(a, b, c, 0, 2, roots);
  REQUIRE(n >= 1);
  return -1 + roots[0];
}

}  // namespace

TEST_CASE("quadratic_roots_in keeps the roots inside the interval, ascending") {
  double r[2];
  CHECK(quadratic_roots_in(1, -3, 2, 0, 10, r) == 2);  // (t-1)(t-2)
  CHECK(r[0] == doctest::Approx(1));
  CHECK(r[1] == doctest::Approx(2));
  CHECK(quadratic_roots_in(1, -3, 2, 1.5, 10, r) == 1);
  CHECK(r[0] == doctest::Approx(2));
  CHECK(quadratic_roots_in(0, 2, -1, 0, 1, r) == 1);  // linear
  CHECK(r[0] == doctest::Approx(0.5));
  CHECK(quadratic_roots_in(1, 0, 1, -5, 5, r) == 0);  // no real root
  CHECK(quadratic_roots_in(1e-30, 1, -1e-3, 0, 1, r) == 1);  // nearly linear, stable
  CHECK(r[0] == doctest::Approx(1e-3));
}

TEST_CASE("MLS and APSS reproduce a plane") {
  auto flat = [](double, double) { return 0.3; };
  auto grad0 = [](double, double) { return std::pair{0.0, 0.0}; };
  for (auto kind : {ProjectionKind::mls, ProjectionKind::apss})
    for (auto w : {WeightKind::gaussian, WeightKind::wendland}) {
      CAPTURE(static_cast<int>(kind));
      CAPTURE(static_cast<int>(w));
      Fixture f(test::height_field(30, 0.01, flat, grad0), make_params(0.025, kind, w));
      const Vec3 x(0.05, -0.02, 0.35);
      const LocalSurface fit = f.proj->fit(x);
      REQUIRE(fit.valid());
      CHECK((fit.projected - Vec3(0.05, -0.02, 0.3)).norm() < 1e-12);
      CHECK(fit.offset == doctest::Approx(0.05).epsilon(1e-10));
      CHECK((fit.normal - Vec3::UnitZ()).norm() < 1e-12);
      CHECK(fit_height(fit, 0.07, 0.01) == doctest::Approx(0.3).epsilon(1e-12));
      // Below the plane the offset is negative (inside).
      CHECK(f.proj->fit(Vec3(0, 0, 0.29)).offset == doctest::Approx(-0.01).epsilon(1e-9));
    }
}

TEST_CASE("MLS polynomial reproduces a paraboloid z = a x^2 + b y^2 exactly") {
  const double a = 0.8, b = -0.5;
  auto f = [&](double x, double y) { return a * x * x + b * y * y; };
  auto g = [&](double x, double y) { return std::pair{2 * a * x, 2 * b * y}; };
  Fixture fx(test::height_field(40, 0.01, f, g), make_params(0.03, ProjectionKind::mls));
  // On the symmetry axis the weighted plane is horizontal, so the paraboloid is a height
  // field over it and the quadratic fit must be exact.
  const LocalSurface fit = fx.proj->fit(Vec3(0, 0, 0.02));
  REQUIRE(fit.valid());
  CHECK(std::abs(fit.n.z()) == doctest::Approx(1).epsilon(1e-12));
  CHECK(fit.projected.norm() < 1e-12);
  CHECK(fit.offset == doctest::Approx(0.02).epsilon(1e-9));
  CHECK(fit.residual < 1e-9);  // sqrt of a roundoff-level difference
  for (double x : {-0.05, 0.0, 0.03, 0.08})
    for (double y : {-0.07, 0.01, 0.04}) CHECK(std::abs(fit_height(fit, x, y) - f(x, y)) < 1e-12);
}

TEST_CASE("APSS reproduces a sphere exactly; MLS within its known bias") {
  PointCloud ico = test::icosphere(4);  // 2,562 points, spacing ~0.075
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), rad(0.97, 1.03);
  for (auto kind : {ProjectionKind::apss, ProjectionKind::mls}) {
    Fixture f(ico, make_params(0.15, kind));
    double worst = 0, worst_n = 0;
    for (int i = 0; i < 200; ++i) {
      Vec3 d(u(rng), u(rng), u(rng));
      if (d.norm() < 0.1) continue;
      d.normalize();
      const LocalSurface fit = f.proj->fit(rad(rng) * d);
      REQUIRE(fit.valid());
      const Vec3 p = kind == ProjectionKind::apss ? fit.projected : f.proj->project(fit.projected);
      worst = std::max(worst, std::abs(p.norm() - 1));
      worst_n = std::max(worst_n, 1 - fit.normal.dot(p.normalized()));
    }
    CAPTURE(static_cast<int>(kind));
    if (kind == ProjectionKind::apss) {
      CHECK(worst < 1e-10);
      CHECK(worst_n < 1e-12);
    } else {
      // The MLS surface of a sampled sphere sits slightly inside it (a bias ~h^2, not an
      // iteration error); the second projection brings points onto it.
      CHECK(worst < 2e-4);
      CHECK(worst_n < 1e-6);
    }
  }
}

TEST_CASE("MLS normal is the normal of the MLS surface, not of the fitted polynomial") {
  // A wavy height field (wavelength 4 h) that a quadratic cannot follow: the fitted
  // polynomial's own slope differs from the slope of the surface rho traces out, because the
  // fit changes with its weight centre. The fit's normal (and linear terms) include that
  // change; compare with the normal of the surface itself, from projections of nearby points.
  const double h = 0.03, k = 2 * M_PI / (4 * h), amp = 0.2 * h;
  auto f = [&](double x, double y) { return amp * std::sin(k * x) * std::cos(0.7 * k * y); };
  auto g = [&](double x, double y) {
    return std::pair{amp * k * std::cos(k * x) * std::cos(0.7 * k * y), -0.7 * amp * k * std::sin(k * x) * std::sin(0.7 * k * y)};
  };
  Fixture fx(test::height_field(40, 0.01, f, g), make_params(h, ProjectionKind::mls));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1), dz(-0.3 * h, 0.3 * h);
  double worst = 0, worst_value = 0;
  for (int i = 0; i < 100; ++i) {
    const LocalSurface fit = fx.proj->fit(Vec3(u(rng), u(rng), dz(rng)));
    REQUIRE(fit.valid());
    const Vec3 p = fit.projected;
    const double d = 0.01 * h;
    const Vec3 tu = fx.proj->project(p + d * fit.u) - fx.proj->project(p - d * fit.u);
    const Vec3 tv = fx.proj->project(p + d * fit.v) - fx.proj->project(p - d * fit.v);
    const Vec3 surface_normal = tu.cross(tv).normalized();
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(surface_normal.dot(fit.normal)))));
    // The polynomial still passes through rho: its height there is the projection.
    worst_value = std::max(worst_value, std::abs((p - fit.origin).dot(fit.n) - fit.c[0]));
  }
  MESSAGE("worst angle between the fit's normal and the MLS surface's: " << worst << " rad");
  // Measured 1.2e-3 rad (the plane's own motion, left out, is second order); without the
  // correction the polynomial's own normal is up to 0.116 rad off here.
  CHECK(worst < 5e-3);
  CHECK(worst_value < 1e-15);
}

TEST_CASE("a cached (compact, float) fit cuts rays where the fit it was packed from does") {
  const PointCloud ico = test::icosphere(4);
  for (auto kind : {ProjectionKind::mls, ProjectionKind::apss}) {
    CAPTURE(static_cast<int>(kind));
    Fixture f(ico, make_params(0.15, kind));
    const Vec3 centre = ico.points[17];
    const LocalSurface fit = f.proj->fit(centre);
    REQUIRE(fit.valid());
    const LocalSurface back = CompactFit::pack(fit, centre).unpack(centre, 1 / 0.15);
    CHECK(back.kind == fit.kind);
    // A ray through the fit's neighbourhood: the same root to float precision (of h).
    const Ray ray{centre + 0.05 * ico.normals[17] + Vec3(0.3, 0.2, 0.1), -Vec3(0.3, 0.2, 0.1) - 0.05 * ico.normals[17]};
    double a1, b1, c1, a2, b2, c2, r1[2], r2[2];
    fit.ray_quadratic(ray.origin, ray.dir, a1, b1, c1);
    back.ray_quadratic(ray.origin, ray.dir, a2, b2, c2);
    REQUIRE(quadratic_roots_in(a1, b1, c1, 0, 2, r1) >= 1);
    REQUIRE(quadratic_roots_in(a2, b2, c2, 0, 2, r2) >= 1);
    CHECK(std::abs(r1[0] - r2[0]) * ray.dir.norm() < 1e-6 * 0.15);
    CHECK((back.projected - fit.projected).norm() < 1e-6 * 0.15);
  }
  CHECK_FALSE(CompactFit::pack(LocalSurface{}, Vec3::Zero()).unpack(Vec3::Zero(), 1).valid());
  CHECK(sizeof(CompactFit) <= 64);
}

TEST_CASE("a fit far from the points is invalid") {
  PointCloud ico = test::icosphere(3);
  Fixture f(ico, make_params(0.2, ProjectionKind::mls));
  CHECK_FALSE(f.proj->fit(Vec3(0, 0, 0)).valid());
  CHECK_FALSE(f.proj->fit(Vec3(5, 0, 0)).valid());
}

TEST_CASE("mean spacing of a regular grid") {
  auto flat = [](double, double) { return 0.0; };
  auto grad0 = [](double, double) { return std::pair{0.0, 0.0}; };
  PointCloud c = test::height_field(20, 0.01, flat, grad0);
  PointKdTree tree(c.points);
  CHECK(tree.mean_spacing() == doctest::Approx(0.01).epsilon(1e-9));
  std::vector<uint32_t> idx;
  tree.radius_search(Vec3(0, 0, 0), 0.0101, idx);
  CHECK(idx.size() == 5);  // the point and its four grid neighbours
}
