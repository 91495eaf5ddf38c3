// Builds a Function's program (function.h) instruction by instruction, as a compiler walks an
// expression: it tracks the operand stack depth (so the function knows the stack it needs),
// resolves jump labels, and folds every operation whose inputs are all constants (everything
// the language computes is pure, so a call, a pattern or a pigment of constants folds too).
#pragma once

#include <memory>
#include <vector>

#include "core/function/function.h"

namespace pss {

class FunctionBuilder {
 public:
  // `ctx` evaluates what folding calls (patterns, other functions) at build time.
  FunctionBuilder(int params, ThreadContext& ctx);

  using Label = int;

  int add_local();  // a new frame slot (sum/prod variables, select's operand)
  void constant(double k);
  void load(int slot);
  void store(int slot);
  void op(fn::Op op);  // a binary or unary operation of ops.h
  Label new_label();
  void jump(Label l);
  void jump_if_zero(Label l);
  void bind(Label l);
  // Calls pop the callee's parameters and push its value.
  void call(std::shared_ptr<const Function> f);
  void internal(int index, int noise_generator);
  void pattern(const Pattern& p);
  void pigment(std::shared_ptr<const Pigment> p, int component);
  // Pops a Spline or Transform function's parameters, pushes its value's component.
  void vector(std::shared_ptr<const Function> f, int component);

  // Whether the last instruction pushed a constant that folding may still use; its value.
  bool last_is_constant(double* value = nullptr) const;
  // The same, and removes that constant (a condition known when compiling picks its branch).
  bool take_constant(double* value);
  int stack_depth() const { return depth_; }
  int nesting() const { return nesting_; }  // what the function's nesting() will be

  std::shared_ptr<const Function> finish();

  // functions.inc's `function { internal(index) }` (index in 0 .. fn::kInternalCount - 1).
  static std::shared_ptr<const Function> internal_function(int index, int noise_generator, ThreadContext& ctx);

 private:
  ThreadContext& ctx_;
  std::shared_ptr<Function> fn_;
  int depth_ = 0, max_depth_ = 0;
  size_t callee_need_ = 0;  // the deepest (operand position + callee need) of any call
  int nesting_ = 1;
  size_t fold_floor_ = 0;  // instructions before this index are jump targets or precede one
  struct LabelInfo {
    int at = -1;     // bound instruction index
    int depth = -1;  // stack depth on arrival
    std::vector<int> uses;
  };
  std::vector<LabelInfo> labels_;

  void emit(const fn::Instr& in, int pops, int pushes);
  // The values of the last n instructions when all are foldable constants.
  bool constant_inputs(int n, double* out) const;
  void replace_inputs(int n, double value);
  void note_call(size_t inputs, size_t need);
  void inline_call(const Function& f);
};

}  // namespace pss
