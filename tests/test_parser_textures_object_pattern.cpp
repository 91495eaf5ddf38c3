// The object pattern (pigment { object { OBJECT A, B } }): entries, defaults, the object in
// pattern space, and its errors.
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser textures: the object pattern picks its entries by the object's inside") {
  Scene s = load37(R"(
#declare Ball = sphere { 0, 1 };
plane { y, 0 pigment { object { Ball rgb <1, 0, 0>, rgb <0, 0, 1> } } }
plane { y, 0 pigment { object { box { -1, 1 } } } }
plane { y, 0 pigment { object { sphere { 0, 1 } pigment { rgb 0.5 } pigment { checker rgb 1, rgb 0 } } scale 2 } }
)");
  const Pigment& by_name = pigment_of(s, 0);
  CHECK(by_name.kind == Pigment::Kind::List);
  CHECK(pigment_at(by_name, Vec3(2, 0, 0)).rgb.isApprox(RGB(1, 0, 0)));    // outside: the first entry
  CHECK(pigment_at(by_name, Vec3(0.5, 0, 0)).rgb.isApprox(RGB(0, 0, 1)));  // inside: the second
  // No entries: POV-Ray's blue outside, green inside (measured).
  const Pigment& defaults = pigment_of(s, 1);
  CHECK(pigment_at(defaults, Vec3(1.5, 0, 0)).rgb.isApprox(RGB(0, 0, 1)));
  CHECK(pigment_at(defaults, Vec3(0.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 1, 0)));
  // scale 2 moves the object with the pattern: a sphere of radius 2 now.
  const Pigment& scaled = pigment_of(s, 2);
  CHECK(pigment_at(scaled, Vec3(1.5, 0.1, 0.1)).rgb.isApprox(RGB(1, 1, 1)));  // the checker, scaled too
  CHECK(pigment_at(scaled, Vec3(2.5, 0, 0)).rgb.isApprox(RGB(0.5, 0.5, 0.5)));
}

TEST_CASE("parser textures: the object pattern's errors") {
  CHECK(error_line37("#declare C = rgb 1;\nplane { y, 0 pigment { object { C rgb 0, rgb 1 } } }") ==
        "scene.pss:4:33: error: the object pattern needs an object identifier, found a colour");
  CHECK(error_line37("plane { y, 0 pigment { object { } } }") ==
        "scene.pss:3:24: error: the object pattern needs an object identifier or an object");
  CHECK(error_line37("plane { y, 0 pigment { object { sphere { 0, 1 } rgb 0, rgb 1, rgb 0.5 } } }") ==
        "scene.pss:3:63: error: the object pattern takes two entries (outside, inside)");
  CHECK(error_line37("plane { y, 0 normal { object { sphere { 0, 1 } normal { bumps } } } }") ==
        "scene.pss:3:23: error: the object pattern of a normal needs two 'normal { }' entries");
  CHECK(error_line37("plane { y, 0 normal { object { sphere { 0, 1 } rgb 1, rgb 0 } } }") ==
        "scene.pss:3:48: error: the object pattern of a normal takes 'normal { }' entries");
  CHECK(error_line37("plane { y, 0 pigment { tiling 0 } }") ==
        "scene.pss:3:24: error: tiling: tiling number must be between 1 and 27");
}
