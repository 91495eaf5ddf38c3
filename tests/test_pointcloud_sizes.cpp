// Headers that lie about their size: the declared count is checked against the file before PCL
// reads (PCL allocates the declared count up front), so these fail at once with a message
// naming the file instead of std::bad_alloc or gigabytes of memory.
#include <doctest/doctest.h>

#include "core/pointcloud/load.h"
#include "tests/pointcloud_test_util.h"
#include "tests/test_support.h"

using pss::test::cloud_data;
using pss::test::cloud_load_error;

namespace {

std::string sized_error(const std::string& name) {
  return cloud_load_error(cloud_data(name));
}

}  // namespace

TEST_CASE("pointcloud sizes: PLY vertex counts beyond the file") {
  CHECK(sized_error("huge_count_ascii.ply") ==
        cloud_data("huge_count_ascii.ply") + ": truncated file: header declares 4000000000 vertices, file has 2");
  CHECK(sized_error("huge_count_binary.ply") ==
        cloud_data("huge_count_binary.ply") + ": truncated file: header declares 3000000000 vertices, file has 1");
  CHECK(sized_error("negative_count.ply") ==
        cloud_data("negative_count.ply") + ":3: PLY header declares -1 vertices (a negative count)");
  // the ordinary truncated files still say how much is there
  CHECK(sized_error("truncated_ascii.ply") ==
        cloud_data("truncated_ascii.ply") + ": truncated file: header declares 50 vertices, file has 30");
  CHECK(sized_error("truncated_mesh.ply") ==
        cloud_data("truncated_mesh.ply") + ": truncated file: header declares 20 'face' elements, file has 8");
}

TEST_CASE("pointcloud sizes: PCD WIDTH x HEIGHT beyond the file") {
  CHECK(sized_error("huge_width_binary.pcd") ==
        cloud_data("huge_width_binary.pcd") + ": truncated file: header declares 4000000000 points, file has 0");
  // ASCII: non-blank lines are counted (the blank one in the body is not a point)
  CHECK(sized_error("huge_width_ascii.pcd") ==
        cloud_data("huge_width_ascii.pcd") + ": truncated file: header declares 200000000 points, file has 2");
  CHECK(sized_error("negative_width.pcd") == cloud_data("negative_width.pcd") + ":7: PCD header declares WIDTH -1 (a negative count)");
  // 150 body bytes of 12-byte points
  CHECK(sized_error("truncated_binary.pcd") ==
        cloud_data("truncated_binary.pcd") + ": truncated file: header declares 15 points, file has 12");
}

TEST_CASE("pointcloud sizes: complete files still load") {
  std::vector<std::string> warnings;
  CHECK(pss::load_point_cloud(cloud_data("ramp_binary.pcd"), warnings).points.size() == 15);
  CHECK(pss::load_point_cloud(cloud_data("cube_normals.pcd"), warnings).points.size() == 12);
  CHECK(pss::load_point_cloud(cloud_data("sphere_binary.ply"), warnings).points.size() == 100);
  CHECK(pss::load_point_cloud(cloud_data("icosahedron_mesh.ply"), warnings).points.size() == 12);
}
