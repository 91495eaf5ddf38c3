// The list patterns (hexagon, square, triangular, brick) and the fractals against
// POV-Ray's renders (tests/reference/patterns), and their parameter errors.
#include <doctest/doctest.h>

#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {
PatternModifiers with_space(const Transform& t) {
  PatternModifiers m;
  m.space = t;
  return m;
}
const TestPatternArgs kNone;
}  // namespace

TEST_CASE("patterns: list patterns against POV-Ray") {
  const Transform xz = rotated(Vec3(-90, 0, 0)).then(scaled(0.5));
  check_against_povray("hexagon", make_test_pattern("hexagon", kNone, with_space(xz)), 1, 0);
  check_against_povray("square", make_test_pattern("square", kNone, with_space(xz)), 1, 0);
  check_against_povray("triangular", make_test_pattern("triangular", kNone, with_space(xz)), 1, 0);
  check_against_povray("brick", make_test_pattern("brick", kNone, with_space(scaled(0.1))), 1, 0);
}

TEST_CASE("patterns: fractals against POV-Ray") {
  check_against_povray("mandel",
                       make_test_pattern("mandel", TestPatternArgs().set("iterations", {30}),
                                         with_space(translated(Vec3(-0.5, 0, 0)))),
                       1, 0);
  check_against_povray("julia",
                       make_test_pattern("julia", TestPatternArgs().set("complex", {0.353, 0.288}).set("iterations", {30})),
                       1, 0);
  check_against_povray("mandel3",
                       make_test_pattern("mandel", TestPatternArgs()
                                                       .set("iterations", {20})
                                                       .set("exponent", {3})
                                                       .set("interior", {1, 1})
                                                       .set("exterior", {1, 1})),
                       1, 0);
  TestPatternArgs magnet;
  magnet.set("type", {1}).set("first", {20}).set_word("form", "mandel");
  check_against_povray("magnet1",
                       make_test_pattern("magnet", magnet, with_space(scaled(0.7).then(translated(Vec3(1.3, 0, 0))))),
                       1, 0);
}

TEST_CASE("patterns: parameter errors") {
  CHECK_THROWS_WITH(make_test_pattern("brick", TestPatternArgs().set("brick_size", {1, 0, 1})),
                    "brick_size components must be greater than 0");
  CHECK_THROWS_WITH(make_test_pattern("mandel", TestPatternArgs().set("iterations", {20}).set("exponent", {40})),
                    "fractal exponent must be 2 to 33");
  CHECK_THROWS_WITH(make_test_pattern("mandel", TestPatternArgs().set("iterations", {0})),
                    "fractal iterations must be 1 to 1e9");
  CHECK_THROWS_WITH(make_test_pattern("julia", TestPatternArgs().set("iterations", {9}).set("interior", {7, 1})),
                    "interior type must be 0 to 6");
  CHECK_THROWS_WITH(make_test_pattern("magnet", TestPatternArgs().set("type", {3}).set("first", {9})),
                    "magnet type must be 1 or 2");
  CHECK_THROWS_WITH(make_test_pattern("gradient", TestPatternArgs().set("orientation", {0, 0, 0})),
                    "gradient needs a non-zero orientation vector");
  CHECK_THROWS_WITH(make_test_pattern("crackle", TestPatternArgs().set("metric", {0})),
                    "crackle metric must be greater than 0");
}
