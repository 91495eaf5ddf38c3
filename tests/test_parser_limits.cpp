// Resource limits of the scene language: deep nesting, loop budget, str()/chr() arguments,
// area_light sizes, non-finite values, string length. Each gives a located error.
#include <string>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser limits: nesting too deep is an error, not a stack overflow") {
  // One level per line; the error is at the token that would open level 257.
  CHECK(error_of(repeat("union {\n", 300)) ==
        "scene.pss:257:1: error: nesting too deep (limit 256)\n"
        "union {\n"
        "^");
  CHECK(error_of(repeat("#if (1)\n", 300)) ==
        "scene.pss:255:6: error: nesting too deep (limit 256)\n"
        "#if (1)\n"
        "     ^");
  const std::string parens = "#declare X = " + repeat("(", 300) + "1" + repeat(")", 300) + ";";
  // A long line is shown as the 160 bytes around the column.
  CHECK(error_of(parens) == "scene.pss:1:269: error: nesting too deep (limit 256)\n..." +
                                parens.substr(188, 160) + "...\n" + std::string(83, ' ') + "^");
  const std::string minus = "#declare X = " + repeat("-", 300) + "1;";
  CHECK(error_of(minus) == "scene.pss:1:269: error: nesting too deep (limit 256)\n..." +
                               minus.substr(188) + "\n" + std::string(83, ' ') + "^");
  // Just under the limit still loads.
  CHECK(error_of(scene37("#declare X = " + repeat("(", 200) + "1" + repeat(")", 200) + ";")).empty());
  // Macro bodies are parsed on their own; the evaluator bounds the stacked depth.
  CHECK(error_of("#macro M(N)\n" + repeat("#if (1) ", 30) + "M(N + 1) " + repeat("#end ", 30) +
                 "\n#end\nM(0)")
            .find("error: nesting too deep while evaluating (limit 1024 levels, counting macro "
                  "calls and include files)") != std::string::npos);
}

TEST_CASE("parser limits: nested loops share a scene-wide budget") {
  ParseOptions opt;
  opt.max_loop_work = 1000;  // the default is 10,000,000; small here to keep the test fast
  CHECK(error_of("#declare I = 0;\n#while (I < 100)\n  #declare J = 0;\n"
                 "  #while (J < 100) #declare J = J + 1; #end\n  #declare I = I + 1;\n#end\n",
                 "scene.pss", opt) ==
        "scene.pss:4:3: error: scene exceeded 1000 loop iterations and macro calls in total\n"
        "  #while (J < 100) #declare J = J + 1; #end\n"
        "  ^");
  CHECK(error_of("#macro M() #end\n#for (I, 1, 2000) M() #end", "scene.pss", opt) ==
        "scene.pss:2:1: error: scene exceeded 1000 loop iterations and macro calls in total\n"
        "#for (I, 1, 2000) M() #end\n"
        "^");  // iteration 501 of #for is the 1001st unit (each iteration also calls M once)
  CHECK(error_of(scene37("#for (I, 1, 30) #for (J, 1, 30) #end #end"), "scene.pss", opt).empty());
}

TEST_CASE("parser limits: str() and chr() arguments") {
  CHECK(error_of("#declare S = str(1, 0, 1e9);") ==
        "scene.pss:1:24: error: str() precision must be a finite number from -100 to 100, found 1e+09\n"
        "#declare S = str(1, 0, 1e9);\n"
        "                       ^");
  CHECK(error_of("#declare S = str(1, sqrt(-1), 2);") ==
        "scene.pss:1:21: error: str() width must be a finite number from -100 to 100, found nan\n"
        "#declare S = str(1, sqrt(-1), 2);\n"
        "                    ^");
  CHECK(error_of("#declare S = chr(1e30);") ==
        "scene.pss:1:18: error: chr() character code must be a finite number from 0 to 255, found 1e+30\n"
        "#declare S = chr(1e30);\n"
        "                 ^");
  CHECK(eval_num("strlen(str(1e300, 100, 100))") == 402);  // 301 digits . 100 decimals: fits
  CHECK(eval_num("strlen(chr(65))") == 1);
}

TEST_CASE("parser limits: area_light sizes") {
  CHECK(error_of("light_source { 0, rgb 1 area_light x, z, 3000, 2 }") ==
        "scene.pss:1:42: error: area_light sizes must be finite numbers from 1 to 256, found 3000\n"
        "light_source { 0, rgb 1 area_light x, z, 3000, 2 }\n"
        "                                         ^");
  CHECK(error_of("light_source { 0, rgb 1 area_light x, z, 2, sqrt(-1) }") ==
        "scene.pss:1:45: error: area_light sizes must be finite numbers from 1 to 256, found nan\n"
        "light_source { 0, rgb 1 area_light x, z, 2, sqrt(-1) }\n"
        "                                            ^");
  CHECK(error_of("light_source { 0, rgb 1 area_light x, z, 1e10, 2 }").find("found 1e+10") != std::string::npos);
  Scene s = load37("light_source { 0, rgb 1 area_light x, z, 256, 2.5 }");
  CHECK(s.lights[0].size1 == 256);
  CHECK(s.lights[0].size2 == 2);  // truncated, as POV-Ray does
}

TEST_CASE("parser limits: non-finite values where finite numbers are needed") {
  CHECK(error_of("global_settings { max_trace_level sqrt(-1) }") ==
        "scene.pss:1:35: error: max_trace_level must be between 1 and 256\n"
        "global_settings { max_trace_level sqrt(-1) }\n"
        "                                  ^");
  CHECK(error_of("global_settings { assumed_gamma sqrt(-1) }") ==
        "scene.pss:1:33: error: assumed_gamma must be positive and finite\n"
        "global_settings { assumed_gamma sqrt(-1) }\n"
        "                                ^");
  // Each with the divide-by-zero warning that explains it first.
  CHECK(error_of("sphere { 0, 1 translate <1/0, 0, 0> }") ==
        "scene.pss:1:27: warning: divide by zero\n"
        "scene.pss:1:25: error: 'translate' value must be finite\n"
        "sphere { 0, 1 translate <1/0, 0, 0> }\n"
        "                        ^");
  CHECK(error_of("camera { location <0, 0, -1/0> }") ==
        "scene.pss:1:28: warning: divide by zero\n"
        "scene.pss:1:19: error: camera location must be finite\n"
        "camera { location <0, 0, -1/0> }\n"
        "                  ^");
  CHECK(error_of("light_source { <0, 1/0, 0>, rgb 1 }") ==
        "scene.pss:1:21: warning: divide by zero\n"
        "scene.pss:1:16: error: light_source position must be finite\n"
        "light_source { <0, 1/0, 0>, rgb 1 }\n"
        "               ^");
  CHECK(error_of("sphere { 0, 1 interior { ior 1/0 } }") ==
        "scene.pss:1:31: warning: divide by zero\n"
        "scene.pss:1:31: error: ior must be finite\n"  // a binary expression is located at its operator
        "sphere { 0, 1 interior { ior 1/0 } }\n"
        "                              ^");
  CHECK(error_of("global_settings { ambient_light sqrt(-1) }") ==
        "scene.pss:1:33: error: ambient_light must be finite\n"
        "global_settings { ambient_light sqrt(-1) }\n"
        "                                ^");
  CHECK(error_of("sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 0,0,1/0> }").find(
            "error: 'matrix' value must be finite") != std::string::npos);
  CHECK(error_of("camera { angle 1/0 }").find("error: camera angle must be finite") != std::string::npos);
  // 1/0 by itself is only a warning, as in POV-Ray.
  CHECK(error_of(scene37("#declare V = 1/0;")).empty());
}

TEST_CASE("parser limits: string length") {
  CHECK(error_of("#declare S = \"ab\";\n#for (I, 1, 25) #declare S = concat(S, S); #end") ==
        "scene.pss:2:30: error: concat() result longer than 1000000 characters\n"
        "#for (I, 1, 25) #declare S = concat(S, S); #end\n"
        "                             ^");
}
