// Bodies and directives. Every body is a list of items; directives are items too, so they may
// appear at top level and inside any body.
#include "parser/parser.h"
#include "parser/parser_impl.h"
#include "parser/shape_registry.h"

namespace pss {

namespace {

bool ends_item_list(const Token& t) {
  if (t.kind == TokenKind::End || t.is_punct("}")) return true;
  return t.kind == TokenKind::Directive &&
         (t.text == "end" || t.text == "else" || t.text == "elseif" || t.text == "case" ||
          t.text == "range" || t.text == "break");
}

bool allows_objects(Ctx c) {
  return c == Ctx::Top || c == Ctx::Csg || c == Ctx::ObjectRef || c == Ctx::MacroExpr;
}

bool allows_expressions(Ctx c) {
  switch (c) {
    case Ctx::ObjectRef:
    case Ctx::Light:
    case Ctx::Background:
    case Ctx::Texture:
    case Ctx::Pigment:
    case Ctx::Finish:
    case Ctx::Reflection:
    case Ctx::Interior:
    case Ctx::MacroExpr:
      return true;
    default:
      return false;
  }
}

bool is_top_block(const std::string& w) {
  return w == "camera" || w == "background" || w == "global_settings";
}

Ctx top_block_context(const std::string& w) {
  if (w == "camera") return Ctx::Camera;
  if (w == "background") return Ctx::Background;
  return Ctx::Globals;
}

}  // namespace

std::vector<Item> parse_file(const std::vector<Token>& tokens) { return Parser(tokens).file(); }

std::vector<Item> parse_macro_body(const std::vector<Token>& tokens, Ctx ctx, const std::string& shape,
                                   const std::string& macro_name) {
  return Parser(tokens).macro_body({ctx, shape, "macro " + macro_name, tokens.front().loc});
}

// macro body -> items EOF, in the caller's context
std::vector<Item> Parser::macro_body(const BodyCtx& bc) {
  std::vector<Item> out;
  items(bc, out);
  if (cur().kind != TokenKind::End)
    throw_error(cur().loc, "unexpected " + cur().describe() + " in the body of '" + bc.owner + "'");
  return out;
}

// file -> items EOF
std::vector<Item> Parser::file() {
  std::vector<Item> out;
  const BodyCtx top{Ctx::Top, "", "file", {}};
  items(top, out);
  if (cur().kind != TokenKind::End) {
    if (cur().kind == TokenKind::Directive) {
      const std::string& d = cur().text;
      if (d == "case" || d == "range" || d == "break") throw_error(cur().loc, "'#" + d + "' outside a '#switch'");
      throw_error(cur().loc, "'#" + d + "' without a matching '#if' or '#while'");
    }
    throw_error(cur().loc, "unexpected " + cur().describe() + " at top level");
  }
  return out;
}

// items -> { item }, up to '}', end of file, #end, #else or #elseif
void Parser::items(const BodyCtx& bc, std::vector<Item>& out) {
  while (!ends_item_list(cur())) item(bc, out);
}

// item -> directive | keyword [args] | object | expression
void Parser::item(const BodyCtx& bc, std::vector<Item>& out) {
  const Token& t = cur();
  if (t.kind == TokenKind::Directive) return directive(bc, out);
  if (t.kind == TokenKind::Word && !is_reserved(t.text) && next_tok().is_punct("(")) return macro_call(bc, out);
  if (t.kind == TokenKind::Word) {
    Rule rule;
    if (find_rule(bc.ctx, bc.shape, t.text, rule)) return keyword_item(bc, rule, out);
    if (bc.ctx == Ctx::MacroExpr && next_tok().is_punct("{") &&
        (t.text == "texture" || t.text == "pigment" || t.text == "finish" || t.text == "interior")) {
      Item it;
      it.kind = ItemKind::Block;
      it.loc = t.loc;
      it.word = t.text;
      advance();
      const Ctx c = it.word == "texture" ? Ctx::Texture : it.word == "pigment" ? Ctx::Pigment
                    : it.word == "finish" ? Ctx::Finish : Ctx::Interior;
      it.block = block(it.word, it.loc, {c, "", it.word, it.loc});
      out.push_back(std::move(it));
      return;
    }
    const bool object = is_object_keyword(t.text) && allows_objects(bc.ctx);
    const bool top_block = bc.ctx == Ctx::Top && is_top_block(t.text);
    if (object || top_block) {
      Item it;
      it.kind = ItemKind::Block;
      it.loc = t.loc;
      it.word = t.text;
      advance();
      const Ctx c = object ? object_context(it.word) : top_block_context(it.word);
      it.block = block(it.word, it.loc, {c, c == Ctx::Shape ? it.word : "", it.word, it.loc});
      out.push_back(std::move(it));
      return;
    }
  }
  if (allows_expressions(bc.ctx) && starts_expression(bc)) {
    out.push_back(expr_item());
    if (bc.ctx == Ctx::Reflection) accept_punct(",");  // reflection { min, max }
    return;
  }
  if (t.kind == TokenKind::Word && is_reserved(t.text) && !is_supported_keyword(t.text))
    throw_error(t.loc, "unsupported keyword '" + t.text + "'");
  if (bc.ctx == Ctx::Top) fail_expected("a statement");
  // A statement that cannot be in this body most likely means its '}' is missing.
  const bool statement = t.kind == TokenKind::Word && (is_object_keyword(t.text) || is_top_block(t.text));
  if (t.kind == TokenKind::Word && is_supported_keyword(t.text) && !statement)
    throw_error(t.loc, "'" + t.text + "' is not allowed inside '" + bc.owner + "'");
  expect_close("}", bc.owner, bc.owner_loc);
}

// expression item -> expr [colour modifiers]   (Red filter 0.5)
Item Parser::expr_item() {
  Item it;
  it.kind = ItemKind::Expr;
  it.loc = cur().loc;
  ExprPtr e = expr();
  if (cur().kind == TokenKind::Word && is_color_modifier(cur().text)) {
    auto c = std::make_unique<Expr>();
    c->kind = ExprKind::Color;
    c->loc = e->loc;
    c->has_base = true;
    c->args.push_back(std::move(e));
    while (cur().kind == TokenKind::Word && is_color_modifier(cur().text)) {
      c->mod_words.push_back(cur().text);
      advance();
      c->args.push_back(expr());
    }
    e = std::move(c);
  }
  it.args.push_back(std::move(e));
  return it;
}

// keyword item -> word [expr | expr, expr, expr, expr | word | '{' body '}' | checker entries]
void Parser::keyword_item(const BodyCtx& bc, const Rule& rule, std::vector<Item>& out) {
  Item it;
  it.kind = ItemKind::Keyword;
  it.loc = cur().loc;
  it.word = cur().text;
  advance();
  const BodyCtx inner{rule.sub, "", it.word, it.loc};
  switch (rule.arg) {
    case Arg::None:
      break;
    case Arg::Expr:
      it.args.push_back(expr());
      break;
    case Arg::OptExpr:
      if (starts_expression(bc)) {
        it.has_arg = true;
        it.args.push_back(expr());
      }
      break;
    case Arg::Exprs4:
      for (int i = 0; i < 4; ++i) {
        if (i > 0) accept_punct(",");
        it.args.push_back(expr());
      }
      break;
    case Arg::Word: {
      if (cur().kind != TokenKind::Word && cur().kind != TokenKind::String)
        fail_expected("a word after '" + it.word + "'");
      auto e = std::make_unique<Expr>();
      e->kind = ExprKind::String;
      e->loc = cur().loc;
      e->text = cur().text;
      advance();
      it.args.push_back(std::move(e));
      break;
    }
    case Arg::Block:
      it.kind = ItemKind::Block;
      it.block = block(it.word, it.loc, inner);
      break;
    case Arg::ExprOrBlock:
      if (cur().is_punct("{")) {
        it.kind = ItemKind::Block;
        it.block = block(it.word, it.loc, inner);
      } else {
        it.args.push_back(expr());
      }
      break;
    case Arg::Checker:
      checker_entries(it);
      break;
  }
  out.push_back(std::move(it));
}

bool Parser::starts_checker_entry() const {
  if (cur().is_word("pigment")) return next_tok().is_punct("{");
  return starts_expression({Ctx::Pigment, "", "checker", {}});
}

// checker entries -> [entry [','] [entry]], entry -> colour | pigment '{' body '}'
void Parser::checker_entries(Item& it) {
  for (int i = 0; i < 2; ++i) {
    if (i > 0 && !accept_punct(",") && !starts_checker_entry()) return;
    if (!starts_checker_entry()) {
      if (i == 0) return;
      fail_expected("a colour or pigment after ','");
    }
    if (cur().is_word("pigment")) {
      Item p;
      p.kind = ItemKind::Block;
      p.loc = cur().loc;
      p.word = "pigment";
      advance();
      p.block = block("pigment", p.loc, {Ctx::Pigment, "", "pigment", p.loc});
      it.body.push_back(std::move(p));
    } else {
      it.body.push_back(expr_item());
    }
  }
}

// block -> '{' positional items '}'
std::unique_ptr<Block> Parser::block(const std::string& word, const FileLoc& loc, const BodyCtx& bc) {
  expect_punct("{", "'{' after '" + word + "'");
  auto b = std::make_unique<Block>();
  b->word = word;
  b->loc = loc;
  positional_args(bc, *b);
  items(bc, b->items);
  expect_close("}", word, loc);
  return b;
}

// positional -> shape arguments (commas optional) | light position [','] | object reference
void Parser::positional_args(const BodyCtx& bc, Block& b) {
  if (bc.ctx == Ctx::Shape) {
    const ShapeEntry* entry = find_shape(bc.shape);
    static const char* type_names[] = {"a float", "a vector", "a string"};
    for (size_t i = 0; i < entry->positional.size(); ++i) {
      const PositionalArg& a = entry->positional[i];
      const bool optional = a.optional_keyword[0] != '\0';
      if (optional) {
        const bool comma_then_value = cur().is_punct(",") && [&] {
          const size_t saved = pos_;
          advance();
          const bool s = starts_expression(bc);
          pos_ = saved;
          return s;
        }();
        if (!comma_then_value && !starts_expression(bc)) return;
      }
      if (i > 0) accept_punct(",");
      if (!starts_expression(bc))
        fail_expected("argument " + std::to_string(i + 1) + " of '" + bc.shape + "' (" +
                      type_names[static_cast<int>(a.type)] + ")");
      b.positional.push_back(expr());
    }
  } else if (bc.ctx == Ctx::Light) {
    if (!starts_expression(bc)) fail_expected("the position of 'light_source'");
    b.positional.push_back(expr());
    accept_punct(",");
  } else if (bc.ctx == Ctx::ObjectRef) {
    if (cur().kind == TokenKind::Word && !is_object_keyword(cur().text) && starts_expression(bc))
      b.positional.push_back(expr());
  }
}

// directive -> #declare | #local | #undef | #if | #ifdef | #ifndef | #while | #for | #version
//            | #include | #debug | #warning | #error | #macro
void Parser::directive(const BodyCtx& bc, std::vector<Item>& out) {
  const Token open = cur();
  const std::string& d = open.text;
  Item it;
  it.loc = open.loc;
  it.word = d;
  advance();
  if (d == "declare" || d == "local") {
    it.kind = ItemKind::Declare;
    it.local = d == "local";
    if (cur().kind != TokenKind::Word) fail_expected("an identifier after '#" + d + "'");
    if (is_reserved(cur().text))
      throw_error(cur().loc, "'" + cur().text + "' is a reserved word and cannot be declared");
    it.word = cur().text;
    it.loc = cur().loc;
    advance();
    if (cur().is_punct("[")) throw_error(cur().loc, "unsupported: arrays");
    expect_punct("=", "'=' after '#" + d + " " + it.word + "'");
    declare_value(it);
    optional_semicolon();
  } else if (d == "undef") {
    it.kind = ItemKind::Undef;
    if (cur().kind != TokenKind::Word) fail_expected("an identifier after '#undef'");
    it.word = cur().text;
    advance();
  } else if (d == "if" || d == "ifdef" || d == "ifndef") {
    if_directive(bc, it, open);
  } else if (d == "while") {
    it.kind = ItemKind::While;
    it.args.push_back(expr());
    it.body = directive_body(bc);
    expect_end(open);
  } else if (d == "for") {
    it.kind = ItemKind::For;
    const FileLoc paren = cur().loc;
    expect_punct("(", "'(' after '#for'");
    if (cur().kind != TokenKind::Word) fail_expected("a loop identifier");
    it.word = cur().text;
    advance();
    for (int i = 0; i < 3; ++i) {
      if (i == 2 && !cur().is_punct(",")) break;
      expect_punct(",", "','");
      it.args.push_back(expr());
    }
    expect_close(")", "#for (", paren);
    it.body = directive_body(bc);
    expect_end(open);
  } else if (d == "version") {
    it.kind = ItemKind::Version;
    it.args.push_back(expr());
    optional_semicolon();
  } else if (d == "include") {
    it.kind = ItemKind::Include;
    it.args.push_back(expr());
  } else if (d == "debug" || d == "warning" || d == "error") {
    it.kind = ItemKind::Message;
    it.args.push_back(expr());
  } else if (d == "macro") {
    skip_macro(it);
  } else if (d == "switch") {
    switch_directive(bc, it, open);
  } else if (d == "end" || d == "else" || d == "elseif") {
    throw_error(open.loc, "'#" + d + "' without a matching '#if' or '#while'");
  } else if (d == "case" || d == "range" || d == "break") {
    throw_error(open.loc, "'#" + d + "' outside a '#switch'");
  } else {
    throw_error(open.loc, "unsupported directive '#" + d + "'");
  }
  out.push_back(std::move(it));
}

std::vector<Item> Parser::directive_body(const BodyCtx& bc) {
  std::vector<Item> body;
  items(bc, body);
  return body;
}

// if -> #if expr body { #elseif expr body } [#else body] #end
//     | #ifdef '(' word ')' body [#else body] #end   (and #ifndef)
void Parser::if_directive(const BodyCtx& bc, Item& it, const Token& open) {
  it.kind = ItemKind::If;
  if (open.text == "if" || open.text == "elseif") {
    it.args.push_back(expr());
  } else {
    it.defined_test = true;
    it.negate = open.text == "ifndef";
    const FileLoc paren = cur().loc;
    expect_punct("(", "'(' after '#" + open.text + "'");
    if (cur().kind != TokenKind::Word) fail_expected("an identifier");
    it.word = cur().text;
    advance();
    expect_close(")", "#" + open.text + " (", paren);
  }
  it.body = directive_body(bc);
  const Token& t = cur();
  if (t.kind == TokenKind::Directive && t.text == "elseif" && !it.defined_test) {
    const Token elseif = t;
    advance();
    Item nested;
    nested.loc = elseif.loc;
    nested.word = "elseif";
    if_directive(bc, nested, elseif);  // consumes the shared #end
    it.else_body.push_back(std::move(nested));
    return;
  }
  if (t.kind == TokenKind::Directive && t.text == "else") {
    advance();
    it.else_body = directive_body(bc);
  }
  expect_end(open);
}

void Parser::expect_end(const Token& open) {
  if (!(cur().kind == TokenKind::Directive && cur().text == "end"))
    fail_expected("'#end' to close '#" + open.text + "' at " + std::to_string(open.loc.line) + ":" +
                  std::to_string(open.loc.col));
  advance();
}

// switch -> #switch expr { (#case expr | #range '(' expr ',' expr ')' | #else) body [#break] } #end
// A clause without #break falls through into the next clause's body (POV-Ray, measured).
void Parser::switch_directive(const BodyCtx& bc, Item& it, const Token& open) {
  it.kind = ItemKind::Switch;
  it.args.push_back(expr());
  for (;;) {
    const Token& t = cur();
    if (t.kind == TokenKind::Directive && t.text == "end") break;
    if (!(t.kind == TokenKind::Directive && (t.text == "case" || t.text == "range" || t.text == "else")))
      fail_expected("'#case', '#range', '#else' or '#end' in '#switch' at " + std::to_string(open.loc.line) +
                    ":" + std::to_string(open.loc.col));
    Item c;
    c.kind = ItemKind::Case;
    c.loc = t.loc;
    c.word = t.text;
    advance();
    if (c.word == "case") {
      c.args.push_back(expr());
    } else if (c.word == "range") {
      const FileLoc paren = cur().loc;
      expect_punct("(", "'(' after '#range'");
      c.args.push_back(expr());
      expect_punct(",", "',' in '#range'");
      c.args.push_back(expr());
      expect_close(")", "#range (", paren);
    }
    c.body = directive_body(bc);
    if (cur().kind == TokenKind::Directive && cur().text == "break") {
      c.has_break = true;
      advance();
    }
    it.body.push_back(std::move(c));
  }
  expect_end(open);
}

// macro call item -> word '(' [expr { ',' expr }] ')'
void Parser::macro_call(const BodyCtx& bc, std::vector<Item>& out) {
  Item it;
  it.kind = ItemKind::MacroCall;
  it.loc = cur().loc;
  it.word = cur().text;
  it.call_ctx = static_cast<int>(bc.ctx);
  it.call_shape = bc.shape;
  advance();
  const FileLoc open = cur().loc;
  advance();  // '('
  if (!cur().is_punct(")")) {
    it.args.push_back(expr());
    while (accept_punct(",")) it.args.push_back(expr());
  }
  expect_close(")", it.word + "(", open);
  out.push_back(std::move(it));
}

// macro -> #macro word '(' [word { ',' word }] ')' tokens #end
// The body stays tokens: it is parsed where the macro is called, in that context.
void Parser::skip_macro(Item& it) {
  it.kind = ItemKind::Macro;
  const FileLoc open = it.loc;
  if (cur().kind != TokenKind::Word) fail_expected("a macro name");
  it.word = cur().text;
  advance();
  const FileLoc paren = cur().loc;
  expect_punct("(", "'(' after '#macro " + it.word + "'");
  while (!cur().is_punct(")")) {
    if (cur().kind != TokenKind::Word) fail_expected("a parameter name");
    it.params.push_back(cur().text);
    advance();
    if (!accept_punct(",")) break;
  }
  expect_close(")", "#macro " + it.word + " (", paren);
  auto body = std::make_shared<std::vector<Token>>();
  int depth = 1;
  for (;;) {
    const Token& t = cur();
    if (t.kind == TokenKind::End)
      throw_error(open, "'#macro " + it.word + "' has no matching '#end'");
    if (t.kind == TokenKind::Directive) {
      if (t.text == "if" || t.text == "ifdef" || t.text == "ifndef" || t.text == "while" ||
          t.text == "switch" || t.text == "macro" || t.text == "for")
        ++depth;
      else if (t.text == "end" && --depth == 0) {
        Token end;
        end.loc = t.loc;
        body->push_back(end);
        advance();
        it.macro_body = body;
        return;
      }
    }
    body->push_back(t);
    advance();
  }
}

// declare value -> object | texture | pigment | finish | interior block | expr
void Parser::declare_value(Item& it) {
  const Token& t = cur();
  if (t.kind == TokenKind::Word && next_tok().is_punct("{")) {
    const std::string& w = t.text;
    Ctx c = Ctx::Top;
    if (is_object_keyword(w)) c = object_context(w);
    else if (w == "texture") c = Ctx::Texture;
    else if (w == "pigment") c = Ctx::Pigment;
    else if (w == "finish") c = Ctx::Finish;
    else if (w == "interior") c = Ctx::Interior;
    if (c != Ctx::Top) {
      const FileLoc loc = t.loc;
      advance();
      it.block = block(w, loc, {c, c == Ctx::Shape ? w : "", w, loc});
      return;
    }
    if (is_reserved(w)) throw_error(t.loc, "unsupported: declaring a '" + w + "'");
  }
  it.args.push_back(expr());
}

}  // namespace pss
