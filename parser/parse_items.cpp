// Bodies and directives. Every body is a list of items; directives are items too, so they may
// appear at top level and inside any body.
#include "core/texture/image_file.h"
#include "parser/language/open_branches.h"
#include "parser/parser.h"
#include "parser/parser_impl.h"
#include "parser/texture/pattern_registry.h"
#include "parser/shape_registry.h"

namespace pss {

namespace {

bool ends_item_list(const Token& t) {
  if (t.kind == TokenKind::End || t.is_punct("}") || t.is_punct("]")) return true;
  return t.kind == TokenKind::Directive &&
         (t.text == "end" || t.text == "else" || t.text == "elseif" || t.text == "case" ||
          t.text == "range" || t.text == "break");
}

bool allows_objects(Ctx c) {
  return c == Ctx::Top || c == Ctx::Csg || c == Ctx::ObjectRef || c == Ctx::MacroExpr || c == Ctx::Clip ||
         c == Ctx::Mesh ||      // mesh { triangle { } }: the evaluator refuses other objects there
         c == Ctx::MeshCamera ||  // mesh_camera { mesh { } }: likewise
         c == Ctx::LightGroup ||
         c == Ctx::ObjectPattern;
}

bool allows_expressions(Ctx c) {
  switch (c) {
    case Ctx::ObjectRef:
    case Ctx::Light:
    case Ctx::Background:
    case Ctx::Camera:     // camera { Name transforms }
    case Ctx::MeshCamera: // mesh_camera { rays distribution [max_distance] ... }
    case Ctx::SkySphere:  // sky_sphere { Name ... }
    case Ctx::Fog:        // fog { Name ... colour distance }
    case Ctx::Texture:
    case Ctx::Pigment:
    case Ctx::Normal:
    case Ctx::Material:
    case Ctx::Map:
    case Ctx::Finish:
    case Ctx::Reflection:
    case Ctx::Interior:
    case Ctx::Irid:
    case Ctx::MacroExpr:
    case Ctx::Transform:
    case Ctx::MeshList:
    case Ctx::Polygon:
    case Ctx::Spline:
    case Ctx::LightGroup:  // light_group { Object_identifier }
    case Ctx::ObjectPattern:
      return true;
    default:
      return false;
  }
}

// Whether the call `Name(...)` at toks[pos] goes on as an expression after its ')'
// (`pigment { Pick(Colors, S) * 0.5 }`, isocacti.pov): then it is a value, not a macro call item.
bool call_goes_on(const std::vector<Token>& toks, size_t pos) {
  int depth = 0;
  for (size_t i = pos + 1; i < toks.size() && toks[i].kind != TokenKind::End; ++i) {
    if (toks[i].is_punct("(")) ++depth;
    else if (toks[i].is_punct(")") && --depth == 0) {
      const Token& n = toks[i + 1];
      return n.is_punct(".") || n.is_punct("*") || n.is_punct("/") || n.is_punct("+") || n.is_punct("-") ||
             n.is_punct("?") || n.is_punct("&") || n.is_punct("|");
    }
  }
  return false;
}

bool is_top_block(const std::string& w) {
  Ctx c;
  return top_block_context(w, c);
}

}  // namespace

std::vector<Item> parse_file(const std::vector<Token>& tokens) {
  std::vector<Token> spliced;  // #if branches that open a block the rest closes (language/open_branches.h)
  if (splice_open_branches(tokens, spliced)) return Parser(spliced).file();
  return Parser(tokens).file();
}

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
  const DepthGuard guard(*this);
  // vertex_vectors { 14 <-1, -1, -1>, ... } (objects/mesh2.pov): as in a map entry, a bare '<'
  // begins a vector (POV-Ray compares only inside parentheses).
  struct EntryFlag {
    bool& flag;
    const bool saved;
    ~EntryFlag() { flag = saved; }
  } entry_flag{in_map_entry_, in_map_entry_};
  if (bc.ctx == Ctx::MeshList || bc.ctx == Ctx::Polygon) in_map_entry_ = true;
  const bool write_args = bc.ctx == Ctx::FileWrite;  // #write (F, ...): up to ')', the commas optional
  if (write_args) accept_punct(",");
  while (!ends_item_list(cur()) && !(write_args && cur().is_punct(")"))) {
    if (bc.ctx == Ctx::Map && cur().is_punct("[")) map_entry(bc, out);
    else if (write_args && cur().kind != TokenKind::Directive) write_argument(out);
    else item(bc, out);
    if (bc.ctx == Ctx::MeshList || bc.ctx == Ctx::Polygon || bc.ctx == Ctx::Spline || bc.ctx == Ctx::ObjectPattern ||
        write_args)
      accept_punct(",");  // vertex_vectors { 3, <..>, <..> }, spline { 0, <..>, 1, <..> }
  }
}

// item -> directive | keyword [args] | object | expression
void Parser::item(const BodyCtx& bc, std::vector<Item>& out) {
  const Token& t = cur();
  if (t.kind == TokenKind::Directive) return directive(bc, out);
  // POV-Ray 3.7 also takes `default { }` without the '#' (measured).
  if (t.is_word("default") && next_tok().is_punct("{")) {
    const FileLoc loc = t.loc;
    advance();
    return default_directive(loc, out);
  }
  // Where a value is wanted (a macro's value) `Name(...)` is an expression, so it may go on:
  // `#macro At(S, T) S(T).x #end` (r3_3 "Splines and Macros").
  if (t.kind == TokenKind::Word && !is_reserved(t.text) && next_tok().is_punct("(") && bc.ctx != Ctx::MacroExpr &&
      !(allows_expressions(bc.ctx) && call_goes_on(toks_, pos_)))
    return macro_call(bc, out);
  if (t.kind == TokenKind::Word) {
    Rule rule;
    if (find_rule(bc.ctx, bc.shape, t.text, rule)) return keyword_item(bc, rule, out);
    // The blocks that stand as items of their own: objects where objects may be, camera and
    // the like at top level, an appearance block as a macro's value.
    Ctx c = Ctx::Top;
    const bool object = is_object_keyword(t.text) && allows_objects(bc.ctx);
    if (object) c = object_context(t.text);
    const bool top_block = bc.ctx == Ctx::Top && top_block_context(t.text, c);
    const bool value_block =
        bc.ctx == Ctx::MacroExpr && next_tok().is_punct("{") && appearance_block_context(t.text, c);
    if (object || top_block || value_block) {
      Item it;
      it.kind = ItemKind::Block;
      it.loc = t.loc;
      it.word = t.text;
      advance();
      it.block = block(it.word, it.loc, {c, c == Ctx::Shape ? it.word : "", it.word, it.loc});
      out.push_back(std::move(it));
      return;
    }
  }
  if (allows_expressions(bc.ctx) && starts_expression(bc)) {
    out.push_back(expr_item());
    if (bc.ctx == Ctx::Reflection) accept_punct(",");  // reflection { min, max }
    if (bc.ctx == Ctx::MacroExpr) accept_punct(";");   // a macro's value `Q;` (tracevines.pov)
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
  // Only a colour identifier takes modifiers this way: in `[0.00 blue 0.4]` (whiltile.pov) the
  // number is the entry's value and `blue 0.4` a colour of its own.
  const bool named = e->kind == ExprKind::Ident || e->kind == ExprKind::Index || e->kind == ExprKind::Call;
  if (named && cur().kind == TokenKind::Word && is_color_modifier(cur().text) && cur().text.rfind("rgb", 0) != 0) {
    auto c = std::make_unique<Expr>();
    c->kind = ExprKind::Color;
    c->loc = e->loc;
    c->has_base = true;
    c->args.push_back(std::move(e));
    color_modifiers(*c);
    e = std::move(c);
  }
  it.args.push_back(std::move(e));
  return it;
}

// keyword item -> word [expr | expr, expr [, expr, expr] | word | '{' body '}' | pattern]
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
    case Arg::Exprs3:
    case Arg::Exprs2:
      for (int i = 0; i < (rule.arg == Arg::Exprs2 ? 2 : rule.arg == Arg::Exprs3 ? 3 : 4); ++i) {
        if (i > 0) accept_punct(",");
        it.args.push_back(expr());
      }
      break;
    case Arg::OptExprs2:
      for (int i = 0; i < 2 && (starts_expression(bc) || (i > 0 && cur().is_punct(","))); ++i) {
        if (i > 0) accept_punct(",");
        it.args.push_back(expr());
      }
      break;
    case Arg::ParenExprs2:  // pwr(x, y)
      expect_punct("(", "'(' after '" + it.word + "'");
      it.args.push_back(expr());
      expect_punct(",", "',' between the values of '" + it.word + "'");
      it.args.push_back(expr());
      expect_punct(")", "')' to close '" + it.word + "('");
      break;
    case Arg::ExprAxes:  // precompute 10 x, y, z: the axes as String expressions
      it.args.push_back(expr());
      accept_punct(",");
      while (cur().is_word("x") || cur().is_word("y") || cur().is_word("z")) {
        it.args.push_back(word_text());
        if (!accept_punct(",")) break;
      }
      break;
    case Arg::PaletteAmount:  // filter all a | filter index, a
      if (cur().is_word("all")) {
        advance();
      } else {
        it.has_arg = true;
        it.args.push_back(expr());
        accept_punct(",");
      }
      it.args.push_back(expr());
      break;
    case Arg::Pattern:
      return pattern_item(bc, std::move(it), out);
    case Arg::Word: {
      if (cur().kind != TokenKind::Word && cur().kind != TokenKind::String)
        fail_expected("a word after '" + it.word + "'");
      it.args.push_back(word_text());
      break;
    }
    case Arg::Block:
      it.kind = ItemKind::Block;
      it.block = block(it.word, it.loc, inner);
      // normal { image_pattern { } 0.5 }: the bump amount, as after any pattern.
      if ((it.word == "image_pattern" || it.word == "pigment_pattern") && bc.ctx == Ctx::Normal && (starts_expression(bc) || cur().is_punct(","))) {
        accept_punct(",");
        Item amount;
        amount.kind = ItemKind::Keyword;
        amount.loc = cur().loc;
        amount.word = "bump_size";
        amount.args.push_back(expr());
        out.push_back(std::move(it));
        out.push_back(std::move(amount));
        return;
      }
      break;
    case Arg::ExprOrBlock:
      if (cur().is_punct("{")) {
        it.kind = ItemKind::Block;
        it.block = block(it.word, it.loc, inner);
      } else {
        it.args.push_back(expr());
      }
      break;
    case Arg::AlbedoExprs:  // diffuse [albedo] a [, b]: the second value only for diffuse
      if (cur().is_word("albedo")) {
        it.has_arg = true;
        advance();
      }
      it.args.push_back(expr());
      if (it.word == "diffuse" && accept_punct(",")) it.args.push_back(expr());
      break;
  }
  out.push_back(std::move(it));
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
    // triangle { <a> <a> + F(x) <c> } (ess-persp-camera.pov), poly { 4 <1, 0, ...> }: as in a map entry, a bare '<'
    // after an argument begins the next vector (POV-Ray compares only inside parentheses).
    const bool saved_entry = in_map_entry_;
    in_map_entry_ = true;
    struct Restore {
      bool& flag;
      const bool saved;
      ~Restore() { flag = saved; }
    } restore{in_map_entry_, saved_entry};
    const ShapeEntry* entry = find_shape(bc.shape);
    static const char* type_names[] = {"a float", "a vector", "a string", "a coefficient vector", "a value",
                                       "a function"};
    leading_flags(*entry, b);
    for (size_t i = 0; i < entry->positional.size(); ++i) {
      const PositionalArg& a = entry->positional[i];
      if (a.type == ArgType::Values) return value_list(bc, b);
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
      if (starts_conditional()) {
        b.positional.push_back(conditional_value(bc, "argument " + std::to_string(i + 1) + " of '" + bc.shape + "'"));
        continue;
      }
      if (!starts_expression(bc))
        fail_expected("argument " + std::to_string(i + 1) + " of '" + bc.shape + "' (" +
                      type_names[static_cast<int>(a.type)] + ")");
      b.positional.push_back(expr());
    }
  } else if (bc.ctx == Ctx::Light) {
    if (!starts_expression(bc)) fail_expected("the position of 'light_source'");
    b.positional.push_back(expr());
    accept_punct(",");
  } else if (bc.ctx == Ctx::Image) {
    height_field_args(b);  // a file, or a function image: function W, H { F }
  } else if (bc.ctx == Ctx::Mesh) {  // mesh { "file.ply" }; not mesh { MakeTriangles() }
    const bool macro = cur().kind == TokenKind::Word && !is_reserved(cur().text) && next_tok().is_punct("(");
    if (!macro && starts_expression(bc)) b.positional.push_back(expr());
  } else if (bc.ctx == Ctx::BlobComponent) {
    blob_component_args(b);
  } else if (bc.ctx == Ctx::HeightField) {
    height_field_args(b);
  } else if (bc.ctx == Ctx::ObjectRef || bc.ctx == Ctx::ObjectPattern) {
    if (cur().kind == TokenKind::Word && !is_object_keyword(cur().text) && starts_expression(bc))
      b.positional.push_back(expr());
  }
}

bool Parser::starts_conditional() const {
  const Token& t = cur();
  return t.kind == TokenKind::Directive && (t.text == "if" || t.text == "ifdef" || t.text == "ifndef" || t.text == "switch");
}

// conditional value -> { #if | #ifdef | #ifndef | #switch ... #end }: the value the branches
// that run yield (isosurface { #if (frame_number = 0) function { A } #end #if ... #end },
// crackle_form.pov; POV-Ray runs directives on the tokens, so any of them may give the value).
// An Expr of kind Block whose block, named "#if", holds the directives as items.
// Whether the conditional at the cursor begins with one of the body's keywords (`#if (c)
// max_gradient 2 #end` after the argument's own #if blocks): then it is not part of the value.
bool Parser::conditional_holds_keyword(const BodyCtx& bc) const {
  size_t k = 1;
  if (next_tok(k).is_punct("(")) {
    for (int depth = 0; next_tok(k).kind != TokenKind::End; ++k) {
      if (next_tok(k).is_punct("(")) ++depth;
      else if (next_tok(k).is_punct(")") && --depth == 0) break;
    }
    ++k;
  }
  const Token& first = next_tok(k);
  Rule rule;
  return first.kind == TokenKind::Word && find_rule(bc.ctx, bc.shape, first.text, rule);
}

ExprPtr Parser::conditional_value(const BodyCtx& bc, const std::string& what) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Block;
  e->loc = cur().loc;
  auto body = std::make_shared<Block>();
  body->word = kConditionalValue;
  body->loc = e->loc;
  e->text = what;
  do directive({Ctx::MacroExpr, "", what, cur().loc}, body->items);
  while (starts_conditional() && !conditional_holds_keyword(bc));
  e->block = std::move(body);
  return e;
}

// leading flags -> { flag | keyword value [','] the shape reads before its arguments }
//                  (prism { cubic_spline ... }, bicubic_patch { type 1 ... })
void Parser::leading_flags(const ShapeEntry& entry, Block& b) {
  while (cur().kind == TokenKind::Word) {
    const KeywordArg* k = entry.find_keyword(cur().text);
    if (!k || !k->leading) return;
    Item it;
    it.kind = ItemKind::Keyword;
    it.loc = cur().loc;
    it.word = cur().text;
    advance();
    // A leading keyword with a value (bicubic_patch { type 1 u_steps 3, ... }), then an
    // optional comma, as POV-Ray reads them.
    if (k->type == KeywordType::Float) {
      it.args.push_back(expr());
      accept_punct(",");
    }
    b.items.push_back(std::move(it));
  }
}

// value list -> value { [','] value }: numbers and vectors while they last (prism's points).
void Parser::value_list(const BodyCtx& bc, Block& b) {
  // A bare '<' begins the next point, as POV-Ray reads `prism { -0.5, 0.5, 4 <-1, -0.3> ...`
  // (atten2.pov): it compares only inside parentheses.
  struct EntryFlag {
    bool& flag;
    const bool saved;
    ~EntryFlag() { flag = saved; }
  } entry_flag{in_map_entry_, in_map_entry_};
  in_map_entry_ = true;
  if (!b.positional.empty()) accept_punct(",");
  if (!starts_expression(bc)) fail_expected("the values of '" + bc.shape + "'");
  b.positional.push_back(expr());
  for (;;) {
    accept_punct(",");
    if (!starts_expression(bc)) return;
    b.positional.push_back(expr());
  }
}

// image file -> [type] file-name { gamma (number | srgb) | premultiplied bool }, as Keyword
// items (the type keyword without arguments, gamma with an Ident "srgb" or its expression)
// and the file name as the block's positional argument.
void Parser::image_file_args(Block& b) {
  ImageFormat format;
  const BodyCtx bc{Ctx::Image, "", b.word, b.loc};
  if (cur().kind == TokenKind::Word && image_format_keyword(cur().text, format)) {
    Item type;
    type.kind = ItemKind::Keyword;
    type.loc = cur().loc;
    type.word = cur().text;
    advance();
    b.items.push_back(std::move(type));
  }
  if (!starts_expression(bc)) fail_expected("the image file name (a string) in '" + b.word + "'");
  b.positional.push_back(expr());
  while (cur().is_word("gamma") || cur().is_word("premultiplied")) {
    Item it;
    it.kind = ItemKind::Keyword;
    it.loc = cur().loc;
    it.word = cur().text;
    advance();
    if (it.word == "gamma" && cur().is_word("srgb")) {
      auto e = std::make_unique<Expr>();
      e->kind = ExprKind::Ident;
      e->loc = cur().loc;
      e->text = "srgb";
      advance();
      it.args.push_back(std::move(e));
    } else {
      it.args.push_back(expr());
    }
    b.items.push_back(std::move(it));
  }
}

}  // namespace pss
