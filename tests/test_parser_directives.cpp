// #declare/#local, #if/#elseif/#else, #ifdef, #while, #for, #include, directives in bodies.
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser directives: #declare values of every kind") {
  Scene s = load37(R"(
#declare N = 2;
#declare V = <1, 2, 3>;
#declare C = color rgb <1, 0, 0>;
#declare S = "text";
#declare O = sphere { 0, 1 }
#declare T = texture { pigment { C } }
#declare P = pigment { checker }
#declare F = finish { phong N / 4 }
#declare I = interior { ior 1.5 }
object { O texture { T } translate V * N }
object { O pigment { P } finish { F } interior { I } }
#if (strlen(S) = 4) sphere { 0, 1 } #end
)");
  REQUIRE(s.objects.size() == 3);
  CHECK(prim(s, 0).transform().point(Vec3::Zero()).isApprox(Vec3(2, 4, 6)));
  CHECK(prim(s, 0).texture->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(prim(s, 1).texture->pigment->kind == Pigment::Kind::List);
  CHECK(prim(s, 1).texture->finish.phong == 0.5);
  CHECK(prim(s, 1).interior->ior == 1.5);
}

TEST_CASE("parser directives: #if, #elseif, #else, #ifdef, #ifndef") {
  auto pick = [](const std::string& n) {
    return eval_num("R", "#declare N = " + n + ";\n#if (N < 0) #declare R = -1; #elseif (N = 0) #declare R = 0; "
                    "#elseif (N < 10) #declare R = 1; #else #declare R = 10; #end\n");
  };
  CHECK(pick("-5") == -1);
  CHECK(pick("0") == 0);
  CHECK(pick("5") == 1);
  CHECK(pick("50") == 10);
  CHECK(eval_num("R", "#declare A = 1;\n#ifdef (A) #declare R = 1; #else #declare R = 2; #end") == 1);
  CHECK(eval_num("R", "#ifdef (A) #declare R = 1; #else #declare R = 2; #end") == 2);
  CHECK(eval_num("R", "#ifndef (A) #declare R = 3; #end") == 3);
  CHECK(eval_num("R", "#declare A = 1;\n#undef A\n#ifndef (A) #declare R = 4; #end") == 4);
}

TEST_CASE("parser directives: #while and #for loops") {
  Scene s = load37(R"(
#declare I = 0;
#while (I < 5)
  sphere { <I, 0, 0>, 0.5 }
  #declare I = I + 1;
#end
#for (J, 1, 3)
  box { 0, 1 translate J * y }
#end
)");
  REQUIRE(s.objects.size() == 8);
  CHECK(prim(s, 4).bounds().center().isApprox(Vec3(4, 0, 0)));
  CHECK(prim(s, 7).transform().point(Vec3::Zero()).isApprox(Vec3(0, 3, 0)));
  CHECK(eval_num("N", "#declare N = 0;\n#for (K, 10, 0, -2) #declare N = N + K; #end") == 30);
}

TEST_CASE("parser directives: directives inside object and texture bodies") {
  Scene s = load37(R"(
#declare Shiny = true;
union {
  #declare K = 0;
  #while (K < 3)
    sphere { <K, 0, 0>, 0.4 #if (K = 1) pigment { rgb 1 } #end }
    #declare K = K + 1;
  #end
  finish { #if (Shiny) phong 1 #else phong 0 #end }
}
)");
  const CsgNode& u = csg(s, 0);
  REQUIRE(u.children().size() == 3);
  CHECK(child_prim(u, 1).texture->pigment->color.rgb.isApprox(RGB(1, 1, 1)));
  CHECK(child_prim(u, 0).texture->finish.phong == 1);
  CHECK(child_prim(u, 1).texture->finish.phong == 0);  // has its own texture
}

TEST_CASE("parser directives: #local is scoped to its include file") {
  ParseOptions opt;
  opt.include_paths.push_back(source_path("tests/data/parser/lib"));
  Scene s = load_scene_file(source_path("tests/data/parser/main.pss"), opt);
  REQUIRE(s.objects.size() == 2);
  CHECK(prim(s, 0).transform().point(Vec3::Zero()).isApprox(Vec3::Zero()));
  CHECK(prim(s, 0).bounds().hi.x() == doctest::Approx(6));  // <Hidden,0,0> with Hidden = 5
  CHECK(prim(s, 1).bounds().hi.x() == doctest::Approx(2));  // Radius from nested.inc
  CHECK(prim(s, 1).texture->pigment->color.rgb.isApprox(RGB(0.25, 0.5, 0.75)));
  CHECK(s.warnings.empty());
  // Hidden does not survive the include.
  const std::string err = error_of("#include \"sub/part.inc\"\nsphere { 0, Hidden }\n",
                                   source_path("tests/data/parser/x.pss"), opt);
  CHECK(err.find("x.pss:2:13: error: unknown identifier 'Hidden'") != std::string::npos);
  // #local at top level of the main file is global.
  CHECK(eval_num("L", "#local L = 7;") == 7);
}

TEST_CASE("parser directives: #warning reports, #debug is silent") {
  Scene s = load37(R"(
#warning "look here"
#debug "not shown\n"
sphere { 0, 1 }
)");
  REQUIRE(s.objects.size() == 1);
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0] == "t.pss:4:1: warning: look here");
}

TEST_CASE("parser macros: values, items in the caller's context, locals") {
  Scene s = load37(R"(
#macro Twice(A) #if (A) (A * 2) #else 0 #end #end
#macro Ball(P, R) sphere { P, R pigment { rgb Twice(0.25) } } #end
#macro Shift(V) translate V #end
#macro Counter(N)
  #local K = 0;
  #while (K < N) box { 0, 1 translate K*x } #local K = K + 1; #end
#end
Ball(<1, 2, 3>, Twice(1))
union { Counter(3) Shift(<0, 5, 0>) }
object { Ball(0, 1) Shift(z) }
light_source { <Twice(2), 0, 0>, rgb 1 }
)");
  REQUIRE(s.objects.size() == 3);
  CHECK(prim(s, 0).bounds().center().isApprox(Vec3(1, 2, 3)));
  CHECK(prim(s, 0).bounds().hi.x() == doctest::Approx(3));
  CHECK(prim(s, 0).texture->pigment->color.rgb.isApprox(RGB::Constant(0.5)));
  REQUIRE(csg(s, 1).children().size() == 3);
  CHECK(child_prim(csg(s, 1), 2).transform().point(Vec3::Zero()).isApprox(Vec3(2, 5, 0)));
  CHECK(prim(s, 2).transform().point(Vec3::Zero()).isApprox(Vec3(0, 0, 1)));
  CHECK(s.lights[0].position.x() == 4);
  // K was local to the macro.
  CHECK(eval_num("defined(K)", "#macro M() #local K = 1; #end\nM()\n") == 0);
}

TEST_CASE("parser macros: the colour macros of colors.inc (POV-Ray's include folder, by default)") {
  Scene s = load37(R"(#include "colors.inc"
sphere { 0, 1 pigment { color CH2RGB(120) } }
sphere { 0, 1 pigment { color CHSV2RGB(<240, 1, 1, 0, 0>) } }
)");
  CHECK(prim(s, 0).texture->pigment->color.rgb.isApprox(RGB(0, 1, 0)));
  CHECK(prim(s, 1).texture->pigment->color.rgb.isApprox(RGB(0, 0, 1)));
}

TEST_CASE("parser directives: #switch with #case, #range, #else and fall-through") {
  auto pick = [](const std::string& n) {
    return eval_num("R", "#declare R = 0;\n#switch (" + n + ")\n"
                         "  #case (1) #declare R = R + 1; #break\n"
                         "  #case (2) #declare R = R + 2;\n"   // falls through
                         "  #range (3, 5) #declare R = R + 10; #break\n"
                         "  #else #declare R = -1;\n"
                         "#end\n");
  };
  CHECK(pick("1") == 1);
  CHECK(pick("2") == 12);
  CHECK(pick("4") == 10);
  CHECK(pick("9") == -1);
}
