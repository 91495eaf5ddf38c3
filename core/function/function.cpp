#include "core/function/function.h"

#include "core/function/internal.h"
#include "core/texture/pigment.h"

namespace pss {

namespace fn {

bool is_binary(Op op) {
  switch (op) {
#define PSS_FN_CASE(name, expr) case Op::name:
    PSS_FN_BINARY_OPS(PSS_FN_CASE)
#undef PSS_FN_CASE
    return true;
    default:
      return false;
  }
}

bool is_unary(Op op) {
  switch (op) {
#define PSS_FN_CASE(name, expr) case Op::name:
    PSS_FN_UNARY_OPS(PSS_FN_CASE)
#undef PSS_FN_CASE
    return true;
    default:
      return false;
  }
}

double apply_binary(Op op, double a, double b) {
  switch (op) {
#define PSS_FN_CASE(name, expr) \
  case Op::name:                \
    return expr;
    PSS_FN_BINARY_OPS(PSS_FN_CASE)
#undef PSS_FN_CASE
    default:
      return 0;
  }
}

double apply_unary(Op op, double a) {
  switch (op) {
#define PSS_FN_CASE(name, expr) \
  case Op::name:                \
    return expr;
    PSS_FN_UNARY_OPS(PSS_FN_CASE)
#undef PSS_FN_CASE
    default:
      return 0;
  }
}

}  // namespace fn

double color_component(const Color& c, int which) {
  switch (which) {
    case 0: case 1: case 2: return c.rgb[which];
    case 3: return c.filter;
    case 4: return c.transmit;
    default: return 0.297 * c.rgb[0] + 0.589 * c.rgb[1] + 0.114 * c.rgb[2];
  }
}

namespace {

using fn::Op;

// Bounds nested public calls (a pattern inside a function inside a pattern ...): compiled
// calls are bounded when they are compiled, these only here. Beyond the bound a call gives 0.
struct NestingGuard {
  FunctionStack& stack;
  bool ok;
  explicit NestingGuard(FunctionStack& s) : stack(s), ok(++s.depth <= Function::kMaxNesting) {}
  ~NestingGuard() { --stack.depth; }
  NestingGuard(const NestingGuard&) = delete;
  NestingGuard& operator=(const NestingGuard&) = delete;
};

}  // namespace

double Function::eval(const double* args, ThreadContext& ctx) const {
  if (kind_ == Kind::Pigment) return color_component(eval_color(args, ctx), 5);
  if (is_vector()) return eval_vector(args)[0];
  FunctionStack& stack = ctx.scratch.get<FunctionStack>();
  const NestingGuard guard(stack);
  if (!guard.ok) return 0;
  const size_t base = stack.top;
  if (stack.data.size() < base + need_) stack.data.resize(base + need_);  // only while warming up
  for (int i = 0; i < params_; ++i) stack.data[base + static_cast<size_t>(i)] = args[i];
  const double r = run(base, stack, ctx);
  stack.top = base;
  return r;
}

double Function::eval(const Vec3& p, ThreadContext& ctx) const {
  const double args[3] = {p.x(), p.y(), p.z()};
  return eval(args, ctx);
}

Color Function::eval_color(const double* args, ThreadContext& ctx) const {
  if (kind_ != Kind::Pigment) return Color::gray(eval(args, ctx));
  PatternPoint at;
  at.p = Vec3(args[0], args[1], args[2]);
  return pigment_->eval(at, ctx);
}

std::shared_ptr<const Function> Function::of_pigment(std::shared_ptr<const Pigment> p) {
  auto f = std::make_shared<Function>();
  f->kind_ = Kind::Pigment;
  f->params_ = 3;
  f->pigment_ = std::move(p);
  return f;
}

std::shared_ptr<const Function> Function::of_spline(std::shared_ptr<const Spline> s) {
  auto f = std::make_shared<Function>();
  f->kind_ = Kind::Spline;
  f->params_ = 1;
  f->spline_ = std::move(s);
  return f;
}

std::shared_ptr<const Function> Function::of_transform(const Transform& t) {
  auto f = std::make_shared<Function>();
  f->kind_ = Kind::Transform;
  f->params_ = 3;
  f->transform_ = t;
  return f;
}

int Function::vector_size() const {
  if (kind_ == Kind::Spline) return spline_->components();
  return kind_ == Kind::Transform ? 3 : 1;
}

Spline::Vector Function::eval_vector(const double* args) const {
  if (kind_ == Kind::Spline) return spline_->eval(args[0]);
  Spline::Vector out{};
  if (kind_ == Kind::Transform) {
    const Vec3 p = transform_.point(Vec3(args[0], args[1], args[2]));
    out[0] = p.x(), out[1] = p.y(), out[2] = p.z();
  }
  return out;
}

// The interpreter. Frames and operands are addressed from stack.data, re-read after every
// call out of the program: a nested call may grow the vector.
double Function::run(size_t frame_index, FunctionStack& stack, ThreadContext& ctx) const {
  double* frame = stack.data.data() + frame_index;
  double* sp = frame + frame_;
  const fn::Instr* pc = code_.data();
  // Saves the stack position before calling out and restores the pointers after.
  auto call_out = [&](size_t inputs, auto&& body) {
    sp -= inputs;
    const size_t sp_index = static_cast<size_t>(sp - stack.data.data());
    stack.top = sp_index;
    const double v = body(sp);
    frame = stack.data.data() + frame_index;
    sp = stack.data.data() + sp_index;
    *sp++ = v;
  };
  for (;;) {
    switch (pc->op) {
      case Op::Const: *sp++ = pc->k; break;
      case Op::Load: *sp++ = frame[pc->a]; break;
      case Op::Store: frame[pc->a] = *--sp; break;
      case Op::Jump: pc += pc->a; continue;
      case Op::JumpIfZero:
        if (*--sp == 0) {
          pc += pc->a;
          continue;
        }
        break;
      case Op::Call: {
        const Function& callee = *callees_[static_cast<size_t>(pc->a)];
        call_out(static_cast<size_t>(callee.params_), [&](double* args) {
          return callee.run(static_cast<size_t>(args - stack.data.data()), stack, ctx);
        });
        break;
      }
      case Op::Internal: {
        const fn::InternalEntry& e = fn::internal_entry(pc->a);
        sp -= e.params;
        fn::InternalEnv env;
        env.noise_generator = pc->b;
        *sp = e.fn(sp, env);
        ++sp;
        break;
      }
      case Op::Pattern: {
        const Pattern& p = patterns_[static_cast<size_t>(pc->a)];
        call_out(3, [&](double* xyz) {
          PatternPoint at;
          at.p = Vec3(xyz[0], xyz[1], xyz[2]);
          return p.value(at, ctx);
        });
        break;
      }
      case Op::Pigment: {
        const Pigment& p = *pigments_[static_cast<size_t>(pc->a)];
        const int which = pc->b;
        call_out(3, [&](double* xyz) {
          PatternPoint at;
          at.p = Vec3(xyz[0], xyz[1], xyz[2]);
          return color_component(p.eval(at, ctx), which);
        });
        break;
      }
      case Op::Vector: {
        const Function& f = *vectors_[static_cast<size_t>(pc->a)];
        sp -= f.params_;
        *sp = f.eval_vector(sp)[static_cast<size_t>(pc->b)];
        ++sp;
        break;
      }
      case Op::Return: return sp[-1];
#define PSS_FN_CASE(name, expr)   \
  case Op::name: {                \
    const double a = sp[-2];      \
    const double b = sp[-1];      \
    sp[-2] = expr;                \
    --sp;                         \
    break;                        \
  }
      PSS_FN_BINARY_OPS(PSS_FN_CASE)
#undef PSS_FN_CASE
#define PSS_FN_CASE(name, expr)   \
  case Op::name: {                \
    const double a = sp[-1];      \
    sp[-1] = expr;                \
    break;                        \
  }
      PSS_FN_UNARY_OPS(PSS_FN_CASE)
#undef PSS_FN_CASE
    }
    ++pc;
  }
}

}  // namespace pss
