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

// The polygon tilings (tiling_tables.cpp), each off the pixel grid a little so that no pixel
// centre falls on a shared edge, where POV-Ray's choice of tile is not measured.
TEST_CASE("patterns: tilings 7 to 24 against POV-Ray") {
  const Vec3 offset(0.05, 0.1, 0);
  const std::vector<std::pair<int, double>> cases = {
      {7, 0.6},  {8, 0.7},  {9, 0.6},  {10, 0.7}, {11, 0.5}, {12, 0.5}, {13, 0.6}, {14, 0.6}, {15, 0.5},
      {16, 0.6}, {17, 0.6}, {18, 0.5}, {19, 0.6}, {20, 0.6}, {21, 0.5}, {22, 0.4}, {23, 0.4}, {24, 0.4}};
  for (auto [number, scale] : cases) {
    CAPTURE(number);
    const Pattern p = tiling(number, scaled(scale).then(translated(offset)));
    check_against_povray("tiling" + std::to_string(number), p, 1, 0);
  }
}

TEST_CASE("patterns: tiling numbers") {
  CHECK_THROWS_WITH(tiling(0, Transform{}), "tiling number must be between 1 and 27");
  CHECK_THROWS_WITH(tiling(28, Transform{}), "tiling number must be between 1 and 27");
  CHECK_THROWS_WITH(tiling(25, Transform{}), "tiling 25 is not supported yet (tilings 1 to 24 are)");
}
