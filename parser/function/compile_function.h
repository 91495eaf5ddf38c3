// Compiles the parser's `function { }` expressions (parse_function.cpp) into core Functions
// (core/function/), and calls them from scene expressions.
//
// Names in a body resolve when the function is defined, as POV-Ray does: parameters (x = u,
// y = v), sum/prod variables, then the scene's identifiers: a float becomes a constant, a
// function a call (no recursion can arise: a body sees only functions defined before it).
// Whatever uses no parameter (a macro call, V.x, vlength(<1,2,3>)) is evaluated once by the
// scene evaluator; the builder folds the rest of the constants.
#pragma once

#include "parser/ast.h"
#include "parser/values.h"

namespace pss {

class Evaluator;

class FunctionCompiler {
 public:
  // The value of a `function { }` expression.
  static Value compile(Evaluator& ev, const Expr& e);
  // F(args) in a scene expression: a float, or a colour for a pigment function.
  static Value call(Evaluator& ev, const Value& f, const Expr& call);

 private:
  friend class FunctionBody;  // compile_function.cpp: one body being compiled
  static const Value* lookup(const Evaluator& ev, const std::string& name);
};

}  // namespace pss
