// The exception every scene-language failure ends in; what() is the complete formatted
// diagnostic (file:line:col: error: message, the source line, a caret under the column).
#pragma once

#include <stdexcept>
#include <string>

namespace pss {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace pss
