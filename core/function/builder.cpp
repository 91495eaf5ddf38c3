#include "core/function/builder.h"

#include <algorithm>

#include "core/function/internal.h"
#include "core/texture/pigment.h"

namespace pss {

using fn::Instr;
using fn::Op;

FunctionBuilder::FunctionBuilder(int params, ThreadContext& ctx) : ctx_(ctx), fn_(std::make_shared<Function>()) {
  fn_->params_ = params;
  fn_->frame_ = params;
}

int FunctionBuilder::add_local() { return fn_->frame_++; }

void FunctionBuilder::emit(const Instr& in, int pops, int pushes) {
  fn_->code_.push_back(in);
  depth_ += pushes - pops;
  max_depth_ = std::max(max_depth_, depth_);
}

void FunctionBuilder::constant(double k) {
  Instr in;
  in.op = Op::Const;
  in.k = k;
  emit(in, 0, 1);
}

void FunctionBuilder::load(int slot) {
  Instr in;
  in.op = Op::Load;
  in.a = slot;
  emit(in, 0, 1);
}

void FunctionBuilder::store(int slot) {
  Instr in;
  in.op = Op::Store;
  in.a = slot;
  emit(in, 1, 0);
}

bool FunctionBuilder::constant_inputs(int n, double* out) const {
  const std::vector<Instr>& code = fn_->code_;
  if (code.size() < static_cast<size_t>(n) || code.size() - static_cast<size_t>(n) < fold_floor_) return false;
  for (int i = 0; i < n; ++i) {
    const Instr& in = code[code.size() - static_cast<size_t>(n) + static_cast<size_t>(i)];
    if (in.op != Op::Const) return false;
    out[i] = in.k;
  }
  return true;
}

void FunctionBuilder::replace_inputs(int n, double value) {
  fn_->code_.resize(fn_->code_.size() - static_cast<size_t>(n));
  depth_ -= n;
  constant(value);
}

bool FunctionBuilder::last_is_constant(double* value) const {
  double v;
  if (!constant_inputs(1, &v)) return false;
  if (value) *value = v;
  return true;
}

bool FunctionBuilder::take_constant(double* value) {
  if (!last_is_constant(value)) return false;
  fn_->code_.pop_back();
  --depth_;
  return true;
}

void FunctionBuilder::op(Op o) {
  double in[2];
  if (fn::is_binary(o)) {
    if (constant_inputs(2, in)) return replace_inputs(2, fn::apply_binary(o, in[0], in[1]));
    Instr i;
    i.op = o;
    return emit(i, 2, 1);
  }
  if (constant_inputs(1, in)) return replace_inputs(1, fn::apply_unary(o, in[0]));
  Instr i;
  i.op = o;
  emit(i, 1, 1);
}

FunctionBuilder::Label FunctionBuilder::new_label() {
  labels_.emplace_back();
  return static_cast<Label>(labels_.size() - 1);
}

void FunctionBuilder::jump(Label l) {
  labels_[static_cast<size_t>(l)].uses.push_back(static_cast<int>(fn_->code_.size()));
  labels_[static_cast<size_t>(l)].depth = depth_;
  Instr in;
  in.op = Op::Jump;
  emit(in, 0, 0);
}

void FunctionBuilder::jump_if_zero(Label l) {
  Instr in;
  in.op = Op::JumpIfZero;
  emit(in, 1, 0);
  labels_[static_cast<size_t>(l)].uses.push_back(static_cast<int>(fn_->code_.size() - 1));
  labels_[static_cast<size_t>(l)].depth = depth_;
}

// Code after an unconditional jump is reached only through its label: the depth is the
// label's. Nothing folds across a label.
void FunctionBuilder::bind(Label l) {
  LabelInfo& info = labels_[static_cast<size_t>(l)];
  info.at = static_cast<int>(fn_->code_.size());
  if (info.depth >= 0) depth_ = info.depth;
  fold_floor_ = fn_->code_.size();
}

void FunctionBuilder::note_call(size_t inputs, size_t need) {
  const size_t base = static_cast<size_t>(depth_) - inputs;  // where the callee's frame starts
  callee_need_ = std::max(callee_need_, base + need);
}

void FunctionBuilder::call(std::shared_ptr<const Function> f) {
  if (f->internal_ >= 0) return internal(f->internal_, f->internal_generator_);  // a wrapper: call it directly
  const int n = f->param_count();
  std::vector<double> args(static_cast<size_t>(n));
  nesting_ = std::max(nesting_, f->nesting() + 1);
  if (constant_inputs(n, args.data())) return replace_inputs(n, f->eval(args.data(), ctx_));
  // A small callee's code is copied in (its frame becomes locals of this one): no call at all.
  constexpr size_t kInlineSize = 32;
  if (f->code_.size() <= kInlineSize) return inline_call(*f);
  note_call(static_cast<size_t>(n), f->need_);
  Instr in;
  in.op = Op::Call;
  in.a = static_cast<int32_t>(fn_->callees_.size());
  fn_->callees_.push_back(std::move(f));
  emit(in, n, 1);
}

void FunctionBuilder::inline_call(const Function& f) {
  const int base = fn_->frame_;
  fn_->frame_ += f.frame_;
  for (int i = f.params_ - 1; i >= 0; --i) store(base + i);  // the last argument is on top
  const int start_depth = depth_;
  max_depth_ = std::max(max_depth_, start_depth + f.operands_);
  // Its own calls need their stack from where its operands begin here.
  callee_need_ = std::max(callee_need_, static_cast<size_t>(start_depth) + (f.need_ - static_cast<size_t>(f.frame_)));
  for (size_t k = 0; k + 1 < f.code_.size(); ++k) {  // all but its Return; jumps are relative
    Instr in = f.code_[k];
    switch (in.op) {
      case Op::Load:
      case Op::Store: in.a += base; break;
      case Op::Call:
        in.a = static_cast<int32_t>(fn_->callees_.size());
        fn_->callees_.push_back(f.callees_[static_cast<size_t>(f.code_[k].a)]);
        break;
      case Op::Pattern:
        in.a = static_cast<int32_t>(fn_->patterns_.size());
        fn_->patterns_.push_back(f.patterns_[static_cast<size_t>(f.code_[k].a)]);
        break;
      case Op::Pigment:
        in.a = static_cast<int32_t>(fn_->pigments_.size());
        fn_->pigments_.push_back(f.pigments_[static_cast<size_t>(f.code_[k].a)]);
        break;
      case Op::Vector:
        in.a = static_cast<int32_t>(fn_->vectors_.size());
        fn_->vectors_.push_back(f.vectors_[static_cast<size_t>(f.code_[k].a)]);
        break;
      default: break;
    }
    fn_->code_.push_back(in);
  }
  depth_ = start_depth + 1;
  max_depth_ = std::max(max_depth_, depth_);
  fold_floor_ = fn_->code_.size();  // its jump targets are not labels here: fold nothing across them
}

void FunctionBuilder::internal(int index, int noise_generator) {
  const fn::InternalEntry& e = fn::internal_entry(index);
  std::vector<double> args(static_cast<size_t>(e.params));
  fn::InternalEnv env;
  env.noise_generator = noise_generator;
  if (constant_inputs(e.params, args.data())) return replace_inputs(e.params, e.fn(args.data(), env));
  Instr in;
  in.op = Op::Internal;
  in.a = index;
  in.b = static_cast<int16_t>(noise_generator);
  emit(in, e.params, 1);
}

void FunctionBuilder::pattern(const Pattern& p) {
  double xyz[3];
  if (constant_inputs(3, xyz)) {
    PatternPoint at;
    at.p = Vec3(xyz[0], xyz[1], xyz[2]);
    return replace_inputs(3, p.value(at, ctx_));
  }
  Instr in;
  in.op = Op::Pattern;
  in.a = static_cast<int32_t>(fn_->patterns_.size());
  fn_->patterns_.push_back(p);
  emit(in, 3, 1);
}

void FunctionBuilder::pigment(std::shared_ptr<const Pigment> p, int component) {
  double xyz[3];
  if (constant_inputs(3, xyz)) {
    PatternPoint at;
    at.p = Vec3(xyz[0], xyz[1], xyz[2]);
    return replace_inputs(3, color_component(p->eval(at, ctx_), component));
  }
  Instr in;
  in.op = Op::Pigment;
  in.a = static_cast<int32_t>(fn_->pigments_.size());
  in.b = static_cast<int16_t>(component);
  fn_->pigments_.push_back(std::move(p));
  emit(in, 3, 1);
}

void FunctionBuilder::vector(std::shared_ptr<const Function> f, int component) {
  const int n = f->param_count();
  double args[3];
  if (constant_inputs(n, args)) return replace_inputs(n, f->eval_vector(args)[static_cast<size_t>(component)]);
  Instr in;
  in.op = Op::Vector;
  in.a = static_cast<int32_t>(fn_->vectors_.size());
  in.b = static_cast<int16_t>(component);
  fn_->vectors_.push_back(std::move(f));
  emit(in, n, 1);
}

std::shared_ptr<const Function> FunctionBuilder::internal_function(int index, int noise_generator,
                                                                  ThreadContext& ctx) {
  const fn::InternalEntry& e = fn::internal_entry(index);
  FunctionBuilder b(e.params, ctx);
  if (e.fn) {
    for (int i = 0; i < e.params; ++i) b.load(i);
    b.internal(index, noise_generator);
  } else {
    b.constant(0);
  }
  std::shared_ptr<const Function> f = b.finish();
  b.fn_->internal_ = e.fn ? index : -1;
  b.fn_->internal_generator_ = noise_generator;
  if (!e.fn)
    b.fn_->unavailable_ = std::string(e.name) + " (internal(" + std::to_string(index) + ")) is not implemented in pssray";
  return f;
}

std::shared_ptr<const Function> FunctionBuilder::finish() {
  Instr ret;
  ret.op = Op::Return;
  emit(ret, 0, 0);
  std::vector<Instr>& code = fn_->code_;
  for (const LabelInfo& l : labels_)
    for (int use : l.uses) code[static_cast<size_t>(use)].a = l.at - use;
  const size_t frame = static_cast<size_t>(fn_->frame_);
  fn_->need_ = frame + std::max(static_cast<size_t>(max_depth_), callee_need_);
  fn_->operands_ = max_depth_;
  fn_->nesting_ = nesting_;
  return fn_;
}

}  // namespace pss
