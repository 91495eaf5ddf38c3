// The exception every scene-language failure ends in; what() is the complete formatted
// diagnostic (file:line:col: error: message, the source line, a caret under the column),
// preceded by the warnings issued before it, one a line: they often explain it (a divide by
// zero before "radius must be finite"), and a caller printing what() shows them all.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace pss {

struct SceneError : std::runtime_error {
  explicit SceneError(const std::string& diagnostic) : std::runtime_error(diagnostic), error(diagnostic) {}
  // `e` with the warnings issued before it (which it must not carry already).
  SceneError(std::vector<std::string> earlier_warnings, const SceneError& e)
      : std::runtime_error(joined(earlier_warnings) + e.error), warnings(std::move(earlier_warnings)),
        error(e.error) {}

  std::vector<std::string> warnings;  // issued before the error, in order (also in what())
  std::string error;                  // the diagnostic alone

 private:
  static std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
  }
};

}  // namespace pss
