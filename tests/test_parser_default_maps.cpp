// The patterns' own default colour maps (parser/texture/pattern_registry.cpp) against POV-Ray 3.7's
// colour renders of `pigment { P }` without a map (tests/reference/patterns/colour_cases.txt).
#include <algorithm>

#include "tests/parser_test_util.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

// The largest channel difference, in 16-bit levels, and how many pixels differ by more than
// `tolerance` levels.
struct ColourComparison {
  double max_levels = 0;
  int differing = 0;
};

ColourComparison compare_with_povray(const std::string& scene, const std::string& reference,
                                     double tolerance) {
  const Scene s = load37(scene);
  REQUIRE(prim(s).texture);
  const Pigment& pigment = *prim(s).texture->pigment;
  const std::vector<RGB> pov = read_colour_reference(reference);
  ColourComparison c;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const RGB ours = pigment_at(pigment, reference_pixel_point(i, j)).rgb;
      const double d = (ours - pov[size_t(j) * 64 + size_t(i)]).cwiseAbs().maxCoeff() * 65535.0;
      c.max_levels = std::max(c.max_levels, d);
      if (d > tolerance) ++c.differing;
    }
  MESSAGE(reference << ": max " << c.max_levels << " levels, " << c.differing << " of 4096 pixels differ");
  return c;
}

}  // namespace

TEST_CASE("parser default maps: pigment { wood } and { radial } render POV-Ray's colours") {
  // Within 4 of 65535 levels (measured: wood 0.3, radial 2.5, POV-Ray's single-precision
  // colours); radial's breakpoints at 1/3 and 2/3 instead of 0.333 and 0.666 would be ~40 off.
  const ColourComparison wood = compare_with_povray("plane { z, 0 pigment { wood } }", "default_map_wood", 4);
  CHECK(wood.differing == 0);
  const ColourComparison radial =
      compare_with_povray("plane { z, 0 pigment { radial rotate x*-90 } }", "default_map_radial", 4);
  CHECK(radial.differing == 0);
}
