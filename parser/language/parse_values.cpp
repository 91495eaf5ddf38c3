// Values beyond plain expressions: array literals and their initializers, subscripts, and
// blocks written where a value goes (a macro argument `pigment { }`, an array element
// `sphere { }`), which POV-Ray reads as values of their kind.
#include "parser/language/array_value.h"
#include "parser/parser_impl.h"

namespace pss {

ExprPtr Parser::bracketed_expr() {
  const bool saved = in_vector_, saved_entry = in_map_entry_;
  in_vector_ = in_map_entry_ = false;
  ExprPtr e = expr();
  in_vector_ = saved;
  in_map_entry_ = saved_entry;
  return e;
}

// subscripts -> { '[' expr ']' }
void Parser::subscripts(std::vector<ExprPtr>& out) {
  while (cur().is_punct("[")) {
    const FileLoc open = cur().loc;
    advance();
    out.push_back(bracketed_expr());
    expect_close("]", "[", open);
  }
}

// array -> 'array' ['mixed'] '[' expr ']' { '[' expr ']' } [ list ]
ExprPtr Parser::array_literal() {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Array;
  e->loc = cur().loc;
  advance();
  if (cur().is_word("mixed")) {
    e->text = "mixed";
    advance();
  }
  if (!cur().is_punct("["))
    fail_expected("'[' and the size of the array's first dimension after 'array'");
  if (next_tok().is_punct("]"))
    throw_error(next_tok().loc, "growing arrays ('array[]', POV-Ray 3.8) are not supported; give the array's size");
  subscripts(e->args);
  if (e->args.size() > ArrayValue::kMaxDimensions)
    throw_error(e->args[ArrayValue::kMaxDimensions]->loc,
                "too many array dimensions (POV-Ray allows " + std::to_string(ArrayValue::kMaxDimensions) + ")");
  e->number = static_cast<double>(e->args.size());
  if (cur().is_punct("{")) e->args.push_back(array_list(0));
  return e;
}

// list -> '{' { (list | rvalue) [','] } '}'   (POV-Ray takes a missing comma: tiling.pov)
ExprPtr Parser::array_list(int depth) {
  const DepthGuard guard(*this);
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::List;
  e->loc = cur().loc;
  advance();  // '{'
  while (!cur().is_punct("}")) {
    if (cur().kind == TokenKind::End) break;  // expect_close reports it
    e->args.push_back(cur().is_punct("{") ? array_list(depth + 1) : rvalue());
    accept_punct(",");
  }
  expect_close("}", "{", e->loc);
  return e;
}

bool Parser::starts_block_value() const {
  const Token& t = cur();
  if (t.kind != TokenKind::Word || !next_tok().is_punct("{")) return false;
  Ctx c = Ctx::Top;
  return is_object_keyword(t.text) || appearance_block_context(t.text, c);
}

// rvalue -> block | expr
ExprPtr Parser::rvalue() {
  if (!starts_block_value()) return expr();
  const Token& t = cur();
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Block;
  e->loc = t.loc;
  const std::string word = t.text;
  Ctx c = Ctx::Top;
  if (is_object_keyword(word)) c = object_context(word);
  else appearance_block_context(word, c);
  advance();
  const bool saved = in_vector_, saved_entry = in_map_entry_;
  in_vector_ = in_map_entry_ = false;
  e->block = block(word, e->loc, {c, c == Ctx::Shape ? word : "", word, e->loc});
  in_vector_ = saved;
  in_map_entry_ = saved_entry;
  return e;
}

}  // namespace pss
