// light_group { } (parser/eval_light_group.cpp, parser/builder.cpp, core/lighting.cpp): which
// lights light which objects, each rule measured on POV-Ray 3.7.
#include "core/light.h"
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

namespace {

const LightGroup* group_of(const Scene& s, size_t object, size_t child = 0) {
  return child_prim(csg(s, object), child).light_group;
}

}  // namespace

TEST_CASE("light_group: its lights light only its objects; the scene's lights only under global_lights on") {
  Scene s = load37(R"(
light_source { <0, 10, 0> rgb 1 }
light_group { light_source { <1, 0, 0> rgb <1, 0, 0> } sphere { 0, 1 } }
light_group { light_source { <2, 0, 0> rgb 1 } light_source { <3, 0, 0> rgb 1 } sphere { 0, 1 } global_lights }
light_group { sphere { 0, 1 } global_lights off }
light_group { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 } translate <0, 5, 0> global_lights yes }
sphere { 0, 1 }
)");
  REQUIRE(s.lights.size() == 1);  // only the global light
  REQUIRE(s.objects.size() == 5);
  REQUIRE(s.light_groups.size() == 4);
  const LightGroup* g = group_of(s, 0);
  REQUIRE(g != nullptr);
  CHECK(g->lights.size() == 1);
  CHECK(g->lights[0].color.isApprox(RGB(1, 0, 0)));
  CHECK_FALSE(g->global_lights);  // the default (measured)
  CHECK(group_of(s, 1)->lights.size() == 2);
  CHECK(group_of(s, 1)->global_lights);
  CHECK(group_of(s, 2)->lights.empty());
  CHECK_FALSE(group_of(s, 2)->global_lights);
  CHECK(group_of(s, 3)->lights[0].position.isApprox(Vec3(1, 5, 0)));  // the group's transform moves its lights
  CHECK(group_of(s, 3)->global_lights);
  CHECK(prim(s, 4).light_group == nullptr);  // outside every group: the scene's lights
}

TEST_CASE("light_group: nested groups as POV-Ray 3.7 lights them") {
  // Written inside another, a group keeps its own lights; the outermost group's global_lights
  // decides for both (the inner one's is ignored).
  Scene s = load37(R"(
light_group {
  light_source { <1, 0, 0> rgb <1, 0, 0> }
  light_group { light_source { <2, 0, 0> rgb <0, 1, 0> } sphere { 0, 1 } global_lights off }
  sphere { 0, 1 }
  global_lights on
}
)");
  const CsgNode& outer = csg(s, 0);
  auto* inner = dynamic_cast<const CsgNode*>(outer.children()[0].get());
  REQUIRE(inner != nullptr);
  const LightGroup* in = child_prim(*inner, 0).light_group;
  REQUIRE(in != nullptr);
  REQUIRE(in->lights.size() == 1);
  CHECK(in->lights[0].color.isApprox(RGB(0, 1, 0)));
  CHECK(in->global_lights);
  CHECK(child_prim(outer, 1).light_group->lights.size() == 1);
  // A copy of a declared group (object { G } or G alone) takes the enclosing group's lights too.
  for (const char* use : {"object { G }", "G"}) {
    Scene c = load37(std::string(R"(
#declare G = light_group { light_source { <2, 0, 0> rgb <0, 1, 0> } sphere { 0, 1 } }
light_group { light_source { <1, 0, 0> rgb <1, 0, 0> } )") + use + " }\n");
    auto* copy = dynamic_cast<const CsgNode*>(csg(c, 0).children()[0].get());
    REQUIRE(copy != nullptr);
    const LightGroup* lit = child_prim(*copy, 0).light_group;
    REQUIRE(lit->lights.size() == 2);
    CHECK(lit->lights[0].color.isApprox(RGB(0, 1, 0)));
    CHECK(lit->lights[1].color.isApprox(RGB(1, 0, 0)));
  }
}

TEST_CASE("light_group: errors") {
  CHECK(error_line37("light_group { sphere { 0, 1 } pigment { rgb 1 } }") ==
        "scene.pss:3:31: error: 'pigment' is not allowed inside 'light_group'");
  CHECK(error_line37("light_group { sphere { 0, 1 } 5 }") ==
        "scene.pss:3:31: error: expected an object identifier in 'light_group', found a float");
}
