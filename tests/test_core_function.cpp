// The function VM (core/function/): the builder's folding and stack accounting, jumps, calls,
// and the interpreter's results.
#include <doctest/doctest.h>

#include "core/function/builder.h"

using namespace pss;
using fn::Op;

TEST_CASE("function VM: constants fold, parameters do not") {
  ThreadContext ctx;
  FunctionBuilder b(1, ctx);
  b.constant(2);
  b.constant(3);
  b.op(Op::Mul);   // 6
  b.op(Op::Sqr);   // 36
  b.load(0);
  b.op(Op::Add);   // 36 + a
  auto f = b.finish();
  REQUIRE(f->code().size() == 4);  // Const 36, Load 0, Add, Return
  CHECK(f->code()[0].op == Op::Const);
  CHECK(f->code()[0].k == 36);
  const double a = 4;
  CHECK(f->eval(&a, ctx) == 40);
}

TEST_CASE("function VM: jumps, labels and locals") {
  ThreadContext ctx;
  // f(a) = a < 0 ? -a : a * 2, through a local.
  FunctionBuilder b(1, ctx);
  const int t = b.add_local();
  b.load(0);
  b.store(t);
  b.load(t);
  b.constant(0);
  b.op(Op::Lt);
  const auto other = b.new_label(), done = b.new_label();
  b.jump_if_zero(other);
  b.load(t);
  b.op(Op::Neg);
  b.jump(done);
  b.bind(other);
  b.load(t);
  b.constant(2);
  b.op(Op::Mul);
  b.bind(done);
  CHECK(b.stack_depth() == 1);
  auto f = b.finish();
  const double m = -3, p = 5;
  CHECK(f->eval(&m, ctx) == 3);
  CHECK(f->eval(&p, ctx) == 10);
}

TEST_CASE("function VM: calls nest and fold") {
  ThreadContext ctx;
  FunctionBuilder inner(2, ctx);
  inner.load(0);
  inner.load(1);
  inner.op(Op::Sub);
  auto sub = inner.finish();
  FunctionBuilder outer(1, ctx);
  outer.constant(10);
  outer.load(0);
  outer.call(sub);   // 10 - a
  outer.constant(7);
  outer.constant(2);
  outer.call(sub);   // folds to 5
  outer.op(Op::Mul);
  auto f = outer.finish();
  CHECK(f->nesting() == 2);
  const double a = 4;
  CHECK(f->eval(&a, ctx) == 30);
  int calls = 0;
  for (const fn::Instr& in : f->code()) calls += in.op == Op::Call;
  CHECK(calls == 0);  // the small callee is copied in

  // A large callee stays a call; it runs on the frame above the caller's operands.
  FunctionBuilder big(1, ctx);
  big.load(0);
  for (int i = 0; i < 40; ++i) {
    big.constant(1);
    big.op(Op::Add);
    big.load(0);
    big.op(Op::Max);
  }
  auto add40 = big.finish();
  FunctionBuilder caller(1, ctx);
  caller.constant(100);
  caller.load(0);
  caller.call(add40);
  caller.op(Op::Sub);
  auto g = caller.finish();
  calls = 0;
  for (const fn::Instr& in : g->code()) calls += in.op == Op::Call;
  CHECK(calls == 1);
  CHECK(g->eval(&a, ctx) == 100 - (4 + 40));
}
