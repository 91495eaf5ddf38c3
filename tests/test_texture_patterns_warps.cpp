// warp { } against POV-Ray's renders (tests/reference/patterns): repeat with offset and
// flip, the order of warps and transforms, the planar warp.
#include <doctest/doctest.h>

#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

const TestPatternArgs kX = TestPatternArgs().set("orientation", {1, 0, 0});
const TestPatternArgs kY = TestPatternArgs().set("orientation", {0, 1, 0});

Pattern warped(const TestPatternArgs& args, std::vector<Warp> warps, const Transform& after = Transform()) {
  PatternModifiers m;
  m.warps = std::move(warps);
  m.space = after;
  return make_test_pattern("gradient", args, m);
}

Warp transform_warp(const Transform& t) {
  Warp w;
  w.kind = Warp::Kind::Transform;
  w.transform = t;
  return w;
}

}  // namespace

TEST_CASE("patterns: repeat warp and the order of warps and transforms against POV-Ray") {
  Warp rep;
  rep.kind = Warp::Kind::Repeat;
  rep.direction = Vec3(0.75, 0, 0);
  rep.offset = Vec3(0, 0.3, 0);
  rep.flip = Vec3(1, 0, 0);
  check_against_povray("warp_repeat", warped(kX, {rep}), 1, 0);
  // gradient x scale 2 warp { repeat x } translate 0.25*x
  Warp unit;
  unit.kind = Warp::Kind::Repeat;
  unit.direction = Vec3(1, 0, 0);
  check_against_povray("warp_order", warped(kX, {transform_warp(scaled(2)), unit}, translated(Vec3(0.25, 0, 0))), 1,
                       0);
}

TEST_CASE("patterns: planar warp against POV-Ray") {
  Warp pl;
  pl.kind = Warp::Kind::Planar;
  pl.orientation = Vec3(0, 0, 1);
  pl.plane_distance = 0.5;
  check_against_povray("warp_planar", warped(kY, {pl}), 1, 0);
}
