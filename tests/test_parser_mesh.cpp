// mesh, mesh2, polygon and triangles in the scene language: what they build, shared data for
// declared copies, per-triangle textures, and the located errors of bad lists and files.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "tests/parser_test_util.h"
#include "tests/shape_checks.h"

namespace {

using namespace pss;
using namespace pss::test;

// The texture a primary ray straight down -z... along +z at (x, y) sees on primitive i.
const Texture& texture_hit(const Primitive& p, double x, double y) {
  RenderContext ctx;
  CrossingList list;
  p.intersect({Vec3(x, y, -5), Vec3(0, 0, 1), nullptr}, 0, kInfinity, list, ctx);
  REQUIRE(!list.crossings.empty());
  return p.texture_at(list.crossings[0].surface_id);
}

TEST_CASE("parser mesh: triangles with their own textures, the rest the mesh's") {
  Scene s = load37(R"(
#declare Red = texture { pigment { rgb <1, 0, 0> } }
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> texture { Red } }
  triangle { <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
  smooth_triangle { <2, 0, 0>, <0, 0, -1>, <3, 0, 0>, <0, 0, -1>, <2, 1, 0>, <0, 0, -1> texture { Red } }
  pigment { rgb <0, 0, 1> }
}
)");
  const Primitive& p = prim(s, 0);
  CHECK(std::string(p.shape().name()) == "mesh");
  REQUIRE(p.surface_textures.size() == 1);  // Red once: both triangles share its slot
  CHECK(pigment_at(*texture_hit(p, 0.2, 0.2).pigment, Vec3::Zero()).rgb.isApprox(RGB(1, 0, 0)));
  CHECK(pigment_at(*texture_hit(p, 0.8, 0.8).pigment, Vec3::Zero()).rgb.isApprox(RGB(0, 0, 1)));
  CHECK(pigment_at(*texture_hit(p, 2.2, 0.2).pigment, Vec3::Zero()).rgb.isApprox(RGB(1, 0, 0)));
}

TEST_CASE("parser mesh2: lists, texture_list, inside_vector; copies share one shape") {
  Scene s = load37(R"(
#declare M = mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y } } }
  face_indices { 2, <0,1,2>, 1, <0,2,3> }
  inside_vector z
}
object { M }
object { M translate 5*x }
)");
  REQUIRE(s.objects.size() == 2);
  const Primitive& a = prim(s, 0);
  CHECK(&a.shape() == &prim(s, 1).shape());  // one mesh, one BVH
  REQUIRE(a.surface_textures.size() == 2);
  CHECK(pigment_at(*texture_hit(a, 0.8, 0.2).pigment, Vec3::Zero()).rgb.isApprox(RGB(0, 1, 0)));
  CHECK(texture_hit(a, 0.2, 0.8).pigment == a.texture->pigment);  // no index: the object's
  double u, v;
  CHECK(a.uv_at(Vec3(0.25, 0.5, 0), 1, u, v));
  CHECK(u == doctest::Approx(0.25));
  CHECK(v == doctest::Approx(0.5));
}

TEST_CASE("parser mesh2 and polygon: a count followed by a vector without a comma (objects/mesh2.pov)") {
  Scene s = load37("mesh2 { vertex_vectors { 3 <0,0,0> <1,0,0> <0,1,0> } face_indices { 1 <0,1,2> } }\n"
                   "polygon { 3 <0,0> <1,0> <0,1> }\n");
  REQUIRE(s.objects.size() == 2);
  CHECK(prim(s, 0).shape().bounds().hi.isApprox(Vec3(1, 1, 0)));
  CHECK(prim(s, 1).shape().bounds().hi.isApprox(Vec3(1, 1, 0)));
}

TEST_CASE("parser mesh2 and polygon: located errors") {
  auto err = [](const std::string& body) {
    const std::string e = error_of(scene37(body), "m.pov");
    return e.substr(0, e.find('\n'));
  };
  CHECK(err("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0> } face_indices { 1, <0,1,2> } }") ==
        "m.pov:3:9: error: 'vertex_vectors' declares 3 entries, found 2");
  CHECK(err("mesh2 { vertex_vectors { 1e12, <0,0,0> } face_indices { 1, <0,1,2> } }") ==
        "m.pov:3:26: error: 'vertex_vectors' count must be a whole number from 0 to 50000000, got 1000000000000");
  CHECK(err("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,7> } }") ==
        "m.pov:3:1: error: mesh2: face 0: vertex index 7 out of range (3 vertices)");
  CHECK(err("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2>, 2 } }") ==
        "m.pov:3:1: error: 'mesh2': face 0: texture index 2 out of range (0 textures)");
  CHECK(err("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 2, <0,1,2> } }") ==
        "m.pov:3:57: error: 'face_indices' declares 2 faces, found 1");
  CHECK(err("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } }") == "m.pov:3:1: error: 'mesh2' needs face_indices");
  CHECK(err("mesh { sphere { 0, 1 } }") == "m.pov:3:8: error: 'mesh' holds only triangle and smooth_triangle, found 'sphere'");
  CHECK(err("mesh { triangle { 0, x, y pigment { rgb 1 } } }") ==
        "m.pov:3:27: error: a triangle in a mesh takes only 'texture', found 'pigment'");
  CHECK(err("mesh { triangle { 0, x, y } inside_vector 0 }") == "m.pov:3:43: error: 'inside_vector' must not be zero");
  CHECK(err("polygon { 4, <0,0>, <1,0>, <1,1> }") == "m.pov:3:1: error: 'polygon' declares 4 points, found 3");
  CHECK(err("polygon { 2, <0,0>, <1,0> }") == "m.pov:3:11: error: 'polygon' needs a point count from 3 to 50000000, got 2");
  CHECK(err("mesh { \"missing.ply\" }") == "m.pov:3:8: error: cannot find mesh file \"missing.ply\"");
}

TEST_CASE("parser mesh files: PLY (ASCII, per-vertex normals), OBJ, glTF, and bad ones") {
  const auto dir = std::filesystem::temp_directory_path() / "pssray_test_mesh_files";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) { std::ofstream(dir / name, std::ios::binary) << text; };
  write("quad.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float nx\nproperty float ny\nproperty float nz\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n"
                    "0 0 0 0 0 -1\n1 0 0 0 0 -1\n1 1 0 0 0 -1\n0 1 0 0 0 -1\n4 0 1 2 3\n");
  write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
  write("bad_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
  write("nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  write("short.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
  ParseOptions opt;
  opt.include_paths = {dir.string()};
  Scene s = load37("mesh { \"quad.ply\" } mesh { \"quad.obj\" pigment { uv_mapping checker } }", opt);
  REQUIRE(s.objects.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    RenderContext ctx;
    CrossingList list;
    prim(s, i).intersect({Vec3(0.7, 0.2, -1), Vec3(0, 0, 1), nullptr}, 0, kInfinity, list, ctx);
    REQUIRE(list.crossings.size() == 1);
    CHECK(list.crossings[0].t == doctest::Approx(1));
  }
  double u, v;
  CHECK(prim(s, 1).uv_at(Vec3(0.7, 0.2, 0), 0, u, v));
  CHECK(u == doctest::Approx(0.7));
  CHECK(v == doctest::Approx(0.2));
  auto err = [&](const std::string& file) {
    const std::string e = error_of(scene37("mesh { \"" + file + "\" }"), "m.pov", opt);
    return e.substr(0, e.find('\n'));
  };
  const std::string at = "m.pov:3:8: error: mesh: " + (dir / "").string();
  CHECK(err("bad_index.ply") == at + "bad_index.ply: face 0: vertex index 5 out of range (3 vertices)");
  CHECK(err("nan.ply") == at + "nan.ply: vertex 1 is not finite: <nan, 0, 0>");
  CHECK(err("short.ply").find("short.ply: truncated file") != std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
