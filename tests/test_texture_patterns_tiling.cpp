// tiling N against POV-Ray's renders pixel by pixel (tests/reference/patterns/tiling*.png,
// rendered on the x-y plane through `rotate x*-90`), and its number's range.
#include <doctest/doctest.h>

#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

Pattern tiling(int number, const Transform& space) {
  PatternModifiers m;
  m.space = rotated(Vec3(-90, 0, 0)).then(space);
  return make_test_pattern("tiling", TestPatternArgs().set("number", {double(number)}), m);
}

}  // namespace

TEST_CASE("patterns: tiling against POV-Ray") {
  check_against_povray("tiling1", tiling(1, scaled(0.7)), 1, 0);
  check_against_povray("tiling2", tiling(2, scaled(0.6)), 1, 0);
  check_against_povray("tiling3", tiling(3, scaled(0.8).then(translated(Vec3(0.1, 0.2, 0)))), 1, 0);
  check_against_povray("tiling4", tiling(4, scaled(0.6)), 1, 0);
  check_against_povray("tiling5", tiling(5, scaled(0.7)), 1, 0);
  check_against_povray("tiling6", tiling(6, scaled(0.5).then(translated(Vec3(0.3, 0, 0)))), 1, 0);
}

TEST_CASE("patterns: tiling numbers") {
  CHECK_THROWS_WITH(tiling(0, Transform{}), "tiling number must be between 1 and 27");
  CHECK_THROWS_WITH(tiling(28, Transform{}), "tiling number must be between 1 and 27");
  CHECK_THROWS_WITH(tiling(7, Transform{}), "tiling 7 is not supported yet (tilings 1 to 6 are)");
}
