// The scene language's entry points: a .pss/.pov file (a subset of POV-Ray 3.7's SDL, see
// docs/language.md) evaluated into a render-ready Scene.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene.h"
#include "parser/scene_error.h"

namespace pss {

struct ParseOptions {
  std::vector<std::string> include_paths;  // +L folders, searched after the including file's folder
  // POV-Ray's own include folder (colors.inc, ...), searched after the +L folders and before
  // the working directory, as in POV-Ray's default library path. Empty: not searched.
  std::string default_include_path = "/usr/share/povray-3.7/include";
  // Folders the scene may read beyond its own folder, the include folders and the working
  // directory (parser/file_access.h).
  std::vector<std::string> allow_read;
  // Folders #fopen may write and append files under (none by default: a scene writes nothing).
  std::vector<std::string> allow_write;
  // Where #debug text goes, as it is parsed (POV-Ray's debug stream). Empty: std::cerr.
  std::function<void(const std::string&)> debug_output;
  // Declare=Name=Value of POV-Ray's ini files and command line: globals set before the scene.
  std::vector<std::pair<std::string, double>> declares;
  // What the image_width / image_height keywords read (the render size, +W +H).
  int image_width = 320;
  int image_height = 240;
  // What clock, clock_delta, clock_on, frame_number, initial_frame, final_frame,
  // initial_clock and final_clock read. A still is POV-Ray's defaults, all 0 (measured with
  // POV-Ray 3.7 without animation options).
  struct Animation {
    double clock = 0, clock_delta = 0;
    bool clock_on = false;
    int frame_number = 0, initial_frame = 0, final_frame = 0;
    double initial_clock = 0, final_clock = 0;
  } animation;
  // Loop iterations plus macro calls the whole scene may run (nested loops multiply).
  long long max_loop_work = 10000000;
  // Render objects (primitives, CSG nodes, lights; each copy counts) the whole scene may make:
  // 100k spheres with a pigment each take 276 MB, 1M copies of one sphere 450 MB (measured).
  long long max_objects = 1000000;
};

// Both throw SceneError (what() = "file:line:col: error: message", the line, a caret line).
Scene load_scene_file(const std::string& path, const ParseOptions& options = {});
Scene load_scene_string(const std::string& text, const std::string& file_name,
                        const ParseOptions& options = {});

}  // namespace pss
