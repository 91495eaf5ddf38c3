// slope { <dir> [, lo, hi] [altitude <a> [, lo, hi]] }: POV-Ray 3.7's braced form of the slope
// pattern gives the same pattern as the bare one (tests/reference has the bare form against
// POV-Ray; the braced form measured identical on a sphere, 64x64).
#include "tests/parser_test_util.h"

#include "core/thread_context.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser slope block: the braced form equals the bare one") {
  Scene s = load37(
      "sphere { 0, 1 pigment { slope { -y*3, 0, 0.5 altitude y } color_map { [0 rgb 0] [1 rgb 1] } } }\n"
      "sphere { 0, 1 pigment { slope -y*3, 0, 0.5 altitude y color_map { [0 rgb 0] [1 rgb 1] } } }\n"
      "sphere { 0, 1 normal { slope { x } 0.5 } }\n");
  const Vec3 points[] = {Vec3(0.3, 0.8, -0.52), Vec3(-0.6, -0.7, 0.39), Vec3(0.9, 0.1, -0.42)};
  for (const Vec3& p : points) {
    PatternPoint at;
    at.p = p;
    at.normal = p.normalized();
    ThreadContext ctx;
    const double braced = pigment_of(s, 0).eval(at, ctx).rgb[0];
    CHECK(braced == doctest::Approx(pigment_of(s, 1).eval(at, ctx).rgb[0]));
  }
  CHECK(prim(s, 2).texture->normal->amount == doctest::Approx(0.5));
  // The altitude's range inside the braces (slopemt_37.pov's form).
  CHECK_NOTHROW(load37("sphere { 0, 1 pigment { slope { -y*3, 0, 0.5 altitude y, 0.005, 0.4 } } }\n"));
  CHECK(error_of("sphere { 0, 1 pigment { slope { x ] } } }\n").find("expected '}' to close 'slope'") !=
        std::string::npos);
}
