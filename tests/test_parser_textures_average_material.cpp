// Average of textures, material_map, function images, a finish (pigment, normal) on a layered
// texture identifier, global_settings number_of_waves and hf_gray_16; and their errors, with
// their exact messages.
#include "tests/parser_test_util.h"

#include "core/texture/patterns/patterns.h"

using namespace pss;
using namespace pss::test;

namespace {

const std::string kColors = "\"tests/reference/scenes/maps/colors8.png\"";
const std::string kPalette = "\"tests/reference/scenes/maps/palette4.png\"";

std::string error_line(const std::string& text) {
  const std::string e = error_of(scene37(text), "t.pss");
  return e.substr(0, e.find('\n'));
}

const Texture& texture_of(const Scene& s, size_t i) {
  const Primitive& p = prim(s, i);
  REQUIRE(p.texture);
  return *p.texture;
}

// The plain texture a list texture (material_map) picks at a world point.
const Texture& picked(const Texture& t, const Vec3& world) {
  ThreadContext ctx;
  PatternPoint at;
  at.p = world;
  REQUIRE(t.kind == Texture::Kind::List);
  const int i = t.pattern.index(at, ctx);
  REQUIRE(i >= 0);
  REQUIRE(size_t(i) < t.list.size());
  return *t.list[size_t(i)];
}

RGB red_of(const Texture& t) { return pigment_at(*t.pigment, Vec3::Zero()).rgb; }

}  // namespace

TEST_CASE("parser textures: average of a texture_map's textures, by weight") {
  Scene s = load37(R"(
#declare A = texture { pigment { rgb <1, 0, 0> } finish { ambient 1 } }
plane { z, 0 texture { average texture_map { [1 A] [3 pigment { rgb <0, 1, 0> }] } } }
plane { z, 0 texture { average texture_map { [A] [pigment { rgb 1 }] } scale 2 } }
)");
  const Texture& t = texture_of(s, 0);
  REQUIRE(t.kind == Texture::Kind::Average);
  REQUIRE(t.textures.entries.size() == 2);
  CHECK(t.textures.entries[0].value == 1);
  CHECK(t.textures.entries[1].value == 3);
  CHECK(t.textures.entries[0].item->finish.ambient.isApprox(RGB::Ones()));
  const Texture& u = texture_of(s, 1);
  REQUIRE(u.kind == Texture::Kind::Average);
  CHECK(u.textures.entries[0].value == 1);  // weights default to 1
  CHECK(u.opaque());
  CHECK(error_line("plane { z, 0 texture { average } }") ==
        "t.pss:3:24: error: 'average' needs a texture_map (the textures and their weights)");
}

TEST_CASE("parser textures: material_map picks a texture by palette index or red value") {
  // Measured on POV-Ray 3.7 (38_average_material): a palette index past the textures picks
  // the last one; a red value is taken modulo their number.
  Scene s = load37("plane { z, 0 texture { material_map { png " + kPalette +
                   " texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 1, 0> } }"
                   " texture { pigment { rgb <0, 0, 1> } } } } }\n"
                   "plane { z, 0 texture { material_map { " + kColors +
                   " texture { pigment { rgb 0 } } texture { pigment { rgb 1 } } } scale 2 } }\n"
                   "plane { z, 0 texture { material_map { png " + kPalette +
                   " once texture { pigment { rgb 0.5 } } texture { pigment { rgb 1 } } } } }\n");
  // palette4.png: index (x + y) % 4 with row 0 at the top; 4 x 4 over the unit square.
  const Texture& t = texture_of(s, 0);
  CHECK(t.list.size() == 3);
  CHECK(red_of(picked(t, Vec3(0.1, 0.9, 0))).isApprox(RGB(1, 0, 0)));    // index 0
  CHECK(red_of(picked(t, Vec3(0.3, 0.9, 0))).isApprox(RGB(0, 1, 0)));    // index 1
  CHECK(red_of(picked(t, Vec3(0.6, 0.9, 0))).isApprox(RGB(0, 0, 1)));    // index 2
  CHECK(red_of(picked(t, Vec3(0.9, 0.9, 0))).isApprox(RGB(0, 0, 1)));    // index 3: the last texture
  CHECK(red_of(picked(t, Vec3(0.9, 0.6, 0))).isApprox(RGB(1, 0, 0)));    // row 1: (3 + 1) % 4 = 0
  // colors8.png has no palette: the red value 32 col + 16 (even) modulo 2 is texture 0; the
  // texture's scale moves the image (2 units a side).
  const Texture& c = texture_of(s, 1);
  CHECK(red_of(picked(c, Vec3(0.1, 1.9, 0))).isApprox(RGB::Zero()));
  // once: off the image, the first texture.
  CHECK(red_of(picked(texture_of(s, 2), Vec3(1.5, 0.5, 0))).isApprox(RGB::Constant(0.5)));
  CHECK(red_of(picked(texture_of(s, 2), Vec3(0.3, 0.9, 0))).isApprox(RGB::Ones()));
  CHECK(error_line("plane { z, 0 texture { material_map { png " + kPalette + " } } }") ==
        "t.pss:3:24: error: a material_map needs its textures (one 'texture { }' per index)");
  CHECK(error_line("plane { z, 0 texture { material_map { png " + kPalette + " use_alpha texture { } } } }") ==
        "t.pss:3:86: error: 'use_alpha' is not allowed inside 'material_map'");
  CHECK(error_line("plane { z, 0 pigment { image_map { png " + kPalette + " texture { } } } }") ==
        "t.pss:3:83: error: 'texture' is not allowed inside 'image_map'");
}

TEST_CASE("parser textures: pigment, normal and finish edit a layered texture's top layer") {
  // Measured on POV-Ray 3.7: texture { L finish { ambient 1 diffuse 0 } } with L two layers
  // lights only the top one so; the lower keeps its finish.
  Scene s = load37(R"(
#declare L = texture { pigment { rgb <1, 0, 0> } finish { diffuse 0.5 } } texture { pigment { rgbt <0, 0, 1, 0.5> } }
plane { z, 0 texture { L finish { ambient 1 diffuse 0 } pigment { rgbt <0, 1, 0, 0.5> } } }
)");
  const Texture& t = texture_of(s, 0);
  REQUIRE(t.kind == Texture::Kind::Layered);
  REQUIRE(t.list.size() == 2);
  CHECK(t.list[1]->finish.diffuse == 0);
  CHECK(t.list[1]->finish.ambient.isApprox(RGB::Ones()));
  CHECK(red_of(*t.list[1]).isApprox(RGB(0, 1, 0)));
  CHECK(t.list[0]->finish.diffuse == 0.5);
  CHECK(red_of(*t.list[0]).isApprox(RGB(1, 0, 0)));
  // A pattern texture takes none (POV-Ray: "No matching } in 'texture', finish found").
  CHECK(error_line("#declare C = texture { checker texture { } texture { } }\n"
                   "plane { z, 0 texture { C finish { ambient 1 } } }") ==
        "t.pss:4:26: error: 'finish' cannot edit a texture made of other textures (a pattern)");
}

TEST_CASE("parser textures: number_of_waves sets the wave centres of ripples and waves") {
  // One centre: the waves pattern is 0.5 + 0.5 cos(2 pi d) around it, so its value is 1 at
  // the centre and 0 half a unit away along any direction.
  Scene s = load37(R"(
global_settings { number_of_waves 1 }
plane { z, 0 pigment { waves } }
)");
  const Pigment& p = pigment_of(s, 0);
  ThreadContext ctx;
  PatternPoint at;
  double lo = 1, hi = 0;
  for (int i = 0; i < 400; ++i) {  // a grid over the unit square finds both extremes
    at.p = Vec3((i % 20) / 19.0, (i / 20) / 19.0, 0.5);
    const double v = p.pattern.value(at, ctx);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  CHECK(hi - lo > 0.5);  // one centre: full swings (ten average out to far less)
  Scene w = load_scene_string(scene37("global_settings { number_of_waves 0 }\n"), "t.pss");
  REQUIRE(w.warnings.size() == 1);
  CHECK(w.warnings[0] == "t.pss:3:35: warning: number_of_waves must be greater than 0; 1 is used");
  CHECK(error_line("global_settings { number_of_waves 1e6 }") ==
        "t.pss:3:35: error: number_of_waves must be at most 1000");
  Scene h = load_scene_string(scene37("global_settings { hf_gray_16 on }\n"), "t.pss");
  REQUIRE(h.warnings.size() == 1);
  CHECK(h.warnings[0] ==
        "t.pss:3:19: warning: 'hf_gray_16' is ignored (POV-Ray 3.7 takes grey output from its command line, +FNg)");
}

TEST_CASE("parser textures: function images in image_map, bump_map and material_map") {
  Scene s = load37(R"(
plane { z, 0 pigment { image_map { function 11, 11 { x } } } }
plane { z, 0 pigment { image_map { function 3, 3 { pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } scale 2 } } interpolate 2 } } }
plane { z, 0 texture { material_map { function 2, 2 { x * 2 / 255 } texture { pigment { rgb 0 } } texture { pigment { rgb 0 } } texture { pigment { rgb 1 } } } } }
)");
  // Pixel i of 11 holds f(i / 10): the pixel under x = 0.75 is column 8, value 0.8.
  CHECK(pigment_at(pigment_of(s, 0), Vec3(0.75, 0.5, 0)).rgb.isApprox(RGB::Constant(std::floor(0.8 * 65535) / 65535), 1e-6));
  // A pigment function gives colour; the image is F upside down (POV-Ray's): the top row
  // holds y = 0, red, the bottom row y = 1, halfway to blue.
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0.5, 5.0 / 6, 0)).rgb.isApprox(RGB(1, 0, 0), 1e-4));
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0.5, 1.0 / 6, 0)).rgb.isApprox(RGB(0.5, 0, 0.5), 1e-4));
  // The index is the red byte: x = 1 gives 2 / 255, index 2.
  CHECK(red_of(picked(texture_of(s, 2), Vec3(0.75, 0.5, 0))).isApprox(RGB::Ones()));
  CHECK(red_of(picked(texture_of(s, 2), Vec3(0.25, 0.5, 0))).isApprox(RGB::Zero()));
  CHECK(error_line("plane { z, 0 pigment { image_map { function 1, 5 { x } } } }") ==
        "t.pss:3:45: error: a function image's resolution must be from 2 x 2 to 32768 a side and 33554432 pixels");
  CHECK(error_line("plane { z, 0 pigment { image_map { function 4, 4 { x } gamma 2 } } }") ==
        "t.pss:3:56: error: 'gamma' is not allowed inside 'image_map'");
}
