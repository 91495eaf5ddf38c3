// Built-ins of parser/language/eval_builtins.cpp against what POV-Ray 3.7 prints: rand(seed(N))
// sequences (tests/data/parser/povray_rand.txt, made by POV-Ray from povray_rand.pov), the
// string functions, vaxis_rotate, the bitwise functions and the animation constants.
#include <fstream>
#include <sstream>

#include "core/texture/noise.h"
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

// The text of the #warning a scene body ends with (the string an expression gives).
std::string string_of(const std::string& expr, const std::string& decls = "") {
  Scene s = load37(decls + "\n#warning " + expr + "\n");
  REQUIRE(!s.warnings.empty());
  const std::string& w = s.warnings.back();
  const size_t at = w.find("warning: ");
  REQUIRE(at != std::string::npos);
  return w.substr(at + 9);
}

}  // namespace

TEST_CASE("builtins: rand(seed(N)) gives POV-Ray's sequences") {
  std::ifstream in(source_path("tests/data/parser/povray_rand.txt"));
  REQUIRE(in);
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string word, seed, expected;
    int n = 0;
    fields >> word >> seed >> n >> expected;
    REQUIRE(word == "rand");
    std::string calls = "#declare S = seed(" + seed + ");\n";
    for (int i = 1; i < n; ++i) calls += "#declare X = rand(S);\n";
    CHECK_MESSAGE(string_of("str(rand(S), 0, 12)", calls) == expected, "seed ", seed, " number ", n);
    ++checked;
  }
  CHECK(checked == 64);
  // each seed() is a stream of its own, numbered from 0
  CHECK(eval_num("A * 10 + B", "#declare A = seed(5);\n#declare B = seed(5);") == 1);
  CHECK(error_of("#declare X = rand(0);").find(
            "scene.pss:1:19: error: rand() needs a stream made by seed() (0 made so far)") == 0);
}

TEST_CASE("builtins: string functions as POV-Ray gives them") {
  CHECK(string_of("concat(strupr(\"abC1\"), strlwr(\"ABc1\"))") == "ABC1abc1");
  CHECK(string_of("substr(\"abcdef\", 2, 3)") == "bcd");
  CHECK(string_of("substr(\"abc\", 4, 0)") == "");
  CHECK(eval_num("strcmp(\"abc\", \"abd\")") == -1);
  CHECK(eval_num("strcmp(\"a\", \"abc\")") == -98);  // C's strcmp: the difference of the characters
  CHECK(eval_num("strcmp(\"abc\", \"abc\")") == 0);
  CHECK(eval_num("asc(\"A\") + asc(\"\")") == 65);
  CHECK(string_of("vstr(2, <1, 2, 3>, \", \", 0, 2)") == "1.00, 2.00");
  CHECK(string_of("vstr(4, <1, 2, 3>, \",\", 5, 1)") == "  1.0,  2.0,  3.0,  0.0");
  CHECK(string_of("vstr(3, 7, \":\", 0, -1)") == "7.000000:0.000000:0.000000");
  CHECK(string_of("str(12.5, 0, -1)") == "12.500000");  // a negative precision is printf's 6
  CHECK(string_of("str(-3, -6, 1)") == "-003.0");
  CHECK(error_of("#declare S = substr(\"abc\", 2, 5);").find(
            "scene.pss:1:14: error: substr() of a string of 3 characters needs 1 <= start and start + length - 1 "
            "<= 3, found start 2.000000, length 5.000000") == 0);
}

TEST_CASE("builtins: vaxis_rotate, bitwise functions, inverse hyperbolics") {
  CHECK(eval_vec("vaxis_rotate(<1, 0, 0>, <0, 1, 0>, 90)").isApprox(Vec3(0, 0, -1)));
  CHECK(eval_vec("vaxis_rotate(<1, 0, 0>, <0, 1, 0>, 90)").isApprox(eval_vec("vrotate(<1, 0, 0>, <0, 90, 0>)")));
  CHECK(eval_num("bitwise_and(12, 10)") == 8);
  CHECK(eval_num("bitwise_or(12, 10, 1)") == 15);
  CHECK(eval_num("bitwise_xor(12.7, 10)") == 6);
  CHECK(eval_num("bitwise_and(-1, 5)") == 5);
  CHECK(eval_num("asinh(1)") == doctest::Approx(0.881373587));
  // vturbulence: turbulence's displacement, the same as a turbulence warp's direction sum
  const Vec3 t = eval_vec("vturbulence(2, 0.5, 6, <0.3, 1.7, 2.2>)");
  Turbulence tb;
  CHECK(t.isApprox(noise::dturbulence(Vec3(0.3, 1.7, 2.2), tb, 2)));
  CHECK(t.norm() > 0);
}

TEST_CASE("builtins: the animation constants of a still are POV-Ray's (all 0)") {
  CHECK(eval_num("clock + clock_delta + clock_on + frame_number + initial_frame + final_frame + initial_clock + "
                 "final_clock") == 0);
  ParseOptions opt;
  opt.animation.clock = 0.25;
  opt.animation.frame_number = 3;
  Scene s = load37("light_source { <clock, frame_number, 0>, 1 }", opt);
  CHECK(s.lights[0].position.isApprox(Vec3(0.25, 3, 0)));
}

TEST_CASE("vectors as POV-Ray reads them") {
  CHECK(eval_vec("<1, 2>").isApprox(Vec3(1, 2, 0)));  // a 2-component vector: z = 0
  Scene s = load37("box { <-2, -2, 0><2, 2, -.1> }\nsphere { 0, 1 translate <-3, 5.5> }\n");
  CHECK(prim(s, 0).bounds().lo.isApprox(Vec3(-2, -2, -0.1)));
  CHECK(prim(s, 1).transform().point(Vec3::Zero()).isApprox(Vec3(-3, 5.5, 0)));
  CHECK(eval_vec("<1 -20 3>").isApprox(Vec3(-19, 3, 0)));  // `1 -20` is one component, as POV-Ray
  CHECK(error_of("sphere { 0, 1 translate <1, 2, 3, 4> }").find(
            "scene.pss:1:25: error: expected a 3-component vector, found a 4-component vector") == 0);
}

TEST_CASE("builtins: min_extent, max_extent, inside, trace (values POV-Ray 3.7 prints)") {
  const std::string d = "#declare S = sphere { <1, 2, 3>, 1 scale 2 }\n#declare P = plane { y, 0 }\n#declare N = <9, 9, 9>;\n";
  CHECK(eval_vec("min_extent(S)", d).isApprox(Vec3(0, 2, 4)));
  CHECK(eval_vec("max_extent(S)", d).isApprox(Vec3(4, 6, 8)));
  CHECK(eval_vec("max_extent(P)", d).isApprox(Vec3(1e10, 1e10, 1e10)));  // unbounded: POV-Ray's 1e10
  CHECK(eval_num("inside(S, <2, 4, 6>) * 10 + inside(S, <2, 4, 8.5>)", d) == 10);
  CHECK(eval_vec("trace(S, <2, 4, 20>, <0, 0, -5>)", d).isApprox(Vec3(2, 4, 8)));
  CHECK(eval_vec("N", d + "#declare H = trace(S, <2, 4, 20>, <0, 0, -1>, N);").isApprox(Vec3(0, 0, 1)));
  CHECK(eval_vec("N", d + "#declare H = trace(S, <2, 4, 6>, <0, 0, 1>, N);").isApprox(Vec3(0, 0, 1)));  // from inside
  CHECK(eval_vec("H + N", d + "#declare H = trace(S, <20, 4, 20>, <0, 0, -1>, N);").isApprox(Vec3::Zero()));  // a miss
  CHECK(error_of(d + "#declare H = trace(S, 0, x, M);").find(
            "scene.pss:4:29: error: 'M' is not declared (trace() sets it; declare it first)") == 0);
  CHECK(error_of("#declare H = min_extent(1);").find(
            "scene.pss:1:25: error: 'min_extent' needs an object identifier, found a float") == 0);
}
