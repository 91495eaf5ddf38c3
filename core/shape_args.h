// What a primitive's factory reads from the scene: its positional arguments and keywords,
// already evaluated. Implemented by the parser's evaluator; a factory throws ShapeError
// (message only; the evaluator adds file:line:col) on bad values.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.h"

namespace pss {

struct ShapeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ShapeArgs {
 public:
  virtual ~ShapeArgs() = default;
  // Positional arguments in order, as declared in the shape's registry entry.
  virtual double number(int index) const = 0;
  virtual Vec3 vector(int index) const = 0;
  virtual std::string string(int index) const = 0;
  // A `<A1, A2, ...>` list of any length (poly's coefficients).
  virtual std::vector<double> coefficients(int index) const = 0;
  // How many positional values there are, and one as its components (a number: 1, a vector:
  // 2 or more), for the shapes whose registry entry ends in a Values list (prism's points).
  virtual int count() const { return 0; }
  virtual std::vector<double> components(int index) const {
    throw ShapeError("argument " + std::to_string(index + 1) + " is missing");
  }
  // Keyword flags (e.g. "open") and keyword values (e.g. "feature_size 0.004").
  virtual bool flag(const std::string& keyword) const = 0;
  virtual std::optional<double> keyword_number(const std::string& keyword) const = 0;
  virtual std::optional<std::string> keyword_word(const std::string& keyword) const = 0;
  // Resolves a data file path the way the scene language does (scene folder, then +L paths);
  // throws ShapeError naming the file when not found.
  virtual std::string resolve_path(const std::string& path) const = 0;
  // Non-fatal diagnostics (e.g. "12 duplicate points merged"), reported with the location.
  virtual void warn(const std::string& message) const = 0;
};

}  // namespace pss
