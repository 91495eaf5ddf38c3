// The noise patterns against POV-Ray's 64x64 renders of the same plane (tests/reference/patterns).
// Noise generators 1, 2 and 3 and the vector noise are POV-Ray's own (measured lattice tables,
// tools/measure_noise): bozo, its turbulence, dents, granite, wrinkles, agate and marble's and
// wood's turbulence are gated pixel by pixel (largest level difference, differing pixels). The patterns
// whose formula on top of the noise is not measured yet are gated on the statistics
// of their values: mean and spread in levels, and the histogram distance (half the L1
// distance of 16-bin histograms). Gates: measured plus about 4 levels and 0.05 (figures and
// PSNR in the case messages).
#include <doctest/doctest.h>

#include "core/texture/noise.h"
#include "core/texture/patterns/crackle_points.h"
#include "core/thread_context.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

PatternModifiers generator(int g) {
  PatternModifiers m;
  m.noise_generator = g;
  return m;
}

}  // namespace

TEST_CASE("patterns: noise ranges") {
  Turbulence t;
  for (int g = 1; g <= 3; ++g) {
    double lo = 1, hi = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec3 p(i * 0.0731, i * 0.0417 - 300, std::sin(i * 0.3) * 40);
      const double n = noise::noise(p, g);
      lo = std::min(lo, n), hi = std::max(hi, n);
      CHECK_MESSAGE(noise::dnoise(p, g).cwiseAbs().maxCoeff() <= 2.5, "dnoise out of range");
    }
    CHECK(lo >= 0);
    CHECK(hi <= 1);
    CHECK(hi - lo > 0.5);  // not flat
  }
  // Far coordinates keep working (no overflow in the lattice index).
  CHECK(std::isfinite(noise::noise(Vec3(1e15, -3e17, 7e12), 2)));
  CHECK(noise::turbulate(Vec3(1, 2, 3), t, 2) == Vec3(1, 2, 3));  // no amount: no motion
}

TEST_CASE("patterns: noise generators 1 and 2 and turbulence are POV-Ray's pixel for pixel") {
  check_against_povray("bozo", make_test_pattern("bozo", kNone), 1, 4);
  check_against_povray("bozo_1", make_test_pattern("bozo", kNone, generator(1)), 1, 4);
  PatternModifiers turb;
  turb.turbulence.amount = Vec3::Constant(0.6);
  check_against_povray("bozo_turb", make_test_pattern("bozo", kNone, turb), 1, 4);
  check_against_povray("dents", make_test_pattern("dents", kNone), 1, 4);
  PatternModifiers s2;
  s2.space = scaled(2);
  check_against_povray("granite", make_test_pattern("granite", kNone, s2), 1, 4);
  check_against_povray("wrinkles", make_test_pattern("wrinkles", kNone), 1, 4);
  PatternModifiers marble;
  marble.turbulence.amount = Vec3::Constant(0.8);
  check_against_povray("marble_turb", make_test_pattern("marble", kNone, marble), 1, 4);
}

TEST_CASE("patterns: noise generator 3, wood's and agate's turbulence are POV-Ray's pixel for pixel") {
  check_against_povray("bozo_3", make_test_pattern("bozo", kNone, generator(3)), 1, 4);
  PatternModifiers wood;
  wood.turbulence.amount = Vec3::Constant(0.1);
  wood.space = scaled(0.5);
  check_against_povray("wood_turb", make_test_pattern("wood", kNone, wood), 1, 4);
  check_against_povray("agate", make_test_pattern("agate", kNone), 1, 4);
}

// Feature points read back exactly from POV-Ray 3.7 (tools/measure_crackle/rule.py points):
// the fractions are whole numbers / 2^32, so they must agree to the last bit.
TEST_CASE("patterns: crackle's feature points are POV-Ray's to the bit") {
  struct Measured {
    int64_t x, y, z;
    uint32_t fraction[3];
  };
  const Measured measured[] = {
      {0, 0, 0, {3057238962u, 1875425985u, 1530721995u}},
      {1, 0, 0, {2926038256u, 2624047458u, 338625410u}},
      {-4097, -3, 100000, {936276241u, 1659295594u, 2455070843u}},
      {-4096, -3, 100000, {2563321948u, 4072096018u, 1553950434u}},
      {4095, 4096, -1, {3317287620u, 1611064790u, 979374201u}},
      {4096, 4096, -1, {3540091169u, 4013553601u, 2934740932u}},
  };
  for (const Measured& m : measured) {
    const Vec3 p = crackle::feature_point(m.x, m.y, m.z);
    const Vec3 cube(double(m.x), double(m.y), double(m.z));
    for (int k = 0; k < 3; ++k) CHECK((p[k] - cube[k]) * 4294967296.0 == double(m.fraction[k]));
    CHECK(crackle::cell_value(m.x, m.y, m.z) * 4294967296.0 == double(m.fraction[0]));  // cells: the x fraction
  }
  // The period is 4096 along each axis, negative cubes included.
  CHECK(crackle::feature_point(-5, 7, 9) + Vec3(4096, -8192, 4096) == crackle::feature_point(4091, -8185, 4105));
}

TEST_CASE("patterns: crackle and cells are POV-Ray's pixel for pixel") {
  // POV-Ray's feature points (core/texture/patterns/crackle_points.h, measured); crackle solid
  // is the noise at the closest point.
  check_against_povray("crackle", make_test_pattern("crackle", kNone), 1, 4);
  check_against_povray("crackle_form", make_test_pattern("crackle", TestPatternArgs().set("form", {1, 0, 0})), 1, 4);
  check_against_povray("crackle_solid", make_test_pattern("crackle", TestPatternArgs().set("solid", {1})), 1, 4);
  PatternModifiers cells;
  cells.space = scaled(0.25);
  check_against_povray("cells", make_test_pattern("cells", kNone, cells), 1, 4);
}

TEST_CASE("patterns: noise patterns against POV-Ray's statistics") {
  PatternModifiers half;
  half.space = scaled(0.5);
  check_stats_against_povray("ripples", make_test_pattern("ripples", kNone, half), 4, 8, 0.15);
  check_stats_against_povray("waves", make_test_pattern("waves", kNone, half), 13, 6, 0.21);
}
