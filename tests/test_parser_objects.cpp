// Primitives, transforms, CSG structure, object { Name }.
#include <string>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser objects: every primitive keyword, commas optional") {
  Scene s = load37(R"(
sphere { <0, 0, 0> 1 }
box { <-1, -1, -1>, 1 }
plane { y, -1 }
cylinder { <0, 0, 0>, <0, 1, 0>, 0.5 open }
cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 }
torus { 2, 0.5 }
disc { <0, 0, 0>, y, 2 }
disc { <0, 0, 0>, y, 2, 1 }
)");
  REQUIRE(s.objects.size() == 8);
  const char* names[] = {"sphere", "box", "plane", "cylinder", "cone", "torus", "disc", "disc"};
  for (size_t i = 0; i < 8; ++i) CHECK(std::string(prim(s, i).shape().name()) == names[i]);
  // The sphere at the origin with radius 1: inside at 0.9, not at 1.1.
  CHECK(prim(s, 0).inside(Vec3(0.9, 0, 0)));
  CHECK(!prim(s, 0).inside(Vec3(1.1, 0, 0)));
  // box { <-1,-1,-1>, 1 }: the float is promoted to <1,1,1>
  CHECK(prim(s, 1).inside(Vec3(0.99, 0.99, 0.99)));
  // plane { y, -1 }: inside below y = -1
  CHECK(prim(s, 2).inside(Vec3(0, -2, 0)));
  CHECK(!prim(s, 2).inside(Vec3(0, 0, 0)));
  // disc with a hole of radius 1 (4th positional)
  CHECK(prim(s, 6).bounds().hi.x() == doctest::Approx(2));
}

TEST_CASE("parser objects: transforms compose in the order written") {
  Scene s = load37(R"(
sphere { 0, 1 scale 2 translate <1, 0, 0> }
sphere { 0, 1 translate <1, 0, 0> scale 2 }
sphere { 0, 1 rotate <0, 0, 90> }
sphere { 0, 1 rotate <90, 90, 0> }
sphere { 0, 1 matrix <1, 0, 0,  0, 1, 0,  0, 0, 1,  4, 5, 6> }
sphere { 0, 1 scale <1, 2, 3> }
)");
  CHECK(prim(s, 0).transform().point(Vec3(1, 0, 0)).isApprox(Vec3(3, 0, 0)));
  CHECK(prim(s, 1).transform().point(Vec3(1, 0, 0)).isApprox(Vec3(4, 0, 0)));
  // POV-Ray rotate about z by 90: x -> y (left-handed)
  CHECK(prim(s, 2).transform().point(Vec3(1, 0, 0)).isApprox(Vec3(0, 1, 0)));
  // rotate <90, 90, 0>: about x first, (1, 2, 3) -> (1, -3, 2), then about y, -> (2, -3, -1).
  CHECK(prim(s, 3).transform().point(Vec3(1, 2, 3)).isApprox(Vec3(2, -3, -1)));
  CHECK(prim(s, 4).transform().point(Vec3(1, 1, 1)).isApprox(Vec3(5, 6, 7)));
  CHECK(prim(s, 5).transform().point(Vec3(1, 1, 1)).isApprox(Vec3(1, 2, 3)));
}

TEST_CASE("parser objects: CSG structure and transforms pushed to the primitives") {
  Scene s = load37(R"(
union { sphere { 0, 1 } box { 0, 1 translate x } translate <0, 5, 0> }
merge { sphere { 0, 1 } sphere { x, 1 } }
intersection { sphere { 0, 1 } sphere { x, 1 } }
difference { box { -1, 1 } sphere { 0, 1.2 } }
union { union { sphere { 0, 1 scale 2 } translate x } rotate <0, 0, 90> }
)");
  REQUIRE(s.objects.size() == 5);
  CHECK(csg(s, 0).op() == CsgOp::Union);
  CHECK(csg(s, 1).op() == CsgOp::Merge);
  CHECK(csg(s, 2).op() == CsgOp::Intersection);
  CHECK(csg(s, 3).op() == CsgOp::Intersection);  // difference = intersection with inverted rest
  CHECK(!child_prim(csg(s, 3), 0).inverted());
  CHECK(child_prim(csg(s, 3), 1).inverted());
  CHECK(child_prim(csg(s, 0), 0).transform().point(Vec3::Zero()).isApprox(Vec3(0, 5, 0)));
  CHECK(child_prim(csg(s, 0), 1).transform().point(Vec3::Zero()).isApprox(Vec3(1, 5, 0)));
  auto* inner = dynamic_cast<CsgNode*>(csg(s, 4).children()[0].get());
  REQUIRE(inner);
  // scale 2, translate x, rotate z 90: (1,0,0) -> (2,0,0) -> (3,0,0) -> (0,3,0)
  CHECK(child_prim(*inner, 0).transform().point(Vec3(1, 0, 0)).isApprox(Vec3(0, 3, 0)));
}

TEST_CASE("parser objects: inverse, no_shadow, hollow") {
  Scene s = load37(R"(
sphere { 0, 1 inverse }
sphere { 0, 1 no_shadow hollow }
union { sphere { 0, 1 } sphere { x, 1 } no_shadow }
sphere { 0, 1 hollow off }
)");
  CHECK(prim(s, 0).inverted());
  CHECK(prim(s, 0).inside(Vec3(2, 0, 0)));
  CHECK(prim(s, 1).no_shadow);
  CHECK(prim(s, 1).hollow);
  CHECK(child_prim(csg(s, 2), 1).no_shadow);
  CHECK(!prim(s, 3).hollow);
}

TEST_CASE("parser objects: declared objects are copied by object { }") {
  Scene s = load37(R"(
#declare Ball = sphere { 0, 1 translate x }
#declare Pair = union { object { Ball } object { Ball translate y } }
object { Ball }
object { Ball translate z pigment { rgb 1 } }
object { Pair scale 2 }
object { sphere { 0, 2 } translate 3*y }
)");
  REQUIRE(s.objects.size() == 4);
  CHECK(prim(s, 0).transform().point(Vec3::Zero()).isApprox(Vec3(1, 0, 0)));
  CHECK(prim(s, 1).transform().point(Vec3::Zero()).isApprox(Vec3(1, 0, 1)));
  CHECK(child_prim(csg(s, 2), 1).transform().point(Vec3::Zero()).isApprox(Vec3(2, 2, 0)));
  CHECK(prim(s, 3).transform().point(Vec3::Zero()).isApprox(Vec3(0, 3, 0)));
  // The first copy kept the default (black) texture; the declaration was not changed.
  CHECK((prim(s, 0).texture->pigment->color.rgb == RGB::Zero()).all());
}

TEST_CASE("parser objects: lights inside CSG move with it") {
  Scene s = load37("union { sphere { 0, 1 } light_source { <0, 2, 0>, rgb 1 } translate x }");
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].position.isApprox(Vec3(1, 2, 0)));
  REQUIRE(s.objects.size() == 1);
  CHECK(csg(s, 0).children().size() == 1);
}

TEST_CASE("parser objects: cubic, quartic and poly take a coefficient vector of their order") {
  Scene s = load37(R"(
#declare C = <1, 0, 0, 0, 1, 0, 0, 1, 0, -1>;
poly { 2, C }
cubic { <1,0,0,0, 0,0,0,0,0,0, 1,0,0,0,0,0, 1,0,0,-1> sturm }
quartic { <1,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 1,0,0,0,0,0,0,0,0,0, 1,0,0,0,-1> }
object { poly { 2, C } sturm }  // sturm is taken on any object, as POV-Ray takes it
)");
  REQUIRE(s.objects.size() == 4);
  CHECK(prim(s, 0).inside(Vec3(0.5, 0.5, 0.5)));
  CHECK_FALSE(prim(s, 0).inside(Vec3(0.6, 0.6, 0.6)));
  CHECK(prim(s, 1).inside(Vec3(0.6, 0.6, 0.6)));   // x^3 + y^3 + z^3 < 1
  CHECK_FALSE(prim(s, 1).inside(Vec3(0.7, 0.7, 0.7)));
  CHECK_FALSE(prim(s, 2).inside(Vec3(0.9, 0.9, 0)));  // x^4 + y^4 + z^4 > 1
  auto first_line = [](const std::string& e) { return e.substr(0, e.find('\n')); };
  CHECK(first_line(error_of(scene37("quartic { <1, 2, 3> }"))) ==
        "scene.pss:3:1: error: quartic: order 4 needs 35 coefficients, got 3");
  CHECK(first_line(error_of(scene37("poly { 40, <1, 2, 3> }"))) ==
        "scene.pss:3:1: error: poly: order must be a whole number from 2 to 35, got 40");
  CHECK(first_line(error_of(scene37("cubic { 1 }"))) ==
        "scene.pss:3:9: error: expected a coefficient vector <A1, A2, ...>, found a float");
}

TEST_CASE("parser objects: clipped_by and bounded_by") {
  // Transforms before clipped_by move only the object; those after move both.
  Scene s = load37(R"(
sphere { 0, 1 translate <5, 0, 0> clipped_by { plane { y, 0 } } translate <0, 10, 0> }
union { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -1, <2, 0.5, 1> } } clipped_by { bounded_by } }
)");
  REQUIRE(s.objects.size() == 2);
  CHECK(s.objects[0]->inside(Vec3(5, 9.5, 0)));
  CHECK_FALSE(s.objects[0]->inside(Vec3(5, 10.5, 0)));
  CHECK(s.objects[1]->inside(Vec3(0.5, 0.2, 0)));
  CHECK_FALSE(s.objects[1]->inside(Vec3(0.5, 0.7, 0)));  // clipped by the bound
  auto first_line = [](const std::string& e) { return e.substr(0, e.find('\n')); };
  CHECK(first_line(error_of(scene37("sphere { 0, 1 clipped_by { light_source { 0, 1 } } }"))) ==
        "scene.pss:3:28: error: 'clipped_by' holds objects, found 'light_source'");
  CHECK(first_line(error_of(scene37("sphere { 0, 1 clipped_by { } }"))) ==
        "scene.pss:3:15: error: 'clipped_by' needs at least one object");
  Scene w = load37("sphere { 0, 1 bounded_by { box { -1, 1 } } }");
  REQUIRE(w.warnings.size() == 1);
  CHECK(w.warnings[0].find("t.pss:3:15: warning: unnecessary bounding object removed (as POV-Ray does for a sphere)") == 0);
}
