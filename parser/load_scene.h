// The scene language's entry points: a .pss/.pov file (a subset of POV-Ray 3.7's SDL, see
// docs/language.md) evaluated into a render-ready Scene.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"
#include "parser/scene_error.h"

namespace pss {

struct ParseOptions {
  std::vector<std::string> include_paths;  // +L folders, searched after the including file's folder
  // What the image_width / image_height keywords read (the render size, +W +H).
  int image_width = 320;
  int image_height = 240;
  // Loop iterations plus macro calls the whole scene may run (nested loops multiply).
  long long max_loop_work = 10000000;
};

// Both throw SceneError (what() = "file:line:col: error: message", the line, a caret line).
Scene load_scene_file(const std::string& path, const ParseOptions& options = {});
Scene load_scene_string(const std::string& text, const std::string& file_name,
                        const ParseOptions& options = {});

}  // namespace pss
