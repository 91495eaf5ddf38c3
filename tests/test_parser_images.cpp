// image_map, bump_map, image_pattern and uv_mapping: every keyword of the image block, the
// file's search and errors (file:line:col at the file name), gamma, and uv on the shapes.
#include "tests/parser_test_util.h"

#include "core/integrator.h"

using namespace pss;
using namespace pss::test;

namespace {

const std::string kColors = "\"tests/reference/scenes/maps/colors8.png\"";
const std::string kPalette = "\"tests/reference/scenes/maps/palette4.png\"";
const std::string kAlpha = "\"tests/reference/scenes/maps/alpha8.png\"";
const std::string kLevels = "\"tests/reference/scenes/maps/gray_levels.png\"";

// The pixel (col, row from the top) of colors8.png: <32 col + 16, 32 row + 16, 48 | 208>.
RGB colors8(int col, int row) {
  return RGB(32 * col + 16, 32 * row + 16, (col + row) % 2 ? 208 : 48) / 255.0;
}

// The located message of a scene's error, without the quoted source line under it.
std::string error_line(const std::string& text) {
  const std::string e = error_of(text);
  return e.substr(0, e.find('\n'));
}

}  // namespace

TEST_CASE("parser images: image_map with and without the type keyword, modifiers") {
  // Legacy scene (no #version): the stored values as they are.
  Scene s = load_scene_string("plane { z, 0 pigment { image_map { png " + kColors + " } } }\n"
                              "plane { z, 0 pigment { image_map { " + kColors + " once interpolate 2 } scale 2 } }\n"
                              "plane { z, 0 pigment { image_map { png " + kColors + " map_type 1 } } }\n",
                              "t.pov");
  const Pigment& a = pigment_of(s, 0);
  REQUIRE(a.kind == Pigment::Kind::Image);
  CHECK(pigment_at(a, Vec3(0.1, 0.9, 0)).rgb.isApprox(colors8(0, 0), 1e-6));
  CHECK(pigment_at(a, Vec3(0.99, 0.01, 0)).rgb.isApprox(colors8(7, 7), 1e-6));
  CHECK(pigment_at(a, Vec3(2.3, 1.3, 0)).rgb.isApprox(colors8(2, 5), 1e-6));  // tiled
  const Pigment& b = pigment_of(s, 1);
  CHECK(pigment_at(b, Vec3(2.5, 1, 0)).transmit == 1);  // once, off the scaled image
  // Bilinear halfway between the centres of columns 0 and 1 of the top row.
  CHECK(pigment_at(b, Vec3(0.25, 2 - 0.125, 0)).rgb[0] == doctest::Approx(32 / 255.0));
  CHECK(pigment_at(pigment_of(s, 2), Vec3(0, 1, -1)).rgb.isApprox(colors8(6, 1), 1e-6));  // spherical
}

TEST_CASE("parser images: gamma as POV-Ray 3.7 decodes image files (measured)") {
  // gray_levels.png holds 0, 64, 128, 255. On an ambient-only plane POV-Ray shows 0, 64,
  // 128, 255 in a 3.7 scene with assumed_gamma 1 or 2.2 and in a legacy one, but 0, 137,
  // 188, 255 in a legacy scene that sets assumed_gamma 1 (the file is then read as linear).
  const std::string plane = "plane { z, 0 pigment { image_map { png " + kLevels + " } } }\n";
  const double srgb128 = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
  CHECK(pigment_at(pigment_of(load37(plane), 0), Vec3(0.6, 0.5, 0)).rgb[0] == doctest::Approx(srgb128));
  Scene g22 = load_scene_string("#version 3.7; global_settings { assumed_gamma 2.2 }\n" + plane, "t.pov");
  CHECK(pigment_at(pigment_of(g22, 0), Vec3(0.6, 0.5, 0)).rgb[0] == doctest::Approx(std::pow(srgb128, 1 / 2.2)));
  Scene legacy = load_scene_string("global_settings { assumed_gamma 1 }\n" + plane, "t.pov");
  CHECK(pigment_at(pigment_of(legacy, 0), Vec3(0.6, 0.5, 0)).rgb[0] == doctest::Approx(128 / 255.0));
  // gamma G / gamma srgb after the file name override.
  Scene given = load37("plane { z, 0 pigment { image_map { png " + kLevels + " gamma 2 } } }\n"
                       "plane { z, 0 pigment { image_map { png " + kLevels + " gamma srgb premultiplied off } } }\n");
  CHECK(pigment_at(pigment_of(given, 0), Vec3(0.6, 0.5, 0)).rgb[0] == doctest::Approx(std::pow(128 / 255.0, 2)));
  CHECK(pigment_at(pigment_of(given, 1), Vec3(0.6, 0.5, 0)).rgb[0] == doctest::Approx(srgb128));
}

TEST_CASE("parser images: filter and transmit, all and per palette index; alpha") {
  Scene s = load37("plane { z, 0 pigment { image_map { png " + kPalette + " transmit 0, 0.8 filter 2, 0.7 filter all 0.1 } } }\n"
                   "plane { z, 0 pigment { image_map { png " + kColors + " transmit all 0.5 } } }\n"
                   "plane { z, 0 pigment { image_map { png " + kAlpha + " } } }\n");
  const Pigment& p = pigment_of(s, 0);
  // palette4.png: index (x + y) % 4 at pixel (x, y from the top); index 3 has tRNS 128.
  const Color i0 = pigment_at(p, Vec3(0.1, 0.9, 0)), i2 = pigment_at(p, Vec3(0.6, 0.9, 0));
  const Color i3 = pigment_at(p, Vec3(0.9, 0.9, 0));
  CHECK(i0.transmit == doctest::Approx(0.8));
  CHECK(i0.filter == doctest::Approx(0.1));
  CHECK(i2.filter == doctest::Approx(0.7));
  CHECK(i3.transmit == doctest::Approx(1 - 128 / 255.0));
  CHECK_FALSE(p.opaque());
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0.5, 0.5, 0)).transmit == doctest::Approx(0.5));
  // alpha8.png: alpha rises from 0 (left) to 255 (right): transmit = 1 - alpha.
  CHECK(pigment_at(pigment_of(s, 2), Vec3(0.01, 0.5, 0)).transmit == doctest::Approx(1));
  CHECK(pigment_at(pigment_of(s, 2), Vec3(0.99, 0.5, 0)).transmit == doctest::Approx(0));
}

TEST_CASE("parser images: bump_map and image_pattern") {
  Scene s = load37("plane { z, 0 normal { bump_map { png " + kColors + " bump_size 2 use_color interpolate 2 } } }\n"
                   "plane { z, 0 pigment { image_pattern { png " + kAlpha + " use_alpha } } }\n"
                   "plane { z, 0 pigment { image_pattern { png " + kPalette + " use_index } color_map { [0 rgb 0] [1 rgb 1] } } }\n"
                   "plane { z, 0 texture { image_pattern { png " + kColors + " } texture_map { [0 pigment { rgb 0 }] [1 pigment { rgb 1 }] } } }\n"
                   "plane { z, 0 normal { image_pattern { png " + kColors + " } 0.7 } }\n");
  const Normal& n = *prim(s, 0).texture->normal;
  CHECK(n.kind == Normal::Kind::BumpMap);
  CHECK(n.amount == 2);
  REQUIRE(n.image);
  // use_alpha: the value is 1 - alpha, through the default grey map.
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0.01, 0.5, 0)).rgb[0] == doctest::Approx(1));
  CHECK(pigment_at(pigment_of(s, 1), Vec3(0.99, 0.5, 0)).rgb[0] == doctest::Approx(0));
  // use_index is taken and ignored, as POV-Ray does (measured): the grey of index 3, yellow.
  CHECK(pigment_at(pigment_of(s, 2), Vec3(0.9, 0.9, 0)).rgb[0] == doctest::Approx(0.886));
  CHECK(prim(s, 3).texture->kind == Texture::Kind::Map);
  const Normal& p = *prim(s, 4).texture->normal;
  CHECK(p.kind == Normal::Kind::Pattern);
  CHECK(p.amount == doctest::Approx(0.7));
}

TEST_CASE("parser images: uv_mapping on a sphere, a box and a torus; a plane keeps the point") {
  Scene s = load37("sphere { 0, 1 pigment { uv_mapping gradient x } scale 3 }\n"
                   "box { 0, 1 texture { uv_mapping pigment { gradient y } } }\n"
                   "torus { 1, 0.25 pigment { gradient x uv_mapping } }\n"
                   "plane { z, 0 pigment { uv_mapping gradient x } }\n"
                   "sphere { 0, 1 pigment { gradient x } }\n");
  const Primitive& sphere = prim(s, 0);
  double u, v;
  // The uv of the scaled sphere at its +z point: a quarter turn from +x, the equator.
  REQUIRE(sphere.uv_at(Vec3(0, 0, 3), 0, u, v));
  CHECK(u == doctest::Approx(0.25));
  CHECK(v == doctest::Approx(0.5));
  CHECK(sphere.texture->pigment->pattern.modifiers().uv_mapping);
  // The object's scale does not move the uv pattern (measured on POV-Ray).
  CHECK(sphere.texture->pigment->pattern.modifiers().space.is_identity());
  CHECK_FALSE(prim(s, 4).texture->pigment->pattern.modifiers().uv_mapping);
  // Box faces: +z (id 5) at its centre is u = 1/4 + 1/8, v = 1/2.
  REQUIRE(prim(s, 1).uv_at(Vec3(0.5, 0.5, 1), 5, u, v));
  CHECK(u == doctest::Approx(0.375));
  CHECK(v == doctest::Approx(0.5));
  CHECK(prim(s, 1).texture->pigment->pattern.modifiers().uv_mapping);
  // Torus: at -z u is 0.75 (0.5 at +x, rising towards -z); the top of the tube is v = 0.75
  // (0 at its inner side, 0.5 at its outer side).
  REQUIRE(prim(s, 2).uv_at(Vec3(0, 0.25, -1), 0, u, v));
  CHECK(u == doctest::Approx(0.75));
  CHECK(v == doctest::Approx(0.75));
  CHECK_FALSE(prim(s, 3).uv_at(Vec3(0, 0, 0), 0, u, v));
  // Through the pattern: the sphere's +z point reads gradient x at u = 0.25.
  ThreadContext ctx;
  PatternPoint at;
  at.p = Vec3(0, 0, 3);
  at.has_uv = sphere.uv_at(at.p, 0, at.u, at.v);
  CHECK(sphere.texture->pigment->eval(at, ctx).rgb[0] == doctest::Approx(0.25));
}

TEST_CASE("parser images: image files resolve like include files; errors at the file name") {
  // From the scene's folder: the scene named in tests/reference/scenes finds maps/.
  Scene s = load_scene_string("#version 3.7; global_settings { assumed_gamma 1 }\n"
                              "plane { z, 0 pigment { image_map { png \"maps/colors8.png\" } } }\n",
                              "tests/reference/scenes/t.pov");
  CHECK(pigment_of(s, 0).kind == Pigment::Kind::Image);
  // From the include path.
  ParseOptions opt;
  opt.include_paths.push_back("tests/reference/scenes/maps");
  Scene l = load_scene_string("plane { z, 0 pigment { image_map { png \"palette4.png\" } } }\n", "t.pov", opt);
  CHECK(pigment_of(l, 0).kind == Pigment::Kind::Image);
  CHECK(error_line("plane { z, 0 pigment { image_map { png \"nope.png\" } } }") ==
        "scene.pss:1:40: error: cannot find image file \"nope.png\"");
  CHECK(error_line("plane { z, 0 pigment { image_map { tiff " + kColors + " } } }") ==
        "scene.pss:1:41: error: cannot read image file \"tests/reference/scenes/maps/colors8.png\": the 'tiff' image "
        "format is not supported (use png, jpeg, tga, gif, ppm, pgm, hdr or exr)");
  CHECK(error_line("plane { z, 0 pigment { image_map { png } } }") ==
        "scene.pss:1:40: error: expected the image file name (a string) in 'image_map', found '}'");
  CHECK(error_line("plane { z, 0 pigment { image_map { " + kColors + " map_type 3 } } }") ==
        "scene.pss:1:87: error: map_type must be 0 (planar), 1 (spherical), 2 (cylindrical) or 5 (torus)");
  CHECK(error_line("plane { z, 0 pigment { image_map { " + kColors + " interpolate 1 } } }") ==
        "scene.pss:1:90: error: interpolate must be 2 (bilinear), 3 (bicubic, done as bilinear) or 4 (normalized distance)");
  CHECK(error_line("plane { z, 0 pigment { image_map { " + kColors + " gamma 0 } } }") ==
        "scene.pss:1:84: error: the image gamma must be positive (or srgb)");
  CHECK(error_line("plane { z, 0 pigment { image_map { " + kColors + " filter 1.5, 1 } } }") ==
        "scene.pss:1:85: error: the palette index of 'filter' must be a whole number from 0");
  CHECK(error_line("plane { z, 0 pigment { image_map { " + kColors + " use_index } } }") ==
        "scene.pss:1:78: error: 'use_index' is not allowed inside 'image_map'");
  CHECK(error_line("plane { z, 0 normal { bump_map { " + kColors + " filter all 1 } } }") ==
        "scene.pss:1:76: error: 'filter' is not allowed inside 'bump_map'");
}
