// An error inside a macro or an include file says where it was called or included from,
// innermost first, after the located message and its caret.
#include <filesystem>
#include <fstream>

#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("error chain: in macro X called at / in file included from") {
  namespace fs = std::filesystem;
  const fs::path dir = temp_path("error_chain");
  fs::create_directories(dir);
  std::ofstream(dir / "m.inc") << "#macro Inner(A)\n  sphere { 0, A pigment { rgb foo } }\n#end\n"
                                  "#macro Outer(B) Inner(B) #end\nOuter(1)\n";
  const std::string main = (dir / "s.pov").string();
  std::ofstream(main) << scene37("#include \"m.inc\"\n");
  std::string error;
  try {
    load_scene_file(main);
  } catch (const SceneError& e) {
    error = e.error;
  }
  const std::string inc = (dir / "m.inc").string();
  CHECK(error == inc + ":2:31: error: unknown identifier 'foo'\n  sphere { 0, A pigment { rgb foo } }\n"
                       "                              ^\n"
                       "in macro Inner called at " + inc + ":4:17\n"
                       "in macro Outer called at " + inc + ":5:1\n"
                       "in file included from " + main + ":3:1");
  fs::remove_all(dir);
}

TEST_CASE("error chain: a deep recursion shows 8 lines and then says there are more") {
  const std::string e = error_of(scene37("#macro R(N) #if (N > 0) R(N - 1) #else #error \"bottom\" #end #end\nR(20)\n"));
  CHECK(e.find("scene.pss:3:40: error: #error: bottom\n") == 0);
  CHECK(e.find("\nin macro R called at scene.pss:3:25\n") != std::string::npos);
  size_t lines = 0;
  for (size_t p = e.find("\nin "); p != std::string::npos; p = e.find("\nin ", p + 1)) ++lines;
  CHECK(lines == 9);
  CHECK(e.substr(e.size() - 32) == "in ... (more calls and includes)");
}
