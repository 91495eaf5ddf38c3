#include "parser/function/compile_function.h"

#include <map>
#include <optional>

#include "core/function/builder.h"
#include "core/function/internal.h"
#include "core/texture/pigment.h"
#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

namespace {

using fn::Op;

const std::map<std::string, Op>& unary_builtins() {
  static const std::map<std::string, Op> m = {
      {"abs", Op::Abs},       {"sqrt", Op::Sqrt},   {"sqr", Op::Sqr},     {"exp", Op::Exp},
      {"ln", Op::Ln},         {"log", Op::Log10},   {"sin", Op::Sin},     {"cos", Op::Cos},
      {"tan", Op::Tan},       {"asin", Op::Asin},   {"acos", Op::Acos},   {"sinh", Op::Sinh},
      {"cosh", Op::Cosh},     {"tanh", Op::Tanh},   {"asinh", Op::Asinh}, {"acosh", Op::Acosh},
      {"atanh", Op::Atanh},   {"floor", Op::Floor}, {"ceil", Op::Ceil},   {"int", Op::Int},
      {"degrees", Op::Degrees}, {"radians", Op::Radians}};
  return m;
}

const std::map<std::string, Op>& binary_builtins() {
  static const std::map<std::string, Op> m = {
      {"pow", Op::Pow}, {"atan2", Op::Atan2}, {"mod", Op::Mod}, {"div", Op::IntDiv}};
  return m;
}

std::optional<Op> binary_operator(const std::string& s) {
  static const std::map<std::string, Op> m = {
      {"+", Op::Add}, {"-", Op::Sub}, {"*", Op::Mul},  {"/", Op::Div},  {"<", Op::Lt},
      {"<=", Op::Le}, {">", Op::Gt},  {">=", Op::Ge},  {"=", Op::Eq},   {"!=", Op::Ne},
      {"&", Op::And}, {"|", Op::Or}};
  auto it = m.find(s);
  if (it == m.end()) return std::nullopt;
  return it->second;
}

// x and u, y and v name the same parameter (r3_3).
std::string canonical(const std::string& name) {
  if (name == "u") return "x";
  if (name == "v") return "y";
  return name;
}

bool is_axis_name(const std::string& n) { return n == "x" || n == "y" || n == "z" || n == "u" || n == "v"; }

// The component a member selects from a pigment function's colour.
int color_member(const std::string& m) {
  if (m == "red" || m == "x") return 0;
  if (m == "green" || m == "y") return 1;
  if (m == "blue" || m == "z") return 2;
  if (m == "filter" || m == "t") return 3;
  if (m == "transmit") return 4;
  if (m == "gray" || m == "grey") return 5;
  return -1;
}

void want_count(const Expr& e, size_t lo, size_t hi) {
  const size_t n = e.args.size();
  if (n >= lo && n <= hi) return;
  const std::string count = lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi);
  throw_error(e.loc, "'" + e.text + "' takes " + count + " argument" + (hi == 1 ? "" : "s") + ", found " +
                         std::to_string(n));
}

}  // namespace

// One function body being compiled.
class FunctionBody {
 public:
  FunctionBody(Evaluator& ev, FunctionBuilder& b, const std::vector<std::string>& params) : ev_(ev), b_(b) {
    for (size_t i = 0; i < params.size(); ++i) names_.push_back({canonical(params[i]), static_cast<int>(i)});
  }
  void expr(const Expr& e);

 private:
  Evaluator& ev_;
  FunctionBuilder& b_;
  std::vector<std::pair<std::string, int>> names_;  // parameters, then sum/prod variables in scope

  std::optional<int> slot_of(const std::string& name) const {
    const std::string c = canonical(name);
    for (auto it = names_.rbegin(); it != names_.rend(); ++it)
      if (it->first == c) return it->second;
    return std::nullopt;
  }
  bool uses_names(const Expr& e) const;
  void constant_from_scene(const Expr& e);
  void binary_chain(const Expr& e);
  void ident(const Expr& e);
  void call(const Expr& e);
  void user_call(const Expr& e, const std::shared_ptr<const Function>& f);
  void member(const Expr& e);
  void vector_member(const Expr& e, const Function& f);
  void conditional(const Expr& cond, const Expr& then, const Expr& otherwise);
  void select(const Expr& e);
  void iterate(const Expr& e, bool product);
  void min_max(const Expr& e, Op op);
  const Value* function_value(const std::string& name) const {
    const Value* v = FunctionCompiler::lookup(ev_, name);
    return v && v->kind == ValueKind::Function ? v : nullptr;
  }
};

// Whether an expression reads a parameter or a sum/prod variable (walked without recursion:
// a long sum is a deep tree).
bool FunctionBody::uses_names(const Expr& e) const {
  std::vector<const Expr*> todo{&e};
  while (!todo.empty()) {
    const Expr* x = todo.back();
    todo.pop_back();
    if (x->kind == ExprKind::Ident && (slot_of(x->text) || is_axis_name(x->text))) return true;
    for (const ExprPtr& a : x->args) todo.push_back(a.get());
  }
  return false;
}

void FunctionBody::constant_from_scene(const Expr& e) {
  const Value v = ev_.eval(e);
  if (v.kind == ValueKind::Function)
    throw_error(e.loc, "a function used as a value in a function: call it, as F(x, y, z)");
  if (v.kind != ValueKind::Float)
    throw_error(e.loc, std::string("functions compute floats: this is ") + kind_name(v.kind));
  b_.constant(v.v[0]);
}

void FunctionBody::expr(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Number: return b_.constant(e.number);
    case ExprKind::Ident: return ident(e);
    case ExprKind::Binary: return binary_chain(e);
    case ExprKind::Unary:
      expr(*e.args[0]);
      if (e.text == "-") b_.op(Op::Neg);
      else if (e.text == "!") b_.op(Op::Not);
      return;
    case ExprKind::Ternary: return conditional(*e.args[0], *e.args[1], *e.args[2]);
    case ExprKind::Call: return call(e);
    case ExprKind::Member: return member(e);
    case ExprKind::String:
      throw_error(e.loc, "functions compute floats: found a string");
    case ExprKind::Vector:
    case ExprKind::Color:
      throw_error(e.loc, "functions compute floats: found a vector");
    case ExprKind::Function:
      throw_error(e.loc, "a function cannot be defined inside a function");
    case ExprKind::Index:  // A[i]: an element of a scene array, fixed when the function is defined
      return constant_from_scene(e);
    case ExprKind::Array:
    case ExprKind::List:
    case ExprKind::Block:
      throw_error(e.loc, "functions compute floats: found an array or a block");
  }
}

// a op b op c ...: along the left spine in a loop (a flat sum of many terms is a deep tree).
void FunctionBody::binary_chain(const Expr& e) {
  std::vector<const Expr*> spine;
  const Expr* leftmost = &e;
  while (leftmost->kind == ExprKind::Binary) {
    spine.push_back(leftmost);
    leftmost = leftmost->args[0].get();
  }
  expr(*leftmost);
  for (auto it = spine.rbegin(); it != spine.rend(); ++it) {
    const Expr& op = **it;
    expr(*op.args[1]);
    const std::optional<Op> o = binary_operator(op.text);
    if (!o) throw_error(op.loc, "operator '" + op.text + "' is not available in functions");
    b_.op(*o);
  }
}

void FunctionBody::ident(const Expr& e) {
  if (const std::optional<int> slot = slot_of(e.text)) return b_.load(*slot);
  if (is_axis_name(e.text))
    throw_error(e.loc, "'" + e.text + "' is not a parameter of this function");
  if (function_value(e.text))
    throw_error(e.loc, "'" + e.text + "' is a function: call it, as " + e.text + "(x, y, z)");
  constant_from_scene(e);
}

// cond ? a : b (and select): a constant condition picks its branch here.
void FunctionBody::conditional(const Expr& cond, const Expr& then, const Expr& otherwise) {
  expr(cond);
  double c;
  if (b_.take_constant(&c)) return expr(c != 0 ? then : otherwise);
  const auto other = b_.new_label(), done = b_.new_label();
  b_.jump_if_zero(other);
  expr(then);
  b_.jump(done);
  b_.bind(other);
  expr(otherwise);
  b_.bind(done);
}

// select(a, b, c) = a < 0 ? b : c; select(a, b, c, d) = a < 0 ? b : a = 0 ? c : d.
void FunctionBody::select(const Expr& e) {
  want_count(e, 3, 4);
  const int a = b_.add_local();
  expr(*e.args[0]);
  b_.store(a);
  const auto not_negative = b_.new_label(), done = b_.new_label();
  b_.load(a);
  b_.constant(0);
  b_.op(Op::Lt);
  b_.jump_if_zero(not_negative);
  expr(*e.args[1]);
  b_.jump(done);
  b_.bind(not_negative);
  if (e.args.size() == 3) {
    expr(*e.args[2]);
  } else {
    const auto positive = b_.new_label();
    b_.load(a);
    b_.constant(0);
    b_.op(Op::Eq);
    b_.jump_if_zero(positive);
    expr(*e.args[2]);
    b_.jump(done);
    b_.bind(positive);
    expr(*e.args[3]);
  }
  b_.bind(done);
}

// sum(i, from, to, a) and prod(...): a over i = from, from + 1, ... while i <= to, that is
// floor(to - from) + 1 terms. The loop counts the terms down instead of comparing i: beyond 2^53
// i + 1 == i, and POV-Ray's comparison would never end. At most kMaxTerms terms, so that no
// call can hang the parser or a render (a NaN bound gives none, as i <= NaN is false).
void FunctionBody::iterate(const Expr& e, bool product) {
  constexpr double kMaxTerms = 1e8;
  want_count(e, 4, 4);
  const Expr& var = *e.args[0];
  if (var.kind != ExprKind::Ident) throw_error(var.loc, "'" + e.text + "' needs a variable name first");
  const int i = b_.add_local(), left = b_.add_local();
  expr(*e.args[1]);
  b_.store(i);
  expr(*e.args[2]);
  b_.load(i);
  b_.op(Op::Sub);
  b_.op(Op::Floor);
  b_.constant(1);
  b_.op(Op::Add);
  b_.constant(0);
  b_.op(Op::Max);
  b_.constant(kMaxTerms);
  b_.op(Op::Min);
  b_.store(left);
  b_.constant(product ? 1 : 0);  // the running result stays on the stack
  const auto loop = b_.new_label(), done = b_.new_label();
  b_.bind(loop);
  b_.load(left);
  b_.constant(0);
  b_.op(Op::Gt);
  b_.jump_if_zero(done);
  names_.push_back({canonical(var.text), i});
  expr(*e.args[3]);
  names_.pop_back();
  b_.op(product ? Op::Mul : Op::Add);
  b_.load(i);
  b_.constant(1);
  b_.op(Op::Add);
  b_.store(i);
  b_.load(left);
  b_.constant(1);
  b_.op(Op::Sub);
  b_.store(left);
  b_.jump(loop);
  b_.bind(done);
}

void FunctionBody::min_max(const Expr& e, Op op) {
  want_count(e, 1, 1000);
  expr(*e.args[0]);
  for (size_t k = 1; k < e.args.size(); ++k) {
    expr(*e.args[k]);
    b_.op(op);
  }
}

void FunctionBody::call(const Expr& e) {
  const std::string& n = e.text;
  if (auto u = unary_builtins().find(n); u != unary_builtins().end()) {
    want_count(e, 1, 1);
    expr(*e.args[0]);
    return b_.op(u->second);
  }
  if (auto bi = binary_builtins().find(n); bi != binary_builtins().end()) {
    want_count(e, 2, 2);
    expr(*e.args[0]);
    expr(*e.args[1]);
    return b_.op(bi->second);
  }
  if (n == "atan") {
    want_count(e, 1, 2);
    for (const ExprPtr& a : e.args) expr(*a);
    return b_.op(e.args.size() == 1 ? Op::Atan : Op::Atan2);
  }
  if (n == "min" || n == "max") return min_max(e, n == "min" ? Op::Min : Op::Max);
  if (n == "select") return select(e);
  if (n == "sum" || n == "prod") return iterate(e, n == "prod");
  if (n == "internal") throw_error(e.loc, "internal(N) must be the whole body of a function");
  if (const Value* f = function_value(n)) return user_call(e, f->function);
  if (!uses_names(e)) return constant_from_scene(e);  // a macro, vlength(<1,2,3>), ...
  const Value* m = FunctionCompiler::lookup(ev_, n);
  if (m && m->kind == ValueKind::Macro)
    throw_error(e.loc, "function parameters cannot be passed to macro '" + n + "'");
  if (is_reserved(n)) throw_error(e.loc, "'" + n + "' is not available in functions");
  throw_error(e.loc, "unknown function '" + n + "' (a function can call only functions declared before it)");
}

void FunctionBody::user_call(const Expr& e, const std::shared_ptr<const Function>& f) {
  if (f->kind() == Function::Kind::Pigment)
    throw_error(e.loc, "'" + e.text + "' is a pigment function: select a component, as " + e.text +
                           "(x, y, z).red (or .green .blue .filter .transmit .gray)");
  if (f->is_vector())
    throw_error(e.loc, "'" + e.text + "' is a " + (f->kind() == Function::Kind::Spline ? "spline" : "transform") +
                           " function, whose value is a vector: select a component, as " + e.text + "(...).x");
  if (!f->unavailable().empty()) throw_error(e.loc, f->unavailable());
  want_count(e, static_cast<size_t>(f->param_count()), static_cast<size_t>(f->param_count()));
  if (f->nesting() >= Function::kMaxNesting)
    throw_error(e.loc, "functions nest too deep (limit " + std::to_string(Function::kMaxNesting) + ")");
  for (const ExprPtr& a : e.args) expr(*a);
  b_.call(f);
}

void FunctionBody::member(const Expr& e) {
  const Expr& base = *e.args[0];
  if (base.kind == ExprKind::Call)
    if (const Value* f = function_value(base.text); f && f->function->kind() == Function::Kind::Pigment) {
      const int which = color_member(e.text);
      if (which < 0) throw_error(e.loc, "unknown component '." + e.text + "' of a pigment function");
      want_count(base, 3, 3);
      for (const ExprPtr& a : base.args) expr(*a);
      return b_.pigment(f->function->pigment(), which);
    }
  if (base.kind == ExprKind::Call)
    if (const Value* f = function_value(base.text); f && f->function->is_vector()) return vector_member(e, *f->function);
  if (!uses_names(e)) return constant_from_scene(e);
  throw_error(e.loc, "'." + e.text + "' in a function needs a pigment function's value, as F(x, y, z).red");
}

// F(args).x of a spline or transform function: .x .y .z .t (.u .v, .red .green .blue .filter
// .transmit name the same components), within the function's vector.
void FunctionBody::vector_member(const Expr& e, const Function& f) {
  const Expr& base = *e.args[0];
  int which = e.text == "u" ? 0 : e.text == "v" ? 1 : color_member(e.text);
  if (which == 5) which = -1;  // .gray is a colour's
  if (which < 0 || which >= f.vector_size())
    throw_error(e.loc, "'" + base.text + "' gives a vector of " + std::to_string(f.vector_size()) +
                           " components, which has no '." + e.text + "'");
  want_count(base, static_cast<size_t>(f.param_count()), static_cast<size_t>(f.param_count()));
  for (const ExprPtr& a : base.args) expr(*a);
  const Value* v = function_value(base.text);
  b_.vector(v->function, which);
}

namespace {

std::shared_ptr<const Function> compile_expression(Evaluator& ev, const Expr& e, ThreadContext& ctx, int noise) {
  std::vector<std::string> params = e.mod_words;
  if (params.empty()) params = {"x", "y", "z"};
  if (params.size() > static_cast<size_t>(Function::kMaxParams))
    throw_error(e.loc, "a function takes at most " + std::to_string(Function::kMaxParams) + " parameters");
  for (size_t i = 0; i < params.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (canonical(params[i]) == canonical(params[j]))
        throw_error(e.loc, "parameter '" + params[i] + "' is written twice" +
                               (params[i] != params[j] ? " ('" + params[j] + "' is the same parameter)" : ""));
  const Expr& body = *e.args[0];
  if (body.kind == ExprKind::Call && body.text == "internal") {
    want_count(body, 1, 1);
    const double n = ev.eval_float(*body.args[0]);
    if (!(n >= 0 && n < fn::kInternalCount && n == static_cast<int>(n)))
      throw_error(body.args[0]->loc, "internal() takes a function number from 0 to " +
                                         std::to_string(fn::kInternalCount - 1));
    return FunctionBuilder::internal_function(static_cast<int>(n), noise, ctx);
  }
  FunctionBuilder b(static_cast<int>(params.size()), ctx);
  FunctionBody(ev, b, params).expr(body);
  return b.finish();
}

}  // namespace

const Value* FunctionCompiler::lookup(const Evaluator& ev, const std::string& name) { return ev.lookup(name); }

Value FunctionCompiler::compile(Evaluator& ev, const Expr& e) {
  Value v = Value::of(ValueKind::Function);
  ThreadContext& ctx = ev.function_ctx_;
  if (e.text == "expression") {
    v.function = compile_expression(ev, e, ctx, ev.default_noise_generator());
    return v;
  }
  if (e.text == "spline") {
    v.function = Function::of_spline(ev.eval_spline(*e.block));
    return v;
  }
  if (e.text == "transform") {
    v.function = Function::of_transform(ev.eval_transform_block(*e.block));
    return v;
  }
  std::shared_ptr<const Pigment> pigment = ev.eval_pigment(*e.block, nullptr);
  if (e.text == "pigment") {
    v.function = Function::of_pigment(std::move(pigment));
    return v;
  }
  if (pigment->kind == Pigment::Kind::Solid || pigment->kind == Pigment::Kind::Average)
    throw_error(e.block->loc, "pattern { } needs a pattern");
  FunctionBuilder b(3, ctx);
  for (int i = 0; i < 3; ++i) b.load(i);
  b.pattern(pigment->pattern);
  v.function = b.finish();
  return v;
}

Value FunctionCompiler::call(Evaluator& ev, const Value& f, const Expr& call) {
  const Function& fn = *f.function;
  if (!fn.unavailable().empty()) throw_error(call.loc, fn.unavailable());
  want_count(call, static_cast<size_t>(fn.param_count()), static_cast<size_t>(fn.param_count()));
  std::vector<double> args;
  for (const ExprPtr& a : call.args) {
    const Value v = ev.eval(*a);
    if (v.kind != ValueKind::Float)
      throw_error(a->loc, "a function's arguments are floats, found " + std::string(kind_name(v.kind)));
    args.push_back(v.v[0]);
  }
  if (fn.kind() == Function::Kind::Pigment) return Value::color(fn.eval_color(args.data(), ev.function_ctx_));
  if (fn.is_vector()) {
    const Spline::Vector r = fn.eval_vector(args.data());
    return Value::vec(std::vector<double>(r.begin(), r.begin() + fn.vector_size()));
  }
  return Value::number(fn.eval(args.data(), ev.function_ctx_));
}

}  // namespace pss
