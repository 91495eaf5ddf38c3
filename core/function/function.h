// A user function of the scene language (POV-Ray's `function { }`), compiled once into a
// small stack-machine program (ops.h) and evaluated many times: patterns, isosurfaces and
// parametric shapes call it in their inner loops.
//
// A Function is immutable once built and shared by every thread. Evaluation allocates nothing
// once warm: the operand stack and the frames live in a FunctionStack owned by the calling
// thread's ThreadContext (its scratch slots), grown only when a deeper function first runs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/function/ops.h"
#include "core/function/spline.h"
#include "core/texture/pattern.h"
#include "core/thread_context.h"
#include "core/transform.h"

namespace pss {

class Pigment;

// The frames and operand stacks of the functions running on one thread.
struct FunctionStack {
  std::vector<double> data;
  size_t top = 0;  // first free slot: a nested public call (a pattern calling a function) starts there
  int depth = 0;   // nested public calls, bounded (see Function::kMaxNesting)
};

// A colour's component as function code selects it: 0 red, 1 green, 2 blue, 3 filter,
// 4 transmit, 5 gray (POV-Ray's weights 0.297, 0.589, 0.114).
double color_component(const Color& c, int which);

class Function {
 public:
  enum class Kind {
    Float,    // a program
    Pigment,  // function { pigment { } }: a colour of x, y, z
    Spline,     // function { spline { } }: the spline's vector at t
    Transform,  // function { transform { } }: the point <x, y, z> transformed
  };

  // POV-Ray's limits (r3_3 "Declaring User-Defined Float Functions").
  static constexpr int kMaxParams = 56;
  static constexpr int kMaxNesting = 1024;

  Kind kind() const { return kind_; }
  int param_count() const { return params_; }
  // How deep calls nest under this function (1: it calls no other function).
  int nesting() const { return nesting_; }

  // A Float function's value for param_count() arguments.
  double eval(const double* args, ThreadContext& ctx) const;
  double eval(const Vec3& p, ThreadContext& ctx) const;  // a function of x, y, z
  // A Pigment function's colour at <args[0], args[1], args[2]>.
  Color eval_color(const double* args, ThreadContext& ctx) const;
  const std::shared_ptr<const Pigment>& pigment() const { return pigment_; }

  static std::shared_ptr<const Function> of_pigment(std::shared_ptr<const Pigment> p);
  static std::shared_ptr<const Function> of_spline(std::shared_ptr<const Spline> s);
  static std::shared_ptr<const Function> of_transform(const Transform& t);
  // A Spline or Transform function: how many components its vector has, and its value for
  // param_count() arguments (the components past vector_size() are 0).
  bool is_vector() const { return kind_ == Kind::Spline || kind_ == Kind::Transform; }
  int vector_size() const;
  Spline::Vector eval_vector(const double* args) const;

  // functions.inc's `function { internal(N) }`: N, or -1 for any other function.
  int internal_index() const { return internal_; }
  // Why the function cannot be evaluated (an internal function pssray lacks); "" when it can.
  const std::string& unavailable() const { return unavailable_; }

  // Instructions, for tests of the compiler's folding and for the benchmark's report.
  const std::vector<fn::Instr>& code() const { return code_; }

 private:
  friend class FunctionBuilder;
  Kind kind_ = Kind::Float;
  int params_ = 0;
  int frame_ = 0;    // parameters and locals
  size_t need_ = 0;  // stack slots a call needs, callees included
  int operands_ = 0;  // the deepest its own operand stack gets
  int nesting_ = 1;
  std::vector<fn::Instr> code_;
  std::vector<std::shared_ptr<const Function>> callees_;
  std::vector<Pattern> patterns_;
  std::vector<std::shared_ptr<const Pigment>> pigments_;
  std::shared_ptr<const Pigment> pigment_;  // Pigment kind
  std::shared_ptr<const Spline> spline_;    // Spline kind
  Transform transform_;                     // Transform kind
  std::vector<std::shared_ptr<const Function>> vectors_;  // what Op::Vector calls
  int internal_ = -1;
  int internal_generator_ = 2;
  std::string unavailable_;

  // Runs the program on the frame at stack.data[frame] (parameters already there).
  double run(size_t frame, FunctionStack& stack, ThreadContext& ctx) const;
};

}  // namespace pss
