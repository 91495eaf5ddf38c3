// Animation and ini files end to end: each frame parsed afresh with POV-Ray 3.7's clock values
// (measured: povray +KFI1 +KFF4 +KC ... printing the constants with #debug), frames numbered
// as POV-Ray numbers them, ini files with sections, Declare=.
#include <filesystem>
#include <fstream>

#include "tests/app_process.h"
#include "tests/test_support.h"

using namespace pss::test;

namespace {

namespace fs = std::filesystem;

struct AnimFolder {
  fs::path dir;
  explicit AnimFolder(const std::string& name) : dir(temp_path(name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    // Prints the animation constants of each frame.
    std::ofstream(dir / "a.pov") << "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
                                    "#debug concat(\"[\", str(frame_number, 0, 0), \" \", str(clock, 0, 3), \" \", "
                                    "str(clock_delta, 0, 3), \" \", str(clock_on, 0, 0), \" \", str(initial_frame, 0, 0), "
                                    "\" \", str(final_frame, 0, 0), \" \", str(initial_clock, 0, 1), \" \", "
                                    "str(final_clock, 0, 1), \"]\")\n"
                                    "#ifdef (Q) #debug concat(\"Q=\", str(Q, 0, 1)) #end\n"
                                    "sphere { 0, 1 pigment { rgb clock } }\n";
  }
  ~AnimFolder() { fs::remove_all(dir); }
};

PssrayRun pssray_in(const fs::path& dir, const std::vector<std::string>& args) {
  std::vector<std::string> all = args;
  all.insert(all.end(), {"-W", "4", "-H", "4", "-q"});
  PssrayProcess p(all, in_folder(dir.string()));
  const int code = p.finish();
  return {code, p.output()};
}

}  // namespace

TEST_CASE("animation: clock values and frame names as POV-Ray 3.7 gives them") {
  AnimFolder f("anim_clock");
  PssrayRun r = pssray_in(f.dir, {"a.pov", "+KFI1", "+KFF4", "+KC"});
  CHECK(r.code == 0);
  CHECK(r.output == "[1 0.000 0.250 1 1 5 0.0 1.0]\n[2 0.250 0.250 1 1 5 0.0 1.0]\n[3 0.500 0.250 1 1 5 0.0 1.0]\n"
                 "[4 0.750 0.250 1 1 5 0.0 1.0]\n");
  for (const char* name : {"a1.png", "a2.png", "a3.png", "a4.png"}) CHECK(fs::exists(f.dir / name));
  r = pssray_in(f.dir, {"a.pov", "+KFI1", "+KFF10", "+KI2", "+KF20", "+SF9", "+EF10", "+Oout"});
  CHECK(r.code == 0);
  CHECK(r.output == "[9 18.000 2.000 1 1 10 2.0 20.0]\n[10 20.000 2.000 1 1 10 2.0 20.0]\n");
  CHECK(fs::exists(f.dir / "out09.png"));  // as many digits as the final frame has
  CHECK(fs::exists(f.dir / "out10.png"));
  CHECK_FALSE(fs::exists(f.dir / "out08.png"));
  // A still: all 0, and +K gives it a clock and clock_on.
  CHECK(pssray_in(f.dir, {"a.pov", "+KFI1", "+KFF1"}).output == "[0 0.000 0.000 0 0 0 0.0 0.0]\n");
  CHECK(pssray_in(f.dir, {"a.pov", "+K0.5"}).output == "[0 0.500 0.000 1 0 0 0.0 0.0]\n");
  r = pssray_in(f.dir, {"a.pov", "+KFI3", "+KFF1"});
  CHECK(r.code == 2);
  CHECK(r.output == "pssray: final frame 1 is before initial frame 3\n");
}

TEST_CASE("animation: POV-Ray ini files, sections and Declare=") {
  AnimFolder f("anim_ini");
  fs::create_directories(f.dir / "sub");
  std::ofstream(f.dir / "sub" / "a.ini") << "; a comment\nInput_File_Name=../a.pov\nOutput_File_Name=frame\n"
                                            "Initial_Frame=1\nFinal_Frame=3 ; frames\nInitial_Clock=0\nFinal_Clock=1\n"
                                            "Cyclic_Animation=off\nPause_when_Done=off\nDeclare=Q=2.5\n+w4 +h4\n"
                                            "[Two]\nSubset_Start_Frame=2\nSubset_End_Frame=2\nInitial_Frame=1\n"
                                            "Final_Frame=3\nInput_File_Name=../a.pov\n";
  PssrayRun r = pssray_in(f.dir, {"sub/a.ini"});
  CHECK(r.code == 0);
  CHECK(r.output == "[1 0.000 0.500 1 1 3 0.0 1.0]Q=2.5\n[2 0.500 0.500 1 1 3 0.0 1.0]Q=2.5\n[3 1.000 0.500 1 1 3 0.0 1.0]Q=2.5\n");
  for (const char* name : {"frame1.png", "frame2.png", "frame3.png"}) CHECK(fs::exists(f.dir / name));
  r = pssray_in(f.dir, {"+Isub/a.ini[two]", "-o", "two.png"});
  CHECK(r.code == 0);
  CHECK(r.output == "[2 0.500 0.500 1 1 3 0.0 1.0]\n");
  CHECK(fs::exists(f.dir / "two2.png"));
  // +I after the ini overrides its Input_File_Name, as in POV-Ray (reflection.ini names a file
  // that is not there); the last scene given counts.
  std::ofstream(f.dir / "gone.ini") << "Input_File_Name=gone.pov\nInitial_Frame=1\nFinal_Frame=2\n";
  r = pssray_in(f.dir, {"gone.ini", "+Ia.pov", "-o", "g.png"});
  CHECK(r.code == 0);
  CHECK(r.output == "[1 0.000 1.000 1 1 2 0.0 1.0]\n[2 1.000 1.000 1 1 2 0.0 1.0]\n");
  CHECK(fs::exists(f.dir / "g1.png"));
  std::ofstream(f.dir / "bad.ini") << "Width=4\nRadiosity_Vain_Pretrace=on\n";
  r = pssray_in(f.dir, {"bad.ini", "a.pov"});
  CHECK(r.code == 2);
  CHECK(r.output == "pssray: bad.ini:2: unsupported ini option 'Radiosity_Vain_Pretrace'\n");
  r = pssray_in(f.dir, {"a.pov", "Declare=1Q=2"});
  CHECK(r.code == 2);
  CHECK(r.output == "pssray: Declare=1Q=2: expected Declare=NAME=VALUE with a number as the value\n");
}
