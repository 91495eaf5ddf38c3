// The patterns defined by formulas (gradient, onion, spherical, ... the wave shapes) against
// their definitions at chosen points and against POV-Ray's renders pixel by pixel
// (tests/reference/patterns; gates: measured figure plus a small margin).
#include <doctest/doctest.h>

#include "core/thread_context.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

double value_at(const Pattern& p, const Vec3& pt) {
  ThreadContext ctx;
  PatternPoint at;
  at.p = pt;
  return p.value(at, ctx);
}

}  // namespace

TEST_CASE("patterns: formulas at chosen points") {
  const Pattern grad = make_test_pattern("gradient", TestPatternArgs().set("orientation", {0, 2, 0}), {});
  CHECK(value_at(grad, Vec3(5, 1.75, 3)) == doctest::Approx(0.75));  // the vector is normalised
  CHECK(value_at(grad, Vec3(0, -0.25, 0)) == doctest::Approx(0.75));  // no mirror below 0 (3.5+)
  CHECK(value_at(make_test_pattern("onion", kNone), Vec3(0, 1.2, 1.6)) == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(value_at(make_test_pattern("onion", kNone), Vec3(0.3, 0, 0.4)) == doctest::Approx(0.5));
  CHECK(value_at(make_test_pattern("spherical", kNone), Vec3(0.3, 0, 0.4)) == doctest::Approx(0.5));
  CHECK(value_at(make_test_pattern("cylindrical", kNone), Vec3(0.6, 9, 0)) == doctest::Approx(0.4));
  CHECK(value_at(make_test_pattern("planar", kNone), Vec3(9, -0.25, 9)) == doctest::Approx(0.75));
  CHECK(value_at(make_test_pattern("boxed", kNone), Vec3(0.1, -0.7, 0.2)) == doctest::Approx(0.3));
  CHECK(value_at(make_test_pattern("boxed", kNone), Vec3(3, 0, 0)) == 0);
  const double s = (std::sin(1.0) + std::sin(2.0) + std::sin(0.5)) / 3;
  CHECK(value_at(make_test_pattern("leopard", kNone), Vec3(1, 2, 0.5)) == doctest::Approx(s * s));
  // radial: 0 at +x, 0.25 at -z, 0.5 at -x, 0.75 at +z (r3_4).
  const Pattern radial = make_test_pattern("radial", kNone);
  CHECK(value_at(radial, Vec3(0, 0, -1)) == doctest::Approx(0.25));
  CHECK(value_at(radial, Vec3(-1, 5, 0)) == doctest::Approx(0.5));
  CHECK(value_at(radial, Vec3(0, 0, 1)) == doctest::Approx(0.75));
}

TEST_CASE("patterns: frequency, phase and the wave shapes") {
  PatternModifiers m;
  m.frequency = 2;
  m.phase = 0.3;
  const TestPatternArgs x = TestPatternArgs().set("orientation", {1, 0, 0});
  CHECK(value_at(make_test_pattern("gradient", x, m), Vec3(0.40625, 0, 0)) == doctest::Approx(0.1125));
  m = {};
  m.wave = WaveType::Triangle;
  CHECK(value_at(make_test_pattern("gradient", x, m), Vec3(0.8, 0, 0)) == doctest::Approx(0.4));
  m.wave = WaveType::Scallop;
  CHECK(value_at(make_test_pattern("gradient", x, m), Vec3(0.5, 0, 0)) == doctest::Approx(1.0));
  m.wave = WaveType::Poly;
  m.wave_exponent = 2;
  CHECK(value_at(make_test_pattern("gradient", x, m), Vec3(0.5, 0, 0)) == doctest::Approx(0.25));
  // marble's default wave is the triangle; ramp_wave overrides it.
  CHECK(value_at(make_test_pattern("marble", kNone), Vec3(0.75, 0, 0)) == doctest::Approx(0.5));
  m = {};
  m.wave = WaveType::Ramp;
  CHECK(value_at(make_test_pattern("marble", kNone, m), Vec3(0.75, 0, 0)) == doctest::Approx(0.75));
}

TEST_CASE("patterns: formulas against POV-Ray") {
  const TestPatternArgs x = TestPatternArgs().set("orientation", {1, 0, 0});
  check_against_povray("checker", make_test_pattern("checker", kNone, with_space(scaled(0.5))), 1, 0);
  check_against_povray("gradient_x", make_test_pattern("gradient", x), 1, 0);
  check_against_povray("gradient_diag",
                       make_test_pattern("gradient", TestPatternArgs().set("orientation", {1, 2, 0}), with_space(scaled(1.5))),
                       1, 0);
  check_against_povray("onion", make_test_pattern("onion", kNone), 1, 0);
  check_against_povray("spherical", make_test_pattern("spherical", kNone, with_space(scaled(2))), 1, 0);
  check_against_povray("cylindrical", make_test_pattern("cylindrical", kNone, with_space(scaled(2))), 1, 0);
  check_against_povray("planar", make_test_pattern("planar", kNone, with_space(scaled(2))), 1, 0);
  check_against_povray("boxed",
                       make_test_pattern("boxed", kNone, with_space(scaled(2).then(rotated(Vec3(0, 0, 30))))), 1, 0);
  check_against_povray("leopard", make_test_pattern("leopard", kNone, with_space(scaled(0.2))), 1, 0);
  PatternModifiers radial = with_space(rotated(Vec3(-90, 0, 0)));
  radial.frequency = 3;
  check_against_povray("radial", make_test_pattern("radial", kNone, radial), 1, 0);
  check_against_povray("marble", make_test_pattern("marble", kNone), 1, 0);
  check_against_povray("wood", make_test_pattern("wood", kNone), 1, 0);
  check_against_povray("spiral1", make_test_pattern("spiral1", TestPatternArgs().set("arms", {3})), 1, 0);
  // Any number of arms: the angle's quarter-turn start shifts the bands by arms / 4.
  check_against_povray("spiral1_5", make_test_pattern("spiral1", TestPatternArgs().set("arms", {5}), with_space(scaled(0.6))),
                       1, 0);
  // A fractional number of arms is truncated, as POV-Ray does (no seam).
  check_against_povray("spiral1_frac", make_test_pattern("spiral1", TestPatternArgs().set("arms", {2.5})), 1, 0);
  // spiral2: the rings' triangle plus the spiral's (a fit of POV-Ray's readback, arms 1-7, any z).
  check_against_povray("spiral2", make_test_pattern("spiral2", TestPatternArgs().set("arms", {3})), 1, 0);
  check_against_povray("spiral2_z",
                       make_test_pattern("spiral2", TestPatternArgs().set("arms", {2}),
                                         with_space(translated(Vec3(0, 0, 0.3)).then(scaled(0.7)))),
                       1, 0);
  check_against_povray("quilted", make_test_pattern("quilted", kNone), 1, 0);
  check_against_povray("quilted_controls",
                       make_test_pattern("quilted", TestPatternArgs().set("control0", {0.3}).set("control1", {0.8}),
                                         with_space(translated(Vec3(0, 0, 0.3)))),
                       1, 0);
}

TEST_CASE("patterns: wave shapes against POV-Ray") {
  const TestPatternArgs x = TestPatternArgs().set("orientation", {1, 0, 0});
  PatternModifiers m;
  m.wave = WaveType::Triangle;
  check_against_povray("wave_triangle", make_test_pattern("gradient", x, m), 1, 0);
  m.wave = WaveType::Sine;
  m.frequency = 0.5;
  check_against_povray("wave_sine", make_test_pattern("gradient", x, m), 1, 0);
  m = {};
  m.wave = WaveType::Scallop;
  m.phase = 0.2;
  check_against_povray("wave_scallop", make_test_pattern("gradient", x, m), 1, 0);
  m = {};
  m.wave = WaveType::Cubic;
  check_against_povray("wave_cubic", make_test_pattern("gradient", x, m), 1, 0);
  m.wave = WaveType::Poly;
  m.wave_exponent = 2.5;
  check_against_povray("wave_poly", make_test_pattern("gradient", x, m), 1, 0);
}
