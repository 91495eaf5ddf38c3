// Expressions: precedence climbing over | & comparisons + - * /, then unary, postfix
// (.x .red ...), primaries (numbers, strings, vectors, colours, identifiers, calls).
#include "parser/parser_impl.h"

namespace pss {

bool Parser::accept_punct(const char* p) {
  if (!cur().is_punct(p)) return false;
  advance();
  return true;
}

void Parser::fail_expected(const std::string& what) const {
  throw_error(cur().loc, "expected " + what + ", found " + cur().describe());
}

void Parser::expect_punct(const char* p, const std::string& what) {
  if (!accept_punct(p)) fail_expected(what);
}

void Parser::expect_close(const char* close, const std::string& opener, const FileLoc& open_loc) {
  if (accept_punct(close)) return;
  fail_expected(std::string("'") + close + "' to close '" + opener + "' at " +
                std::to_string(open_loc.line) + ":" + std::to_string(open_loc.col));
}

bool Parser::starts_expression(const BodyCtx& bc) const {
  const Token& t = cur();
  switch (t.kind) {
    case TokenKind::Number:
    case TokenKind::String:
      return true;
    case TokenKind::Punct:
      return t.text == "<" || t.text == "(" || t.text == "-" || t.text == "+" || t.text == "!";
    case TokenKind::Word: {
      Rule r;
      if (find_rule(bc.ctx, bc.shape, t.text, r)) return false;
      return is_expression_keyword(t.text) || !is_reserved(t.text);
    }
    default:
      return false;
  }
}

// expr -> binary(1) ['?' expr ':' expr]
ExprPtr Parser::expr() {
  ExprPtr cond = binary(1);
  if (!cur().is_punct("?")) return cond;
  const DepthGuard guard(*this);  // a ? b : c ? d : ... nests to the right
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Ternary;
  e->loc = cur().loc;
  advance();
  e->args.push_back(std::move(cond));
  e->args.push_back(expr());
  expect_punct(":", "':' in '?:' expression");
  e->args.push_back(expr());
  return e;
}

// Priorities: & | 1 (one level, as POV-Ray: 1 | 0 & 0 is 0), comparisons 3, + - 4, * / 5,
// all left associative.
int Parser::binary_precedence(const Token& t) const {
  if (t.kind != TokenKind::Punct) return 0;
  const std::string& s = t.text;
  // An operand that ends in '>' is a vector: POV-Ray reads `<a><b>` (box corners without a
  // comma) as two vectors, never as a comparison (measured).
  if (s == "<" && pos_ > 0 && toks_[pos_ - 1].is_punct(">")) return 0;
  if (s == "|") return 1;
  if (s == "&") return in_function_ ? 2 : 1;
  if (s == ">" && in_vector_) return 0;
  if (s == "<" && in_map_entry_) return 0;
  if (s == "=" || s == "!=" || s == "<" || s == "<=" || s == ">" || s == ">=") return 3;
  if (s == "+" || s == "-") return 4;
  if (s == "*" || s == "/") return 5;
  return 0;
}

// binary(p) -> unary { op unary } with op of priority >= p
ExprPtr Parser::binary(int min_prec) {
  ExprPtr lhs = unary();
  for (;;) {
    const int prec = binary_precedence(cur());
    if (prec == 0 || prec < min_prec) return lhs;
    auto e = std::make_unique<Expr>();
    e->kind = ExprKind::Binary;
    e->loc = cur().loc;
    e->text = cur().text;
    advance();
    e->args.push_back(std::move(lhs));
    e->args.push_back(binary(prec + 1));
    lhs = std::move(e);
  }
}

// unary -> ('-' | '+' | '!') unary | postfix
ExprPtr Parser::unary() {
  if (cur().is_punct("-") || cur().is_punct("+") || cur().is_punct("!")) {
    const DepthGuard guard(*this);
    auto e = std::make_unique<Expr>();
    e->kind = ExprKind::Unary;
    e->loc = cur().loc;
    e->text = cur().text;
    advance();
    e->args.push_back(unary());
    return e;
  }
  return postfix();
}

// postfix -> primary { '.' word | '[' expr ']' }   (subscripts after an identifier)
ExprPtr Parser::postfix() {
  ExprPtr e = primary();
  while (cur().is_punct("[") && (e->kind == ExprKind::Ident || e->kind == ExprKind::Index)) {
    auto ix = std::make_unique<Expr>();
    ix->kind = ExprKind::Index;
    ix->loc = e->loc;  // messages about the element point at the array's name
    const FileLoc open = cur().loc;
    advance();
    ix->args.push_back(std::move(e));
    ix->args.push_back(bracketed_expr());
    expect_close("]", "[", open);
    e = std::move(ix);
  }
  while (cur().is_punct(".") && next_tok().kind == TokenKind::Word) {
    auto m = std::make_unique<Expr>();
    m->kind = ExprKind::Member;
    m->loc = next_tok().loc;
    advance();
    m->text = cur().text;
    advance();
    m->args.push_back(std::move(e));
    e = std::move(m);
  }
  return e;
}

ExprPtr Parser::word_text() {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::String;
  e->loc = cur().loc;
  e->text = cur().text;
  advance();
  return e;
}

// primary -> number | string | '(' expr ')' | vector | colour | word ['(' args ')']
ExprPtr Parser::primary() {
  const DepthGuard guard(*this);  // ( < and calls nest through here
  const Token& t = cur();
  auto e = std::make_unique<Expr>();
  e->loc = t.loc;
  switch (t.kind) {
    case TokenKind::Number:
      e->kind = ExprKind::Number;
      e->number = t.number;
      advance();
      return e;
    case TokenKind::String:
      e->kind = ExprKind::String;
      e->text = t.text;
      advance();
      return e;
    case TokenKind::Punct:
      if (t.text == "(") {
        const FileLoc open = t.loc;
        advance();
        const bool saved = in_vector_, saved_entry = in_map_entry_;
        in_vector_ = in_map_entry_ = false;
        ExprPtr inner = expr();
        in_vector_ = saved;
        in_map_entry_ = saved_entry;
        expect_close(")", "(", open);
        return inner;
      }
      if (t.text == "<") return vector_literal();
      break;
    case TokenKind::Word: {
      if (t.text == "array") return array_literal();
      if (is_color_keyword(t.text)) return color_expr();
      if (t.text == "function" && (next_tok().is_punct("{") || next_tok().is_punct("("))) {
        const FileLoc loc = t.loc;
        advance();
        return function_rest(loc);
      }
      if (next_tok().is_punct("(") && (is_expression_keyword(t.text) || !is_reserved(t.text))) {
        const Token& name = t;
        advance();
        return call(name);
      }
      // S(t, cubic_spline): a spline's type as a call's last argument (language/eval_spline.cpp).
      const bool spline_type = is_spline_type(t.text) && next_tok().is_punct(")");
      if (is_reserved(t.text) && !is_expression_keyword(t.text) && !spline_type) {
        if (!is_supported_keyword(t.text)) throw_error(t.loc, "unsupported keyword '" + t.text + "'");
        break;
      }
      e->kind = ExprKind::Ident;
      e->text = t.text;
      advance();
      return e;
    }
    default:
      break;
  }
  fail_expected("an expression");
}

// vector -> '<' expr { [','] expr } [','] '>'
ExprPtr Parser::vector_literal() {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Vector;
  e->loc = cur().loc;
  advance();
  const bool saved = in_vector_;
  in_vector_ = true;
  e->args.push_back(expr());
  // POV-Ray's commas between components are optional (woods.inc: `translate < -1 0 0 >`).
  // A comma before the '>' is taken too, as POV-Ray reads it (float4.pov: `rgb<0.2,0.1,0.5,>`).
  while ((accept_punct(",") && !cur().is_punct(">")) || starts_vector_component()) e->args.push_back(expr());
  in_vector_ = saved;
  expect_close(">", "<", e->loc);
  return e;
}

// A component written without its comma: a number, a word or '(' (not '-' or '+', which
// continue the previous component as POV-Ray reads them too).
bool Parser::starts_vector_component() const {
  const Token& t = cur();
  return t.kind == TokenKind::Number || t.kind == TokenKind::Word || t.is_punct("(");
}

// call -> word '(' [expr { ',' expr }] ')'
ExprPtr Parser::call(const Token& name) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Call;
  e->loc = name.loc;
  e->text = name.text;
  const FileLoc open = cur().loc;
  advance();  // '('
  const bool saved = in_vector_;
  in_vector_ = false;
  if (!cur().is_punct(")")) {
    e->args.push_back(rvalue());
    while (accept_punct(",")) e->args.push_back(rvalue());
  }
  in_vector_ = saved;
  expect_close(")", name.text + "(", open);
  return e;
}

// colour -> ['color' | 'colour'] [base] { modifier expr }
//   modifier -> rgb | rgbf | rgbt | rgbft | red | green | blue | filter | transmit
ExprPtr Parser::color_expr() {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Color;
  e->loc = cur().loc;
  if (cur().is_word("color") || cur().is_word("colour")) {
    advance();
    if (!(cur().kind == TokenKind::Word && is_color_modifier(cur().text))) {
      e->has_base = true;
      e->args.push_back(expr());
    }
  }
  color_modifiers(*e);
  if (!e->has_base && e->mod_words.empty()) fail_expected("a colour");
  return e;
}

// POV-Ray (measured): rgb/rgbf/rgbt/rgbft may only begin a colour; after a base or another
// modifier they begin the next colour (so `checker rgb 1 rgb 0` has two entries), while
// red/green/blue/filter/transmit keep editing the current one.
void Parser::color_modifiers(Expr& e) {
  while (cur().kind == TokenKind::Word && is_color_modifier(cur().text)) {
    const bool whole = cur().text.rfind("rgb", 0) == 0;
    if (whole && (e.has_base || !e.mod_words.empty())) return;
    e.mod_words.push_back(cur().text);
    advance();
    e.args.push_back(expr());
  }
}

}  // namespace pss
