// The guards before PCL and tinygltf (ply_header.cpp, pcd_header.cpp, gltf_input.cpp) and the
// coordinate repairs: each hostile file in tests/data/pointcloud/guards/ gets its exact message,
// with the header line where there is one, before the third-party reader sees it.
#include <doctest/doctest.h>

#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "core/pss/point_set_shape.h"
#include "core/shape_args.h"
#include "tests/pointcloud_test_util.h"
#include "tests/test_support.h"

namespace {

std::string guard(const std::string& name) { return pss::test::source_path("tests/data/pointcloud/guards/" + name); }

std::string guard_error(const std::string& name) {
  return pss::test::cloud_load_error(guard(name));
}

// The message with the file's path taken off the front.
std::string message_of(const std::string& name) {
  const std::string e = guard_error(name), prefix = guard(name);
  return e.rfind(prefix, 0) == 0 ? e.substr(prefix.size()) : "(unprefixed) " + e;
}

}  // namespace

TEST_CASE("pointcloud guards: PLY vertex layouts PCL mishandles") {
  CHECK(message_of("ply_list_vertex.ply") == ":4: list property 'x' in the vertex element is not supported");
  CHECK(message_of("ply_lone_blue.ply") ==
        ":3: uchar vertex property 'blue' is not part of a red, green, blue sequence (alpha only right after blue)");
  CHECK(message_of("ply_duplicate_property.ply") == ":7: vertex property 'x' listed twice");
  CHECK(message_of("ply_no_z.ply") == ":3: the vertex element has no 'z' property");
  CHECK(message_of("ply_range_grid.ply") == ":7: range_grid elements are not supported");
  CHECK(message_of("ply_obj_info.ply") ==
        ":4: obj_info num_cols and num_rows must both be given and multiply to the vertex count (12)");
}

TEST_CASE("pointcloud guards: PLY counts that would take minutes or gigabytes") {
  // 4e9 empty vertex records (PCL loops over them) and 3e9 empty faces after real vertices
  CHECK(message_of("ply_no_properties.ply") == ":3: element 'vertex' has no properties");
  CHECK(message_of("ply_empty_faces.ply") == ":7: element 'face' has no properties");
  // binary faces with lists: at least the count byte each, so 1e6 faces need 1e6 bytes
  CHECK(message_of("ply_binary_lists_short.ply") ==
        ": truncated file: header declares 1000000 'face' elements, file has at most 100");
}

TEST_CASE("pointcloud guards: malformed PLY headers") {
  CHECK(message_of("ply_unknown_type.ply") == ":6: unknown PLY property type 'quad'");
  CHECK(message_of("ply_bad_format.ply") == ":2: unsupported PLY version '2.0' (expected 1.0)");
  CHECK(message_of("ply_no_end_header.ply") == ":7: unknown PLY header keyword '0'");
}

TEST_CASE("pointcloud guards: PCD headers that disagree with themselves") {
  CHECK(message_of("pcd_size_mismatch.pcd") == ":4: SIZE has 2 entries for 3 FIELDS");
  CHECK(message_of("pcd_float_size.pcd") == ":5: field 'z' has TYPE F and SIZE 1 (a float is 4 or 8 bytes)");
  CHECK(message_of("pcd_count_zero.pcd") == ":6: COUNT 0 of field 'y' is not in 1..1048576");
  CHECK(message_of("pcd_points_mismatch.pcd") == ":10: POINTS 12 is not WIDTH x HEIGHT = 24");
  CHECK(message_of("pcd_unknown_keyword.pcd") == ":7: unknown PCD header keyword 'COLOUR'");
  CHECK(message_of("pcd_twice.pcd") == ":8: WIDTH given twice");
  CHECK(message_of("pcd_no_data.pcd") == ": PCD header has no DATA line");
  CHECK(message_of("pcd_no_z.pcd") == ":3: FIELDS has no 'z'");
  CHECK(message_of("pcd_data_kind.pcd") == ":10: DATA must be ascii, binary or binary_compressed");
}

TEST_CASE("pointcloud guards: PCD bodies shorter than their header") {
  // POINTS without WIDTH: PCL takes POINTS as the width and allocates it
  CHECK(message_of("pcd_points_only.pcd") == ": truncated file: header declares 4000000000 points, file has 12");
  // the sixth point line has two values: PCL would index a third token that is not there
  CHECK(message_of("pcd_ascii_columns.pcd") == ":16: expected 3 values, found 2");
  CHECK(message_of("pcd_compressed_short.pcd") == ": truncated file: compressed block of 5000 bytes, file has 20");
  CHECK(message_of("pcd_compressed_lie.pcd") ==
        ": binary_compressed block of 20 bytes cannot unpack to the 12000000 the header declares");
}

TEST_CASE("pointcloud guards: glTF input tinygltf would mishandle") {
  CHECK(message_of("gltf_deep.gltf") == ": glTF JSON nested deeper than 256 levels");
  CHECK(message_of("gltf_chunk_lie.glb") == ": GLB JSON chunk of 1000000 bytes, file has 27 after the header");
  // 10 x 10 x ... instances of one node: 10^9 from 500 bytes
  CHECK(message_of("gltf_instancing.gltf") == ": more than 1000000 node instances (instanced too often?)");
  // count x stride wraps around 2^64 to a small number
  CHECK(message_of("gltf_count_overflow.gltf") == ": accessor 0 (POSITION): runs past the end of its buffer");
}

TEST_CASE("pointcloud guards: glTF buffers only from regular files in the glTF's folder") {
  CHECK(message_of("gltf_dev_zero.gltf") == ": cannot read glTF: File not found : /dev/zero");
  // ../sphere_binary.ply exists, but outside the folder
  CHECK(message_of("gltf_outside.gltf") == ": cannot read glTF: File not found : ../sphere_binary.ply");
  std::vector<std::string> warnings;
  const pss::PointCloud c = pss::load_point_cloud(guard("gltf_external.gltf"), warnings);
  CHECK(c.points.size() == 12);
  CHECK((c.points[1] - pss::Vec3(0.93, 1.24, 1.55)).norm() < 1e-6);  // floats 3, 4, 5 of triangle.bin
}

TEST_CASE("pointcloud guards: far-off, non-finite and too few points") {
  std::vector<std::string> warnings;
  const pss::PointCloud c = pss::load_point_cloud(guard("far_point.xyz"), warnings);
  CHECK(c.points.size() == 60);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "dropped 1 point with a coordinate beyond 1e15 in magnitude");
  CHECK(c.points.back().norm() == doctest::Approx(1.0));
  CHECK(message_of("all_far.xyz") ==
        ": needs at least 10 points for a surface fit, has 0 (after dropping 60 unusable points)");
  CHECK(message_of("infinite.xyz") ==
        ": needs at least 10 points for a surface fit, has 9 (after dropping 3 unusable points)");
  CHECK(message_of("identical.xyz") == ": needs at least 10 points for a surface fit, has 1 (after merging 19 duplicates)");
  CHECK(message_of("three.xyz") == ": needs at least 10 points for a surface fit, has 3");
}

TEST_CASE("pointcloud guards: PLY headers wide enough to stall PCL or exhaust memory") {
  // PCL's header parser is quadratic in elements and properties
  CHECK(message_of("ply_many_elements.ply") == ":259: more than 256 elements");
  CHECK(message_of("ply_many_properties.ply") == ":1028: more than 1024 properties");
  // 60 body bytes hold at most 31 values, not 10 x 1000 (PCL would allocate 10 x 1000 bytes per
  // vertex up front: with more lines and wider types, gigabytes)
  CHECK(message_of("ply_wide_short.ply") ==
        ": truncated file: header declares 10 vertices of 1000 values, the file has room for 0");
}

TEST_CASE("pointcloud guards: a cloud too wide for single-precision balls") {
  // a unit sphere and one point at z = 1e12 (within the 1e15 bound, so kept)
  std::vector<std::string> warnings;
  pss::PointCloud c = pss::load_point_cloud(guard("spread.xyz"), warnings);
  pss::estimate_normals(c);
  pss::PssParams p;
  p.h = 0.05;
  CHECK_THROWS_WITH_AS(pss::PointSetShape(c, p),
                       "point_set: the cloud spans 1e+12, more than 1e6 x its feature size 0.05: Embree's "
                       "single-precision balls cannot resolve that (is a point far from the others?)",
                       pss::ShapeError);
  c.points.pop_back();  // without the stray point the same feature size is fine
  c.normals.pop_back();
  CHECK_NOTHROW(pss::PointSetShape(c, p));
}

TEST_CASE("pointcloud guards: a text number beyond double range") {
  // inf and nan are read (and the points dropped); 1e400 is neither, so it is an error
  CHECK(message_of("out_of_range.xyz") == ":2: '1e400' is out of range for a double");
}

TEST_CASE("pointcloud guards: file bytes in messages are made printable and short") {
  // a NUL would end the message there; an escape sequence would reach the terminal
  CHECK(message_of("ply_nul_keyword.ply") == ":3: unknown PLY header keyword 'el\\x00em\\x1b[2J'");
  const std::string long_token = guard_error("xyz_long_token.xyz");
  CHECK(long_token.size() == pss::kMaxErrorMessage + 3);
  CHECK(long_token.substr(long_token.size() - 8) == "77777...");
}
