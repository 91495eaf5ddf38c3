// #if branches that each carry half of a construct closed or opened outside the #if (hoisted
// over their directive body: parser/language/hoisted_branches.h), and directives among #write's
// values (shapes.inc's HFCreate_ builds a mesh2 inline or writes it that way).
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

namespace fs = std::filesystem;

std::string first_error_line(const std::string& text, const std::string& name = "scene.pss",
                       const ParseOptions& opt = {}) {
  const std::string e = error_of(text, name, opt);
  return e.substr(0, e.find('\n'));
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// HFCreate_'s shape in small: a mesh2 of three points, written to F when W, else inline.
const std::string kGrid =
    "#macro Grid(W, F)\n"
    "  #if (W) #fopen Out F write #write (Out, \"mesh2 {\\nvertex_vectors {\\n\", 3, #else mesh2 { "
    "vertex_vectors { 3, #end\n"
    "  #local I = 0;\n"
    "  #while (I < 3)\n"
    "    #if (W) \",\\n\", <I, 0, I>, #else <I, 0, I>, #end\n"
    "    #local I = I + 1;\n"
    "  #end\n"
    "  #if (W) \"\\n}\\n\") #else } #end\n"
    "  #if (W) #write (Out, \"face_indices {\\n1,\\n\", <0, 1, 2>, \"\\n}\\n}\\n\") #fclose Out\n"
    "  #else face_indices { 1, <0, 1, 2> } }\n"
    "  #end\n"
    "#end\n";

}  // namespace

TEST_CASE("hoisted branches: a macro builds a mesh2 inline or writes it with #write, as POV-Ray reads both") {
  CHECK(eval_vec("max_extent(M)", kGrid + "#declare M = object { Grid(0, \"\") }") == Vec3(2, 0, 2));
  const fs::path dir = temp_path("hoisted_write");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string mesh = (dir / "grid.inc").string();
  ParseOptions opt;
  opt.allow_write = {dir.string()};
  // the written file is the scene's until the parse ends; the next scene includes it
  load_scene_string(scene37(kGrid + "Grid(1, \"" + mesh + "\")\n"), (dir / "w.pov").string(), opt);
  CHECK(file_text(mesh) ==
        "mesh2 {\nvertex_vectors {\n3,\n<0,0,0> ,\n<1,0,1> ,\n<2,0,2> \n}\nface_indices {\n1,\n<0,1,2> "
        "\n}\n}\n");
  Scene back =
      load_scene_string(scene37("object { #include \"grid.inc\" }\n"), (dir / "r.pov").string(), opt);
  CHECK(back.objects.size() == 1);
  // outside the --allow-write folders the write branch stops with the policy's error
  CHECK(first_error_line(scene37(kGrid + "Grid(1, \"" + mesh + "\")\n")) ==
        "scene.pss:4:22: error: cannot write #fopen file \"" + mesh +
            "\": it is outside the folders this scene may write (none unless --allow-write DIR gives one)");
  fs::remove_all(dir);
}

TEST_CASE("hoisted branches: the branch taken closes the block, in every form of #if") {
  const std::string u = "union { sphere { 0, 1 } #if (W) } #else sphere { x, 1 } } #end\n";
  CHECK(csg(load37("#declare W = 1;\n" + u), 0).children().size() == 1);
  CHECK(csg(load37("#declare W = 0;\n" + u), 0).children().size() == 2);
  const std::string d = "union { sphere { 0, 1 } #ifdef (A) } #elseif (B) sphere { x, 1 } } #end\n";
  CHECK(csg(load37("#declare A = 0;\n" + d), 0).children().size() == 1);
  CHECK(csg(load37("#declare B = 1;\n" + d), 0).children().size() == 2);
  // no branch taken: the copy without the #if does not close the union, and says so there
  CHECK(first_error_line(scene37("#declare B = 0;\n" + d)) ==
        "scene.pss:4:68: error: expected '}' to close 'union' at 4:1, found '#end'");
}

TEST_CASE("hoisted branches: not when the body may change the condition, and errors keep their place") {
  // the body sets W before the #if: running the condition first would not be what POV-Ray does
  CHECK(first_error_line(
            scene37("#declare W = 1;\nunion { #declare W = 0; sphere { 0, 1 } #if (W) } #else } #end\n")) ==
        "scene.pss:4:49: error: expected '#end' to close '#if' at 4:41, found '}'");
  // nor a condition that goes on past its parentheses (it is not one group to copy)
  CHECK(first_error_line(scene37("#declare W = 1;\nunion { sphere { 0, 1 } #if (W) | (0) } #else } #end\n")) ==
        "scene.pss:4:39: error: expected '#end' to close '#if' at 4:25, found '}'");
  // a condition with rand() may not move either
  CHECK(first_error_line(
            scene37("#declare S = seed(1);\nunion { sphere { 0, 1 } #if (rand(S) < 2) } #else } #end\n")) ==
        "scene.pss:4:43: error: expected '#end' to close '#if' at 4:25, found '}'");
  // the taken branch leaves the union open: the error is where the text as written ends it
  CHECK(first_error_line(
            scene37("#declare W = 1;\nunion { sphere { 0, 1 } #if (W) sphere { x, 1 } #else } #end\n")) ==
        "scene.pss:4:49: error: expected '}' to close 'union' at 4:1, found '#else'");
}

TEST_CASE("#write: directives among its values, and a file closed while its #write runs") {
  const fs::path dir = temp_path("hoisted_write_loop");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "o.txt").string();
  ParseOptions opt;
  opt.allow_write = {dir.string()};
  load_scene_string(
      scene37("#fopen F \"" + out + "\" write\n#write (F, #for (I, 1, 3) I, \",\" #end \"\\n\")\n" +
              "#write (F #if (0) \"no\" #else \"yes\" #end uint8 65)\n#fclose F\n"),
      "t.pov", opt);
  CHECK(file_text(out) == "1,2,3,\nyesA");
  CHECK(first_error_line(scene37("#fopen F \"" + out + "\" write\n#write (F, \"a\" #fclose F)\n"), "t.pov", opt) ==
        "t.pov:4:1: error: 'F' was closed while its #write ran");
  CHECK(first_error_line(scene37("#fopen F \"" + out + "\" write\n#write (F, #while (1) \"a\" }\n"), "t.pov",
                   opt) == "t.pov:4:27: error: expected '#end' to close '#while' at 4:12, found '}'");
  fs::remove_all(dir);
}
