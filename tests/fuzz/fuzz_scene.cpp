// libFuzzer target for the scene loader: lexer, parser, evaluator and builder on the input as a
// .pov scene (load_scene_string's steps), without rendering. Bad input must end in a SceneError (or
// another std::exception), never in a crash, a sanitizer report, a hang or unbounded memory.
//   bash tools/fuzz.sh scene 1800 -rss_limit_mb=4096
#include <cstdint>
#include <exception>
#include <string>

#include "parser/builder.h"
#include "parser/evaluator.h"
#include "parser/file_access.h"
#include "parser/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Includes are confined by the scene language's file access rules (parser/file_access.h:
  // the scene's folder, +L folders and the working directory); POV-Ray's include folder is
  // left out so each input costs only its own text.
  pss::ParseOptions options;
  options.default_include_path.clear();
  options.image_width = 16;
  options.image_height = 12;
  // Loops, macro calls and the objects built: keeps one input well under a second.
  options.max_loop_work = 2000;
  options.max_objects = 20000;
  try {
    // load_scene_string's two steps, with a data-file finder that finds nothing: a point_set
    // is never loaded (no cloud read, no surface set-up that could take long).
    pss::Evaluator ev(options);
    (void)pss::build_scene(ev.run(text, "fuzz.pov"), [](const std::string& name, const std::string&,
                                                         const std::string& what) {
      return pss::FileLookup{"", "fuzz_scene reads no " + what + " (\"" + name + "\")"};
    });
  } catch (const std::exception&) {
    // SceneError and friends: the expected outcome for most inputs.
  }
  return 0;
}
