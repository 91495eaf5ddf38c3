// Arrays (parser/language/): literals, initializers, subscripts, element assignment, #ifdef of
// elements, dimensions(), arrays of objects, pigments and transforms, and every error with its
// location. Behaviours measured with POV-Ray 3.7 (docs/language.md, section 9).
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("arrays: initializers, subscripts, dimensions") {
  const std::string a = "#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6}, }\n";  // a trailing comma is fine
  CHECK(eval_num("A[1][2]", a) == 6);
  CHECK(eval_num("A[0][1] + A[1][0]", a) == 6);
  CHECK(eval_num("A[1.7][0.2]", a) == 4);  // subscripts are truncated
  CHECK(eval_num("dimensions(A)", a) == 2);
  CHECK(eval_num("dimension_size(A, 1) * 10 + dimension_size(A, 2)", a) == 23);
  CHECK(eval_num("dimension_size(A, 3)", a) == 0);  // past the last dimension, as POV-Ray
  CHECK(eval_num("dimensions(array[2][2][2][2][2])") == 5);
  const Vec3 v = eval_vec("V[1]", "#declare V = array[2] { <1, 2, 3>, <4, 5, 6> }");
  CHECK(v.isApprox(Vec3(4, 5, 6)));
}

TEST_CASE("arrays: elements are given one at a time and tested with #ifdef and defined()") {
  const std::string d = "#declare B = array[3];\n#declare B[1] = 7;\n";
  CHECK(eval_num("B[1]", d) == 7);
  CHECK(eval_num("R", d + "#ifdef (B[1]) #declare R = 1; #else #declare R = 0; #end") == 1);
  CHECK(eval_num("R", d + "#ifdef (B[0]) #declare R = 1; #else #declare R = 0; #end") == 0);
  CHECK(eval_num("R", d + "#ifndef (B[2]) #declare R = 1; #else #declare R = 0; #end") == 1);
  CHECK(eval_num("defined(B[1]) * 10 + defined(B[2])", d) == 10);
  // #local of an element changes the array where it is (POV-Ray, measured)
  CHECK(eval_num("B[1]", d + "#local B[1] = 5;") == 5);
  // element by element in a loop
  CHECK(eval_num("S", "#declare Q = array[100];\n#for (I, 0, 99) #declare Q[I] = I * I; #end\n"
                      "#declare S = 0;\n#for (I, 0, 99) #declare S = S + Q[I]; #end") == 328350);
}

TEST_CASE("arrays: #declare B = A copies the array") {
  const std::string d = "#declare A = array[2] {1, 2}\n#declare C = A;\n#declare C[0] = 99;\n";
  CHECK(eval_num("A[0]", d) == 1);
  CHECK(eval_num("C[0]", d) == 99);
}

TEST_CASE("arrays: objects, pigments and transforms as elements") {
  Scene s = load37(R"(
#declare O = array[2] { sphere { 0, 1 }, box { 0, 1 } }
#declare P = array[2] { pigment { rgb <1, 0, 0> }, pigment { rgb <0, 0, 1> } }
#declare T = array[1] { transform { translate <2, 0, 0> } }
object { O[0] pigment { P[1] } transform T[0] }
#declare I = 0;
#while (I < 2) object { O[I] translate I * y } #declare I = I + 1; #end
)");
  REQUIRE(s.objects.size() == 3);
  CHECK(prim(s, 0).transform().point(Vec3::Zero()).isApprox(Vec3(2, 0, 0)));
  CHECK(pigment_of(s, 0).color.rgb.isApprox(RGB(0, 0, 1)));
  CHECK(prim(s, 2).bounds().hi.isApprox(Vec3(1, 2, 1)));
}

TEST_CASE("arrays: mixed arrays (POV-Ray 3.8 syntax) hold any kinds") {
  CHECK(eval_num("strlen(M[1]) + M[0].y", "#declare M = array mixed[2] { <1, 2, 3>, \"abc\" }") == 5);
}

TEST_CASE("arrays: errors name the place") {
  CHECK(error_of("#declare A = array[2];\n#declare X = A[0];") ==
        "scene.pss:2:14: error: array element used before it was given a value (uninitialized array element)\n"
        "#declare X = A[0];\n"
        "             ^");
  CHECK(error_of("#declare A = array[2];\n#declare A[2] = 1;") ==
        "scene.pss:2:12: error: array subscript 2 out of range: dimension 1 of 'A' has size 2 (subscripts 0 to 1)\n"
        "#declare A[2] = 1;\n"
        "           ^");
  CHECK(error_of("#declare A = array[2];\n#declare X = A[-1];").find(
            "scene.pss:2:16: error: negative array subscript -1 of 'A'") == 0);
  CHECK(error_of("#declare A = array[0];").find(
            "scene.pss:1:20: error: an array dimension must be a number from 1 to 4000000, found 0") == 0);
  CHECK(error_of("#declare A = array[2][2][2][2][2][2];").find(
            "scene.pss:1:35: error: too many array dimensions (POV-Ray allows 5)") == 0);
  CHECK(error_of("#declare A = array[2] {1, 2, 3}").find(
            "scene.pss:1:23: error: this initializer has 3 entries where the array's dimension 1 has 2 elements") == 0);
  CHECK(error_of("#declare A = array[2][2] {1, 2}").find(
            "scene.pss:1:27: error: '{' expected for dimension 2 of the array") == 0);
  CHECK(error_of("#declare A = array[2] {1, <1, 2, 3>}").find(
            "scene.pss:1:27: error: this array holds a float in each element and cannot hold a vector "
            "(a POV-Ray array holds one kind of value; 'array mixed' holds any)") == 0);
  CHECK(error_of("#declare A = array[2] {1, 2}\n#declare X = A[0][0];").find(
            "scene.pss:2:14: error: 'A' has 1 dimension, found 2 subscripts") == 0);
  CHECK(error_of("#declare A = 1;\n#declare X = A[0];").find("scene.pss:2:14: error: 'A' is a float, not an array") == 0);
  CHECK(error_of("#declare A = array[2000][2000][2];").find(
            "scene.pss:1:14: error: this array would have more than 4000000 elements") == 0);
  CHECK(error_of("#declare A = array;").find(
            "scene.pss:1:19: error: expected '[' and the size of the array's first dimension after 'array', found ';'") == 0);
  CHECK(error_of("#declare X = dimensions(1);").find("scene.pss:1:25: error: 'dimensions' needs an array, found a float") == 0);
}
