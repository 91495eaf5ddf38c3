#include "parser/load_scene.h"

#include <fstream>
#include <sstream>

#include "parser/builder.h"
#include "parser/evaluator.h"

namespace pss {

Scene load_scene_string(const std::string& text, const std::string& file_name, const ParseOptions& options) {
  Evaluator ev(options);
  SceneDesc desc = ev.run(text, file_name);
  return build_scene(std::move(desc), [&ev](const std::string& name, const std::string& folder, const std::string& what) {
    return ev.find_file(name, folder, what);
  });
}

Scene load_scene_file(const std::string& path, const ParseOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": error: cannot open scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_scene_string(ss.str(), path, options);
}

}  // namespace pss
