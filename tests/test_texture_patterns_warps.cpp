// warp { } against POV-Ray's renders (tests/reference/patterns): repeat with offset and
// flip, the order of warps and transforms, black holes, the mapping warps.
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

TEST_CASE("patterns: black hole warps against POV-Ray") {
  Warp bh;
  bh.kind = Warp::Kind::BlackHole;
  bh.center = Vec3(0.5, 0.3, 0);
  bh.radius = 1.2;
  bh.falloff = 1.5;
  bh.strength = 0.8;
  check_against_povray("warp_black_hole", warped(kX, {bh}), 1, 0);
  Warp inv;
  inv.kind = Warp::Kind::BlackHole;
  inv.radius = 1.5;
  inv.inverse = true;
  check_against_povray("warp_black_hole_inverse", warped(kY, {inv}), 1, 0);
}

TEST_CASE("patterns: mapping warps against POV-Ray") {
  Warp cyl;
  cyl.kind = Warp::Kind::Cylindrical;
  cyl.orientation = Vec3(0, 1, 0);
  cyl.dist_exp = 1;
  check_against_povray("warp_cylindrical", warped(kX, {cyl}), 1, 0);
  Warp cylx;
  cylx.kind = Warp::Kind::Cylindrical;
  cylx.orientation = Vec3(1, 0, 0);
  check_against_povray("warp_cylindrical_x", warped(kX, {cylx}), 1, 0);
  Warp sph;
  sph.kind = Warp::Kind::Spherical;
  sph.orientation = Vec3(0, 1, 0);
  check_against_povray("warp_spherical", warped(kY, {sph}), 1, 0);
  Warp sphe;
  sphe.kind = Warp::Kind::Spherical;
  sphe.dist_exp = 1;
  check_against_povray("warp_spherical_exp", warped(kY, {sphe}), 1, 0);
  Warp tor;
  tor.kind = Warp::Kind::Toroidal;
  check_against_povray("warp_toroidal", warped(kX, {tor}), 1, 0);
  Warp tore;
  tore.kind = Warp::Kind::Toroidal;
  tore.dist_exp = 1;
  tore.major_radius = 0.5;
  check_against_povray("warp_toroidal_exp", warped(kY, {tore}, translated(Vec3(0, 0, 0.3))), 1, 0);
}

TEST_CASE("patterns: planar warp against POV-Ray") {
  Warp pl;
  pl.kind = Warp::Kind::Planar;
  pl.orientation = Vec3(0, 0, 1);
  pl.plane_distance = 0.5;
  check_against_povray("warp_planar", warped(kY, {pl}), 1, 0);
}
