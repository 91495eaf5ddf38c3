// Command-line options of the pssray command, in both GNU style and POV-Ray's +/- style.
#pragma once

#include <string>
#include <vector>

namespace pss {

struct CliOptions {
  std::string scene;
  std::string output;          // empty: scene name with the format's extension
  int width = 320, height = 240;
  double aa_threshold = -1;    // < 0: off
  int threads = 0;             // 0: all cores
  bool quiet = false;
  std::string stats_file;
  std::vector<std::string> aovs;  // depth, normal
  std::vector<std::string> include_paths;
  char format = 0;             // 'N' PNG, 'E' EXR, 0: from the output file's extension
};

// Rewrites POV-Ray style arguments (+Iscene +Oout +W640 +H480 +A0.3 -A +FN +FE -D +L<dir>
// +WT2) into the GNU style ones that the option parser understands. Throws
// std::invalid_argument on a POV-Ray option it does not know.
std::vector<std::string> translate_povray_args(const std::vector<std::string>& args);

}  // namespace pss
