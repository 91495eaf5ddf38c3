// #fopen / #read / #write / #fclose, #debug and #undef as POV-Ray 3.7 runs them (each rule
// measured with POV-Ray 3.7's #debug output; see parser/language/eval_file_io.cpp).
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

namespace fs = std::filesystem;

// A fresh folder for one test, with the scene file t.pov in it.
struct Folder {
  fs::path dir;
  explicit Folder(const std::string& name) : dir(temp_path(name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Folder() { fs::remove_all(dir); }
  std::string put(const std::string& file, const std::string& text) const {
    std::ofstream(dir / file, std::ios::binary) << text;
    return (dir / file).string();
  }
  std::string get(const std::string& file) const {
    std::ifstream in(dir / file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  bool has(const std::string& file) const { return fs::exists(dir / file); }
};

// The #debug text a scene prints while it loads.
std::string debug_of(const std::string& path, ParseOptions opt = {}) {
  std::string out;
  opt.debug_output = [&out](const std::string& s) { out += s; };
  load_scene_file(path, opt);
  return out;
}

std::string error_in(const std::string& path, const ParseOptions& opt = {}) {
  try {
    load_scene_file(path, opt);
  } catch (const SceneError& e) {
    return e.error;
  }
  return {};
}

}  // namespace

TEST_CASE("file io: #write prints floats as %g, vectors as <a,b,c> and a space, strings as they are") {
  Folder f("io_write");
  const std::string w = (f.dir / "out.txt").string();
  const std::string scene = f.put("t.pov", scene37(
      "#fopen F \"" + w + "\" write\n"
      "#write (F, 1/3, \"|\", 1e10, \"|\", -0.5, \"|\", 1e-7, \"|\", 123456789, \"|\", <1/3, 2, -3>, \"|\", <1, 2>, \"\\n\")\n"
      "#fclose F\n"
      "#fopen F \"" + w + "\" append\n#write (F \"app\\n\" uint8 65, sint16be -2, uint16le 258)\n#fclose F\n"));
  ParseOptions opt;
  opt.allow_write = {f.dir.string()};
  load_scene_file(scene, opt);
  CHECK(f.get("out.txt") == std::string("0.333333|1e+10|-0.5|1e-07|1.23457e+08|<0.333333,2,-3> |<1,2> \napp\n") +
                                "A\xff\xfe\x02\x01");
}

TEST_CASE("file io: writes only under --allow-write folders, and only when the parse succeeds") {
  Folder f("io_write_policy");
  const std::string w = (f.dir / "out.txt").string();
  const std::string scene = f.put("t.pov", scene37("#fopen F \"" + w + "\" write\n#write (F, 1)\n"));
  CHECK(error_in(scene) == scene + ":3:10: error: cannot write #fopen file \"" + w +
                               "\": it is outside the folders this scene may write (none unless --allow-write DIR "
                               "gives one)\n#fopen F \"" + w + "\" write\n         ^");
  ParseOptions opt;
  opt.allow_write = {f.dir.string()};
  load_scene_file(scene, opt);  // left open: written when the parse ends
  CHECK(f.get("out.txt") == "1");
  fs::remove(f.dir / "out.txt");
  const std::string failing = f.put("u.pov", scene37("#fopen F \"" + w + "\" write\n#write (F, 1)\n#error \"stop\"\n"));
  CHECK(error_in(failing, opt).find(failing + ":5:1: error: #error: stop") == 0);
  CHECK_FALSE(f.has("out.txt"));  // written whole or not at all
  // colours cannot be written (POV-Ray: "Expected 'string', color keyword found")
  const std::string colour = f.put("c.pov", scene37("#fopen F \"" + w + "\" write\n#write (F, rgb 1)\n"));
  CHECK(error_in(colour, opt).find(colour + ":4:12: error: #write writes floats, vectors and strings, not a colour") == 0);
}

TEST_CASE("file io: #read takes comma-separated literals; the end of the file deletes the handle") {
  Folder f("io_read");
  f.put("d.txt", "1.5, <4,5,-6>, \"a\\\"b\",\n7, -8e1 ,9\n");
  f.put("a.txt", "1,2,3");
  f.put("b.txt", "1,2,3,\n\n");
  f.put("e.txt", "");
  const std::string scene = f.put("t.pov", scene37(
      "#fopen G \"d.txt\" read\n#read (G, A, B, C)\n"
      "#debug concat(str(A,0,1), \" \", vstr(3, B, \",\", 0, 0), \" \", C, \"\\n\")\n"
      "#while (defined(G)) #read (G, D) #debug str(D, 0, 0) #end\n#debug \"\\n\"\n"
      "#macro T(Name) #declare N = 0; #fopen H Name read\n"
      "  #while (defined(H)) #read (H, D) #declare N = N + 1; #end #debug concat(Name, str(N, 1, 0), \" \") #end\n"
      "T(\"a.txt\") T(\"b.txt\") T(\"e.txt\")\n"
      "#fopen H \"a.txt\" read #read (H, P) #fclose H #ifdef (H) #debug \"open\" #else #debug \"closed\" #end\n"));
  CHECK(debug_of(scene) == "1.5 4,5,-6 a\"b\n7-809\na.txt3 b.txt4 e.txt1 closed");
}

TEST_CASE("file io: #read errors name the data file or the directive") {
  Folder f("io_read_errors");
  f.put("d.txt", "1,\n  foo\n");
  f.put("s.txt", "\"text\"\n");
  const std::string bad = f.put("t.pov", scene37("#fopen G \"d.txt\" read\n#read (G, A, B)\n"));
  CHECK(error_in(bad) == (f.dir / "d.txt").string() +
                             ":2:3: error: expected a float literal in the data file, found 'foo'\n  foo\n  ^");
  const std::string kind = f.put("k.pov", scene37("#declare A = 1;\n#fopen G \"s.txt\" read\n#read (G, A)\n"));
  CHECK(error_in(kind).find(kind + ":5:11: error: #read gives a string for 'A', which holds a float") == 0);
  const std::string closed = f.put("c.pov", scene37("#read (G, A)\n"));
  CHECK(error_in(closed).find(closed + ":3:1: error: 'G' is not an open file (#fopen it first)") == 0);
  const std::string twice = f.put("w.pov", scene37("#fopen G \"s.txt\" read\n#fopen G \"s.txt\" read\n"));
  CHECK(error_in(twice).find(twice + ":4:1: error: file handle 'G' is already open (#fclose it first)") == 0);
  const std::string outside = f.put("o.pov", scene37("#fopen G \"/etc/passwd\" read\n"));
  CHECK(error_in(outside).find(outside + ":3:10: error: cannot read #fopen file \"/etc/passwd\": it is outside the "
                               "folders this scene may read") == 0);
}

TEST_CASE("debug: #debug text goes out as it is parsed, before a later error") {
  Folder f("io_debug");
  const std::string scene = f.put("t.pov", scene37("#debug \"one\\n\"\n#debug concat(\"v=\", vstr(3, <1,2,3>, \",\", 0, 1))\n#error \"two\""));
  std::string out;
  ParseOptions opt;
  opt.debug_output = [&out](const std::string& s) { out += s; };
  CHECK(error_in(scene, opt).find(scene + ":5:1: error: #error: two") == 0);
  CHECK(out == "one\nv=1.0,2.0,3.0");
}

TEST_CASE("undef: removes the innermost variable of the name only") {
  // POV-Ray 3.7: after #local X = 2; #undef X in a macro, X is the global again.
  Folder f("io_undef");
  const std::string scene = f.put("t.pov", scene37(
      "#declare X = 1;\n#macro M() #local X = 2; #undef X #debug str(X, 0, 0) #undef X #end\nM()\n"
      "#ifdef (X) #debug \"defined\" #else #debug \" undefined\" #end\n"));
  CHECK(debug_of(scene) == "1 undefined");
}
