// User functions (parser/function/, core/function/): values against analytic answers, the
// function grammar (& above |, x = u), calls between functions, folding, the function pattern,
// the internal functions of functions.inc against their documented formulas, and the errors.
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/function/function.h"
#include "core/texture/noise.h"
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

// The first line of a located error ("scene.pss:L:C: error: ..."), empty when the scene loads.
std::string first_line(const std::string& body) {
  const std::string e = error_of(scene37(body));
  return e.substr(0, e.find('\n'));
}

const std::string kInc = "#include \"functions.inc\"\n";

}  // namespace

TEST_CASE("functions: arithmetic, built-ins and comparisons against analytic values") {
  CHECK(eval_num("F(2, 3, 4)", "#declare F = function { x + y * z }") == 14);
  CHECK(eval_num("F(2, 3, 4)", "#declare F = function { (x + y) * z - x / 4 }") == 19.5);
  CHECK(eval_num("F(-1.5, -1.5, -1.5)", "#declare F = function { int(x) + floor(y) * 10 + ceil(z) * 100 }") == -121);
  CHECK(eval_num("F(100, 0, 1)", "#declare F = function { log(x) + exp(y) + ln(exp(z)) }") == doctest::Approx(4));
  CHECK(eval_num("F(-7, 3, 0)", "#declare F = function { mod(x, y) + div(7, 2) * 10 }") == 29);  // fmod: -1
  CHECK(eval_num("F(1, 2, 3)", "#declare F = function { min(x, y, z) + max(x, y) * 10 }") == 21);
  CHECK(eval_num("F(180, 0, 0)", "#declare F = function { radians(x) }") == doctest::Approx(kPi));
  CHECK(eval_num("F(1, 1, 0)", "#declare F = function { atan2(x, y) + atan(y) }") == doctest::Approx(kPi / 2));
  CHECK(eval_num("F(0.5, 0, 0)", "#declare F = function { asin(x) + acos(x) }") == doctest::Approx(kPi / 2));
  CHECK(eval_num("F(2, 0, 0)", "#declare F = function { acosh(cosh(x)) + asinh(sinh(x)) + atanh(tanh(1)) }") ==
        doctest::Approx(5));
  CHECK(eval_num("F(9, 2, 3)", "#declare F = function { sqrt(x) + pow(y, z) + abs(-x) + degrees(pi) }") ==
        doctest::Approx(3 + 8 + 9 + 180));
  CHECK(eval_num("F(1, 2, 2)", "#declare F = function { (x < y) + (y = z) * 10 + (x != y) * 100 + (x >= z) * 1000 }") ==
        111);
}

TEST_CASE("functions: & binds tighter than | inside functions (POV-Ray's function grammar)") {
  // Measured on POV-Ray 3.7: function { x | y & z } at (1, 0, 0) is 1; scene expressions
  // keep their single level (1 | 0 & 0 is 0 there).
  CHECK(eval_num("F(1, 0, 0)", "#declare F = function { x | y & z }") == 1);
  CHECK(eval_num("F(0, 1, 1)", "#declare F = function { x & y | z }") == 1);
  CHECK(eval_num("(1 | 0 & 0)") == 0);
  CHECK(eval_num("F(3, 2, 1)", "#declare F = function { x < y < z }") == 1);  // (3 < 2) < 1
}

TEST_CASE("functions: parameters, x = u and y = v, calls between functions") {
  CHECK(eval_num("F(5, 2)", "#declare F = function(a, b) { a - b }") == 3);
  CHECK(eval_num("F(5, 2)", "#declare F = function(u, v) { x * 10 + y }") == 52);
  CHECK(eval_num("G(5, 2, 0)", "#declare F = function(a, b) { a - b }\n#declare H = function(u, v) { u * v }\n"
                                "#declare G = function { F(x, y) * 2 + H(1, 2) }") == 8);
  // A declared float is a constant of the body, read when the function is defined.
  CHECK(eval_num("F(1, 0, 0)", "#declare K = 5;\n#declare F = function { x + K }\n#declare K = 7;") == 6);
  // Functions passed to a macro and called there (r3_3 "Functions and Macros").
  CHECK(eval_num("Y", "#macro Foo(Bar, X) #declare Y = Bar(Bar(X)); #end\n#declare FUNC = function(n) { n + 2 }\n"
                      "Foo(FUNC, 1)") == 5);
}

TEST_CASE("functions: select, ?:, sum and prod") {
  CHECK(eval_num("F(0, 0, 0)", "#declare F = function { select(x, 1, 2, 3) + select(y, 10, 20) }") == 22);
  CHECK(eval_num("F(-1, 1, 0)", "#declare F = function { select(x, 1, 2, 3) + select(y, 10, 20) }") == 21);
  CHECK(eval_num("F(2, 0, 0)", "#declare F = function { select(x, 1, 2, 3) }") == 3);
  CHECK(eval_num("F(1, 2, 3) + F(0, 2, 3) * 10", "#declare F = function { x ? y : z }") == 32);
  CHECK(eval_num("F(5)", "#declare F = function(a) { prod(i, 1, a, i) + sum(j, 1, 3, j * j) }") == 134);
  CHECK(eval_num("F(3)", "#declare F = function(n) { sum(i, 1, n, sum(j, 1, i, j)) }") == 10);  // 1 + 3 + 6
  CHECK(eval_num("F(0)", "#declare F = function(n) { sum(i, 1, n, i) + prod(i, 1, n, 2) }") == 1);  // empty: 0 and 1
  CHECK(eval_num("F(2.5)", "#declare F = function(n) { sum(i, 0.5, n, i) }") == 4.5);  // 0.5 + 1.5 + 2.5
  // Beyond 2^53, i + 1 == i: the terms are counted, not compared, so this ends (1e8 terms at most).
  CHECK(eval_num("F(1)", "#declare F = function(a) { sum(i, 1e17, 1e17 + 3, a) }") == 1);  // 1e17 + 3 is 1e17
  CHECK(eval_num("F(1)", "#declare F = function(a) { sum(i, 1e300, 1e300, a) }") == 1);
}

TEST_CASE("functions: IEEE results instead of errors, as POV-Ray gives them") {
  // Measured: POV-Ray 3.7 prints inf, -inf and nan for these.
  const std::string decls =
      "#declare F = function { 1 / x }\n#declare G = function { sqrt(x) }\n"
      "#declare R = (F(0, 0, 0) > 1e300) + (F(-0.0, 0, 0) < -1e300) * 2 + (G(-1, 0, 0) != G(-1, 0, 0)) * 4;";
  CHECK(eval_num("R", decls) == 7);
}

TEST_CASE("functions: functions inside patterns inside functions") {
  // Each level runs on the same thread's stack: the inner calls start above the outer frame.
  const std::string decls =
      "#declare F = function(a, b, c) { a * 0.1 + b * 0.01 + c * 0.001 }\n"
      "#declare P = function { pattern { function { F(x, y, z) + F(1, 1, 1) * 0 } } }\n"
      "#declare G = function { P(x, y, z) * 10 + F(z, y, x) }\n"
      "#declare Q = function { pigment { function { G(x, y, z) / 20 } color_map { [0 rgb 0] [1 rgb 1] } } }\n";
  CHECK(eval_num("G(1, 2, 3)", decls) == doctest::Approx((0.1 + 0.02 + 0.003) * 10 + 0.3 + 0.02 + 0.001));
  CHECK(eval_num("Q(1, 2, 3).red", decls) == doctest::Approx(((0.1 + 0.02 + 0.003) * 10 + 0.321) / 20));
  // A chain of functions each calling the previous twice.
  std::string chain = "#declare F0 = function(a) { a + 1 }\n";
  for (int i = 1; i <= 12; ++i)
    chain += "#declare F" + std::to_string(i) + " = function(a) { F" + std::to_string(i - 1) + "(a) + F" +
             std::to_string(i - 1) + "(a * 0) }\n";
  // F_n(a) = F_{n-1}(a) + F_{n-1}(0): F_n(0) = 2^n, F_n(a) = a + 2^n.
  CHECK(eval_num("F12(3)", chain) == doctest::Approx(3 + 4096));
}

TEST_CASE("functions: pigment and pattern functions") {
  const std::string decls =
      "#declare P = function { pigment { rgb <0.1, 0.2, 0.3> } }\n"
      "#declare G = function { P(x, y, z).green + P(x, y, z).gray }\n"
      "#declare Grad = function { pattern { gradient x } }\n";
  CHECK(eval_num("G(1, 1, 1)", decls) == doctest::Approx(0.2 + 0.297 * 0.1 + 0.589 * 0.2 + 0.114 * 0.3));
  CHECK(eval_num("P(1, 2, 3).blue", decls) == doctest::Approx(0.3));
  // The pattern's value, wrapped as POV-Ray wraps gradient (measured: -0.3 reads 0.7).
  CHECK(eval_num("Grad(-0.3, 0, 0)", decls) == doctest::Approx(0.7));
  CHECK(eval_num("Grad(1.3, 0, 0)", decls) == doctest::Approx(0.3));
  CHECK(eval_num("Grad(2.25, 0, 0)", decls) == doctest::Approx(0.25));
}

TEST_CASE("functions: the function pattern in a pigment") {
  Scene s = load37(
      "#declare F = function(a, b) { a * b }\n"
      "plane { z, 0 pigment { function { F(x, y) } color_map { [0 rgb 0] [1 rgb <1, 0, 0>] } } }\n"
      "plane { z, 1 pigment { function { x } } }");
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0.5, 0.8, 0)).rgb[0] == doctest::Approx(0.4));
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0.5, 0.8, 0)).rgb[1] == doctest::Approx(0));
  // Outside [0,1] the value wraps as gradient's does (measured: 1.3 -> 0.3, 2 -> 0, 1 -> 1).
  CHECK(pigment_at(pigment_of(s, 1), Vec3(1.3, 0, 0)).rgb[0] == doctest::Approx(0.3));
  CHECK(pigment_at(pigment_of(s, 1), Vec3(-0.3, 0, 0)).rgb[0] == doctest::Approx(0.7));
  CHECK(pigment_at(pigment_of(s, 1), Vec3(2, 0, 0)).rgb[0] == doctest::Approx(0));
  CHECK(pigment_at(pigment_of(s, 1), Vec3(1, 0, 0)).rgb[0] == doctest::Approx(1));
}

TEST_CASE("functions: functions.inc's internal functions against their formulas") {
  CHECK(eval_num("f_sphere(3, 4, 0, 2)", kInc) == doctest::Approx(3));
  CHECK(eval_num("f_r(1, 2, 2)", kInc) == doctest::Approx(3));
  CHECK(eval_num("f_th(1, 5, 1)", kInc) == doctest::Approx(kPi / 4));     // atan2(x, z)
  CHECK(eval_num("f_ph(1, 1, 0)", kInc) == doctest::Approx(kPi / 4));     // atan2(sqrt(x^2 + z^2), y)
  CHECK(eval_num("f_torus(3, 0.5, 0, 2, 1)", kInc) == doctest::Approx(std::sqrt(1.25) - 1));
  CHECK(eval_num("f_ellipsoid(1, 1, 1, 2, 3, 6)", kInc) == doctest::Approx(7));
  // Rounded box of half sizes 1, 0.8, 1, radius 0.3: 0 on the flat faces, the distance outside.
  CHECK(eval_num("f_rounded_box(1, 0, 0, 0.3, 1, 0.8, 1)", kInc) == doctest::Approx(0).epsilon(1e-5));
  CHECK(eval_num("f_rounded_box(2, 0, 0, 0.3, 1, 0.8, 1)", kInc) == doctest::Approx(1).epsilon(1e-5));
  CHECK(eval_num("f_rounded_box(0, 0, 0, 0.3, 1, 0.8, 1)", kInc) == doctest::Approx(-0.3).epsilon(1e-5));
  // Corner: the rounding sphere of radius 0.3 centred at (0.7, 0.5, 0.7).
  CHECK(eval_num("f_rounded_box(1.7, 1.5, 1.7, 0.3, 1, 0.8, 1)", kInc) == doctest::Approx(std::sqrt(3.0) - 0.3).epsilon(1e-5));
  // superellipsoid <1, 1>: the unit sphere, 1 - r.
  CHECK(eval_num("f_superellipsoid(0.3, 0.4, 0, 1, 1)", kInc) == doctest::Approx(0.5));
  // f_noise3d is the scene's noise (generator 2), f_snoise3d its signed form.
  const double n = noise::noise(Vec3(0.3, 1.7, -2.2), 2);
  CHECK(eval_num("f_noise3d(0.3, 1.7, -2.2)", kInc) == doctest::Approx(n));
  CHECK(eval_num("f_snoise3d(0.3, 1.7, -2.2)", kInc) == doctest::Approx(2 * n - 1));
  CHECK(eval_num("f_noise_generator(0.3, 1.7, -2.2, 3)", kInc) == doctest::Approx(noise::noise(Vec3(0.3, 1.7, -2.2), 3)));
  // A ridged multifractal of one octave is (offset - |2 noise - 1|)^2.
  CHECK(eval_num("f_ridged_mf(0.3, 1.7, -2.2, 0.5, 2, 1, 1, 2, 2)", kInc) ==
        doctest::Approx(std::pow(1 - std::fabs(2 * n - 1), 2)));
  // Algebraic surfaces: strength times the polynomial, clamped to [-10, 10].
  CHECK(eval_num("f_heart(0, 0, 0, 1) + f_heart(0, 0, 0, 100) * 10", kInc) == doctest::Approx(101));
  CHECK(eval_num("f_paraboloid(1, 3, 1, 0.5)", kInc) == doctest::Approx(0.5));      // -(x^2 - y + z^2)
  CHECK(eval_num("f_witch_of_agnesi(0.5, 1, 0, 1, 2)", kInc) == doctest::Approx(-0.25));  // -(a(y-1) + (x^2+z^2) y)
  // A 2d curve revolved (SOR switch 1): at <3, 0, 4> it reads the distance 5 from the y axis.
  CHECK(eval_num("f_devils_curve_2d(3, 0, 4, 1, 5, 1, 1, 0, 0)", kInc) == doctest::Approx(0));
  CHECK(eval_num("f_devils_curve_2d(3, 0, 4, 0.001, 4, 1, 1, 0, 0)", kInc) == doctest::Approx(-0.001 * 25 * 9));
  CHECK(eval_num("f_devils_curve_2d(3, 0, 4, 0.001, 4, 1, 0, 0, 0)", kInc) == doctest::Approx(-0.001 * 9 * (9 - 16)));
  // Gaussian blobs: threshold less strength times the components (f_blob2 at a centre, far away).
  CHECK(eval_num("f_blob2(0, 0, 0, 100, 1, 2, 0.5)", kInc) == doctest::Approx(0.5 - 2));
  CHECK(eval_num("f_blob2(50, 50, 50, 1, 1, 2, 0.5)", kInc) == doctest::Approx(0.5));
  CHECK(eval_num("f_poly4(3, 2, 4, 1, 2, 0, 0, 0)", kInc) == doctest::Approx(5 - 5));  // radius 1 + 2y at y = 2
  CHECK(eval_num("f_spikes_2d(0, 0.5, 0, 1, 1, 1, 0)", kInc) == doctest::Approx(-0.5));  // -(P0 - y) at the origin
  // Counts in parameters are bounded: a huge octave count does not run away.
  CHECK(std::isfinite(eval_num("f_ridged_mf(0.3, 1.7, -2.2, 0.5, 2, 1e12, 1, 2, 2)", kInc)));
  CHECK(std::isfinite(eval_num("f_polytubes(1, 1, 1, 1e15, 1, 0, 0, 0, 0)", kInc)));
  // math.inc's functions load with it and work.
  CHECK(eval_num("even(4) + odd(3) * 10 + sgn(-2) * 100 + clip(5, 0, 1) * 1000", "#include \"math.inc\"\n") == 911);
}

TEST_CASE("functions: internal functions give POV-Ray 3.7's values") {
  // tests/reference/functions/internal_values.txt: POV-Ray's values (9 decimals), recorded by
  // make_internal_values.sh there. The scene checks each and names the first that differs.
  std::ifstream in(pss::test::source_path("tests/reference/functions/internal_values.txt"));
  REQUIRE(in);
  std::string scene = kInc, line;
  int count = 0;
  while (std::getline(in, line)) {
    const size_t a = line.find('|'), b = line.rfind('|');
    const std::string name = line.substr(0, a), args = line.substr(a + 1, b - a - 1), value = line.substr(b + 1);
    const std::string call = name + "(" + args + ")";
    scene += "#if (abs(" + call + " - " + value + ") > 1e-6 * max(1, abs(" + value + ")))\n  #error concat(\"" +
             call + " = \", str(" + call + ", 0, 9), \", POV-Ray " + value + "\")\n#end\n";
    ++count;
  }
  CHECK(count == 170);
  CHECK(error_of(scene37(scene)) == "");
}

TEST_CASE("functions: errors are located") {
  CHECK(first_line("#declare F = function { x + Foo }") == "scene.pss:3:29: error: unknown identifier 'Foo'");
  CHECK(first_line("#declare F = function { x }\n#declare A = F(1, 2);") ==
        "scene.pss:4:14: error: 'F' takes 3 arguments, found 2");
  CHECK(first_line("#declare F = function { x }\n#declare G = function { F(x, y) }") ==
        "scene.pss:4:25: error: 'F' takes 3 arguments, found 2");
  CHECK(first_line("#declare F = function(a) { a + x }") ==
        "scene.pss:3:32: error: 'x' is not a parameter of this function");
  CHECK(first_line("#declare F = function { F(x, y, z) }") ==
        "scene.pss:3:25: error: unknown function 'F' (a function can call only functions declared before it)");
  CHECK(first_line("#declare F = function { <1, 2, 3> }") ==
        "scene.pss:3:25: error: functions compute floats: found a vector");
  CHECK(first_line("#declare V = <1, 2, 3>;\n#declare F = function { x + V }") ==
        "scene.pss:4:29: error: functions compute floats: this is a vector");
  CHECK(first_line("#declare P = function { pigment { rgb 1 } }\n#declare F = function { P(x, y, z) }") ==
        "scene.pss:4:25: error: 'P' is a pigment function: select a component, as P(x, y, z).red "
        "(or .green .blue .filter .transmit .gray)");
  CHECK(first_line("#declare F = function { x }\n#declare G = function { F + 1 }") ==
        "scene.pss:4:25: error: 'F' is a function: call it, as F(x, y, z)");
  CHECK(first_line("#declare F = function(a, b, a) { a }") ==
        "scene.pss:3:14: error: parameter 'a' is written twice");
  CHECK(first_line("#declare F = function(x, u) { x }") ==
        "scene.pss:3:14: error: parameter 'u' is written twice ('x' is the same parameter)");
  CHECK(first_line("#declare F = function { internal(79) }") ==
        "scene.pss:3:34: error: internal() takes a function number from 0 to 78");
  CHECK(first_line("#declare P = function { internal(77) }\n#declare F = function { P(x, y, z) }") ==
        "scene.pss:4:25: error: f_pattern (internal(77)) is not implemented in pssray");
  CHECK(first_line("#macro M(A) A #end\n#declare F = function { M(x) }") ==
        "scene.pss:4:25: error: function parameters cannot be passed to macro 'M'");
  CHECK(first_line("#declare F = function { vlength(x) }") ==
        "scene.pss:3:25: error: 'vlength' is not available in functions");
  CHECK(first_line("#declare F = function { x }\n#declare A = F(<1, 2, 3>, 0, 0);") ==
        "scene.pss:4:16: error: a function's arguments are floats, found a vector");
  CHECK(first_line("sphere { 0, 1 pigment { function(a) { a } } }") ==
        "scene.pss:3:25: error: function: the function must take 3 parameters (x, y, z), it takes 1");
}

TEST_CASE("functions: a constant part uses the scene's values (macros, vector members)") {
  CHECK(eval_num("F(1, 0, 0)", "#macro Two() 2 #end\n#declare V = <1, 2, 3>;\n"
                               "#declare F = function { x * Two() + V.z + vlength(<3, 4, 0>) }") == 10);
}
