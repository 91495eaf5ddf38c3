// What a scene may read: its own folder, the include folders, the working directory, and the
// --allow-read folders; `..`, absolute paths and symbolic links that lead out are refused at
// the string that names the file, without a word of the file's content. POV-Ray's include
// folder is searched by default.
#include <doctest/doctest.h>

#include "parser/load_scene.h"
#include "tests/app_process.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

constexpr const char* kHeader = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n";
const std::string kSecret = "SECRET_FIRST_LINE do not echo me";
const std::string kRefused =
    ": it is outside the folders this scene may read (its own folder, the include folders and the working "
    "directory; --allow-read DIR adds one)";

// A scene folder and, beside it (outside it and outside the working directory), a folder
// with a file whose first line must never be shown.
struct Layout {
  TempFolder root{"access"};
  std::string scene_dir = root / "scene";
  std::string other_dir = root / "other";
  Layout() {
    std::filesystem::create_directories(scene_dir);
    std::filesystem::create_directories(other_dir);
    write_bytes(other_dir + "/secret.inc", kSecret + "\n");
    write_bytes(other_dir + "/ok.inc", "#declare R = 2;\n");
  }
  std::string scene(const std::string& body) const {
    const std::string path = scene_dir + "/s.pov";
    write_bytes(path, kHeader + body);
    return path;
  }
};

std::string error_loading(const std::string& path, const ParseOptions& opt = {}) {
  try {
    load_scene_file(path, opt);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("app access: .. and absolute paths out of the allowed folders are refused, located") {
  Layout l;
  std::string path = l.scene("#include \"../other/secret.inc\"\n");
  std::string e = error_loading(path);
  CHECK(e.rfind(path + ":3:10: error: cannot read include file \"../other/secret.inc\"" + kRefused + "\n", 0) == 0);
  CHECK(e.find("SECRET") == std::string::npos);
  path = l.scene("#include \"" + l.other_dir + "/secret.inc\"\n");
  e = error_loading(path);
  CHECK(e.rfind(path + ":3:10: error: cannot read include file \"" + l.other_dir + "/secret.inc\"" + kRefused, 0) == 0);
  CHECK(e.find("SECRET") == std::string::npos);
  // A NUL in the name: the system would open the part before it, so the name is refused.
  path = l.scene("#include concat(\"../other/ok.inc\", chr(0), \"x\")\n");
  CHECK(error_loading(path).rfind(path + ":3:10: error: cannot read include file: its name contains a NUL byte\n", 0) == 0);
  // Refused whether or not the file exists: the message tells nothing about the outside.
  path = l.scene("#include \"/nonexistent/x.inc\"\n");
  CHECK(error_loading(path).find("cannot read include file \"/nonexistent/x.inc\"" + kRefused) != std::string::npos);
}

TEST_CASE("app access: a symbolic link out of the scene's folder is refused") {
  Layout l;
  std::filesystem::create_symlink(l.other_dir + "/secret.inc", l.scene_dir + "/link.inc");
  std::filesystem::create_directory_symlink(l.other_dir, l.scene_dir + "/linkdir");
  for (const std::string name : {"link.inc", "linkdir/secret.inc"}) {
    const std::string path = l.scene("#include \"" + name + "\"\n");
    const std::string e = error_loading(path);
    CHECK(e.rfind(path + ":3:10: error: cannot read include file \"" + name + "\"" + kRefused, 0) == 0);
    CHECK(e.find("SECRET") == std::string::npos);
  }
  // A link that stays inside is fine.
  std::filesystem::copy_file(l.other_dir + "/ok.inc", l.scene_dir + "/ok.inc");
  std::filesystem::create_symlink("ok.inc", l.scene_dir + "/inner_link.inc");
  CHECK(error_loading(l.scene("#include \"inner_link.inc\"\nsphere { 0, R }\n")).empty());
}

TEST_CASE("app access: --allow-read widens the readable folders") {
  Layout l;
  const std::string path = l.scene("#include \"../other/ok.inc\"\nsphere { 0, R }\n");
  ParseOptions opt;
  opt.allow_read.push_back(l.other_dir);
  const Scene s = load_scene_file(path, opt);
  CHECK(s.objects.size() == 1);
  // Through the command line too (before the scene: a repeatable option takes one value).
  PssrayProcess p({"--allow-read", l.other_dir, path, "-q", "-W", "4", "-H", "3", "-o", l.root / "out.png"});
  CHECK_MESSAGE(p.finish() == 0, p.output());
  PssrayProcess q({path, "-q", "-W", "4", "-H", "3", "-o", l.root / "out2.png"});
  CHECK(q.finish() == 1);
  CHECK(q.output().find(path + ":3:10: error: cannot read include file \"../other/ok.inc\"" + kRefused) != std::string::npos);
}

TEST_CASE("app access: point-set data files follow the same rule, located at the string") {
  Layout l;
  std::filesystem::copy_file(source_path("tests/data/pointcloud/sphere_ascii.ply"), l.other_dir + "/cloud.ply");
  const std::string path = l.scene("point_set {\n  \"../other/cloud.ply\" }\n");
  CHECK(error_loading(path).rfind(path + ":4:3: error: point_set: cannot read file \"../other/cloud.ply\"" + kRefused, 0) == 0);
  ParseOptions opt;
  opt.allow_read.push_back(l.other_dir);
  CHECK(load_scene_file(path, opt).objects.size() == 1);
}

TEST_CASE("app access: an include that is not text is refused without echoing its bytes") {
  Layout l;
  std::filesystem::copy_file(source_path("tests/data/pointcloud/sphere_binary.ply"), l.scene_dir + "/cloud.ply");
  const std::string path = l.scene("#include \"cloud.ply\"\n");
  const std::string e = error_loading(path);
  CHECK(e.rfind(path + ":3:10: error: include file \"" + l.scene_dir + "/cloud.ply\" is not a scene file (it contains NUL bytes)\n", 0) == 0);
  for (const char c : e) CHECK((c == '\n' || (c >= 0x20 && c < 0x7f)));
}

TEST_CASE("app access: POV-Ray's include folder is searched by default, after the +L folders") {
  Layout l;
  const std::string path = l.scene("#include \"colors.inc\"\nsphere { 0, 1 pigment { NeonPink } }\n");
  CHECK(load_scene_file(path).objects.size() == 1);
  ParseOptions off;
  off.default_include_path.clear();
  CHECK(error_loading(path, off).rfind(path + ":3:10: error: cannot find include file \"colors.inc\"\n", 0) == 0);
  // A +L folder comes first: its colors.inc (without NeonPink) hides POV-Ray's.
  write_bytes(l.other_dir + "/colors.inc", "#declare Mine = 1;\n");
  ParseOptions mine;
  mine.include_paths.push_back(l.other_dir);
  CHECK(error_loading(path, mine).find("unknown identifier 'NeonPink'") != std::string::npos);
  // --no-default-include on the command line.
  PssrayProcess p({path, "-q", "-W", "4", "-H", "3", "-o", l.root / "out.png", "--no-default-include"});
  CHECK(p.finish() == 1);
  CHECK(p.output().find(path + ":3:10: error: cannot find include file \"colors.inc\"") != std::string::npos);
}

TEST_CASE("app access: the working directory is searched and readable, after POV-Ray's folder") {
  Layout l;
  const std::string work = l.root / "work";
  std::filesystem::create_directory(work);
  write_bytes(work + "/colors.inc", "#declare Mine = 1;\n");
  write_bytes(work + "/here.inc", "#declare R = 3;\n");
  const std::string path = l.scene("#include \"colors.inc\"\n#include \"here.inc\"\nsphere { 0, R pigment { NeonPink } }\n");
  // POV-Ray's colors.inc (with NeonPink) comes before the working directory's.
  PssrayProcess p({path, "-q", "-W", "4", "-H", "3", "-o", l.root / "out.png"}, in_folder(work));
  CHECK_MESSAGE(p.finish() == 0, p.output());
  // Without it, the working directory's is found.
  PssrayProcess q({path, "-q", "-W", "4", "-H", "3", "-o", l.root / "out.png", "--no-default-include"}, in_folder(work));
  CHECK(q.finish() == 1);
  CHECK_MESSAGE(q.output().find(path + ":5:25: error: unknown identifier 'NeonPink'") != std::string::npos, q.output());
}
