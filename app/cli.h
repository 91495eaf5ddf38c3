// Command-line options of the pssray command, in both GNU style and POV-Ray's +/- style.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/animation.h"

namespace pss {

struct CliOptions {
  std::string scene;
  std::string output;          // empty: scene name with the format's extension
  bool exr = false;            // OpenEXR output (from -o's extension, else --format); else PNG
  int width = 320, height = 240;
  double aa_threshold = -1;    // < 0: off
  int threads = 0;             // 0: all cores
  bool quiet = false;
  std::string stats_file;
  std::vector<std::string> aovs;  // depth, normal
  std::vector<std::string> include_paths;
  bool no_default_include = false;     // do not search POV-Ray's include folder
  std::vector<std::string> allow_read;   // folders the scene may read beyond the default ones
  std::vector<std::string> allow_write;  // folders #fopen may write files under (default: none)
  bool no_partial = false;     // interrupted: write no image at all
  AnimationOptions animation;  // +KFI +KFF +KI +KF +SF +EF +KC +K
  std::vector<std::pair<std::string, double>> declares;  // Declare=Name=Value
  bool want_depth() const;
  bool want_normal() const;
};

// Parses and checks the command line into opt. Returns the exit code when the program should
// stop now (0 after --help, 2 on a usage error, with the message printed), else nothing.
std::optional<int> parse_command_line(int argc, char** argv, CliOptions& opt);

// Rewrites POV-Ray style arguments (+Iscene +Oout +W640 +H480 +A0.3 -A +FN +FE -D +L<dir>
// +WT2, the animation switches +KFI +KFF +KI +KF +SF +EF +KC +K, Declare=N=V, and ini files
// `scene.ini[Section]` or `+Iscene.ini`, expanded in place) into the GNU style ones that the
// option parser understands. Throws std::invalid_argument on a POV-Ray option it does not know.
std::vector<std::string> translate_povray_args(const std::vector<std::string>& args);

}  // namespace pss
