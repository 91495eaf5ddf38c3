// Pigments, finishes, interiors, textures and their propagation through CSG.
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

namespace {
const Color& solid_color(const Primitive& p) {
  REQUIRE(p.texture);
  REQUIRE(p.texture->pigment);
  return p.texture->pigment->color;
}
}  // namespace

TEST_CASE("parser pigments: colour forms") {
  Scene s = load37(R"(
sphere { 0, 1 }
sphere { 0, 1 pigment { color rgb <1, 0.5, 0> } }
sphere { 0, 1 pigment { rgbf <1, 0.5, 0, 0.6> } }
sphere { 0, 1 pigment { rgbt <1, 0.5, 0, 0.6> } }
sphere { 0, 1 pigment { rgbft <1, 0.5, 0, 0.3, 0.2> } }
sphere { 0, 1 pigment { color red 0.2 green 0.4 blue 0.6 filter 0.1 transmit 0.3 } }
sphere { 0, 1 pigment { rgb 0.5 } }
#declare C = rgb <0, 1, 0>;
sphere { 0, 1 pigment { C filter 0.5 } }
sphere { 0, 1 pigment { color C * 0.5 } }
sphere { 0, 1 pigment { <1, 2, 3> } }
sphere { 0, 1 pigment { color red 1 filter 0.5 green 0.2 } }
sphere { 0, 1 pigment { rgb <0, 0, 1> filter 0.3 transmit 0.2 } }
)");
  CHECK(solid_color(prim(s, 0)) == Color{});  // default pigment: black
  CHECK(solid_color(prim(s, 1)) == Color{RGB(1, 0.5, 0), 0, 0});
  CHECK(solid_color(prim(s, 2)) == Color{RGB(1, 0.5, 0), 0.6, 0});
  CHECK(solid_color(prim(s, 3)) == Color{RGB(1, 0.5, 0), 0, 0.6});
  CHECK(solid_color(prim(s, 4)) == Color{RGB(1, 0.5, 0), 0.3, 0.2});
  CHECK(solid_color(prim(s, 5)) == Color{RGB(0.2, 0.4, 0.6), 0.1, 0.3});
  CHECK(solid_color(prim(s, 6)) == Color{RGB(0.5, 0.5, 0.5), 0, 0});
  CHECK(solid_color(prim(s, 7)) == Color{RGB(0, 1, 0), 0.5, 0});
  CHECK(solid_color(prim(s, 8)) == Color{RGB(0, 0.5, 0), 0, 0});
  CHECK(solid_color(prim(s, 9)) == Color{RGB(1, 2, 3), 0, 0});
  CHECK(solid_color(prim(s, 10)) == Color{RGB(1, 0.2, 0), 0.5, 0});
  CHECK(solid_color(prim(s, 11)) == Color{RGB(0, 0, 1), 0.3, 0.2});
}

TEST_CASE("parser pigments: checker, defaults, pigment entries, transforms") {
  Scene s = load37(R"(
plane { y, 0 pigment { checker } }
plane { y, 0 pigment { checker rgb 1, rgb 0 scale 2 } }
plane { y, 0 pigment { checker pigment { rgb <1, 0, 0> } pigment { checker rgb 1, rgb 0.5 scale 0.5 } } }
)");
  const Pigment& p0 = *prim(s, 0).texture->pigment;
  CHECK(p0.kind == Pigment::Kind::List);
  CHECK(pigment_at(p0, Vec3(0.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 0, 1)));  // even: blue
  CHECK(pigment_at(p0, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 1, 0)));  // odd: green
  const Pigment& p1 = *prim(s, 1).texture->pigment;
  CHECK(pigment_at(p1, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 1, 1)));  // scaled: cell size 2
  CHECK(pigment_at(p1, Vec3(2.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 0, 0)));
  const Pigment& p2 = *prim(s, 2).texture->pigment;
  CHECK(pigment_at(p2, Vec3(0.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 0, 0)));
  CHECK(pigment_at(p2, Vec3(1.25, 0.25, 0.25)).rgb.isApprox(RGB(1, 1, 1)));
  CHECK(pigment_at(p2, Vec3(1.75, 0.25, 0.25)).rgb.isApprox(RGB(0.5, 0.5, 0.5)));
  // A second rgb starts the second entry, commas or not (POV-Ray renders both colours).
  Scene t = load37("plane { y, 0 pigment { checker rgb 1 rgb 0.5 } }");
  const Pigment& p3 = *prim(t, 0).texture->pigment;
  CHECK(pigment_at(p3, Vec3(0.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 1, 1)));
  CHECK(pigment_at(p3, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(0.5, 0.5, 0.5)));
}

TEST_CASE("parser textures: given before a transform they move, after they do not") {
  Scene s = load37(R"(
sphere { 0, 1 pigment { checker } translate <1, 0, 0> }
sphere { 0, 1 translate <1, 0, 0> pigment { checker } }
union { sphere { 0, 1 pigment { checker } } translate <1, 0, 0> }
)");
  const Pigment& moved = *prim(s, 0).texture->pigment;
  CHECK(pigment_at(moved, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 0, 1)));
  const Pigment& fixed = *prim(s, 1).texture->pigment;
  CHECK(pigment_at(fixed, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 1, 0)));
  const Pigment& in_csg = *child_prim(csg(s, 2), 0).texture->pigment;
  CHECK(pigment_at(in_csg, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 0, 1)));
}

TEST_CASE("parser finishes") {
  Scene s = load37(R"(
sphere { 0, 1 }
sphere { 0, 1 finish { ambient 0.2 diffuse 0.5 brilliance 2 phong 0.5 phong_size 60
                       specular 0.3 roughness 0.01 reflection 0.4 metallic emission 0.1 } }
sphere { 0, 1 finish { ambient rgb <0.1, 0.2, 0.3> reflection rgb <0.1, 0.2, 0.3> metallic 0.5 } }
sphere { 0, 1 finish { reflection { 0.25 } } }
sphere { 0, 1 finish { reflection { rgb <0.5, 0.6, 0.7> } emission rgb <1, 0, 0> } }
#declare F = finish { phong 1 }
sphere { 0, 1 finish { F diffuse 0.9 } }
)");
  const Finish& d = prim(s, 0).texture->finish;
  CHECK((d.ambient == RGB::Constant(0.1)).all());
  CHECK(d.diffuse == 0.6);
  CHECK(d.phong_size == 40);
  CHECK(d.roughness == 0.05);
  const Finish& f = prim(s, 1).texture->finish;
  CHECK((f.ambient == RGB::Constant(0.2)).all());
  CHECK(f.diffuse == 0.5);
  CHECK(f.brilliance == 2);
  CHECK(f.phong == 0.5);
  CHECK(f.phong_size == 60);
  CHECK(f.specular == 0.3);
  CHECK(f.roughness == 0.01);
  CHECK((f.reflection == RGB::Constant(0.4)).all());
  CHECK(f.metallic == 1);
  CHECK((f.emission == RGB::Constant(0.1)).all());
  const Finish& g = prim(s, 2).texture->finish;
  CHECK((g.ambient == RGB(0.1, 0.2, 0.3)).all());
  CHECK((g.reflection == RGB(0.1, 0.2, 0.3)).all());
  CHECK(g.metallic == 0.5);
  CHECK((prim(s, 3).texture->finish.reflection == RGB::Constant(0.25)).all());
  CHECK((prim(s, 4).texture->finish.reflection == RGB(0.5, 0.6, 0.7)).all());
  CHECK((prim(s, 4).texture->finish.emission == RGB(1, 0, 0)).all());
  CHECK(prim(s, 5).texture->finish.phong == 1);
  CHECK(prim(s, 5).texture->finish.diffuse == 0.9);
}

TEST_CASE("parser textures: texture blocks and declared textures, pigments, interiors") {
  Scene s = load37(R"(
#declare T = texture { pigment { rgb <1, 0, 0> } finish { phong 0.7 } }
#declare P = pigment { rgb <0, 0, 1> }
#declare I = interior { ior 1.5 }
sphere { 0, 1 texture { T } }
sphere { 0, 1 texture { T pigment { P } } }
sphere { 0, 1 texture { pigment { P } } interior { I } }
sphere { 0, 1 pigment { P } pigment { scale 2 } finish { phong 0.2 } }
sphere { 0, 1 interior { ior 1.33 } }
)");
  CHECK(solid_color(prim(s, 0)).rgb.isApprox(RGB(1, 0, 0)));
  CHECK(prim(s, 0).texture->finish.phong == 0.7);
  CHECK(solid_color(prim(s, 1)).rgb.isApprox(RGB(0, 0, 1)));
  CHECK(prim(s, 1).texture->finish.phong == 0.7);
  REQUIRE(prim(s, 2).interior);
  CHECK(prim(s, 2).interior->ior == 1.5);
  CHECK(solid_color(prim(s, 3)).rgb.isApprox(RGB(0, 0, 1)));
  CHECK(prim(s, 3).texture->finish.phong == 0.2);
  CHECK(prim(s, 4).interior->ior == 1.33);
  CHECK(!prim(s, 0).interior);
}

TEST_CASE("parser textures: CSG textures reach only children without their own") {
  Scene s = load37(R"(
union {
  sphere { 0, 1 }
  sphere { x, 1 pigment { rgb <0, 1, 0> } }
  union { sphere { y, 1 } }
  pigment { rgb <1, 0, 0> }
  finish { phong 0.9 }
  interior { ior 1.2 }
}
difference { box { -1, 1 pigment { rgb 1 } } sphere { 0, 1.2 } finish { specular 0.5 } }
)");
  const CsgNode& u = csg(s, 0);
  CHECK(solid_color(child_prim(u, 0)).rgb.isApprox(RGB(1, 0, 0)));
  CHECK(child_prim(u, 0).texture->finish.phong == 0.9);
  // A child with only a pigment has a texture: the CSG finish does not reach it.
  CHECK(solid_color(child_prim(u, 1)).rgb.isApprox(RGB(0, 1, 0)));
  CHECK(child_prim(u, 1).texture->finish.phong == 0);
  auto* nested = dynamic_cast<CsgNode*>(u.children()[2].get());
  REQUIRE(nested);
  CHECK(solid_color(child_prim(*nested, 0)).rgb.isApprox(RGB(1, 0, 0)));
  CHECK(child_prim(u, 1).interior->ior == 1.2);
  const CsgNode& d = csg(s, 1);
  CHECK(child_prim(d, 0).texture->finish.specular == 0);
  CHECK(child_prim(d, 1).texture->finish.specular == 0.5);
  CHECK(solid_color(child_prim(d, 1)).rgb.isApprox(RGB(0, 0, 0)));
}
