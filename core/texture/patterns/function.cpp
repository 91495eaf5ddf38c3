// The function pattern: `pigment { function { x * y } }` takes a user function's value at
// the point (core/function/function.h). Pattern wraps values outside [0,1] as it does
// gradient's (measured on POV-Ray 3.7: 1.3 reads 0.3, -0.3 reads 0.7, 1 stays 1, 2 reads 0).
#include "core/function/function.h"
#include "core/texture/patterns/patterns.h"

namespace pss {

namespace {

class FunctionPattern final : public PatternFunction {
 public:
  explicit FunctionPattern(std::shared_ptr<const Function> f) : f_(std::move(f)) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext& ctx) const override {
    return f_->eval(p, ctx);
  }

 private:
  std::shared_ptr<const Function> f_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_function_pattern(const PatternArgs& args) {
  std::shared_ptr<const Function> f = args.function("function");
  if (!f) throw PatternError("needs a function { }");
  if (f->kind() != Function::Kind::Float) throw PatternError("needs a float function, not a pigment function");
  if (f->param_count() != 3)
    throw PatternError("the function must take 3 parameters (x, y, z), it takes " + std::to_string(f->param_count()));
  return std::make_shared<FunctionPattern>(std::move(f));
}

}  // namespace pss
