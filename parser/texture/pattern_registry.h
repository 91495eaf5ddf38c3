// The patterns the scene language knows: keyword, positional parameters, the pattern's own
// keywords, list size defaults, factory. Adding a pattern is one line in pattern_registry.cpp.
// The modifiers every pattern shares (turbulence, octaves, omega, lambda, warp, frequency,
// phase, the wave types, noise_generator, transforms) are not listed here: the evaluator
// reads them into PatternModifiers for any pattern.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/texture/pattern.h"
#include "core/texture/pattern_args.h"

namespace pss {

// How a parameter is written.
enum class PatternParamKind {
  Flag,     // solid
  Expr,     // mortar 0.5 | brick_size <1, 2, 3> | gradient's <0, 1, 0>
  Exprs2,   // interior 1, 0.5 (two comma-separated expressions)
  Word,     // a bare word
  Function, // { body } of a user function (the function pattern: `function { x * y }`)
};

struct PatternParam {
  const char* name;
  PatternParamKind kind;
  bool optional = false;  // positional only: may be left out (optional ones come last)
};

// One entry of a continuous pattern's built-in colour map: value, rgb, filter, transmit.
struct DefaultMapEntry {
  double value;
  double r, g, b;
  double filter = 0, transmit = 0;
};

using PatternFactory = std::shared_ptr<const PatternFunction> (*)(const PatternArgs&);

struct PatternEntry {
  const char* keyword;
  std::vector<PatternParam> positional;  // after the keyword, comma separated (gradient <v>)
  std::vector<PatternParam> keywords;    // anywhere in the body that holds the pattern
  PatternFactory factory;
  // A list pattern's entries when none are written (checker: blue, green), rgb triples.
  std::vector<std::vector<double>> default_list = {};
  // A continuous pattern's colour map when a pigment gives none (radial, wood, ...); empty:
  // the grey ramp black at 0 to white at 1.
  std::vector<DefaultMapEntry> default_map = {};

  const PatternParam* find_keyword(const std::string& w) const;
};

// Every registered pattern, in registry order.
const std::vector<PatternEntry>& all_patterns();

// nullptr when `keyword` names no pattern.
const PatternEntry* find_pattern(const std::string& keyword);

}  // namespace pss
