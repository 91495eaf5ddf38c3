// Hostile scenes: what once overflowed the stack (a flat sum of 250 000 terms, CSG nested
// 10 000 deep), exhausted memory (object copies doubling in a loop), or cut a message short
// (a NUL byte), and warnings shown with the error they explain.
#include <cstring>
#include <string>

#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

// "1 op 1 op ... 1" with n terms.
std::string chain(const std::string& op, int n) {
  std::string r = "1";
  r += repeat(op + "1", n - 1);
  return r;
}

}  // namespace

TEST_CASE("hostile: a flat chain of 250000 terms is evaluated, not a stack overflow") {
  CHECK(eval_num(chain("+", 250000)) == 250000);
  CHECK(eval_num(chain("-", 250000)) == 1 - 249999);  // left associative
  CHECK(eval_num(chain("*", 250000)) == 1);
  CHECK(eval_num(chain("+2*", 100000)) == 1 + 2 * 99999);  // higher priority on the right
  const std::string sum = chain("+", 100000);
  CHECK(eval_num("(" + sum + ") + " + sum) == 200000);
  // A chain inside a vector, and an unused one in a macro body that is only parsed.
  CHECK(eval_vec("<" + sum + ", 0, 0>") == Vec3(100000, 0, 0));
  CHECK(error_of(scene37("#macro Unused() " + chain("+", 250000) + " #end")).empty());
}

TEST_CASE("hostile: CSG nested deeper than 256 levels is a located error") {
  const std::string loop = "#declare A = sphere { 0, 1 }\n#for (I, 1, N)\n"
                           "  #declare A = union { object { A } sphere { I * x, 1 } }\n#end\nobject { A }\n";
  auto with_n = [&](int n) { return "#declare N = " + std::to_string(n) + ";\n" + loop; };
  CHECK(error_of(scene37(with_n(255))).empty());  // 256 levels: the deepest allowed
  CHECK(error_of(with_n(10000)) ==
        "scene.pss:4:16: error: CSG nested deeper than 256 levels (to collect objects in a loop, put "
        "the loop inside one union)\n"
        "  #declare A = union { object { A } sphere { I * x, 1 } }\n"
        "               ^");
  // difference and intersection nest the same way.
  CHECK(error_of("#declare A = sphere { 0, 1 }\n#for (I, 1, 5000) #declare A = difference { object "
                 "{ A } sphere { 0, 1 } } #end")
            .find("scene.pss:2:32: error: CSG nested deeper than 256 levels") == 0);
}

TEST_CASE("hostile: object copies that double are stopped by the scene's object budget") {
  CHECK(error_of("#declare A = sphere { 0, 1 }\n#for (I, 1, 40)\n"
                 "  #declare A = union { object { A } object { A } }\n#end\n") ==
        "scene.pss:3:37: error: 'union' would hold more than 1000000 objects (primitives, CSG and "
        "lights, each copy counted)\n"
        "  #declare A = union { object { A } object { A } }\n"
        "                                    ^");
  // The budget is the whole scene's: statements that each fit add up.
  ParseOptions opt;
  opt.max_objects = 100;
  const std::string forty = "#declare B = union { #for (I, 1, 39) sphere { I * x, 1 } #end }\n";
  CHECK(error_of(scene37(forty + "object { B }\nobject { B }\n"), "scene.pss", opt).empty());  // 80
  CHECK(error_of(forty + "object { B }\nobject { B }\nobject { B }\n", "scene.pss", opt) ==
        "scene.pss:4:1: error: the scene would hold more than 100 objects (primitives, CSG and lights, "
        "each copy counted)\n"
        "object { B }\n"
        "^");
}

TEST_CASE("hostile: control characters and NUL are escaped in messages") {
  const std::string text = std::string("sphere { 0, 1 }\0 x", 18);
  const std::string err = error_of(text);
  CHECK(err ==
        "scene.pss:1:16: error: unexpected character '\\x00'\n"
        "sphere { 0, 1 }\\x00 x\n"
        "               ^");
  CHECK(std::strlen(err.c_str()) == err.size());  // what() is not cut short
  // A control character before the column widens the caret line by its escape.
  CHECK(error_of("#declare S = \"a\x01\";\x02") ==
        "scene.pss:1:19: error: unexpected character '\\x02'\n"
        "#declare S = \"a\\x01\";\\x02\n"
        "                     ^");
  // Quoted names from strings are escaped too.
  CHECK(error_of("#include concat(\"x\", chr(1), chr(10))") ==
        "scene.pss:1:10: error: cannot find include file \"x\\x01\\x0a\"\n"
        "#include concat(\"x\", chr(1), chr(10))\n"
        "         ^");
}

TEST_CASE("hostile: long source lines and names are echoed in part") {
  const std::string line = "#declare X = " + repeat("1 + ", 5000) + "@" + repeat(" + 1", 100) + ";";
  const std::string err = error_of(line);
  // The 160 bytes around the column, marked as cut on both sides.
  CHECK(err == "scene.pss:1:20014: error: unexpected character '@'\n..." + line.substr(20013 - 80, 160) +
                   "...\n" + std::string(83, ' ') + "^");
  const std::string name(5000, 'n');
  const std::string missing = error_of("#include \"" + name + "\"");
  // Built by append: GCC 12 warns (-Warray-bounds, wrongly) on a literal + std::string here.
  const std::string missing_prefix = std::string("error: cannot find include file \"").append(900, 'n');
  CHECK(missing.find(missing_prefix) != std::string::npos);
  CHECK(missing.size() < 1500);
  CHECK(error_of("#declare S = 1;\n\"" + name + "\"") ==
        std::string("scene.pss:2:1: error: expected a statement, found string \"").append(60, 'n') + "...\"\n\"" +
            std::string(159, 'n') + "...\n^");
}

TEST_CASE("hostile: warnings issued before an error are part of it") {
  try {
    load_scene_string("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#declare R = 1/0;\nsphere { 0, R }\n",
                      "scene.pss");
    FAIL("the scene loaded");
  } catch (const SceneError& e) {
    REQUIRE(e.warnings.size() == 1);
    CHECK(e.warnings[0] == "scene.pss:3:15: warning: divide by zero");
    CHECK(std::string(e.what()) == e.warnings[0] + "\n" + e.error);
    CHECK(e.error.find("scene.pss:4:1: error: sphere: radius must be positive, got inf\n") == 0);
  }
  // Without earlier warnings what() is the error alone.
  try {
    load_scene_string(scene37("sphere { 0, R }"), "scene.pss");
    FAIL("the scene loaded");
  } catch (const SceneError& e) {
    CHECK(e.warnings.empty());
    CHECK(std::string(e.what()) == e.error);
  }
}

TEST_CASE("hostile: keyword tables define the reserved words") {
  // Every point_set keyword is reserved alike (weight used to be accepted as a name).
  for (const char* w : {"feature_size", "sphere_radius", "precision", "normals", "projection", "weight"})
    CHECK(error_of(std::string("#declare ") + w + " = 2;").find("error: ") != std::string::npos);
  CHECK(error_of("#declare weight = 2;") ==
        "scene.pss:1:10: error: 'weight' is a reserved word and cannot be declared\n"
        "#declare weight = 2;\n"
        "         ^");
  // hole_radius is disc's fourth value, not a keyword: a name like any other.
  CHECK(error_of(scene37("#declare hole_radius = 2;")).empty());
}

TEST_CASE("hostile: an include file in a loop is parsed once and run every time") {
  const std::string scene = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#declare Count = 0;\n"
                            "#for (I, 1, 5000) #include \"counter.inc\" #end\n"
                            "light_source { <Count, 0, 0>, rgb 1 }\n";
  Scene s = load_scene_string(scene, source_path("tests/data/parser/loop.pss"));
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].position.x() == 5000);
}

TEST_CASE("hostile: a warning in a loop is given once, and warnings are bounded") {
  Scene s = load37("#for (I, 1, 10000) #declare V = 1/0; #end");
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0] == "t.pss:3:34: warning: divide by zero");
  // 2000 distinct places: the first 1000, then one line saying the rest are not shown.
  std::string many;
  for (int i = 0; i < 2000; ++i) many += "#declare V = 1/0;\n";
  s = load37(many);
  REQUIRE(s.warnings.size() == 1001);
  CHECK(s.warnings[999] == "t.pss:1002:15: warning: divide by zero");
  CHECK(s.warnings[1000] == "t.pss:1003:15: warning: more than 1000 warnings; the rest are not shown");
}
