// The instruction set of the function VM (function.h): a stack machine over doubles. Each
// arithmetic operation is defined once here, as an X-macro entry, so the interpreter and the
// constant folding of the builder (builder.cpp) compute exactly the same thing.
#pragma once

#include <cmath>
#include <cstdint>

namespace pss::fn {

// POV-Ray's function language (r3_3 "Function"): IEEE arithmetic (1/0 is inf, sqrt(-1) NaN,
// measured on POV-Ray 3.7), comparisons and logic give 1 or 0, log is log10, int truncates,
// mod is fmod, div truncates the quotient.
#define PSS_FN_BINARY_OPS(X)                       \
  X(Add, a + b)                                    \
  X(Sub, a - b)                                    \
  X(Mul, a * b)                                    \
  X(Div, a / b)                                    \
  X(Lt, a < b ? 1.0 : 0.0)                         \
  X(Le, a <= b ? 1.0 : 0.0)                        \
  X(Gt, a > b ? 1.0 : 0.0)                         \
  X(Ge, a >= b ? 1.0 : 0.0)                        \
  X(Eq, a == b ? 1.0 : 0.0)                        \
  X(Ne, a != b ? 1.0 : 0.0)                        \
  X(And, (a != 0 && b != 0) ? 1.0 : 0.0)           \
  X(Or, (a != 0 || b != 0) ? 1.0 : 0.0)            \
  X(Pow, std::pow(a, b))                           \
  X(Atan2, std::atan2(a, b))                       \
  X(Mod, std::fmod(a, b))                          \
  X(IntDiv, std::trunc(a / b))                     \
  X(Min, a < b ? a : b)                            \
  X(Max, a > b ? a : b)

#define PSS_FN_UNARY_OPS(X)                        \
  X(Neg, -a)                                       \
  X(Not, a == 0 ? 1.0 : 0.0)                       \
  X(Abs, std::fabs(a))                             \
  X(Sqr, a * a)                                    \
  X(Sqrt, std::sqrt(a))                            \
  X(Exp, std::exp(a))                              \
  X(Ln, std::log(a))                               \
  X(Log10, std::log10(a))                          \
  X(Sin, std::sin(a))                              \
  X(Cos, std::cos(a))                              \
  X(Tan, std::tan(a))                              \
  X(Asin, std::asin(a))                            \
  X(Acos, std::acos(a))                            \
  X(Atan, std::atan(a))                            \
  X(Sinh, std::sinh(a))                            \
  X(Cosh, std::cosh(a))                            \
  X(Tanh, std::tanh(a))                            \
  X(Asinh, std::asinh(a))                          \
  X(Acosh, std::acosh(a))                          \
  X(Atanh, std::atanh(a))                          \
  X(Floor, std::floor(a))                          \
  X(Ceil, std::ceil(a))                            \
  X(Int, std::trunc(a))                            \
  X(Degrees, a * (180.0 / 3.14159265358979323846)) \
  X(Radians, a * (3.14159265358979323846 / 180.0))

#define PSS_FN_ENUM(name, expr) name,

enum class Op : uint8_t {
  Const,       // push k
  Load,        // push frame[a]
  Store,       // frame[a] = pop
  Jump,        // pc += a
  JumpIfZero,  // pc += a if pop == 0
  Call,        // pop the callee's parameters (callee a), push its value
  Internal,    // pop internal function a's parameters, push its value (b: noise generator)
  Pattern,     // pop x y z, push pattern a's value there
  Pigment,     // pop x y z, push component b (0 red .. 4 transmit, 5 gray) of pigment a there
  Vector,      // pop vector function a's parameters, push component b of its value
  Return,      // the value on top of the stack is the result
  PSS_FN_BINARY_OPS(PSS_FN_ENUM)  // pop b, pop a, push a op b
  PSS_FN_UNARY_OPS(PSS_FN_ENUM)   // pop a, push op a
};

#undef PSS_FN_ENUM

struct Instr {
  Op op = Op::Const;
  int16_t b = 0;
  int32_t a = 0;
  double k = 0;
};

bool is_binary(Op op);
bool is_unary(Op op);
// The value of a binary or unary operation (the same formulas the interpreter runs).
double apply_binary(Op op, double a, double b);
double apply_unary(Op op, double a);

}  // namespace pss::fn
