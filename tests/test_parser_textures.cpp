// Pigment patterns from the pattern registry, their list entries, the shared modifiers and
// warps, colour maps, pigment maps and average.
#include "parser/texture/pattern_registry.h"
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

namespace {

Scene plane_with(const std::string& pigment_body, const std::string& decls = "") {
  return load37(decls + "\nplane { y, 0 pigment { " + pigment_body + " } }\n");
}

bool same(const Color& a, const Color& b) {
  return a.rgb.isApprox(b.rgb, 1e-12) && std::abs(a.filter - b.filter) < 1e-12 && std::abs(a.transmit - b.transmit) < 1e-12;
}

}  // namespace

TEST_CASE("parser textures: list patterns take the registry's entries and defaults") {
  Scene s = load37(R"(
plane { y, 0 pigment { checker } }
plane { y, 0 pigment { checker rgb <1, 0, 0> } }
plane { y, 0 pigment { checker rgb <1, 0, 0>, pigment { checker rgb 1, rgb 0 scale 0.5 } } }
)");
  const Pigment& d = pigment_of(s, 0);
  CHECK(d.kind == Pigment::Kind::List);
  REQUIRE(d.list.size() == 2);
  const PatternEntry& checker = *find_pattern("checker");
  for (size_t i = 0; i < 2; ++i)
    CHECK(same(d.list[i]->color, Color{RGB(checker.default_list[i][0], checker.default_list[i][1], checker.default_list[i][2]), 0, 0}));
  // One entry given: the second keeps its default.
  const Pigment& one = pigment_of(s, 1);
  CHECK(same(one.list[0]->color, Color{RGB(1, 0, 0), 0, 0}));
  CHECK(same(one.list[1]->color, Color{RGB(0, 1, 0), 0, 0}));
  const Pigment& nested = pigment_of(s, 2);
  REQUIRE(nested.list[1]->kind == Pigment::Kind::List);
  CHECK(pigment_at(nested, Vec3(1.25, 0.25, 0.25)).rgb.isApprox(RGB(1, 1, 1)));
  CHECK(pigment_at(nested, Vec3(1.75, 0.25, 0.25)).rgb.isApprox(RGB(0, 0, 0)));
}

TEST_CASE("parser textures: every registry pattern parses in a pigment, a normal and a texture") {
  // Generic over the registry: each pattern with its positional parameters written out.
  for (const PatternEntry& e : all_patterns()) {
    std::string args;
    bool expressible = true;
    for (const PatternParam& p : e.positional) {
      if (p.optional) break;
      if (!args.empty()) args += ", ";
      if (p.kind == PatternParamKind::Expr) args += std::string(p.name) == "file" ? "\"none.df3\"" : "1";
      else if (p.kind == PatternParamKind::Exprs2) args += "1, 1";
      else expressible = false;  // words (magnet's type, density_file's format) are tested by their helper
    }
    if (!expressible || std::string(e.keyword) == "density_file") continue;
    const std::string keyword = e.keyword;
    CAPTURE(keyword);
    const std::string pattern = std::string(e.keyword) + " " + args;
    const std::string text = "plane { y, 0 pigment { " + pattern + " scale 2 } normal { " + pattern +
                             " 0.25 } }\nplane { y, 0 texture { " + pattern +
                             (e.default_list.empty() ? " texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb 0 }] }"
                                                     : " texture { pigment { rgb 1 } }") +
                             " } }\n";
    std::string err;
    try {
      Scene s = load37(text);
      const Primitive& p = prim(s, 0);
      CHECK(p.texture->pigment->pattern.function() != nullptr);
      CHECK(p.texture->pigment->pattern.modifiers().space.inv_point(Vec3(2, 2, 2)).isApprox(Vec3(1, 1, 1)));
      REQUIRE(p.texture->normal);
      CHECK(p.texture->normal->amount == 0.25);
      CHECK(prim(s, 1).texture->kind != Texture::Kind::Plain);
    } catch (const SceneError& ex) {
      // A factory may refuse a parameter value of 1 (iterations, ...): then its message says so.
      err = ex.what();
      CAPTURE(err);
      CHECK(err.find(std::string(e.keyword) + ": ") != std::string::npos);
    }
  }
}

TEST_CASE("parser textures: the shared modifiers reach PatternModifiers") {
  Scene s = plane_with(R"(checker turbulence 0.5 octaves 3 omega 0.4 lambda 3 frequency 2 phase 0.25
    sine_wave noise_generator 1
    warp { repeat x*2 offset y flip x }
    warp { black_hole <1, 0, 0>, 2 strength 0.5 falloff 3 inverse repeat <1, 1, 1> turbulence 0.2 }
    warp { cylindrical orientation y dist_exp 1 }
    warp { planar z, 1 }
    warp { toroidal major_radius 2 }
    warp { turbulence <0.1, 0.2, 0.3> octaves 2 omega 0.3 lambda 2.5 }
    warp { spherical })");
  const PatternModifiers& m = pigment_of(s, 0).pattern.modifiers();
  CHECK(m.turbulence.amount.isApprox(Vec3(0.5, 0.5, 0.5)));
  CHECK(m.turbulence.octaves == 3);
  CHECK(m.turbulence.omega == 0.4);
  CHECK(m.turbulence.lambda == 3);
  CHECK(m.frequency == 2);
  CHECK(m.phase == 0.25);
  CHECK(m.wave == WaveType::Sine);
  CHECK(m.noise_generator == 1);
  REQUIRE(m.warps.size() == 7);
  CHECK(m.warps[0].kind == Warp::Kind::Repeat);
  CHECK(m.warps[0].direction.isApprox(Vec3(2, 0, 0)));
  CHECK(m.warps[0].offset.isApprox(Vec3(0, 1, 0)));
  CHECK(m.warps[0].flip.isApprox(Vec3(1, 0, 0)));
  const Warp& bh = m.warps[1];
  CHECK(bh.kind == Warp::Kind::BlackHole);
  CHECK(bh.center.isApprox(Vec3(1, 0, 0)));
  CHECK(bh.radius == 2);
  CHECK(bh.strength == 0.5);
  CHECK(bh.falloff == 3);
  CHECK(bh.inverse);
  CHECK(bh.repeat.isApprox(Vec3(1, 1, 1)));
  CHECK(bh.jitter.isApprox(Vec3(0.2, 0.2, 0.2)));
  CHECK(m.warps[2].kind == Warp::Kind::Cylindrical);
  CHECK(m.warps[2].orientation.isApprox(Vec3(0, 1, 0)));
  CHECK(m.warps[2].dist_exp == 1);
  CHECK(m.warps[3].kind == Warp::Kind::Planar);
  CHECK(m.warps[3].orientation.isApprox(Vec3(0, 0, 1)));
  CHECK(m.warps[3].plane_distance == 1);
  CHECK(m.warps[4].kind == Warp::Kind::Toroidal);
  CHECK(m.warps[4].major_radius == 2);
  const Warp& turb = m.warps[5];
  CHECK(turb.kind == Warp::Kind::Turbulence);
  CHECK(turb.turbulence.amount.isApprox(Vec3(0.1, 0.2, 0.3)));
  CHECK(turb.turbulence.octaves == 2);
  CHECK(turb.turbulence.omega == 0.3);
  CHECK(turb.turbulence.lambda == 2.5);
  CHECK(m.warps[6].kind == Warp::Kind::Spherical);
  // The other waves, poly_wave's exponent, octaves clipped to 1..10 as POV-Ray does.
  const std::pair<const char*, WaveType> waves[] = {{"ramp_wave", WaveType::Ramp},     {"triangle_wave", WaveType::Triangle},
                                                    {"scallop_wave", WaveType::Scallop}, {"cubic_wave", WaveType::Cubic},
                                                    {"poly_wave", WaveType::Poly}};
  for (const auto& [word, type] : waves) CHECK(pigment_of(plane_with(std::string("checker ") + word), 0).pattern.modifiers().wave == type);
  CHECK(pigment_of(plane_with("checker poly_wave"), 0).pattern.modifiers().wave_exponent == 1);
  CHECK(pigment_of(plane_with("checker poly_wave 3"), 0).pattern.modifiers().wave_exponent == 3);
  CHECK(pigment_of(plane_with("checker octaves 20"), 0).pattern.modifiers().turbulence.octaves == 10);
  CHECK(pigment_of(plane_with("checker octaves 0"), 0).pattern.modifiers().turbulence.octaves == 1);
  CHECK(pigment_of(plane_with("checker"), 0).pattern.modifiers().noise_generator == PatternModifiers{}.noise_generator);
}

TEST_CASE("parser textures: transforms move the pattern and the entries given before them") {
  Scene s = load37(R"(
#declare P = pigment { checker rgb 1, rgb 0 }
plane { y, 0 pigment { P scale 2 } }
plane { y, 0 pigment { P turbulence 0.3 } }
plane { y, 0 pigment { checker pigment { checker rgb 1, rgb 0 } pigment { rgb 0.5 } scale 2 } }
plane { y, 0 pigment { checker scale 2 rotate <0, 90, 0> translate <1, 0, 0> } }
)");
  const Pigment& scaled = pigment_of(s, 0);
  CHECK(pigment_at(scaled, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 1, 1)));  // cells of 2
  CHECK(pigment_at(scaled, Vec3(2.5, 0.5, 0.5)).rgb.isApprox(RGB(0, 0, 0)));
  const Pigment& turb = pigment_of(s, 1);
  CHECK(turb.kind == Pigment::Kind::List);
  CHECK(turb.pattern.modifiers().turbulence.amount.isApprox(Vec3::Constant(0.3)));
  CHECK(same(turb.list[0]->color, Color::gray(1)));  // P's entries stay
  // The entry pigment moves with its parent: its cells are 2 wide too.
  const Pigment& nested = pigment_of(s, 2);
  CHECK(pigment_at(nested, Vec3(0.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 1, 1)));
  CHECK(pigment_at(nested, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 1, 1)));
  CHECK(pigment_at(nested, Vec3(2.5, 0.5, 0.5)).rgb.isApprox(RGB(0.5, 0.5, 0.5)));
  const Transform& t = pigment_of(s, 3).pattern.modifiers().space;
  CHECK(t.point(Vec3(1, 0, 0)).isApprox(Vec3(1, 0, -2), 1e-12));  // scale, rotate y 90, translate
}

TEST_CASE("parser textures: quick_color is accepted and ignored") {
  Scene s = plane_with("checker quick_color rgb <1, 0, 0> quick_colour rgb 1");
  CHECK(pigment_of(s, 0).kind == Pigment::Kind::List);
  CHECK(same(pigment_of(s, 0).list[0]->color, Color{RGB(0, 0, 1), 0, 0}));
}

TEST_CASE("parser textures: global_settings noise_generator is the default of the patterns after it") {
  Scene s = load37(R"(
plane { y, 0 pigment { bozo } }
global_settings { noise_generator 3 }
plane { y, 0 pigment { bozo } }
plane { y, 0 pigment { bozo noise_generator 1 } }
)");
  CHECK(prim(s, 0).texture->pigment->pattern.modifiers().noise_generator == 2);
  CHECK(prim(s, 1).texture->pigment->pattern.modifiers().noise_generator == 3);
  CHECK(prim(s, 2).texture->pigment->pattern.modifiers().noise_generator == 1);
  CHECK(error_of(scene37("global_settings { noise_generator 4 }")).rfind(
            "scene.pss:3:35: error: noise_generator must be 1, 2 or 3\n", 0) == 0);
}
