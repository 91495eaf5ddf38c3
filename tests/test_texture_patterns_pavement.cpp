// pavement against POV-Ray's renders pixel by pixel (tests/reference/patterns/pavement*.png,
// rendered on the x-y plane through `rotate x*-90`), and its parameters' ranges.
#include <doctest/doctest.h>

#include <cmath>

#include "core/thread_context.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

Pattern pavement_pattern(int sides, int tiles, int pattern, double scale) {
  PatternModifiers m;
  m.space = rotated(Vec3(-90, 0, 0)).then(scaled(scale)).then(translated(Vec3(0.05, 0.1, 0)));
  TestPatternArgs args;
  args.set("number_of_sides", {double(sides)})
      .set("number_of_tiles", {double(tiles)})
      .set("pattern", {double(pattern)});
  return make_test_pattern("pavement", args, m);
}

Pattern pavement_from(TestPatternArgs args) { return make_test_pattern("pavement", args); }

double pavement_value_at(const Pattern& p, const Vec3& pt) {
  ThreadContext ctx;
  PatternPoint at;
  at.p = pt;
  return p.value(at, ctx);
}

const double kPavementTriangleInradius = std::sqrt(3.0) / 6;

}  // namespace

TEST_CASE("patterns: pavement against POV-Ray") {
  check_against_povray("pavement_3_1", pavement_pattern(3, 1, 1, 0.7), 1, 0);
  check_against_povray("pavement_3_2", pavement_pattern(3, 2, 1, 0.6), 1, 0);  // rhombi
  check_against_povray("pavement_3_3", pavement_pattern(3, 3, 1, 0.5), 1, 0);  // trapezoids
  check_against_povray("pavement_4_1", pavement_pattern(4, 1, 1, 0.7), 1, 0);
  check_against_povray("pavement_4_2", pavement_pattern(4, 2, 1, 0.6), 1, 0);
  check_against_povray("pavement_4_3_1", pavement_pattern(4, 3, 1, 0.5), 1, 0);
  check_against_povray("pavement_4_3_2", pavement_pattern(4, 3, 2, 0.5), 1,
                       0);                          // L trominoes: concave corners
  for (int pattern = 1; pattern <= 5; ++pattern) {  // tetrominoes I, L, T, O, S
    CAPTURE(pattern);
    check_against_povray("pavement_4_4_" + std::to_string(pattern), pavement_pattern(4, 4, pattern, 0.4), 1,
                         0);
  }
  check_against_povray("pavement_6_1", pavement_pattern(6, 1, 1, 0.6), 1, 0);
  check_against_povray("pavement_6_2", pavement_pattern(6, 2, 1, 0.5), 1,
                       0);  // concave corners of 240 degrees
}

TEST_CASE("patterns: pavement parameters") {
  // The defaults are triangles, one per tile (measured: `pavement` renders as number_of_sides 3).
  const Pattern triangles = pavement_from(TestPatternArgs());
  // A triangle's centre, then a point 0.01 above its base.
  CHECK(pavement_value_at(triangles, Vec3(0.5, 0, kPavementTriangleInradius)) == doctest::Approx(0));
  CHECK(pavement_value_at(triangles, Vec3(0.5, 0, 0.01)) ==
        doctest::Approx(1 - 0.01 / kPavementTriangleInradius));
  auto sides = [](double s) { return TestPatternArgs().set("number_of_sides", {s}); };
  CHECK_THROWS_WITH(pavement_from(sides(5)), "number_of_sides must be 3, 4 or 6");
  CHECK_THROWS_WITH(pavement_from(sides(4).set("number_of_tiles", {7})),
                    "number_of_tiles must be between 1 and 6 for number_of_sides 4");
  CHECK_THROWS_WITH(pavement_from(sides(6).set("number_of_tiles", {6})),
                    "number_of_tiles must be between 1 and 5 for number_of_sides 6");
  CHECK_THROWS_WITH(pavement_from(sides(4).set("number_of_tiles", {3}).set("pattern", {3})),
                    "pattern must be between 1 and 2 for number_of_sides 4 number_of_tiles 3");
  CHECK_THROWS_WITH(pavement_from(sides(4).set("exterior", {1})),
                    "exterior 1 is not supported yet (only the default pointy corners, 0, are)");
  CHECK_THROWS_WITH(
      pavement_from(sides(4).set("number_of_tiles", {5})),
      "number_of_sides 4 number_of_tiles 5 pattern 1 is not supported yet (triangles 1 to 3, squares 1 "
      "to 4 and hexagons 1 and 2 are)");
}
