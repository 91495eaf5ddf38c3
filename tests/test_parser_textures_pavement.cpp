// tiling N and pavement's keywords (number_of_sides, number_of_tiles, pattern, exterior,
// interior, form) through the parser, and their located errors.
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser textures: pavement and tiling keywords") {
  Scene s = load37(R"(
plane { y, 0 pigment { pavement number_of_sides 4 number_of_tiles 3 pattern 2 exterior 0 interior 0 form 0
                       color_map { [0 rgb 0] [1 rgb 1] } } }
plane { y, 0 pigment { tiling 22 color_map { [0 rgb 0] [1 rgb 1] } } }
)");
  // The L tromino from <0, 0, 0> to <2, 0, 2>: its middle square's centre is half a side from
  // the outline, its concave corner's diagonal a quarter side from both edges.
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0.5, 0, 1.5)).rgb.isApprox(RGB(0, 0, 0)));
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0.75, 0, 1.25)).rgb.isApprox(RGB(0.5, 0.5, 0.5)));
  // tiling 22's up triangle has its centroid at <0, 0, 1/2 + sqrt3/6>: value 0.
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0, 0, 0.5 + std::sqrt(3.0) / 6)).rgb.isApprox(RGB(0, 0, 0)));
}

TEST_CASE("parser textures: pavement and tiling errors") {
  CHECK(error_line37("plane { y, 0 pigment { pavement number_of_sides 5 } }") ==
        "scene.pss:3:24: error: pavement: number_of_sides must be 3, 4 or 6");
  CHECK(error_line37("plane { y, 0 pigment { pavement number_of_sides 4 number_of_tiles 7 } }") ==
        "scene.pss:3:24: error: pavement: number_of_tiles must be between 1 and 6 for number_of_sides 4");
  CHECK(error_line37("plane { y, 0 pigment { pavement number_of_sides 4 number_of_tiles 3 pattern 3 } }") ==
        "scene.pss:3:24: error: pavement: pattern must be between 1 and 2 for number_of_sides 4 "
        "number_of_tiles 3");
  CHECK(error_line37("plane { y, 0 pigment { pavement form 2 } }") ==
        "scene.pss:3:24: error: pavement: form 2 is not supported yet (only the default pointy corners, 0, "
        "are)");
  CHECK(error_line37("plane { y, 0 pigment { tiling 28 } }") ==
        "scene.pss:3:24: error: tiling: tiling number must be between 1 and 27");
  CHECK(error_line37("plane { y, 0 pigment { tiling 26 } }") ==
        "scene.pss:3:24: error: tiling: tiling 26 is not supported yet (tilings 1 to 24 are)");
}
