// Camera, lights, background, global settings and the #version rules.
#include <cmath>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser camera: defaults") {
  Scene s = load37("");
  CHECK(s.camera.type == Camera::Type::Perspective);
  CHECK(s.camera.location.isApprox(Vec3::Zero()));
  CHECK(s.camera.direction.isApprox(Vec3(0, 0, 1)));
  CHECK(s.camera.right.isApprox(Vec3(1.33, 0, 0)));
  CHECK(s.camera.up.isApprox(Vec3(0, 1, 0)));
}

TEST_CASE("parser camera: look_at keeps lengths, order is fixed") {
  Scene s = load37("camera { look_at <0, 0, 0> location <0, 5, -5> }");
  const double a = std::sqrt(0.5);
  CHECK(s.camera.location.isApprox(Vec3(0, 5, -5)));
  CHECK(s.camera.direction.isApprox(Vec3(0, -a, a)));
  CHECK(s.camera.right.isApprox(Vec3(1.33, 0, 0)));
  CHECK(s.camera.up.isApprox(Vec3(0, a, a)));
}

TEST_CASE("parser camera: angle sets the direction length from right") {
  Scene s = load37("camera { location <0, 0, -5> look_at 0 angle 90 }");
  CHECK(s.camera.direction.norm() == doctest::Approx(0.665));
  CHECK(s.camera.right.norm() == doctest::Approx(1.33));
  // angle is applied after right whatever the order written
  Scene t = load37("camera { angle 90 right 2*x }");
  CHECK(t.camera.direction.isApprox(Vec3(0, 0, 1)));
}

TEST_CASE("parser camera: right-handed right keeps its sign through look_at") {
  Scene s = load37("camera { right -1.33*x location <0, 0, -5> look_at <1, 0, 0> }");
  CHECK(s.camera.right.dot(s.camera.up.cross(s.camera.direction)) < 0);
  CHECK(s.camera.right.norm() == doctest::Approx(1.33));
}

TEST_CASE("parser camera: sky and transforms") {
  Scene s = load37("camera { location <0, 0, -5> sky <1, 0, 0> look_at 0 }");
  CHECK(s.camera.up.isApprox(Vec3(1, 0, 0)));
  CHECK(s.camera.right.isApprox(Vec3(0, -1.33, 0)));
  Scene t = load37("camera { location <0, 0, -5> look_at 0 translate <1, 2, 3> rotate <0, 90, 0> }");
  // translate then rotate about y by 90: (1, 2, -2) -> (-2, 2, -1)
  CHECK(t.camera.location.isApprox(Vec3(-2, 2, -1)));
  // The direction (0, 0, 1) turns with it: POV-Ray's rotate y 90 takes +z to +x.
  CHECK(t.camera.direction.isApprox(Vec3(1, 0, 0)));
}

TEST_CASE("parser camera: orthographic view matches the look_at plane") {
  Scene s = load37("camera { orthographic location <0, 0, -10> look_at 0 }");
  CHECK(s.camera.type == Camera::Type::Orthographic);
  CHECK(s.camera.right.isApprox(Vec3(13.3, 0, 0)));
  CHECK(s.camera.up.isApprox(Vec3(0, 10, 0)));
  Scene t = load37("camera { orthographic location <0, 0, -10> look_at 0 right 4*x up 3*y }");
  CHECK(t.camera.right.isApprox(Vec3(4, 0, 0)));
  CHECK(t.camera.up.isApprox(Vec3(0, 3, 0)));
}

TEST_CASE("parser lights") {
  Scene s = load37(R"(
light_source { <1, 2, 3>, color rgb <0.5, 0.25, 2> }
light_source { <0, 10, 0> rgb 1 fade_distance 2 fade_power 2 shadowless }
light_source { <0, 0, 0> color red 1 green 0.5 translate <1, 0, 0> }
light_source { <0, 5, 0>, 1 area_light <2, 0, 0>, <0, 0, 2>, 3, 4 adaptive 1 circular orient }
light_source { <0, 5, 0>, rgb 1 area_light x, z, 2, 2 jitter }
)");
  REQUIRE(s.lights.size() == 5);
  CHECK(s.lights[0].position.isApprox(Vec3(1, 2, 3)));
  CHECK((s.lights[0].color == RGB(0.5, 0.25, 2)).all());
  CHECK(s.lights[1].fade_distance == 2);
  CHECK(s.lights[1].fade_power == 2);
  CHECK(s.lights[1].shadowless);
  CHECK(!s.lights[0].shadowless);
  CHECK(s.lights[2].position.isApprox(Vec3(1, 0, 0)));
  CHECK((s.lights[2].color == RGB(1, 0.5, 0)).all());
  CHECK(s.lights[3].is_area());
  CHECK(s.lights[3].size1 == 3);
  CHECK(s.lights[3].size2 == 4);
  CHECK(s.lights[3].axis1.isApprox(Vec3(2, 0, 0)));
  CHECK(s.lights[3].axis2.isApprox(Vec3(0, 0, 2)));
  CHECK(s.lights[3].adaptive == 1);
  CHECK(s.lights[3].circular);
  CHECK(s.lights[3].orient);
  CHECK(s.lights[4].adaptive == Light::kFullGrid);  // no adaptive: every sample
  CHECK(!s.lights[4].circular);
  CHECK(s.lights[4].jitter);
  CHECK(!s.lights[3].jitter);
  CHECK(s.warnings.empty());
  Scene neg = load37("light_source { 0, rgb 1 area_light x, z, 3, 3 adaptive -2 }");
  CHECK(neg.lights[0].adaptive == 0);
  REQUIRE(neg.warnings.size() == 1);
  CHECK(neg.warnings[0].find("warning: adaptive below 0 is taken as 0") != std::string::npos);
  Scene ori = load37("light_source { 0, rgb 1 area_light x, 2*z, 3, 3 orient }");
  CHECK(ori.lights[0].circular);  // POV-Ray's correction
  REQUIRE(ori.warnings.size() == 2);
  CHECK(ori.warnings[0].find("warning: orient needs a circular area light: this one is made circular") !=
        std::string::npos);
  CHECK(ori.warnings[1].find("warning: orient needs area light axes of equal length: only the first axis's "
                             "length is used") != std::string::npos);
}

TEST_CASE("area light axes: circular rings onto the circle, orient faces the lit point") {
  Light l;
  l.position = Vec3(0, 4, 0);
  l.axis1 = Vec3(2, 0, 0);
  l.axis2 = Vec3(0, 0, 2);
  l.size1 = l.size2 = 5;
  const Light::AreaAxes flat = l.area_axes(Vec3(3, 0, 1));
  CHECK(l.grid_point(4, 4, flat).isApprox(Vec3(1, 4, 1)));  // square grid: the corner
  l.circular = true;
  const double h = std::sqrt(0.5);
  CHECK(l.grid_point(4, 4, flat).isApprox(Vec3(h, 4, h)));         // onto the circle at 45 degrees
  CHECK(l.grid_point(4, 2, flat).isApprox(Vec3(1, 4, 0)));         // an edge's middle stays
  CHECK(l.grid_point(3, 3, flat).isApprox(Vec3(0.5 * h, 4, 0.5 * h)));  // the inner ring
  CHECK(l.grid_point(2, 4, flat).isApprox(Vec3(0, 4, 1)));
  CHECK(l.grid_point(3, 4, flat).isApprox(Vec3(1 / std::sqrt(5.0), 4, 2 / std::sqrt(5.0))));  // along its ray
  // jitter: half a step (0.25 of the 0.5 spacing) out from the corner, before circular.
  CHECK(l.grid_point(4, 4, flat, 0.5, 0.5).isApprox(Vec3(1.25 * h, 4, 1.25 * h)));
  const double ring = 0.125 / std::hypot(0.125, 0.0625);  // the square ring at 0.125 onto the circle
  CHECK(l.grid_point(2, 2, flat, -0.5, 0.25).isApprox(Vec3(-0.25 * ring, 4, 0.125 * ring)));
  // Its offsets: in [-0.5, 0.5), even over many points (mean and variance of a uniform),
  // the same for the same point and light, others for another sample, axis, point or light.
  double sum = 0, sum_sq = 0, lowest = 1, highest = -1;
  for (int i = 0; i < 4000; ++i) {
    const double j = l.sample_jitter(Light::jitter_seed(Vec3(0.001 * i, 0, 1), 0), i % 5, 2, i % 2);
    sum += j, sum_sq += j * j, lowest = std::min(lowest, j), highest = std::max(highest, j);
  }
  CHECK(lowest >= -0.5);
  CHECK(highest < 0.5);
  CHECK(std::abs(sum / 4000) < 0.015);
  CHECK(std::abs(sum_sq / 4000 - 1.0 / 12) < 0.006);
  const uint64_t seed = Light::jitter_seed(Vec3(1, 2, 3), 1);
  CHECK(seed == Light::jitter_seed(Vec3(1, 2, 3), 1));
  CHECK(seed != Light::jitter_seed(Vec3(1, 2, 3), 2));
  CHECK(seed != Light::jitter_seed(Vec3(1, 2, 3.000001), 1));
  CHECK(l.sample_jitter(seed, 1, 2, 0) != l.sample_jitter(seed, 1, 2, 1));
  CHECK(l.sample_jitter(seed, 1, 2, 0) != l.sample_jitter(seed, 2, 1, 0));
  l.orient = true;
  const Vec3 lit(-4, 0, 0);  // down and to the side: the light tilts to face it
  const Light::AreaAxes turned = l.area_axes(lit);
  const Vec3 n = (l.position - lit).normalized();
  CHECK(std::abs(turned.axis1.dot(n)) < 1e-12);
  CHECK(std::abs(turned.axis2.dot(n)) < 1e-12);
  CHECK(turned.axis2.isApprox(Vec3(0, 0, 2)));  // z is square to n here, so axis2 keeps it
  CHECK(turned.axis1.norm() == doctest::Approx(2));
  l.axis2 = Vec3(0, 0, 5);  // unequal axes: both take axis1's length
  CHECK(l.area_axes(lit).axis2.isApprox(Vec3(0, 0, 2)));
}

TEST_CASE("parser background and global_settings") {
  Scene s = load_scene_string(R"(#version 3.7;
background { color rgb <0.1, 0.2, 0.3> }
global_settings { max_trace_level 10 adc_bailout 0.01 assumed_gamma 2.2 ambient_light rgb <0.5, 0.5, 1> }
)", "g.pss");
  CHECK((s.background.rgb == RGB(0.1, 0.2, 0.3)).all());
  CHECK(s.globals.max_trace_level == 10);
  CHECK(s.globals.adc_bailout == 0.01);
  CHECK(s.globals.assumed_gamma == 2.2);
  CHECK((s.globals.ambient_light == RGB(0.5, 0.5, 1)).all());
  CHECK(!s.globals.legacy_gamma);
  CHECK(s.globals.language_version == doctest::Approx(3.7));
  CHECK(s.warnings.empty());
}

TEST_CASE("parser #version: missing means legacy 3.62 with gamma off") {
  Scene s = load_scene_string("sphere { 0, 1 }\n", "old.pov");
  CHECK(s.globals.legacy_gamma);
  CHECK(s.globals.language_version == doctest::Approx(3.62));
  REQUIRE(s.warnings.size() == 2);
  CHECK(s.warnings[0] ==
        "old.pov:1:1: warning: assumed_gamma not specified, so gamma correction is turned off for "
        "compatibility with this pre POV-Ray 3.7 scene");
  CHECK(s.warnings[1] ==
        "old.pov:1:1: warning: this scene did not contain a #version directive; language version "
        "3.62 (legacy) semantics apply (put '#version 3.7;' first)");
}

TEST_CASE("parser #version 3.7 without assumed_gamma behaves like assumed_gamma 1") {
  Scene s = load_scene_string("#version 3.7;\nsphere { 0, 1 }\n", "new.pss");
  CHECK(!s.globals.legacy_gamma);
  CHECK(s.globals.assumed_gamma == 1.0);
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0] ==
        "new.pss:1:1: warning: assumed_gamma not specified in this POV-Ray 3.7 or later scene; "
        "assuming 'assumed_gamma 1.0' (say so in global_settings)");
}

TEST_CASE("parser #version 3.6 is legacy; a late #version warns") {
  Scene s = load_scene_string("#version 3.6;\n", "a.pss");
  CHECK(s.globals.legacy_gamma);
  CHECK(s.globals.language_version == doctest::Approx(3.6));
  Scene t = load_scene_string("#declare A = 1;\n#version 3.7;\nglobal_settings { assumed_gamma 1 }\n", "b.pss");
  REQUIRE(t.warnings.size() == 1);
  CHECK(t.warnings[0].rfind("b.pss:2:1: warning: this scene had other declarations before the first #version", 0) == 0);
}
