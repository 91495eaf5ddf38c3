// What a pattern's factory reads from the scene: the pattern's own parameters, already
// evaluated, by the names its registry entry (parser/texture/pattern_registry.cpp) gives them.
// Implemented by the parser's evaluator; a factory throws PatternError (message only; the
// evaluator adds file:line:col) on bad values.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.h"

namespace pss {

class Function;

struct PatternError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class PatternArgs {
 public:
  virtual ~PatternArgs() = default;
  // Whether a parameter (positional or keyword) was given.
  virtual bool has(const std::string& name) const = 0;
  // A parameter's value; a float read as a vector is <f, f, f>, a vector read as a float is
  // its first component; `fallback` when not given.
  virtual double number(const std::string& name, double fallback) const = 0;
  virtual Vec3 vector(const std::string& name, const Vec3& fallback) const = 0;
  // Every number given for a parameter (vector components flattened: `interior 1, 0.5` is
  // {1, 0.5}, `form <1, 0, 0>` is {1, 0, 0}); empty when not given.
  virtual std::vector<double> numbers(const std::string& name) const = 0;
  virtual std::string word(const std::string& name) const = 0;  // "" when not given
  // A user function given for a parameter (the function pattern's `function { }`); null when
  // not given.
  virtual std::shared_ptr<const Function> function(const std::string& name) const {
    (void)name;
    return nullptr;
  }
  // Resolves a data file (density_file) the way the scene language does.
  virtual std::string resolve_path(const std::string& path) const = 0;
  virtual void warn(const std::string& message) const = 0;
  // global_settings { number_of_waves } in force (ripples, waves).
  virtual int number_of_waves() const { return 10; }
};

}  // namespace pss
