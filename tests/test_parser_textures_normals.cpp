// normal { }, textures (plain, texture_map, list, layers), material, interior_texture, #default.
#include <cstdio>
#include <fstream>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

namespace {

const Texture& texture_of(const Scene& s, size_t i) {
  const Primitive& p = prim(s, i);
  REQUIRE(p.texture);
  return *p.texture;
}

const Normal& normal_of(const Scene& s, size_t i) {
  const Texture& t = texture_of(s, i);
  REQUIRE(t.normal);
  return *t.normal;
}

}  // namespace

TEST_CASE("parser normals: pattern, amount, bump_size, accuracy, no_bump_scale, slope_map") {
  Scene s = load37(R"(
plane { y, 0 normal { bumps 0.5 scale 0.2 } }
plane { y, 0 normal { bumps bump_size 0.3 accuracy 0.01 no_bump_scale } }
plane { y, 0 normal { gradient x, 0.7 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1, <0, -1>] } } }
plane { y, 0 normal { wrinkles } }
plane { y, 0 texture { normal { dents 0.4 } } }
)");
  const Normal& a = normal_of(s, 0);
  CHECK(a.kind == Normal::Kind::Pattern);
  CHECK(a.amount == 0.5);
  CHECK(a.pattern.function() != nullptr);
  CHECK(a.pattern.modifiers().space.inv_point(Vec3(0.2, 0.2, 0.2)).isApprox(Vec3(1, 1, 1)));
  const Normal& b = normal_of(s, 1);
  CHECK(b.amount == 0.3);
  CHECK(b.accuracy == 0.01);
  CHECK(b.no_bump_scale);
  const Normal& c = normal_of(s, 2);
  CHECK(c.amount == 0.7);
  REQUIRE(c.slopes.entries.size() == 3);
  CHECK(c.slopes.entries[1].value == 0.5);
  CHECK(c.slopes.entries[1].item == Eigen::Vector2d(1, 0));
  CHECK(c.slopes.entries[2].item == Eigen::Vector2d(0, -1));
  CHECK(normal_of(s, 3).amount == Normal{}.amount);  // POV-Ray's default bump size
  CHECK(normal_of(s, 4).amount == 0.4);
}

TEST_CASE("parser normals: normal_map, list entries, average, identifiers, in an object") {
  Scene s = load37(R"(
#declare N = normal { bumps 0.25 scale 2 }
plane { y, 0 normal { gradient x normal_map { [0 bumps 0.1] [0.5 N] [1 dents 0.9 scale 3] } } }
plane { y, 0 normal { checker normal { bumps 0.2 } normal { N } } }
plane { y, 0 normal { average normal_map { [1 bumps] [2 N] } } }
plane { y, 0 normal { N bump_size 0.6 } }
plane { y, 0 pigment { rgb 1 } normal { N } finish { phong 1 } }
#declare T = texture { normal { N } }
plane { y, 0 texture { T normal { scale 2 } } }
)");
  const Normal& m = normal_of(s, 0);
  CHECK(m.kind == Normal::Kind::NormalMap);
  REQUIRE(m.normals.entries.size() == 3);
  CHECK(m.normals.entries[0].item->amount == 0.1);
  CHECK(m.normals.entries[1].item->amount == 0.25);
  CHECK(m.normals.entries[2].item->amount == 0.9);
  const Normal& l = normal_of(s, 1);
  CHECK(l.kind == Normal::Kind::List);
  REQUIRE(l.list.size() == 2);
  CHECK(l.list[0]->amount == 0.2);
  CHECK(l.list[1]->amount == 0.25);
  const Normal& avg = normal_of(s, 2);
  CHECK(avg.kind == Normal::Kind::Average);
  REQUIRE(avg.normals.entries.size() == 2);
  CHECK(avg.normals.entries[1].value == 2);
  CHECK(normal_of(s, 3).amount == 0.6);
  CHECK(normal_of(s, 3).pattern.modifiers().space.inv_point(Vec3(2, 2, 2)).isApprox(Vec3(1, 1, 1)));
  CHECK(texture_of(s, 4).pigment->color.rgb.isApprox(RGB(1, 1, 1)));
  CHECK(texture_of(s, 4).finish.phong == 1);
  CHECK(normal_of(s, 4).amount == 0.25);
  CHECK(normal_of(s, 5).pattern.modifiers().space.inv_point(Vec3(4, 4, 4)).isApprox(Vec3(1, 1, 1)));
}

TEST_CASE("parser textures: texture_map, list entries, identifiers with modifiers") {
  Scene s = load37(R"(
#declare A = texture { pigment { rgb <1, 0, 0> } }
#declare B = texture { pigment { rgb <0, 0, 1> } finish { phong 1 } }
plane { y, 0 texture { gradient x texture_map { [0 A] [0.5 pigment { rgb 1 } finish { phong 0.5 }] [1 B] } } }
plane { y, 0 texture { checker texture { A } texture { B } scale 2 } }
plane { y, 0 texture { B scale 2 } }
#declare M = texture { bozo turbulence 0.5 texture_map { [0 A] [1 B] } }
plane { y, 0 texture { M warp { repeat x } } }
)");
  const Texture& map = texture_of(s, 0);
  CHECK(map.kind == Texture::Kind::Map);
  REQUIRE(map.textures.entries.size() == 3);
  CHECK(map.textures.entries[0].item->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(map.textures.entries[1].item->finish.phong == 0.5);
  CHECK(map.textures.entries[2].item->finish.phong == 1);
  const Texture& list = texture_of(s, 1);
  CHECK(list.kind == Texture::Kind::List);
  REQUIRE(list.list.size() == 2);
  CHECK(list.list[1]->finish.phong == 1);
  CHECK(list.pattern.modifiers().space.inv_point(Vec3(2, 2, 2)).isApprox(Vec3(1, 1, 1)));
  // The entries move with the texture.
  CHECK(list.list[0]->pigment->kind == Pigment::Kind::Solid);
  CHECK(texture_of(s, 2).finish.phong == 1);
  const Texture& m = texture_of(s, 3);
  CHECK(m.kind == Texture::Kind::Map);
  CHECK(m.pattern.modifiers().turbulence.amount.isApprox(Vec3::Constant(0.5)));
  REQUIRE(m.pattern.modifiers().warps.size() == 1);
  CHECK(m.pattern.modifiers().warps[0].kind == Warp::Kind::Repeat);
}

TEST_CASE("parser textures: layers, in an object and declared") {
  Scene s = load37(R"(
#declare A = texture { pigment { rgb <1, 0, 0> } }
#declare B = texture { pigment { rgbt <0, 0, 1, 0.5> } }
#declare L = texture { A } texture { B }
#declare O = sphere { 0, 1 texture { A } }
sphere { 0, 1 texture { A } texture { B } }
sphere { 0, 1 texture { L } }
sphere { 0, 1 texture { L } texture { A } pigment { rgb 1 } }
object { O texture { B } }
sphere { 0, 1 texture { checker texture { A } texture { B } } pigment { rgb 0.5 } }
)");
  for (size_t i : {0, 1, 3}) {
    CAPTURE(i);
    const Texture& t = texture_of(s, i);
    CHECK(t.kind == Texture::Kind::Layered);
    REQUIRE(t.list.size() == 2);  // bottom first
    CHECK(t.list[0]->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
    CHECK(t.list[1]->pigment->color.transmit == 0.5);
  }
  // A pigment edits the top layer.
  const Texture& three = texture_of(s, 2);
  REQUIRE(three.list.size() == 3);
  CHECK(three.list[2]->pigment->color.rgb.isApprox(RGB(1, 1, 1)));
  CHECK(three.list[0]->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  // Over a pattern texture a pigment makes a new plain layer.
  const Texture& over = texture_of(s, 4);
  REQUIRE(over.kind == Texture::Kind::Layered);
  REQUIRE(over.list.size() == 2);
  CHECK(over.list[0]->kind == Texture::Kind::List);
  CHECK(over.list[1]->pigment->color.rgb.isApprox(RGB::Constant(0.5)));
}

TEST_CASE("parser textures: material and interior_texture") {
  Scene s = load37(R"(
#declare Glass = material { texture { pigment { rgbf <1, 1, 1, 0.9> } } interior { ior 1.5 } }
sphere { 0, 1 material { Glass } }
sphere { 0, 1 material { Glass interior { ior 1.33 } } }
sphere { 0, 1 texture { pigment { rgb 1 } } interior_texture { pigment { rgb <1, 0, 0> } } translate x }
)");
  CHECK(texture_of(s, 0).pigment->color.filter == 0.9);
  REQUIRE(prim(s, 0).interior);
  CHECK(prim(s, 0).interior->ior == 1.5);
  CHECK(prim(s, 1).interior->ior == 1.33);
  REQUIRE(prim(s, 2).interior_texture);
  CHECK(prim(s, 2).interior_texture->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(!prim(s, 0).interior_texture);
}

TEST_CASE("parser #default: what later textures, pigments, finishes and normals start from") {
  // Checked on POV-Ray 3.7: the default applies where an object is placed (a sphere declared
  // before it and used after gets it), a texture declared before keeps what it had, a
  // declared finish copies the default of its time, and `default` works without '#'.
  Scene s = load37(R"(
#declare S = sphere { 0, 1 }
#declare T = texture { pigment { rgb <0, 1, 0> } }
#declare F = finish { diffuse 0.3 }
#default { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
object { S }
sphere { 0, 1 texture { T } }
sphere { 0, 1 pigment { rgb <0, 0, 1> } finish { F } }
sphere { 0, 1 texture { pigment { rgb <0, 0, 1> } } }
union { sphere { 0, 1 } sphere { x, 1 pigment { rgb 1 } } }
default { texture { pigment { rgb 0.5 } normal { bumps 0.3 } } }
sphere { 0, 1 }
sphere { 0, 1 finish { phong 1 } }
)");
  CHECK(texture_of(s, 0).pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(texture_of(s, 0).finish.ambient.isApprox(RGB::Ones()));
  CHECK(texture_of(s, 1).pigment->color.rgb.isApprox(RGB(0, 1, 0)));
  CHECK(texture_of(s, 1).finish.ambient.isApprox(RGB::Constant(0.1)));
  CHECK(texture_of(s, 2).finish.ambient.isApprox(RGB::Constant(0.1)));  // F: the old default
  CHECK(texture_of(s, 2).finish.diffuse == 0.3);
  CHECK(texture_of(s, 3).finish.ambient.isApprox(RGB::Ones()));
  const CsgNode& u = csg(s, 4);
  CHECK(child_prim(u, 0).texture->pigment->color.rgb.isApprox(RGB(1, 0, 0)));
  CHECK(child_prim(u, 1).texture->finish.ambient.isApprox(RGB::Ones()));
  CHECK(texture_of(s, 5).pigment->color.rgb.isApprox(RGB::Constant(0.5)));
  REQUIRE(texture_of(s, 5).normal);
  CHECK(texture_of(s, 5).normal->amount == 0.3);
  CHECK(texture_of(s, 5).finish.ambient.isApprox(RGB::Ones()));  // a texture starts from the default
  CHECK(texture_of(s, 6).finish.phong == 1);
  CHECK(texture_of(s, 6).pigment->color.rgb.isApprox(RGB::Constant(0.5)));
}

TEST_CASE("parser #default: set in an include file, it holds after it") {
  const std::string inc = "pssray_test_default_" + std::to_string(::getpid()) + ".inc";
  {
    std::ofstream f(inc);
    f << "#default { pigment { rgb <0, 1, 0> } }\n";
  }
  Scene s = load_scene_string(scene37("#include \"" + inc + "\"\nsphere { 0, 1 }\n"), "t.pss");
  std::remove(inc.c_str());
  CHECK(texture_of(s, 0).pigment->color.rgb.isApprox(RGB(0, 1, 0)));
}
