// libFuzzer target for the scene loader: lexer, parser, evaluator and builder on the input as a
// .pov scene (load_scene_string's steps), without rendering. Bad input must end in a SceneError (or
// another std::exception), never in a crash, a sanitizer report, a hang or unbounded memory.
//   bash tools/fuzz.sh scene 1800 -rss_limit_mb=4096
#include <cstdint>
#include <exception>
#include <string>

#include "parser/builder.h"
#include "parser/evaluator.h"
#include "parser/load_scene.h"

namespace {

// Only #include reads a file here (the builder's finder below finds none). An include that
// could leave the working directory (an absolute path, a step up, or chr() to spell either)
// is not run, so an include reads at most a file under it, and that only as scene text.
bool may_read_outside(const std::string& text) {
  if (text.find("include") == std::string::npos) return false;
  return text.find("..") != std::string::npos || text.find("\"/") != std::string::npos ||
         text.find("chr") != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (may_read_outside(text)) return 0;
  pss::ParseOptions options;
  options.image_width = 16;
  options.image_height = 12;
  // Loops, macro calls and the objects built: keeps one input well under a second.
  options.max_loop_work = 2000;
  options.max_objects = 20000;
  try {
    // load_scene_string's two steps, with a file finder that finds nothing: a point_set is
    // never loaded (no file read, no surface set-up that could take long).
    pss::Evaluator ev(options);
    (void)pss::build_scene(ev.run(text, "fuzz.pov"), [](const std::string&, const std::string&) {
      return std::string();
    });
  } catch (const std::exception&) {
    // SceneError and friends: the expected outcome for most inputs.
  }
  return 0;
}
