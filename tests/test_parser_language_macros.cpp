// Macros as POV-Ray calls them (parser/language/, evaluator.cpp): identifiers by reference,
// expressions by value, #declare into the innermost variable, blocks as arguments and
// results, transforms as values, #elseif after #ifdef. Each rule measured with POV-Ray 3.7.
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("macros: an identifier argument is the caller's variable, an expression a copy") {
  const std::string inc = "#macro Inc(A) #declare A = A + 1; #end\n#declare X = 1;\n";
  CHECK(eval_num("X", inc + "Inc(X)") == 2);
  CHECK(eval_num("X", inc + "Inc(X + 0)") == 1);
  CHECK(eval_num("X", "#macro L(A) #local A = A + 1; #end\n#declare X = 1;\nL(X)") == 2);  // #local too
  CHECK(eval_num("X", inc + "#macro Twice(B) Inc(B) Inc(B) #end\nTwice(X)") == 3);    // through nested calls
  CHECK(eval_num("A[0]", "#declare A = array[2] {1, 2}\n#macro Set(P) #declare P[0] = 9; #end\nSet(A)") == 9);
  CHECK(eval_num("A[0]", "#declare A = array[2] {1, 2}\n" + inc + "Inc(A[0])") == 2);  // an element too
  CHECK(error_of("#macro M(A) #declare A = 5; #end\nM(Y)") ==
        "scene.pss:2:3: error: 'Y' is not declared and cannot be passed to macro 'M' (an identifier argument "
        "is passed by reference; declare it first)\n"
        "M(Y)\n"
        "  ^");
}

TEST_CASE("macros: #declare changes the innermost variable of the name, #local stays in the macro") {
  const std::string m = "#declare Z = 1;\n#macro M() #local Z = 2; #declare Z = 3; #declare Inner = Z; #end\nM()\n";
  CHECK(eval_num("Z", m) == 1);
  CHECK(eval_num("Inner", m) == 3);
  CHECK(eval_num("G", "#macro M() #local L = 3; #declare G = L; #end\nM()") == 3);
  CHECK(eval_num("R", "#macro M() #local L = 3; #end\nM()\n#ifdef (L) #declare R = 1; #else #declare R = 0; #end") == 0);
  // a macro sees its caller's locals (POV-Ray's scopes are dynamic)
  CHECK(eval_num("Seen", "#macro N() #declare Seen = Z; #end\n#macro M() #local Z = 2; N() #end\nM()") == 2);
}

TEST_CASE("macros: blocks as arguments and results") {
  Scene s = load37(R"(
#macro Gamma(P) pigment { P } #end
#macro Ball(Tex) sphere { 0, 1 texture { Tex } } #end
#macro Red() pigment { rgb <1, 0, 0> } #end
#declare Rp = Red();
sphere { 0, 1 Gamma(pigment { rgb <0, 1, 0> }) }
Ball(texture { pigment { Rp } })
#declare B = Ball(texture { pigment { rgb 1 } finish { phong 1 } });
object { B }
)");
  REQUIRE(s.objects.size() == 3);
  CHECK(pigment_of(s, 0).color.rgb.isApprox(RGB(0, 1, 0)));
  CHECK(pigment_of(s, 1).color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(prim(s, 2).texture->finish.phong == 1);
}

TEST_CASE("transforms as values: transform { }, identifiers, inverse") {
  Scene s = load37(R"(
#declare T = transform { scale 2 translate <1, 0, 0> }
#declare Back = transform { T inverse }
sphere { 0, 1 transform T }
sphere { 0, 1 transform { T } transform Back }
sphere { 0, 1 transform { inverse translate <0, 3, 0> } }
)");
  REQUIRE(s.objects.size() == 3);
  CHECK(prim(s, 0).transform().point(Vec3(1, 0, 0)).isApprox(Vec3(3, 0, 0)));
  CHECK(prim(s, 1).transform().point(Vec3(1, 2, 3)).isApprox(Vec3(1, 2, 3)));
  CHECK(prim(s, 2).transform().point(Vec3::Zero()).isApprox(Vec3(0, -3, 0)));
  CHECK(error_of("#declare T = 1;\nsphere { 0, 1 transform T }").find(
            "scene.pss:2:25: error: expected a transform identifier, found a float") == 0);
}

TEST_CASE("directives: #elseif after #ifdef and #ifndef (POV-Ray takes it)") {
  CHECK(eval_num("R", "#ifdef (Foo) #declare R = 1; #elseif (1) #declare R = 2; #else #declare R = 3; #end") == 2);
  CHECK(eval_num("R", "#ifndef (Foo) #declare R = 1; #elseif (1) #declare R = 2; #end") == 1);
}

TEST_CASE("directives: a conditional as a #declare value, a lone '#'") {
  const std::string d = "#declare O =\n#ifdef (Simple)\n  sphere { 0, 1 }\n#else\n  box { 0, 2 }\n#end\nobject { O }\n";
  Scene s = load37(d);
  CHECK(prim(s, 0).bounds().hi.isApprox(Vec3(2, 2, 2)));
  Scene s2 = load37("#declare Simple = 1;\n" + d);
  CHECK(prim(s2, 0).bounds().hi.isApprox(Vec3(1, 1, 1)));
  CHECK(eval_num("N", "#declare N = #if (1) 5 #else 6 #end") == 5);
  CHECK(eval_num("N", "#macro Pick(A) #if (A) 7; #else 8; #end #end\n#declare N = Pick(0);") == 8);  // `7;` as a value
  CHECK(eval_num("N", "#declare N = 1; #\n") == 1);  // POV-Ray ignores a '#' with no name after it
  CHECK(error_of("#declare A = array[];").find(
            "scene.pss:1:20: error: growing arrays ('array[]', POV-Ray 3.8) are not supported; give the array's size") == 0);
}

TEST_CASE("syntax as POV-Ray reads it: macro parameters without commas, strings over lines") {
  CHECK(eval_num("N", "#macro Add(A B, C,) A + B + C #end\n#declare N = Add(1, 2, 3);") == 6);  // shapes3.inc
  CHECK(eval_num("strlen(S)", "#declare S = \"ab\ncd\";") == 5);  // the newline is in the string (measured)
}
