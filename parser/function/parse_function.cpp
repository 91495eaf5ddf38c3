// User functions: function [ '(' name { ',' name } ')' ] '{' body '}' with body an expression
// (parsed with the function grammar's & above |), `pattern { ... }`, `pigment { ... }`,
// `transform { ... }` or `spline { ... }`.
// parser/function/compile_function.cpp compiles what this records.
#include "parser/parser_impl.h"

namespace pss {

namespace {

// Restores a flag when the scope ends.
struct SavedFlag {
  bool& flag;
  bool saved;
  SavedFlag(bool& f, bool value) : flag(f), saved(f) { flag = value; }
  ~SavedFlag() { flag = saved; }
  SavedFlag(const SavedFlag&) = delete;
  SavedFlag& operator=(const SavedFlag&) = delete;
};

}  // namespace

ExprPtr Parser::function_rest(const FileLoc& loc) {
  const DepthGuard guard(*this);
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Function;
  e->loc = loc;
  if (cur().is_punct("(")) {
    const FileLoc paren = cur().loc;
    advance();
    while (!cur().is_punct(")")) {
      if (cur().kind != TokenKind::Word) fail_expected("a parameter name");
      e->mod_words.push_back(cur().text);
      advance();
      if (!accept_punct(",")) break;
    }
    expect_close(")", "function (", paren);
    if (e->mod_words.empty()) throw_error(paren, "a function needs at least one parameter");
  }
  const FileLoc brace = cur().loc;
  expect_punct("{", "'{' after 'function'");
  const Token& t = cur();
  if (t.kind == TokenKind::Word && next_tok().is_punct("{") && (t.text == "pattern" || t.text == "pigment")) {
    if (!e->mod_words.empty())
      throw_error(t.loc, "a " + t.text + " function takes x, y, z: write it without a parameter list");
    e->text = t.text;
    const FileLoc at = t.loc;
    advance();
    const SavedFlag in_function(in_function_, false);
    e->block = block(e->text, at, {Ctx::Pigment, "", e->text, at});
  } else if (t.kind == TokenKind::Word && next_tok().is_punct("{") && (t.text == "transform" || t.text == "spline")) {
    // Vector functions: a transform of <x, y, z>, a spline's value at t.
    if (!e->mod_words.empty())
      throw_error(t.loc, "a " + t.text + " function takes " + (t.text == "spline" ? "t" : "x, y, z") +
                             ": write it without a parameter list");
    e->text = t.text;
    const FileLoc at = t.loc;
    advance();
    const SavedFlag in_function(in_function_, false);
    e->block = block(e->text, at, {t.text == "spline" ? Ctx::Spline : Ctx::Transform, "", e->text, at});
  } else {
    const SavedFlag in_function(in_function_, true);
    const SavedFlag vec(in_vector_, false), entry(in_map_entry_, false);
    e->text = "expression";
    e->args.push_back(expr());
  }
  expect_close("}", "function", brace);
  return e;
}

}  // namespace pss
