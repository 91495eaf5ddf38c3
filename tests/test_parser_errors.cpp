// Error messages: exact text, line, column, source line and caret.
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser errors: unterminated comment and string, stray character") {
  CHECK(error_of("#version 3.7;\n  /* never closed\nsphere { 0, 1 }\n") ==
        "scene.pss:2:3: error: no '*/' closing this comment\n"
        "  /* never closed\n"
        "  ^");
  CHECK(error_of("/* outer /* nested */ still a comment */ sphere { 0, 1 }\n#version 3.7;").empty());
  CHECK(error_of("#include \"colors.inc\n") ==
        "scene.pss:1:10: error: no end quote for this string\n"
        "#include \"colors.inc\n"
        "         ^");
  CHECK(error_of("sphere { 0, 1 } @") ==
        "scene.pss:1:17: error: unexpected character '@'\n"
        "sphere { 0, 1 } @\n"
        "                ^");
}

TEST_CASE("parser errors: missing brace names the opener") {
  CHECK(error_of("#version 3.7;\nsphere { <0,0,0>, 1\n  translate x\n") ==
        "scene.pss:4:1: error: expected '}' to close 'sphere' at 2:1, found end of file\n"
        "\n"
        "^");
  CHECK(error_of("sphere { 0, 1 pigment { rgb 1 }\nbox { 0, 1 }") ==
        "scene.pss:2:1: error: expected '}' to close 'sphere' at 1:1, found 'box'\n"
        "box { 0, 1 }\n"
        "^");
  CHECK(error_of("#if (1)\n sphere { 0, 1 }\n") ==
        "scene.pss:3:1: error: expected '#end' to close '#if' at 1:1, found end of file\n"
        "\n"
        "^");
}

TEST_CASE("parser errors: tabs are kept in the caret line") {
  CHECK(error_of("\tsphere {\t0, Foo }") ==
        "scene.pss:1:14: error: unknown identifier 'Foo'\n"
        "\tsphere {\t0, Foo }\n"
        "\t        \t   ^");
}

TEST_CASE("parser errors: unknown identifier, wrong type, unsupported keyword") {
  CHECK(error_of("#version 3.7;\nsphere { 0, 1 translate Offset }") ==
        "scene.pss:2:25: error: unknown identifier 'Offset'\n"
        "sphere { 0, 1 translate Offset }\n"
        "                        ^");
  CHECK(error_of("#declare S = \"s\";\nsphere { 0, S }") ==
        "scene.pss:2:13: error: expected a float, found a string\n"
        "sphere { 0, S }\n"
        "            ^");
  CHECK(error_of("#declare P = pigment { rgb 1 }\nsphere { 0, 1 finish { P } }") ==
        "scene.pss:2:24: error: expected a finish identifier, found a pigment\n"
        "sphere { 0, 1 finish { P } }\n"
        "                       ^");
  CHECK(error_of("blob { threshold 0.5 }") ==
        "scene.pss:1:1: error: blob: needs at least one component\n"
        "blob { threshold 0.5 }\n"
        "^");
  CHECK(error_of("sphere { 0, 1 pigment { photons } }") ==
        "scene.pss:1:25: error: unsupported keyword 'photons'\n"
        "sphere { 0, 1 pigment { photons } }\n"
        "                        ^");
  CHECK(error_of("sphere { 0, 1 pigment { material_map } }") ==  // material_map is a texture's
        "scene.pss:1:25: error: 'material_map' is not allowed inside 'pigment'\n"
        "sphere { 0, 1 pigment { material_map } }\n"
        "                        ^");
  CHECK(error_of("sphere { 0, 1 phong 1 }") ==
        "scene.pss:1:15: error: 'phong' is not allowed inside 'sphere'\n"
        "sphere { 0, 1 phong 1 }\n"
        "              ^");
  CHECK(error_of("sphere { 0 }") ==
        "scene.pss:1:12: error: expected argument 2 of 'sphere' (a float), found '}'\n"
        "sphere { 0 }\n"
        "           ^");
  CHECK(error_of("#foo \"x\"") ==
        "scene.pss:1:1: error: unsupported directive '#foo'\n"
        "#foo \"x\"\n"
        "^");
  CHECK(error_of("#break") ==
        "scene.pss:1:1: error: '#break' outside a '#switch'\n"
        "#break\n"
        "^");
  CHECK(error_of("#declare X = Twice(2);") ==
        "scene.pss:1:14: error: unknown function or macro 'Twice'\n"
        "#declare X = Twice(2);\n"
        "             ^");
  CHECK(error_of("#end") ==
        "scene.pss:1:1: error: '#end' without a matching '#if' or '#while'\n"
        "#end\n"
        "^");
}

TEST_CASE("parser errors: macros") {
  CHECK(error_of("#macro M(A, B) A + B #end\n#declare X = M(1);") ==
        "scene.pss:2:14: error: macro 'M' takes 2 arguments, found 1\n"
        "#declare X = M(1);\n"
        "             ^");
  CHECK(error_of("#macro R(N) R(N + 1) #end\n#declare X = R(0);").find(
            "error: too many nested macro calls (limit 200)") != std::string::npos);
  // An error inside a macro body points into the body, then says where the macro was called.
  CHECK(error_of("#macro M()\n  1 + Nope\n#end\n#declare X = M();") ==
        "scene.pss:2:7: error: unknown identifier 'Nope'\n"
        "  1 + Nope\n"
        "      ^\n"
        "in macro M called at scene.pss:4:14");
}

TEST_CASE("parser errors: unsupported forms of supported keywords") {
  CHECK(error_of("sphere { 0, 1 finish { reflection { 0.1, 0.6, 0.7 } } }") ==
        "scene.pss:1:47: error: reflection takes at most two colours (minimum, maximum)\n"
        "sphere { 0, 1 finish { reflection { 0.1, 0.6, 0.7 } } }\n"
        "                                              ^");
  CHECK(error_of("light_source { 0, 1 photons { reflection on } }") ==
        "scene.pss:1:21: error: unsupported keyword 'photons'\n"
        "light_source { 0, 1 photons { reflection on } }\n"
        "                    ^");
}

TEST_CASE("parser errors: #while iteration limit") {
  CHECK(error_of("#declare I = 0;\n#while (I >= 0)\n  #declare I = I + 1;\n#end\n") ==
        "scene.pss:2:1: error: #while loop exceeded 100000 iterations\n"
        "#while (I >= 0)\n"
        "^");
}

TEST_CASE("parser errors: include files") {
  CHECK(error_of("#include \"no_such_file.inc\"\n") ==
        "scene.pss:1:10: error: cannot find include file \"no_such_file.inc\"\n"
        "#include \"no_such_file.inc\"\n"
        "         ^");
  // An error inside an include names the include's file and line.
  const std::string dir = source_path("tests/data/parser");
  CHECK(error_of("#include \"bad.inc\"\n", dir + "/main2.pss") ==
        dir + "/bad.inc:3:1: error: expected an expression, found end of file\n\n^");
}

TEST_CASE("parser errors: bad arguments to a shape name the object") {
  const std::string e = error_of("#version 3.7;\n\n  sphere { <0, 0, 0>, -1 }\n");
  // After the assumed_gamma warning the 3.7 scene without it was given before the build.
  CHECK(e.rfind("scene.pss:1:1: warning: assumed_gamma not specified", 0) == 0);
  CHECK(e.find("\nscene.pss:3:3: error: sphere: radius must be positive") != std::string::npos);
  CHECK(e.find("\n  sphere { <0, 0, 0>, -1 }\n  ^") != std::string::npos);
  CHECK(error_of("camera { angle 200 }") ==
        "scene.pss:1:16: error: camera angle must be between 0 and 180 degrees\n"
        "camera { angle 200 }\n"
        "               ^");
}

TEST_CASE("parser errors: a scene file that does not exist") {
  try {
    load_scene_file("/nonexistent/scene.pss");
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/scene.pss: error: cannot open scene file");
  }
}
