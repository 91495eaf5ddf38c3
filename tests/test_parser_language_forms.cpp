// Forms of the scene language POV-Ray reads because it runs directives and macros on its tokens,
// and old forms it still takes: an #if as a shape's argument, a macro argument that ends where
// an object ends, uv_mapping as an object modifier, tiles { }. Each measured on POV-Ray 3.7.
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("forms: a conditional directive as a shape's argument") {
  // isosurface { #if (frame_number = 0) function { A } #end #if ... #end } (crackle_form.pov)
  Scene s = load37(R"(
#declare Big = 1;
sphere { #if (Big) <1, 2, 3> #else <0, 0, 0> #end, 2 }
sphere { #if (0) <9, 9, 9> #end #if (1) <0, 4, 0> #end 1 }
isosurface { #if (0) function { x } #end #if (1) function { x * x + y * y + z * z - 1 } #end
  #if (1) max_gradient 3 #end contained_by { box { -2, 2 } } }
)");
  REQUIRE(s.objects.size() == 3);
  auto center = [&](size_t i) { return Vec3(0.5 * (s.objects[i]->bounds().lo + s.objects[i]->bounds().hi)); };
  CHECK(center(0).isApprox(Vec3(1, 2, 3)));
  CHECK((s.objects[0]->bounds().hi - s.objects[0]->bounds().lo).isApprox(Vec3(4, 4, 4)));
  CHECK(center(1).isApprox(Vec3(0, 4, 0)));
  CHECK(error_line37("sphere { #if (0) <1, 2, 3> #end, 2 }") ==
        "scene.pss:3:10: error: argument 1 of 'sphere' gets no value from its directive");
}

TEST_CASE("forms: a macro argument ends where an object ends, comma or not") {
  // Align_Object(Center_Object(Text, x) -y, <0, 0, 0>) (incdemo/shapes.pov): three arguments.
  const std::string macros = R"(
#macro Ball() sphere { 0, 1 } #end
#macro Three() 3 #end
#macro Take(O, A, P) #declare Got = A; #end
#macro Two(A, B) #declare Got = A; #end
)";
  CHECK(eval_vec("Got", macros + "Take(Ball() -y, <0, 0, 0>)").isApprox(Vec3(0, -1, 0)));
  CHECK(eval_vec("Got", macros + "Take(Ball() + 2 * x, 0)").isApprox(Vec3(2, 0, 0)));
  CHECK(eval_num("Got", macros + "Two(Three() - 1, 5)") == 2);  // a number: still a difference
  CHECK(error_line37(macros + "Take(Three() - 1, 5)") ==
        "scene.pss:8:1: error: macro 'Take' takes 3 arguments, found 2");
  CHECK(error_line37(macros + "Take(1, 2)") == "scene.pss:8:1: error: macro 'Take' takes 3 arguments, found 2");
}

TEST_CASE("forms: uv_mapping as an object modifier maps the next texture, pigment or normal") {
  Scene s = load37(R"(
sphere { 0, 1 uv_mapping pigment { checker rgb 1 rgb 0 } }
sphere { 0, 1 uv_mapping texture { pigment { checker rgb 1 rgb 0 } } }
sphere { 0, 1 uv_mapping normal { bumps 0.5 } }
sphere { 0, 1 pigment { checker rgb 1 rgb 0 } uv_mapping finish { phong 1 } normal { bumps 0.5 } }
)");
  REQUIRE(s.objects.size() == 4);
  CHECK(pigment_of(s, 0).pattern.modifiers().uv_mapping);
  CHECK(pigment_of(s, 1).pattern.modifiers().uv_mapping);
  CHECK(prim(s, 2).texture->normal->pattern.modifiers().uv_mapping);
  CHECK_FALSE(pigment_of(s, 3).pattern.modifiers().uv_mapping);  // a finish between: still the next
  CHECK(prim(s, 3).texture->normal->pattern.modifiers().uv_mapping);
  CHECK(error_line37("sphere { 0, 1 pigment { rgb 1 } uv_mapping }") ==
        "scene.pss:3:33: error: 'uv_mapping' must be followed by a texture, pigment or normal");
}

TEST_CASE("forms: tiles { A tile2 B } is checker B, A") {
  Scene s = load37(R"(
plane { y, 0 texture { tiles { texture { pigment { rgb <1, 0, 0> } } tile2
                                texture { pigment { rgb <0, 0, 1> } } texture { finish { phong 1 } } } scale 2 } }
)");
  const Texture& t = *prim(s, 0).texture;
  REQUIRE(t.kind == Texture::Kind::List);
  REQUIRE(t.list.size() == 2);
  CHECK(t.list[0]->kind == Texture::Kind::Layered);  // the textures after tile2, layered
  CHECK(t.list[1]->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  ThreadContext ctx;
  PatternPoint at;
  at.p = Vec3(0.5, 0, 0.5);  // checker cell 0 at scale 2: the first entry
  CHECK(t.pattern.value(at, ctx) == 0);
  at.p = Vec3(2.5, 0, 0.5);
  CHECK(t.pattern.value(at, ctx) == 1);
  CHECK(error_line37("plane { y, 0 texture { tiles { texture { pigment { rgb 1 } } } } }") ==
        "scene.pss:3:24: error: 'tiles' needs a texture, 'tile2' and another texture");
  CHECK(error_line37("plane { y, 0 texture { tiles { pigment { rgb 1 } } } }") ==
        "scene.pss:3:32: error: 'pigment' is not allowed inside 'tiles'");
}
