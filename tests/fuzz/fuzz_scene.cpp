// libFuzzer target for the scene loader: lexer, parser, evaluator and builder on the input as a
// .pov scene (pss::load_scene_string), without rendering. Bad input must end in a SceneError (or
// another std::exception), never in a crash, a sanitizer report, a hang or unbounded memory.
//   bash tools/fuzz.sh scene 1800 -rss_limit_mb=4096
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "parser/load_scene.h"

namespace {

// The scene is evaluated in an empty folder of its own, so include files and point clouds it
// names by relative path are not found (a quick error instead of reading whatever is there).
const std::string& empty_scene_folder() {
  static const std::string folder = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "pssray_fuzz_scene_XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    std::filesystem::current_path(pattern);
    return pattern;
  }();
  return folder;
}

// Paths that could leave the empty folder: an absolute path or a step up. A scene would need
// these to read a file outside it; such inputs are not run.
bool names_outside_files(const std::string& text) {
  return text.find("..") != std::string::npos || text.find("\"/") != std::string::npos ||
         text.find("chr") != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (names_outside_files(text)) return 0;
  pss::ParseOptions options;
  options.image_width = 16;
  options.image_height = 12;
  // Loops, macro calls and the objects built: keeps one input well under a second.
  options.max_loop_work = 2000;
  options.max_objects = 20000;
  try {
    (void)pss::load_scene_string(text, empty_scene_folder() + "/fuzz.pov", options);
  } catch (const std::exception&) {
    // SceneError and friends: the expected outcome for most inputs.
  }
  return 0;
}
