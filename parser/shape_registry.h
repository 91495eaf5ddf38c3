// The primitives the scene language knows: keyword, positional arguments, keywords, factory.
// Adding a primitive is one line in shape_registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/shape.h"
#include "core/shape_args.h"

namespace pss {

// Coefficients: a `<...>` list of any length (poly, cubic, quartic).
// Values: the rest of the leading values, comma-separated numbers and vectors of any count
// (prism's heights, point count and points), each its own positional value; the last entry.
// Function: a `function { }` (isosurface, parametric).
enum class ArgType { Float, Vector, String, Coefficients, Values, Function };
// Object: `contained_by { box { } }`, a body holding one object; Floats3: `evaluate a, b, c`.
// Values2: two values, numbers or vectors, the comma optional (`slice <n>, d`), read as their
// components in a row; Call2: `pwr(X, Y)`; FloatAxes: `precompute 10 x, y, z`, a number and
// the axes as a word ("xyz").
enum class KeywordType { Flag, Float, Word, Object, Floats3,
                         Values2, Call2, FloatAxes };

struct PositionalArg {
  ArgType type;
  // Non-empty: the argument is optional and the factory reads it as keyword_number(name)
  // (disc's fourth value is its hole radius).
  const char* optional_keyword = "";
};

struct KeywordArg {
  const char* word;
  KeywordType type;
  // A flag that may stand before the positional arguments (prism's spline and sweep types,
  // text's ttf), as POV-Ray reads them.
  bool leading = false;
};

using ShapeFactory = std::unique_ptr<Shape> (*)(const ShapeArgs&);

struct ShapeEntry {
  const char* keyword;
  std::vector<PositionalArg> positional;
  std::vector<KeywordArg> keywords;
  ShapeFactory factory;
  // Whether bounded_by applies. POV-Ray 3.7 removes it from the simple primitives ("Unnecessary
  // bounding object removed": sphere, box, cylinder, cone, torus, plane, disc, quadric,
  // measured) and keeps it on polynomials, CSG and the rest.
  bool takes_bounded_by = false;

  const KeywordArg* find_keyword(const std::string& w) const;
};

// julia_fractal's keywords (parser/shapes/julia_keywords.cpp), from its function list.
std::vector<KeywordArg> julia_fractal_keywords();

// Every registered primitive, in registry order.
const std::vector<ShapeEntry>& all_shapes();

// nullptr when `keyword` names no primitive.
const ShapeEntry* find_shape(const std::string& keyword);

}  // namespace pss
