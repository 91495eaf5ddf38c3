// Directives: #declare/#local/#undef, #if/#ifdef/#ifndef, #while/#for, #switch, #version,
// #include, messages, #macro definitions and macro calls. They become items like any other.
#include "parser/parser_impl.h"

namespace pss {

// directive -> #declare | #local | #undef | #if | #ifdef | #ifndef | #while | #for | #version
//            | #include | #debug | #warning | #error | #macro | #default
//            | #fopen | #fclose | #read | #write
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
    // #declare deprecated [once] ["message"] Name = ... (glass_old.inc): POV-Ray warns when
    // Name is used; here the name is declared as usual and the note is not kept.
    if (cur().is_word("deprecated")) {
      advance();
      if (cur().is_word("once")) advance();
      if (cur().kind == TokenKind::String) advance();
      if (cur().kind != TokenKind::Word) fail_expected("an identifier after '#" + d + " deprecated'");
    }
    if (is_reserved(cur().text))
      throw_error(cur().loc, "'" + cur().text + "' is a reserved word and cannot be declared");
    it.word = cur().text;
    it.loc = cur().loc;
    advance();
    subscripts(it.subscripts);  // #declare A[i][j] = ...: an array element
    expect_punct("=", "'=' after '#" + d + " " + it.word + (it.subscripts.empty() ? "" : "[...]") + "'");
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
  } else if (d == "debug" || d == "warning" || d == "error" || d == "render" || d == "statistics") {
    it.kind = ItemKind::Message;
    it.args.push_back(expr());
  } else if (d == "fopen" || d == "fclose" || d == "read" || d == "write") {
    file_io_directive(it);
  } else if (d == "macro") {
    skip_macro(it);
  } else if (d == "default") {
    return default_directive(open.loc, out);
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

// The body of an #if, #else or #case branch. POV-Ray skips a branch it does not take without
// reading it, so what this grammar cannot parse there (`#if (version < 3.1) ior 1.5 #end`
// inside a finish, in textures.inc) must not stop the scene: the branch becomes one Error
// item, reported only if the branch runs.
std::vector<Item> Parser::conditional_body(const BodyCtx& bc) {
  const size_t start = pos_;
  try {
    return directive_body(bc);
  } catch (const SceneError& e) {
    pos_ = start;
    int depth = 0;  // directives opened inside the branch
    for (;; advance()) {
      const Token& t = cur();
      if (t.kind == TokenKind::End) throw;
      if (t.kind != TokenKind::Directive) continue;
      const std::string& d = t.text;
      if (d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" || d == "switch" || d == "macro")
        ++depth;
      else if (depth > 0 && d == "end")
        --depth;
      else if (depth == 0 && (d == "end" || d == "else" || d == "elseif" || d == "case" || d == "range" || d == "break"))
        break;
    }
    Item err;
    err.kind = ItemKind::Error;
    err.loc = toks_[start].loc;
    err.word = e.what();
    std::vector<Item> body;
    body.push_back(std::move(err));
    return body;
  }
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
    subscripts(it.subscripts);  // #ifdef (A[i]): is the element given
    expect_close(")", "#" + open.text + " (", paren);
  }
  it.body = conditional_body(bc);
  const Token& t = cur();
  // POV-Ray takes #elseif after #ifdef and #ifndef too (measured).
  if (t.kind == TokenKind::Directive && t.text == "elseif") {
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
    it.else_body = conditional_body(bc);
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
    c.body = conditional_body(bc);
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
    it.args.push_back(rvalue());
    while (accept_punct(",")) it.args.push_back(rvalue());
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
  // POV-Ray takes a missing or trailing comma between parameters (shapes3.inc has both).
  while (!cur().is_punct(")")) {
    if (cur().kind != TokenKind::Word) fail_expected("a parameter name");
    it.params.push_back(cur().text);
    advance();
    accept_punct(",");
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

// declare value -> object | texture {texture} | pigment | finish | interior | normal | material
//                | map block | expr
void Parser::declare_value(Item& it) {
  const Token& t = cur();
  // #declare X = #if (c) value #else value #end: POV-Ray takes a directive as the value
  // (whiltile.pov); its branches are read as a macro's value is.
  if (t.kind == TokenKind::Directive &&
      (t.text == "if" || t.text == "ifdef" || t.text == "ifndef" || t.text == "switch")) {
    it.value_from_items = true;
    directive({Ctx::MacroExpr, "", "#declare " + it.word, t.loc}, it.body);
    return;
  }
  if (t.kind == TokenKind::Word && next_tok().is_punct("{")) {
    const std::string& w = t.text;
    Ctx c = Ctx::Top;
    if (is_object_keyword(w)) c = object_context(w);
    else if (!declarable_top_block(w, c)) appearance_block_context(w, c);
    if (c != Ctx::Top) {
      const FileLoc loc = t.loc;
      advance();
      it.block = block(w, loc, {c, c == Ctx::Shape ? w : "", w, loc});
      // #declare T = texture { A } texture { B }: a layered texture, B over A.
      while (c == Ctx::Texture && cur().is_word("texture") && next_tok().is_punct("{")) {
        Item layer;
        layer.kind = ItemKind::Block;
        layer.loc = cur().loc;
        layer.word = "texture";
        advance();
        layer.block = block("texture", layer.loc, {c, "", "texture", layer.loc});
        it.body.push_back(std::move(layer));
      }
      return;
    }
    if (is_reserved(w) && !is_expression_keyword(w)) throw_error(t.loc, "unsupported: declaring a '" + w + "'");
  }
  it.args.push_back(expr());
}

}  // namespace pss
