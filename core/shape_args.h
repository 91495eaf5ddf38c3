// What a primitive's factory reads from the scene: its positional arguments and keywords,
// already evaluated. Implemented by the parser's evaluator; a factory throws ShapeError
// (message only; the evaluator adds file:line:col) on bad values.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.h"

namespace pss {

class Function;

// An object given as a shape's keyword value (isosurface's contained_by { box { } }): its
// keyword and positional values, each as its numbers (a float has one).
struct NestedShapeArgs {
  std::string keyword;
  std::vector<std::vector<double>> values;
  bool transformed = false;  // it carries transforms or other modifiers
};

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
  // A `function { }` positional argument; a keyword's list of numbers (evaluate a, b, c);
  // an object keyword's object. Defaults for readers that have none of these.
  virtual std::shared_ptr<const Function> function(int index) const {
    (void)index;
    return nullptr;
  }
  virtual std::optional<std::vector<double>> keyword_numbers(const std::string& keyword) const {
    (void)keyword;
    return std::nullopt;
  }
  virtual std::optional<NestedShapeArgs> keyword_object(const std::string& keyword) const {
    (void)keyword;
    return std::nullopt;
  }
  // The linear part of the object's transform to world space, for a shape POV-Ray builds
  // after transforming it (bicubic_patch measures its flatness there). A shape shared by
  // copies of a declared object gets its first copy's.
  virtual Eigen::Matrix3d world_linear() const { return Eigen::Matrix3d::Identity(); }
  // "file:line:col: warning: <shape>: ", for messages the shape gives later (render notes).
  virtual std::string warning_prefix() const { return ""; }
  // Resolves a data file path the way the scene language does (scene folder, then +L paths);
  // throws ShapeError naming the file when not found.
  virtual std::string resolve_path(const std::string& path) const = 0;
  // Non-fatal diagnostics (e.g. "12 duplicate points merged"), reported with the location.
  virtual void warn(const std::string& message) const = 0;
};

}  // namespace pss
