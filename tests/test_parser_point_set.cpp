// point_set { "file" keywords }: path resolution and keyword plumbing through the registry.
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser point_set: file relative to the scene, then the +L folders") {
  const std::string scene = source_path("tests/data/parser/ps.pss");
  Scene s = load_scene_string(scene37("point_set { \"../pointcloud/sphere_ascii.ply\" feature_size 0.6 "
                                      "sphere_radius 0.8 precision 1e-5 normals file projection apss "
                                      "translate <0, 1, 0> pigment { rgb 1 } }\n"),
                              scene);
  REQUIRE(s.objects.size() == 1);
  CHECK(std::string(prim(s).shape().name()).find("point") != std::string::npos);
  CHECK(prim(s).transform().point(Vec3::Zero()).isApprox(Vec3(0, 1, 0)));
  ParseOptions opt;
  opt.include_paths.push_back(source_path("tests/data/pointcloud"));
  Scene t = load_scene_string(scene37("point_set { \"sphere_ascii.ply\" }\n"), scene, opt);
  CHECK(t.objects.size() == 1);
}

TEST_CASE("parser point_set: errors name the object's location") {
  const std::string scene = source_path("tests/data/parser/ps.pss");
  const std::string e = error_of(scene37("point_set { \"missing.ply\" }\n"), scene);
  CHECK(e.rfind(scene + ":3:13: error: point_set: cannot find file \"missing.ply\"", 0) == 0);  // at the string
  const std::string f =
      error_of(scene37("point_set { \"../pointcloud/sphere_ascii.ply\" projection foo }\n"), scene);
  CHECK(f.rfind(scene + ":3:1: error: point_set: projection must be mls or apss, got foo", 0) == 0);
}
