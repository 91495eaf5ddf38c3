// Patterns, list entries, map entries and #default. A pattern keyword's syntax comes from
// the pattern registry (parser/texture/pattern_registry.h), so a pattern added there parses here
// with no change.
#include "parser/parser_impl.h"
#include "parser/texture/pattern_registry.h"

namespace pss {

namespace {

// The block a list entry is written as in each body that holds a pattern.
const char* entry_word(Ctx c) {
  switch (c) {
    case Ctx::Normal: return "normal";
    case Ctx::Texture: return "texture";
    default: return "pigment";
  }
}

}  // namespace

// pattern -> keyword positional-parameters [list entries] [bump amount (normal only)]
void Parser::pattern_item(const BodyCtx& bc, Item it, std::vector<Item>& out) {
  const PatternEntry& entry = *find_pattern(it.word);
  // POV-Ray 3.7's own form: slope { <dir> [, lo, hi] [altitude <a> [, lo, hi]] }.
  const bool braced = it.word == "slope" && cur().is_punct("{");
  const FileLoc open_loc = cur().loc;
  if (braced) advance();
  pattern_positional(bc, entry, it);
  if (!entry.default_list.empty()) list_entries(bc, entry.default_list.size(), it);
  out.push_back(std::move(it));
  if (braced) {
    if (cur().is_word("altitude")) {
      Item altitude;
      altitude.kind = ItemKind::Keyword;
      altitude.loc = cur().loc;
      altitude.word = "altitude";
      advance();
      altitude.args.push_back(expr());
      while (accept_punct(",")) altitude.args.push_back(expr());
      out.push_back(std::move(altitude));
    }
    expect_close("}", "slope", open_loc);
  }
  // normal { bumps 0.5 }: the amount after the pattern, as if written `bump_size 0.5`.
  if (bc.ctx == Ctx::Normal && (starts_expression(bc) || cur().is_punct(","))) {
    accept_punct(",");
    Item amount;
    amount.kind = ItemKind::Keyword;
    amount.loc = cur().loc;
    amount.word = "bump_size";
    amount.args.push_back(expr());
    out.push_back(std::move(amount));
  }
}

// positional -> param { [','] param } in the registry's order; optional ones may be left out.
void Parser::pattern_positional(const BodyCtx& bc, const PatternEntry& entry, Item& it) {
  for (size_t i = 0; i < entry.positional.size(); ++i) {
    const PatternParam& p = entry.positional[i];
    const bool comma_then_value = cur().is_punct(",") && [&] {
      const size_t saved = pos_;
      advance();
      const bool s = starts_expression(bc);
      pos_ = saved;
      return s;
    }();
    // An optional parameter is introduced by its comma (slope <dir>, lo, hi), so that in a
    // normal `slope y 0.5` keeps 0.5 as the bump amount.
    if (p.optional && !comma_then_value) return;
    if (i > 0) accept_punct(",");
    const int count = p.kind == PatternParamKind::Exprs2 ? 2 : p.kind == PatternParamKind::Flag ? 0 : 1;
    for (int k = 0; k < count; ++k) {
      if (k > 0) accept_punct(",");
      if (p.kind == PatternParamKind::Function) {
        if (!cur().is_punct("{") && !cur().is_punct("(")) fail_expected("'{' after 'function'");
        it.args.push_back(function_rest(it.loc));
      } else if (p.kind == PatternParamKind::Word) {
        if (cur().kind != TokenKind::Word && cur().kind != TokenKind::String)
          fail_expected("a word for '" + std::string(p.name) + "' of '" + it.word + "'");
        it.args.push_back(word_text());
      } else {
        if (!starts_expression(bc)) {
          // Appended piece by piece: GCC 12's -Wrestrict misfires on "'" + std::string(...).
          std::string what = "'";
          what.append(p.name).append("' of '").append(it.word).append("' (an expression)");
          fail_expected(what);
        }
        it.args.push_back(expr());
      }
      it.params.push_back(p.name);
    }
  }
}

// A list entry: a colour (pigments only) or the body's own block (pigment | normal | texture).
bool Parser::starts_list_entry(const BodyCtx& bc) const {
  if (cur().is_word(entry_word(bc.ctx))) return next_tok().is_punct("{");
  return bc.ctx == Ctx::Pigment && starts_expression(bc);
}

Item Parser::entry_block(const std::string& word, Ctx ctx) {
  Item p;
  p.kind = ItemKind::Block;
  p.loc = cur().loc;
  p.word = word;
  advance();
  p.block = block(word, p.loc, {ctx, "", word, p.loc});
  return p;
}

// list entries -> [entry { [','] entry }], at most the pattern's count, into it.body
void Parser::list_entries(const BodyCtx& bc, size_t count, Item& it) {
  for (size_t i = 0; i < count; ++i) {
    if (i > 0 && !accept_punct(",") && !starts_list_entry(bc)) return;
    if (!starts_list_entry(bc)) {
      if (i == 0) return;
      fail_expected(std::string(bc.ctx == Ctx::Pigment ? "a colour or " : "") + "'" + entry_word(bc.ctx) +
                    " { }' after ','");
    }
    if (cur().is_word(entry_word(bc.ctx))) {
      Ctx c = Ctx::Pigment;
      appearance_block_context(entry_word(bc.ctx), c);
      it.body.push_back(entry_block(entry_word(bc.ctx), c));
    } else {
      it.body.push_back(expr_item());
    }
  }
}

// map entry -> '[' parts ']' with, by the map:
//   color_map:  value colour | value1 [','] value2 colour1 colour2   (parts as expressions)
//   slope_map:  value [','] <height, slope>
//   pigment_map, normal_map, texture_map:  [value [',']] BODY, the body of a pigment { },
//   normal { } or texture { } without the keyword and braces (POV-Ray's *_MAP_ENTRY)
void Parser::map_entry(const BodyCtx& bc, std::vector<Item>& out) {
  const DepthGuard guard(*this);
  Item e;
  e.kind = ItemKind::MapEntry;
  e.loc = cur().loc;
  e.word = bc.owner;
  advance();  // '['
  const Ctx body = bc.owner == "pigment_map" ? Ctx::Pigment
                   : bc.owner == "normal_map" ? Ctx::Normal
                   : bc.owner == "texture_map" ? Ctx::Texture
                                               : Ctx::Map;
  if (body == Ctx::Map) {
    struct EntryFlag {
      bool& flag;
      bool saved;
      explicit EntryFlag(bool& f) : flag(f), saved(f) { flag = true; }
      ~EntryFlag() { flag = saved; }
    } entry_flag(in_map_entry_);
    while (!cur().is_punct("]")) {
      if (!e.body.empty()) accept_punct(",");
      const Token& t = cur();
      Ctx c = Ctx::Top;
      if (t.kind == TokenKind::Word && next_tok().is_punct("{") && appearance_block_context(t.text, c))
        e.body.push_back(entry_block(t.text, c));  // refused by the evaluator, with its reason
      else if (t.kind == TokenKind::End || t.is_punct("[") || t.is_punct("}"))
        expect_close("]", "[", e.loc);
      else
        e.body.push_back(expr_item());
    }
  } else {
    const BodyCtx inner{body, "", bc.owner + " entry", e.loc};
    if (starts_expression(inner)) {
      e.has_arg = true;
      e.args.push_back(expr());
      accept_punct(",");
    }
    e.block = std::make_unique<Block>();
    e.block->word = bc.owner;
    e.block->loc = e.loc;
    items(inner, e.block->items);
  }
  expect_close("]", "[", e.loc);
  out.push_back(std::move(e));
}

// default -> ['#'] default '{' { texture | pigment | finish | normal } '}', the keyword
// already read
void Parser::default_directive(const FileLoc& loc, std::vector<Item>& out) {
  Item it;
  it.kind = ItemKind::Default;
  it.loc = loc;
  it.word = "default";
  it.block = block("#default", loc, {Ctx::Default, "", "#default", loc});
  out.push_back(std::move(it));
}

}  // namespace pss
