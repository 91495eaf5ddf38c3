// Normal estimation and outward orientation (core/pointcloud/normals.h).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "tests/test_support.h"

using pss::PointCloud;
using pss::Vec3;

namespace {

constexpr double kTorusR = 1.0, kTorusTube = 0.35;

// mt19937's output sequence is fixed by the standard (its distributions are not): map it ourselves.
struct Rng {
  std::mt19937 gen{12345};
  double uniform() { return (double(gen()) + 0.5) / 4294967296.0; }
  bool coin() { return (gen() >> 31) != 0; }
};

// Uniform points on a sphere (centre c, radius r) with the analytic outward normals.
PointCloud sphere(std::size_t n, Rng& rng, const Vec3& c = Vec3::Zero(), double r = 1.0) {
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 2 * rng.uniform() - 1, phi = 2 * pss::kPi * rng.uniform(), s = std::sqrt(1 - z * z);
    const Vec3 d(s * std::cos(phi), s * std::sin(phi), z);
    cloud.points.push_back(c + r * d);
    cloud.normals.push_back(d);
  }
  return cloud;
}

// Area-uniform points on a torus around the z axis, with analytic outward normals.
PointCloud torus(std::size_t n, Rng& rng) {
  PointCloud cloud;
  while (cloud.points.size() < n) {
    const double u = 2 * pss::kPi * rng.uniform(), v = 2 * pss::kPi * rng.uniform();
    // area element is proportional to R + r cos v: rejection sampling
    if (rng.uniform() * (kTorusR + kTorusTube) > kTorusR + kTorusTube * std::cos(v)) continue;
    const Vec3 d(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    cloud.points.push_back(kTorusR * Vec3(std::cos(u), std::sin(u), 0) + kTorusTube * d);
    cloud.normals.push_back(d);
  }
  return cloud;
}

// A thin "pill": the points at distance c from the unit disk in the xy plane (flat faces at
// z = +-c, a half-torus rim), with analytic outward normals. Thickness 2c.
PointCloud pill(std::size_t n, double c, Rng& rng) {
  PointCloud cloud;
  const double face_area = pss::kPi, rim_area = 2 * pss::kPi * pss::kPi * c;  // rim: (R + c cos v) dv du
  while (cloud.points.size() < n) {
    const double pick = rng.uniform() * (2 * face_area + rim_area);
    const double u = 2 * pss::kPi * rng.uniform();
    if (pick < 2 * face_area) {
      const double rad = std::sqrt(rng.uniform()), side = pick < face_area ? 1.0 : -1.0;
      cloud.points.emplace_back(rad * std::cos(u), rad * std::sin(u), side * c);
      cloud.normals.emplace_back(0, 0, side);
    } else {
      const double v = pss::kPi * (rng.uniform() - 0.5);  // outer half of the tube
      if (rng.uniform() * (1 + c) > 1 + c * std::cos(v)) continue;
      const Vec3 d(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      cloud.points.push_back(Vec3(std::cos(u), std::sin(u), 0) + c * d);
      cloud.normals.push_back(d);
    }
  }
  return cloud;
}

void randomise_signs(PointCloud& cloud, Rng& rng) {
  for (Vec3& n : cloud.normals)
    if (rng.coin()) n = -n;
}

struct Agreement {
  double min_dot = 1, mean_angle_deg = 0, max_angle_deg = 0;
};

Agreement compare(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  Agreement a;
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    const double d = got[i].dot(want[i]);
    a.min_dot = std::min(a.min_dot, d);
    const double angle = std::acos(std::clamp(d, -1.0, 1.0)) * 180 / pss::kPi;
    a.mean_angle_deg += angle / double(got.size());
    a.max_angle_deg = std::max(a.max_angle_deg, angle);
  }
  return a;
}

double fraction(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  std::size_t agree = 0;
  for (std::size_t i = 0; i < got.size(); ++i) agree += got[i].dot(want[i]) > 0;
  return double(agree) / double(got.size());
}

}  // namespace

TEST_CASE("pointcloud normals: estimated sphere normals are analytic and outward") {
  Rng rng;
  PointCloud cloud = sphere(3000, rng);
  const std::vector<Vec3> truth = cloud.normals;
  cloud.normals.clear();
  pss::estimate_normals(cloud);
  REQUIRE(cloud.normals.size() == 3000);
  const Agreement a = compare(cloud.normals, truth);
  CHECK(a.min_dot > 0.9);
  // PCA over 16 random neighbours on a curved surface: measured mean 0.97, max 4.0 degrees
  CHECK(a.mean_angle_deg < 1.5);
  CHECK(a.max_angle_deg < 6.0);
  for (const Vec3& n : cloud.normals) CHECK(n.norm() == doctest::Approx(1.0));
}

TEST_CASE("pointcloud normals: estimated torus normals are analytic and outward from the tube") {
  Rng rng;
  PointCloud cloud = torus(10000, rng);
  const std::vector<Vec3> truth = cloud.normals;
  pss::estimate_normals(cloud);  // replaces the given normals
  const Agreement a = compare(cloud.normals, truth);
  CHECK(a.min_dot > 0.9);
  // tube radius 0.35 is about 9 point spacings: measured mean 1.5, max 6.7 degrees
  CHECK(a.mean_angle_deg < 2.0);
  CHECK(a.max_angle_deg < 9.0);
}

TEST_CASE("pointcloud normals: random signs are made consistently outward") {
  Rng rng;
  SUBCASE("sphere") {
    PointCloud cloud = sphere(3000, rng);
    const std::vector<Vec3> truth = cloud.normals;
    randomise_signs(cloud, rng);
    pss::orient_normals_outward(cloud);
    CHECK(compare(cloud.normals, truth).min_dot > 0.9);
  }
  SUBCASE("torus") {
    PointCloud cloud = torus(4000, rng);
    const std::vector<Vec3> truth = cloud.normals;
    randomise_signs(cloud, rng);
    pss::orient_normals_outward(cloud);
    CHECK(compare(cloud.normals, truth).min_dot > 0.9);
  }
  SUBCASE("estimated, then signs scrambled and re-oriented") {
    PointCloud cloud = torus(4000, rng);
    const std::vector<Vec3> truth = cloud.normals;
    pss::estimate_normals(cloud);
    randomise_signs(cloud, rng);
    pss::orient_normals_outward(cloud);
    CHECK(compare(cloud.normals, truth).min_dot > 0.9);
  }
}

TEST_CASE("pointcloud normals: orientation does not jump across a thin sheet") {
  // Sheet thickness 0.1 against a point spacing of about 0.05: the 16-neighbourhoods reach the
  // other side, where the true normal is antiparallel. Pure Hoppe weights (1 - |n.n| = 0 there)
  // let the tree cross and flip one face the wrong way; the tangent-plane term forbids that.
  Rng rng;
  PointCloud cloud = pill(2900, 0.05, rng);
  const std::vector<Vec3> truth = cloud.normals;
  randomise_signs(cloud, rng);
  pss::orient_normals_outward(cloud);
  const double agree = fraction(cloud.normals, truth);
  CAPTURE(agree);
  CHECK(agree == 1.0);
}

TEST_CASE("pointcloud normals: every connected component is seeded") {
  Rng rng;
  PointCloud a = sphere(1500, rng, Vec3(0, 0, 0), 1.0);
  const PointCloud b = sphere(1500, rng, Vec3(5, 0, -3), 0.5);
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  const std::vector<Vec3> truth = a.normals;
  a.normals.clear();
  pss::estimate_normals(a);
  CHECK(compare(a.normals, truth).min_dot > 0.9);
}

TEST_CASE("pointcloud normals: the bunny's estimated normals match the file's") {
  std::vector<std::string> warnings;
  PointCloud bunny = pss::load_point_cloud(pss::test::source_path("samples/data/bunny.ply"), warnings);
  const std::vector<Vec3> truth = bunny.normals;
  REQUIRE(truth.size() == 35947);
  SUBCASE("estimated from the points alone") {
    pss::estimate_normals(bunny);
    const double agree = fraction(bunny.normals, truth);
    CAPTURE(agree);
    CHECK(agree > 0.999);  // measured: all 35,947
  }
  SUBCASE("file normals with random signs re-oriented") {
    Rng rng;
    randomise_signs(bunny, rng);
    pss::orient_normals_outward(bunny);
    const double agree = fraction(bunny.normals, truth);
    CAPTURE(agree);
    CHECK(agree > 0.9999);  // measured: all
  }
}

TEST_CASE("pointcloud normals: the raw scan bun000 faces its scanner (+z)") {
  // bun000.xyz is the 0-degree Stanford range scan; its viewing direction is the z axis with the
  // scanner on the +z side (the x coordinates lie on a 0.5 mm grid of scan lines and every
  // surface seen has z increasing toward the viewer). A visible surface faces the scanner, so
  // all normals but a few at grazing silhouettes and noisy specks must have n.z > 0.
  std::vector<std::string> warnings;
  PointCloud scan = pss::load_point_cloud(pss::test::source_path("samples/data/bun000.xyz"), warnings);
  REQUIRE(scan.points.size() == 40256);
  pss::estimate_normals(scan);
  std::size_t facing = 0;
  for (const Vec3& n : scan.normals) facing += n.z() > 0;
  const double f = double(facing) / double(scan.normals.size());
  CAPTURE(f);
  CHECK(f > 0.99);  // measured 0.99993 (3 points)
}

TEST_CASE("pointcloud normals: argument errors") {
  Rng rng;
  PointCloud cloud = sphere(100, rng);
  CHECK_THROWS_WITH_AS(pss::estimate_normals(cloud, 2), "estimate_normals: needs at least 3 neighbours, got 2",
                       pss::PointCloudError);
  PointCloud bare;
  bare.points = cloud.points;
  CHECK_THROWS_WITH_AS(pss::orient_normals_outward(bare), "orient_normals_outward: the cloud has 0 normals for 100 points",
                       pss::PointCloudError);
  PointCloud two;
  two.points = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  CHECK_THROWS_WITH_AS(pss::estimate_normals(two), "estimate_normals: needs at least 3 points, has 2",
                       pss::PointCloudError);
}
