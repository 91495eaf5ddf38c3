#include <cmath>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser expressions: arithmetic and precedence") {
  CHECK(eval_num("1 + 2 * 3") == 7);
  CHECK(eval_num("(1 + 2) * 3") == 9);
  CHECK(eval_num("-2 * -3") == 6);
  CHECK(eval_num("10 - 4 - 3") == 3);
  CHECK(eval_num("8 / 4 / 2") == 1);
  CHECK(eval_num(".5 + 1e-3 + 1.5") == doctest::Approx(2.001));
  CHECK(eval_num("1E2") == 100);
}

TEST_CASE("parser expressions: comparisons, logic, ternary") {
  CHECK(eval_num("(3 < 2) | (1 & 1)") == 1);
  CHECK(eval_num("(2 <= 2) + (2 >= 3) + (1 = 1) + (1 != 1)") == 2);
  CHECK(eval_num("!0 + !5") == 1);
  // & and | share one level, left to right (POV-Ray 3.7 prints 0 for 1 | 0 & 0)
  CHECK(eval_num("(1 | 0 & 0)") == 0);
  CHECK(eval_num("(0 & 0 | 1)") == 1);
  CHECK(eval_num("(1 < 2 = 1)") == 1);
  CHECK(eval_num("(-2 * 3 < -5 ? 7 : 8)") == 7);
  CHECK(eval_num("mod(-7, 3) + int(-1.5)") == -2);
  CHECK(eval_num("(1 > 2 ? 10 : 20)") == 20);
  CHECK(eval_num("0 ? 1 : 0 ? 2 : 3") == 3);
  // Inside <...> a bare '>' ends the vector; parentheses allow comparisons.
  CHECK(eval_vec("<(2 > 1), 0, 0>").x() == 1);
}

TEST_CASE("parser expressions: vectors, promotion, components") {
  CHECK(eval_vec("<1, 2, 3> * 2").isApprox(Vec3(2, 4, 6)));
  CHECK(eval_vec("2").isApprox(Vec3(2, 2, 2)));
  CHECK(eval_vec("x + 2*y - z").isApprox(Vec3(1, 2, -1)));
  CHECK(eval_vec("<1, 2, 3> + 1").isApprox(Vec3(2, 3, 4)));
  CHECK(eval_vec("-<1, 2, 3>").isApprox(Vec3(-1, -2, -3)));
  CHECK(eval_num("V.x + V.y * 10 + V.z * 100", "#declare V = <1, 2, 3>;") == 321);
  CHECK(eval_num("C.red + C.green + C.blue + C.filter + C.transmit",
                 "#declare C = rgbft <1, 2, 3, 4, 5>;") == 15);
  CHECK(eval_num("(<1,2,3,4>).t") == 4);
  CHECK(eval_num("(<7,8>).u + (<7,8>).v") == 15);
}

TEST_CASE("parser expressions: constants") {
  CHECK(eval_num("pi") == doctest::Approx(kPi));
  CHECK(eval_num("true + yes + on + false + no + off") == 3);
  CHECK(eval_num("version") == doctest::Approx(3.7));
}

TEST_CASE("parser expressions: functions") {
  CHECK(eval_num("sin(pi/2)") == doctest::Approx(1));
  CHECK(eval_num("cos(0)") == doctest::Approx(1));
  CHECK(eval_num("tan(pi/4)") == doctest::Approx(1));
  CHECK(eval_num("asin(1)") == doctest::Approx(kPi / 2));
  CHECK(eval_num("acos(1)") == doctest::Approx(0));
  CHECK(eval_num("atan2(1, 1)") == doctest::Approx(kPi / 4));
  CHECK(eval_num("sqrt(16)") == 4);
  CHECK(eval_num("pow(2, 10)") == 1024);
  CHECK(eval_num("abs(-3)") == 3);
  CHECK(eval_num("min(4, 2, 8)") == 2);
  CHECK(eval_num("max(4, 2, 8, 1)") == 8);
  CHECK(eval_num("floor(-1.5)") == -2);
  CHECK(eval_num("ceil(1.2)") == 2);
  CHECK(eval_num("int(-1.7)") == -1);
  CHECK(eval_num("mod(7, 3)") == 1);
  CHECK(eval_num("exp(0)") == 1);
  CHECK(eval_num("log(1000)") == doctest::Approx(3));
  CHECK(eval_num("ln(exp(2))") == doctest::Approx(2));
  CHECK(eval_num("radians(180)") == doctest::Approx(kPi));
  CHECK(eval_num("degrees(pi)") == doctest::Approx(180));
  CHECK(eval_num("vlength(<3, 4, 0>)") == doctest::Approx(5));
  CHECK(eval_vec("vnormalize(<0, 0, 5>)").isApprox(Vec3(0, 0, 1)));
  CHECK(eval_vec("vcross(x, y)").isApprox(Vec3(0, 0, 1)));
  CHECK(eval_num("vdot(<1, 2, 3>, <4, 5, 6>)") == 32);
  CHECK(eval_num("select(-1, 10, 20)") == 10);
  CHECK(eval_num("select(0, 10, 20, 30)") == 20);
  CHECK(eval_num("strlen(concat(\"ab\", \"cde\"))") == 5);
  CHECK(eval_num("strlen(str(7, -4, 0))") == 4);
}

TEST_CASE("parser expressions: division by zero renders, with a warning") {
  // (A light at infinity is an error since positions must be finite; test the value itself.)
  Scene s = load37("#declare V = 1/0;\n#if (V > 1e308) sphere { 0, 1 } #end\n");
  CHECK(s.objects.size() == 1);
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0] == "t.pss:3:15: warning: divide by zero");
}
