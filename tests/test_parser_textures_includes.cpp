// What the standard texture includes need of the language: vectors without commas
// (woods.inc), conditional branches this grammar cannot read (textures.inc's
// `#if (version < 3.1) ior 1.5 #end` inside a finish), #declare deprecated (glass_old.inc);
// and the includes that load.
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser includes: vector components without commas, as POV-Ray reads them") {
  CHECK(eval_vec("< -1 0 0 >").isApprox(Vec3(-1, 0, 0)));
  CHECK(eval_vec("<1, 2 3>").isApprox(Vec3(1, 2, 3)));
  CHECK(eval_vec("<1 -2 3, 0>").isApprox(Vec3(-1, 3, 0)));  // 1-2: the minus continues it, as in POV-Ray
  CHECK(eval_vec("<1 (2) A>", "#declare A = 3;").isApprox(Vec3(1, 2, 3)));
}

TEST_CASE("parser includes: a branch not taken may hold what does not parse here") {
  Scene s = load37(R"(
sphere { 0, 1 finish { phong 0.5
#if (version < 3.1)
  ior 1.5
#else
  diffuse 0.3
#end
} }
)");
  CHECK(prim(s, 0).texture->finish.diffuse == 0.3);
  // Taken, the branch reports the error where it is.
  CHECK(error_of(scene37("sphere { 0, 1 finish {\n#if (1)\n  ior 1.5\n#end\n} }\n")).find(
            "scene.pss:5:3: error: 'ior' is not allowed inside 'finish'") == 0);
  // #switch clauses too.
  Scene t = load37("#switch (2)\n#case (1) sphere { 0, 1 frobnicate } #break\n#case (2) sphere { 0, 2 } #break\n#end\n");
  CHECK(t.objects.size() == 1);
}

TEST_CASE("parser includes: #declare deprecated [once] \"note\" Name") {
  Scene s = load37(R"(
#declare deprecated once "use T2" T1 = texture { pigment { rgb <1, 0, 0> } }
#declare deprecated T3 = pigment { rgb <0, 1, 0> }
sphere { 0, 1 texture { T1 } }
sphere { 0, 1 pigment { T3 } }
)");
  CHECK(prim(s, 0).texture->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(prim(s, 1).texture->pigment->color.rgb.isApprox(RGB(0, 1, 0)));
}

TEST_CASE("parser includes: woods.inc, metals.inc and golds.inc load and their textures apply") {
  Scene s = load37(R"(
#include "colors.inc"
#include "metals.inc"
#include "golds.inc"
#include "woods.inc"
sphere { 0, 1 texture { T_Gold_1A } }
sphere { 0, 1 texture { T_Wood1 } }
sphere { 0, 1 texture { T_Chrome_2A } }
)");
  REQUIRE(s.objects.size() == 3);
  CHECK(prim(s, 0).texture->kind == Texture::Kind::Plain);
  // T_Wood1 is a layered texture of a wood colour map and a transparent layer.
  const Texture& wood = *prim(s, 1).texture;
  CHECK(wood.kind == Texture::Kind::Layered);
  REQUIRE(wood.list.size() == 2);
  CHECK(wood.list[0]->pigment->kind == Pigment::Kind::ColorMap);
  CHECK(prim(s, 2).texture->finish.reflection.maxCoeff() > 0);
}
