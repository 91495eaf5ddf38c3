// Loaders: every format, the repairs and the error messages (core/pointcloud/load.h).
#include <doctest/doctest.h>

#include <cmath>

#include "core/pointcloud/load.h"
#include "tests/pointcloud_test_util.h"
#include "tests/test_support.h"

using pss::load_point_cloud;
using pss::PointCloud;
using pss::PointCloudError;
using pss::Vec3;

using pss::test::cloud_data;
using pss::test::cloud_load_error;

namespace {

PointCloud load(const std::string& name, std::vector<std::string>& warnings) { return load_point_cloud(cloud_data(name), warnings); }

PointCloud load_clean(const std::string& name) {
  std::vector<std::string> warnings;
  PointCloud c = load(name, warnings);
  CHECK(warnings.empty());
  return c;
}

void check_fib_sphere(const PointCloud& c, std::size_t n, double r) {
  REQUIRE(c.points.size() == n);
  REQUIRE(c.normals.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(c.points[i].norm() == doctest::Approx(r).epsilon(1e-6));
    CHECK((c.normals[i] - c.points[i] / r).norm() < 1e-6);
    CHECK(c.normals[i].norm() == doctest::Approx(1.0).epsilon(1e-12));
  }
  // first Fibonacci point: z = r * (1 - 1/n)
  CHECK(c.points[0].z() == doctest::Approx(r * (1 - 1.0 / double(n))).epsilon(1e-6));
}

}  // namespace

TEST_CASE("pointcloud load: ASCII and binary PLY with normals") {
  check_fib_sphere(load_clean("sphere_ascii.ply"), 50, 1.0);
  check_fib_sphere(load_clean("sphere_binary.ply"), 100, 2.0);
}

TEST_CASE("pointcloud load: big-endian double PLY without normals") {
  const PointCloud c = load_clean("grid_double_be.ply");
  REQUIRE(c.points.size() == 30);
  CHECK_FALSE(c.has_normals());
  // point (i, j) = (0.5 i, 0.25 j, 1 + 0.125 i j), i major; all exact in binary
  CHECK(c.points[0] == Vec3(0, 0, 1));
  CHECK(c.points[29] == Vec3(2.5, 1.0, 1.0 + 0.125 * 20));
  CHECK(c.points[7] == Vec3(0.5, 0.5, 1.25));
}

TEST_CASE("pointcloud load: a mesh PLY gives its vertices, faces ignored") {
  const PointCloud c = load_clean("icosahedron_mesh.ply");
  REQUIRE(c.points.size() == 12);
  CHECK_FALSE(c.has_normals());
  const double t = (1 + std::sqrt(5.0)) / 2;
  CHECK((c.points[0] - Vec3(-1, t, 0)).norm() < 1e-6);
  CHECK((c.points[11] - Vec3(-t, 0, 1)).norm() < 1e-6);
}

TEST_CASE("pointcloud load: PCD ASCII with normals, binary without; non-unit normals normalised") {
  const PointCloud a = load_clean("cube_normals.pcd");
  REQUIRE(a.points.size() == 12);
  REQUIRE(a.normals.size() == 12);
  CHECK((a.points[11] - Vec3(0.2, 0.1, 0.1)).norm() < 1e-7);
  for (const Vec3& n : a.normals) CHECK(n == Vec3(0, 0, 1));  // stored as (0, 0, 3)
  const PointCloud b = load_clean("ramp_binary.pcd");
  REQUIRE(b.points.size() == 15);
  CHECK_FALSE(b.has_normals());
  CHECK(b.points[14] == Vec3(14, 14 * 14 / 10.0f, -14));
}

TEST_CASE("pointcloud load: XYZ and TXT text formats") {
  const PointCloud a = load_clean("points.xyz");  // comments, blank lines, tabs, trailing comment
  REQUIRE(a.points.size() == 12);
  CHECK_FALSE(a.has_normals());
  CHECK(a.points[3] == Vec3(3, 1.5, -3));
  CHECK(a.points[11] == Vec3(11, 5.5, -11));
  const PointCloud b = load_clean("normals.txt");  // comma separated, 6 numbers
  REQUIRE(b.points.size() == 11);
  REQUIRE(b.normals.size() == 11);
  CHECK(b.points[10] == Vec3(10, 20, 30));
  CHECK(b.normals[4] == Vec3(0, 0, 1));
  const PointCloud c = load_clean("caps.XYZ");  // extension is case-insensitive
  CHECK(c.points.size() == 10);
  CHECK(c.points[9] == Vec3(9, 0, 81));
}

TEST_CASE("pointcloud load: glTF and GLB with node transforms and interleaved buffer") {
  const double t = (1 + std::sqrt(5.0)) / 2;
  const Vec3 v0(-1, t, 0);  // first icosahedron vertex; its normal is v0 / |v0|
  // Node 0: T(1,2,3) R_z(90) S(2,1,1), child node 1: T(0,0,10). p -> T R S (p + (0,0,10)).
  auto world = [](const Vec3& p) -> Vec3 {
    const Vec3 q = p + Vec3(0, 0, 10);
    const Vec3 s(2 * q.x(), q.y(), q.z());
    return Vec3(-s.y(), s.x(), s.z()) + Vec3(1, 2, 3);
  };
  for (const char* name : {"icosahedron_nodes.gltf", "icosahedron_nodes.glb"}) {
    CAPTURE(name);
    const PointCloud c = load_clean(name);
    // two instances in the scene (node 0's child and node 2); node 3 is not in the scene
    REQUIRE(c.points.size() == 24);
    REQUIRE(c.normals.size() == 24);
    CHECK((c.points[0] - world(v0)).norm() < 1e-5);
    CHECK((c.points[12] - v0).norm() < 1e-6);
    // normals: inverse transpose of R S = R S^-1, renormalised
    const Vec3 n0 = v0.normalized();
    const Vec3 m(n0.x() / 2, n0.y(), n0.z());
    const Vec3 expected = Vec3(-m.y(), m.x(), m.z()).normalized();
    CHECK((c.normals[0] - expected).norm() < 1e-6);
    CHECK((c.normals[12] - n0).norm() < 1e-6);
    for (const Vec3& p : c.points) CHECK(p.x() < 50);
  }
}

TEST_CASE("pointcloud load: repairs are reported") {
  std::vector<std::string> warnings;
  PointCloud c = load("nan.xyz", warnings);
  CHECK(c.points.size() == 12);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "dropped 3 points with non-finite coordinates");
  for (const Vec3& p : c.points) CHECK(p.allFinite());
  CHECK(c.points[8] == Vec3(8, 1, 2));

  warnings.clear();
  c = load("duplicates.xyz", warnings);
  CHECK(c.points.size() == 20);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "merged 12 duplicate points");
  CHECK(c.points[19] == Vec3(19, 19, 0));

  warnings.clear();
  c = load("zero_normal.xyz", warnings);
  CHECK(c.points.size() == 11);
  CHECK_FALSE(c.has_normals());
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "dropped the normals: 1 is zero or non-finite");
}

TEST_CASE("pointcloud repair: duplicates keep the first normal, -0 equals +0") {
  PointCloud c;
  for (int i = 0; i < 10; ++i) c.points.emplace_back(i, 0, 0), c.normals.emplace_back(0, 0, 2);
  c.points.emplace_back(-0.0, 0, 0), c.normals.emplace_back(0, 5, 0);
  std::vector<std::string> warnings;
  pss::repair_point_cloud(c, "mem", warnings);
  CHECK(c.points.size() == 10);
  CHECK(c.normals[0] == Vec3(0, 0, 1));
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "merged 1 duplicate point");
}

TEST_CASE("pointcloud load: errors name the file") {
  CHECK(cloud_load_error(cloud_data("nothere.ply")) == cloud_data("nothere.ply") + ": file not found");
  CHECK(cloud_load_error(cloud_data("nothere.xyz")) == cloud_data("nothere.xyz") + ": file not found");
  CHECK(cloud_load_error(cloud_data("points.obj")) ==
        cloud_data("points.obj") + ": unknown point cloud format '.obj' (expected .ply, .pcd, .xyz, .txt, .gltf or .glb)");
  CHECK(cloud_load_error(cloud_data("bad_count.xyz")) == cloud_data("bad_count.xyz") + ":17: expected 3 or 6 numbers, found 2");
  CHECK(cloud_load_error(cloud_data("bad_token.xyz")) == cloud_data("bad_token.xyz") + ":2: 'abc' is not a number");
  CHECK(cloud_load_error(cloud_data("mixed.xyz")) == cloud_data("mixed.xyz") + ":2: found 3 numbers, but line 1 has 6");
  CHECK(cloud_load_error(cloud_data("empty.xyz")) == cloud_data("empty.xyz") + ": no points in file");
  CHECK(cloud_load_error(cloud_data("few.xyz")) == cloud_data("few.xyz") + ": needs at least 10 points for a surface fit, has 4");
  CHECK(cloud_load_error(cloud_data("truncated_ascii.ply")) ==
        cloud_data("truncated_ascii.ply") + ": truncated file: header declares 50 vertices, file has 30");
  CHECK(cloud_load_error(cloud_data("truncated_binary.ply")) ==
        cloud_data("truncated_binary.ply") + ": truncated file: header declares 100 vertices, file has 59");
  CHECK(cloud_load_error(cloud_data("bad_component.gltf")) ==
        cloud_data("bad_component.gltf") + ": accessor 0 (POSITION): component type 5123 is not supported (only 5126, float)");
  CHECK(cloud_load_error(cloud_data("truncated_mesh.ply")) ==
        cloud_data("truncated_mesh.ply") + ": truncated file: header declares 20 'face' elements, file has 8");
  CHECK(cloud_load_error(cloud_data("truncated_binary.pcd")) ==
        cloud_data("truncated_binary.pcd") + ": truncated file: header declares 15 points, file has 12");
  CHECK(cloud_load_error(cloud_data("noext")) == cloud_data("noext") + ": no file extension (expected .ply, .pcd, .xyz, .txt, .gltf or .glb)");
  CHECK(cloud_load_error(pss::test::source_path("tests/data/pointcloud.ply")) ==
        pss::test::source_path("tests/data/pointcloud.ply") + ": file not found");
}

TEST_CASE("pointcloud load: the sample data") {
  std::vector<std::string> warnings;
  const PointCloud bunny = load_point_cloud(pss::test::source_path("samples/data/bunny.ply"), warnings);
  CHECK(warnings.empty());
  CHECK(bunny.points.size() == 35947);
  CHECK(bunny.normals.size() == 35947);
  CHECK((bunny.points[0] - Vec3(-0.0378297, 0.12794, 0.00447467)).norm() < 1e-7);
  const PointCloud scan = load_point_cloud(pss::test::source_path("samples/data/bun000.xyz"), warnings);
  CHECK(warnings.empty());
  CHECK(scan.points.size() == 40256);
  CHECK_FALSE(scan.has_normals());
}

// Integer and float properties, after another element: the direct binary reader when that
// element has fixed-size records (camera), PCL's when it has lists (face).
TEST_CASE("pointcloud load: binary PLY vertices of integer types after another element") {
  for (const char* name : {"types_after_camera.ply", "types_after_face.ply"}) {
    CAPTURE(name);
    const PointCloud c = load_clean(name);
    REQUIRE(c.points.size() == 12);
    REQUIRE(c.has_normals());
    CHECK(c.points[0] == Vec3(-3, 0, 0));
    CHECK(c.points[3] == Vec3(0, 300000, 1.5));
    CHECK(c.normals[1] == Vec3(1, 0, 0));
    CHECK(c.normals[2] == Vec3(0, -1, 0));
    CHECK(c.points[11] == Vec3(8, 1100000, 5.5));
  }
}
