#include <doctest/doctest.h>

#include "core/shapes/shapes.h"
#include "parser/load_scene.h"

using namespace pss;

TEST_CASE("parser: a sphere, a camera, a light") {
  Scene s = load_scene_string(R"(
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <10, 10, -10>, color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
)", "t.pss");
  REQUIRE(s.objects.size() == 1);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].position.isApprox(Vec3(10, 10, -10)));
  CHECK(s.camera.location.isApprox(Vec3(0, 0, -5)));
  CHECK(s.warnings.empty());
}

TEST_CASE("parser: colors.inc from the POV-Ray include folder, searched by default") {
  Scene s = load_scene_string(R"(#version 3.7;
#include "colors.inc"
sphere { 0, 1 pigment { color Gray50 } }
sphere { 0, 1 pigment { NeonPink } }
)", "t.pss");
  REQUIRE(s.objects.size() == 2);
  CHECK(s.warnings.size() == 1);  // assumed_gamma missing; colors.inc itself is clean
}
