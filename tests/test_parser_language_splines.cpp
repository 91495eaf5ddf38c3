// spline { } values and calls, spline and transform functions (parser/language/eval_spline.cpp,
// core/function/spline.h), against what POV-Ray 3.7 prints (tests/data/parser/povray_splines.txt,
// made by POV-Ray from povray_splines.pov); and the other language constructs of session 7:
// #if branches that open a block the rest closes (parser/language/open_branches.h), a comma
// before a vector's '>', #fclose of a closed file.
#include <cmath>
#include <fstream>
#include <sstream>

#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

std::string debug_of_file(const std::string& path) {
  std::string out;
  ParseOptions opt;
  opt.debug_output = [&out](const std::string& s) { out += s; };
  load_scene_file(path, opt);
  return out;
}

std::string error_head(const std::string& body) {
  const std::string e = error_of(scene37(body));
  return e.substr(0, e.find('\n'));
}

}  // namespace

TEST_CASE("splines: linear, quadratic, cubic and natural values as POV-Ray gives them") {
  std::ifstream in(source_path("tests/data/parser/povray_splines.txt"));
  REQUIRE(in);
  std::istringstream ours(debug_of_file(source_path("tests/data/parser/povray_splines.pov")));
  std::string expected, got;
  int checked = 0;
  while (std::getline(in, expected)) {
    const bool have = static_cast<bool>(std::getline(ours, got));
    REQUIRE(have);
    std::istringstream e(expected), g(got);
    std::string ew, gw;
    // the label words and then the numbers, which POV-Ray printed with 9 decimals
    while (e >> ew) {
      const bool more = static_cast<bool>(g >> gw);
      REQUIRE(more);
      const bool number = ew.find_first_not_of("-.0123456789") == std::string::npos;
      if (!number) CHECK(ew == gw);
      else CHECK_MESSAGE(std::abs(std::stod(gw) - std::stod(ew)) <= 2e-9, expected, " | ", got);
    }
    ++checked;
  }
  CHECK(checked == 135);
}

TEST_CASE("splines: copies, types, macros and loops give the points") {
  const std::string decls =
      "#declare S = spline { 0, <0, 0, 0> 1, <1, 2, 3> 2, <4, 4, 4> }\n"
      "#declare C = spline { S cubic_spline -1, <0, 0, 0> 3, <0, 0, 0> }\n"  // a copy, another type, more points
      "#macro Build(N) spline { #for (I, 0, N) I, <I * I, 0, 0> #end } #end\n"
      "#declare B = Build(3)\n"
      "#macro At(Sp, T) Sp(T).x #end\n";
  CHECK(eval_vec("S(0.5)", decls) == Vec3(0.5, 1, 1.5));
  CHECK(eval_vec("S(-5)", decls) == Vec3(0, 0, 0));  // held at the ends
  CHECK(eval_vec("S(7)", decls) == Vec3(4, 4, 4));
  CHECK(eval_vec("C(1)", decls) == Vec3(1, 2, 3));
  CHECK(eval_vec("C(-1)", decls) == Vec3(0, 0, 0));  // cubic: held at the second point
  CHECK(eval_num("B(2.5).x", decls) == doctest::Approx(6.5));
  CHECK(eval_num("At(B, 1.5)", decls) == doctest::Approx(2.5));       // a spline passed to a macro
  CHECK(eval_num("S(0.5, cubic_spline).y", decls) == doctest::Approx(2));  // three points: the middle one
}

TEST_CASE("splines: errors name the point and the call") {
  CHECK(error_head("#declare S = spline { 0, <1, 2> 1 }") ==
        "scene.pss:3:33: error: this spline parameter has no point after it");
  CHECK(error_head("#declare S = spline { 0, \"a\" }") ==
        "scene.pss:3:26: error: expected the spline's point (a vector) after its parameter, found a string");
  CHECK(error_head("#declare S = spline { <1, 2> }") ==
        "scene.pss:3:23: error: expected a spline point's parameter (a float), found a vector");
  CHECK(error_head("#declare S = spline { 0, <1, 1> pigment { rgb 1 } }") ==
        "scene.pss:3:33: error: 'pigment' is not allowed inside 'spline'");
  const std::string s = "#declare S = spline { 0, <1, 1> 1, <2, 2> }\n";
  CHECK(error_head(s + "#declare V = S(0, 1);") ==
        "scene.pss:4:19: error: a spline call's second argument is a spline type (linear_spline, "
        "quadratic_spline, cubic_spline or natural_spline)");
  CHECK(error_head(s + "#declare V = S();") ==
        "scene.pss:4:14: error: spline 'S' takes its parameter and an optional spline type, found 0 arguments");
  CHECK(error_head(s + "#declare T = spline { S S }") ==
        "scene.pss:4:25: error: a spline identifier must come first in 'spline { }'");
  CHECK(error_head("#declare E = spline { linear_spline }\n#declare V = E(0);") ==
        "scene.pss:4:14: error: spline 'E' has no points");
}

TEST_CASE("spline and transform functions: vectors in scenes, components in functions") {
  const std::string decls =
      "#declare F = function { spline { linear_spline 0, <0, 0> 2, <4, 2> } }\n"
      "#declare G = function { F(x).y * 10 + F(x).u }\n"
      "#declare T = function { transform { rotate 90 * z translate x } }\n"
      "#declare H = function { T(x, y, z).y + T(x, y, z).x * 100 }\n"
      "#include \"transforms.inc\"\n";
  CHECK(eval_vec("<0, 0, 0> + F(1)", decls) == Vec3(2, 1, 0));
  CHECK(eval_num("G(1, 0, 0)", decls) == doctest::Approx(12));
  CHECK(eval_vec("T(1, 0, 0)", decls).isApprox(Vec3(1, 1, 0)));
  CHECK(eval_num("H(1, 0, 0)", decls) == doctest::Approx(101));
  CHECK(eval_vec("vtransform(<1, 0, 0>, transform { rotate 90 * z })", decls).isApprox(Vec3(0, 1, 0)));
  CHECK(eval_vec("vinv_transform(<0, 1, 0>, transform { rotate 90 * z })", decls).isApprox(Vec3(1, 0, 0)));
  CHECK(error_head(decls + "#declare K = function { F(x) }") ==
        "scene.pss:8:25: error: 'F' is a spline function, whose value is a vector: select a component, as F(...).x");
  CHECK(error_head(decls + "#declare K = function { F(x).z }") ==
        "scene.pss:8:30: error: 'F' gives a vector of 2 components, which has no '.z'");
  CHECK(error_head("#declare K = function(a) { spline { 0, <1, 1> } }") ==
        "scene.pss:3:28: error: a spline function takes t: write it without a parameter list");
}

TEST_CASE("open branches: an #if branch may open a block the text after #end closes") {
  // shapes.inc's Round_Box and Bevelled_Text: `#if (M) merge { #else union { #end ... }`
  const std::string m =
      "#macro Pair(M) #if (M) merge { #else union { #end sphere { 0, 1 } sphere { x, 1 } } #end\n";
  Scene merged = load37(m + "Pair(1)\nPair(0)\n");
  REQUIRE(merged.objects.size() == 2);
  CHECK(csg(merged, 0).op() == CsgOp::Merge);
  CHECK(csg(merged, 1).op() == CsgOp::Union);
  CHECK(csg(merged, 1).children().size() == 2);
  Scene direct = load37("#ifdef (Nope) merge { #elseif (1) intersection { #else union { #end sphere { 0, 1 } }\n");
  CHECK(csg(direct, 0).op() == CsgOp::Intersection);
  // an error in the shared text keeps its place (line 4, col 25: the second sphere's radius)
  CHECK(error_head("#if (1) union { #else merge { #end\n sphere { 0, 1 } sphere { 0, -1 } }") ==
        "scene.pss:4:18: error: sphere: radius must be positive, got -1");
  // without an #else the branches differ; the parser reports the open brace as before
  CHECK(error_head("#if (1) union { #end sphere { 0, 1 }") ==
        "scene.pss:3:17: error: expected '}' to close 'union' at 3:9, found '#end'");
}

TEST_CASE("vectors take a comma before '>'; #fclose of a closed file does nothing") {
  CHECK(eval_vec("<1, 2, 3,>") == Vec3(1, 2, 3));
  CHECK(error_head("#declare V = <1, 2, , 3>;") == "scene.pss:3:21: error: expected an expression, found ','");
  CHECK(error_head("#fclose Never\n#declare A = 1;\n#fclose A\n#error \"reached\"") ==
        "scene.pss:6:1: error: #error: reached");
}

TEST_CASE("syntax: a call in a body that goes on is a value; a bare '<' in a shape's list begins a point") {
  // isocacti.pov: pigment { Rand_Array_Item(RockColors, RS) * RRand(0.1, 1, RS) }
  Scene s = load37("#macro Half(C) C #end\nsphere { 0, 1 pigment { Half(rgb 1) * 0.5 } }\n");
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0, 0, 0)).rgb.isApprox(RGB(0.5, 0.5, 0.5)));
  // atten2.pov: the point count and the first point without a comma between them
  Scene p = load37("prism { -0.5, 0.5, 4 <-1, -0.3>, <1, 0>, <-1, 0.3>, <-1, -0.3> }\n");
  CHECK(p.objects.size() == 1);
}
