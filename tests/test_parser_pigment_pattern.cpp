// pigment_pattern { PIGMENT }: the grey value of a pigment as a pattern, in pigments, normals
// and textures, against POV-Ray's renders (tests/reference/patterns, made by
// make_pattern_references.sh from the same bodies).
#include "tests/parser_test_util.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

// The pigment's red level at each pixel centre of the reference plane, compared with POV-Ray's.
LevelComparison compare_with_reference(const std::string& body, const std::string& name) {
  Scene s = load_scene_string("plane { z, 0 pigment { " + body + " } }\n", "t.pov");
  std::vector<double> ours;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) ours.push_back(pigment_at(pigment_of(s, 0), reference_pixel_point(i, j)).rgb[0]);
  return compare_levels(ours, read_reference(name));
}

const std::string kGrey = " color_map { [0 rgb 0] [1 rgb 1] }";

}  // namespace

TEST_CASE("parser pigment_pattern: POV-Ray's grey weights") {
  // Measured on POV-Ray 3.7: rgb <1,0,0>, <0,1,0>, <0,0,1> read back 76, 150 and 29 of 255.
  Scene s = load_scene_string("plane { z, 0 pigment { pigment_pattern { rgb <1, 0, 0> }" + kGrey + " } }\n"
                              "plane { z, 0 pigment { pigment_pattern { rgb <0, 1, 0> }" + kGrey + " } }\n"
                              "plane { z, 0 pigment { pigment_pattern { rgb <0, 0, 1> }" + kGrey + " } }\n",
                              "t.pov");
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0.3, 0.2, 0)).rgb[0] == doctest::Approx(0.297));
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0.3, 0.2, 0)).rgb[0] == doctest::Approx(0.589));
  CHECK(pigment_at(pigment_of(s, 2), Vec3(0.3, 0.2, 0)).rgb[0] == doctest::Approx(0.114));
}

TEST_CASE("parser pigment_pattern: against POV-Ray, the outer transforms moving the inner pigment") {
  const LevelComparison a = compare_with_reference(
      "pigment_pattern { checker rgb <1,0,0>, rgb <0,0.5,1> scale 0.5 }" + kGrey + " scale 1.3", "pigment_pattern");
  CHECK(a.max_levels <= 1);
  CHECK(a.differing == 0);
  const LevelComparison b = compare_with_reference(
      "pigment_pattern { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,1,1>] } }" + kGrey + " rotate 30*z",
      "pigment_pattern_map");
  CHECK(b.max_levels <= 1);
  CHECK(b.differing == 0);
}

TEST_CASE("parser pigment_pattern: in a normal with its amount, in a texture with a texture_map") {
  Scene s = load37("plane { z, 0 normal { pigment_pattern { checker rgb 0, rgb 1 } , 0.5 } }\n"
                   "plane { z, 0 texture { pigment_pattern { rgb 0.5 } texture_map { [0 pigment { rgb 0 }] [1 pigment { rgb 1 }] } } }\n");
  const Normal& n = *prim(s, 0).texture->normal;
  CHECK(n.kind == Normal::Kind::Pattern);
  CHECK(n.amount == doctest::Approx(0.5));
  CHECK(prim(s, 1).texture->kind == Texture::Kind::Map);
}
