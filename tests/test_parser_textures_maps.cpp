// color_map / colour_map (both entry forms, identifiers, the default map, 256 entries),
// pigment_map (bodies and identifiers), average, and map entries made by directives.
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

namespace {

void check_entry(const BlendMap<Color>& m, size_t i, double value, const RGB& rgb, double filter = 0, double transmit = 0) {
  REQUIRE(i < m.entries.size());
  CHECK(m.entries[i].value == doctest::Approx(value));
  CHECK(m.entries[i].item.rgb.isApprox(rgb));
  CHECK(m.entries[i].item.filter == doctest::Approx(filter));
  CHECK(m.entries[i].item.transmit == doctest::Approx(transmit));
}

}  // namespace

TEST_CASE("parser maps: color_map entries, both forms, colour_map, identifiers") {
  Scene s = load37(R"(
#declare M = color_map { [0 rgb <1, 0, 0>] [0.5 rgbt <0, 1, 0, 0.5>] [1 rgb <0, 0, 1>] }
plane { y, 0 pigment { gradient x color_map { [0.2 color rgb 1] [0.8 rgbf <0, 0, 0, 0.3>] } } }
plane { y, 0 pigment { gradient x colour_map { [0.0, 0.5 color rgb 1 color rgb 0] [0.5 1.0 rgb 0.5 rgb 0.25] } } }
plane { y, 0 pigment { gradient x color_map { M } } }
plane { y, 0 pigment { bozo color_map { [1 rgb 1] [0 rgb 0] [0.5 rgb 0.2] [0.5 rgb 0.7] } } }
)");
  const Pigment& a = pigment_of(s, 0);
  CHECK(a.kind == Pigment::Kind::ColorMap);
  REQUIRE(a.colors.entries.size() == 2);
  check_entry(a.colors, 0, 0.2, RGB(1, 1, 1));
  check_entry(a.colors, 1, 0.8, RGB(0, 0, 0), 0.3);
  // [v1, v2 c1 c2] is two entries.
  const Pigment& old = pigment_of(s, 1);
  REQUIRE(old.colors.entries.size() == 4);
  check_entry(old.colors, 0, 0.0, RGB(1, 1, 1));
  check_entry(old.colors, 1, 0.5, RGB(0, 0, 0));
  check_entry(old.colors, 2, 0.5, RGB::Constant(0.5));
  check_entry(old.colors, 3, 1.0, RGB::Constant(0.25));
  const Pigment& ident = pigment_of(s, 2);
  REQUIRE(ident.colors.entries.size() == 3);
  check_entry(ident.colors, 1, 0.5, RGB(0, 1, 0), 0, 0.5);
  // Sorted by value, stably: the two 0.5 entries keep their order (a sharp step).
  const Pigment& sorted = pigment_of(s, 3);
  REQUIRE(sorted.colors.entries.size() == 4);
  check_entry(sorted.colors, 0, 0, RGB::Zero());
  check_entry(sorted.colors, 1, 0.5, RGB::Constant(0.2));
  check_entry(sorted.colors, 2, 0.5, RGB::Constant(0.7));
  check_entry(sorted.colors, 3, 1, RGB::Ones());
  // The map is looked up at the pattern's value: gradient x at x = 0.5 is halfway.
  CHECK(pigment_at(a, Vec3(0.5, 0, 0)).rgb.isApprox(RGB::Constant(0.5)));
  CHECK(pigment_at(ident, Vec3(0.25, 0, 0)).rgb.isApprox(RGB(0.5, 0.5, 0)));
}

TEST_CASE("parser maps: the default colour map is black at 0 to white at 1 (measured on POV-Ray)") {
  // povray: pigment { gradient x } on a plane with ambient 1, no #version, reads back 0..255
  // as a straight ramp (pixel x of 256 -> x), with no filter or transmit.
  Scene s = load37("plane { y, 0 pigment { gradient x } }");
  const Pigment& p = pigment_of(s, 0);
  CHECK(p.kind == Pigment::Kind::ColorMap);
  REQUIRE(p.colors.entries.size() == 2);
  check_entry(p.colors, 0, 0, RGB::Zero());
  check_entry(p.colors, 1, 1, RGB::Ones());
  CHECK(pigment_at(p, Vec3(0.25, 0, 0)).rgb.isApprox(RGB::Constant(0.25)));
}

TEST_CASE("parser maps: radial, bozo, marble, wood, agate and mandel have their own default maps") {
  // Measured on POV-Ray 3.7: `pigment { P }` paired pixel by pixel with the same pattern through
  // [0 rgb 0][1 rgb 1] (16-bit output, ambient 1, no #version). Read back: wood at x = 0.21
  // (value 0.42) rgb <0.666, 0.312, 0.2>, at x = 0.41 (0.82) <0.4, 0.1333, 0.066>; marble at
  // x = 0.25 (value 0.5) <0.9, 0.4, 0.4>.
  Scene s = load37(R"(
plane { y, 0 pigment { wood } }
plane { y, 0 pigment { marble } }
plane { y, 0 pigment { radial } }
plane { y, 0 pigment { bozo } }
plane { y, 0 pigment { agate } }
plane { y, 0 pigment { mandel 25 } }
plane { y, 0 pigment { spotted } }
plane { y, 0 pigment { wood color_map { [0 rgb 0] [1 rgb 1] } } }
)");
  const Pigment& wood = pigment_of(s, 0);
  CHECK(pigment_at(wood, Vec3(0.21, 0.01, 0)).rgb.isApprox(RGB(0.666, 0.312, 0.2)));
  CHECK(pigment_at(wood, Vec3(0.41, 0.01, 0)).rgb.isApprox(RGB(0.4, 0.1333, 0.066)));
  const Pigment& marble = pigment_of(s, 1);
  CHECK(pigment_at(marble, Vec3(0.25, 0, 0)).rgb.isApprox(RGB(0.9, 0.4, 0.4)));
  CHECK(pigment_at(marble, Vec3(0.75, 0, 0)).rgb.isApprox(RGB(0.9, 0.4, 0.4)));
  const auto& radial = pigment_of(s, 2).colors;
  REQUIRE(radial.entries.size() == 4);
  check_entry(radial, 0, 0, RGB(0, 1, 1));
  check_entry(radial, 1, 0.333, RGB(1, 1, 0));
  check_entry(radial, 2, 0.666, RGB(1, 0, 1));
  check_entry(radial, 3, 1, RGB(0, 1, 1));
  const auto& bozo = pigment_of(s, 3).colors;
  REQUIRE(bozo.entries.size() == 6);
  check_entry(bozo, 0, 0.4, RGB(1, 1, 1));
  check_entry(bozo, 1, 0.4, RGB(0, 1, 0));
  check_entry(bozo, 3, 0.6, RGB(0, 0, 1));
  check_entry(bozo, 5, 0.8, RGB(1, 0, 0));
  const auto& agate = pigment_of(s, 4).colors;
  REQUIRE(agate.entries.size() == 6);
  check_entry(agate, 1, 0.5, RGB(0.95, 0.75, 0.5));
  check_entry(agate, 4, 0.6, RGB(1, 0.7, 0.4));
  check_entry(agate, 5, 1, RGB(0.6, 0.3, 0));
  const auto& mandel = pigment_of(s, 5).colors;
  REQUIRE(mandel.entries.size() == 5);
  check_entry(mandel, 0, 0.001, RGB(0, 0, 0));
  check_entry(mandel, 1, 0.001, RGB(0, 1, 1));
  check_entry(mandel, 2, 0.012, RGB(1, 1, 0));
  check_entry(mandel, 3, 0.015, RGB(1, 0, 1));
  check_entry(mandel, 4, 0.1, RGB(0, 1, 1));
  // spotted shares bozo's function but POV-Ray renders it grey; a written map wins.
  const auto& spotted = pigment_of(s, 6).colors;
  REQUIRE(spotted.entries.size() == 2);
  check_entry(spotted, 1, 1, RGB::Ones());
  CHECK(pigment_at(pigment_of(s, 7), Vec3(0.21, 0, 0)).rgb.isApprox(RGB::Constant(0.42), 1e-6));
}

TEST_CASE("parser maps: 256 entries, made by a loop") {
  Scene s = load37(R"(
plane { y, 0 pigment { gradient x color_map { #for (i, 0, 255) [i / 255 rgb i / 255] #end } } }
)");
  const Pigment& p = pigment_of(s, 0);
  REQUIRE(p.colors.entries.size() == 256);
  check_entry(p.colors, 255, 1, RGB::Ones());
  check_entry(p.colors, 51, 0.2, RGB::Constant(0.2));
  // POV-Ray stops at the 257th entry too ("Blend_Map too long").
  const std::string err = error_of(scene37(
      "plane { y, 0 pigment { gradient x color_map { #for (i, 0, 256) [i / 256 rgb 1] #end } } }"));
  CHECK(err.find("scene.pss:3:64: error: 'color_map' has more than 256 entries") == 0);
}

TEST_CASE("parser maps: pigment_map entries are pigment bodies or identifiers") {
  Scene s = load37(R"(
#declare P = pigment { checker rgb <1, 0, 0>, rgb <0, 1, 0> }
#declare PM = pigment_map { [0 rgb 1] [1 P scale 2] }
plane { y, 0 pigment { gradient x pigment_map { [0 checker rgb 1, rgb 0] [0.5 P] [1 rgb <0, 0, 1>] } } }
plane { y, 0 pigment { gradient x pigment_map { PM } } }
)");
  const Pigment& p = pigment_of(s, 0);
  CHECK(p.kind == Pigment::Kind::PigmentMap);
  REQUIRE(p.pigments.entries.size() == 3);
  CHECK(p.pigments.entries[0].item->kind == Pigment::Kind::List);
  CHECK(p.pigments.entries[1].value == 0.5);
  CHECK(p.pigments.entries[1].item->list[0]->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(p.pigments.entries[2].item->color.rgb.isApprox(RGB(0, 0, 1)));
  const Pigment& d = pigment_of(s, 1);
  REQUIRE(d.pigments.entries.size() == 2);
  // P scale 2 in the entry: its cells are 2 wide.
  CHECK(pigment_at(*d.pigments.entries[1].item, Vec3(1.5, 0.5, 0.5)).rgb.isApprox(RGB(1, 0, 0)));
}

TEST_CASE("parser maps: average takes a pigment_map's weights (1 when left out)") {
  Scene s = load37(R"(
#declare P = pigment { rgb <0, 0, 1> }
plane { y, 0 pigment { average pigment_map { [1 rgb <1, 0, 0>] [3 rgb <0, 1, 0>] } } }
plane { y, 0 pigment { average pigment_map { [P] [rgb <1, 0, 0>] } } }
)");
  const Pigment& p = pigment_of(s, 0);
  CHECK(p.kind == Pigment::Kind::Average);
  CHECK(pigment_at(p, Vec3(0.3, 0.2, 0.1)).rgb.isApprox(RGB(0.25, 0.75, 0)));
  const Pigment& q = pigment_of(s, 1);
  REQUIRE(q.pigments.entries.size() == 2);
  CHECK(q.pigments.entries[0].value == 1);
  CHECK(pigment_at(q, Vec3::Zero()).rgb.isApprox(RGB(0.5, 0, 0.5)));
}

TEST_CASE("parser maps: a map's pattern takes the body's modifiers, written before or after it") {
  Scene s = load37(R"(
plane { y, 0 pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } scale 2 frequency 2 } }
)");
  const PatternModifiers& m = pigment_of(s, 0).pattern.modifiers();
  CHECK(m.frequency == 2);
  CHECK(m.space.inv_point(Vec3(2, 2, 2)).isApprox(Vec3(1, 1, 1)));
}
