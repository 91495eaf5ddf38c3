// slope and aoi against POV-Ray's renders of a sphere of radius 2 filling the view
// (sphere_cases.txt in tests/reference/patterns). Pixels within 0.1 of the silhouette are
// left out (there the hit point moves fastest and the background shows).
#include <doctest/doctest.h>

#include <cmath>

#include "core/thread_context.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

void check_on_sphere(const std::string& name, const Pattern& p, double max_levels, int max_differing) {
  const std::vector<double> ref = read_reference(name);
  ThreadContext ctx;
  double worst = 0;
  int differing = 0, compared = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const Vec3 xy = reference_pixel_point(i, j);
      const double r2 = xy.squaredNorm();
      if (r2 > 1.9 * 1.9) continue;
      PatternPoint at;
      at.p = Vec3(xy.x(), xy.y(), -std::sqrt(4 - r2));
      at.normal = at.p / 2;
      at.ray_dir = Vec3(0, 0, 1);
      const double d = std::fabs(p.value(at, ctx) - ref[size_t(j) * 64 + size_t(i)]) * 255;
      worst = std::max(worst, d);
      differing += d > 0.5;
      ++compared;
    }
  MESSAGE(name << ": max " << worst << " levels, " << differing << " of " << compared << " pixels differ");
  CHECK(worst <= max_levels);
  CHECK(differing <= max_differing);
}

}  // namespace

TEST_CASE("patterns: slope and aoi against POV-Ray") {
  check_on_sphere("slope_y", make_test_pattern("slope", TestPatternArgs().set("direction", {0, 1, 0})), 1, 0);
  check_on_sphere("slope_range",
                  make_test_pattern("slope", TestPatternArgs().set("direction", {1, 1, 0}).set("lo_slope", {0.2}).set("hi_slope", {0.8})),
                  1, 0);
  check_on_sphere("slope_altitude",
                  make_test_pattern("slope", TestPatternArgs().set("direction", {0, 1, 0}).set("altitude", {0, 1, 0, -2, 2})), 1,
                  0);
  check_on_sphere("aoi", make_test_pattern("aoi", TestPatternArgs()), 1, 0);
  CHECK_THROWS_WITH(make_test_pattern("slope", TestPatternArgs().set("direction", {0, 1, 0}).set("altitude", {0, 1})),
                    "slope altitude needs a vector, optionally followed by two numbers");
}
