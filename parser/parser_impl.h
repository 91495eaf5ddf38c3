// The parser's internals, shared by parse_expr.cpp (expressions) and parse_items.cpp (bodies
// and directives). Lua-style helpers do every syntax check: accept, check, expect, close.
#pragma once

#include <string>
#include <vector>

#include "parser/ast.h"
#include "parser/grammar.h"
#include "parser/lexer.h"

namespace pss {

struct ShapeEntry;

struct BodyCtx {
  Ctx ctx = Ctx::Top;
  std::string shape;  // the primitive's keyword when ctx == Shape
  std::string owner;  // the block's keyword, for messages
  FileLoc owner_loc;  // where the block began
};

class Parser {
 public:
  explicit Parser(const std::vector<Token>& tokens) : toks_(tokens) {}

  std::vector<Item> file();
  std::vector<Item> macro_body(const BodyCtx& bc);

  // ---- expressions (parse_expr.cpp)
  ExprPtr expr();
  bool starts_expression(const BodyCtx& bc) const;

 private:
  const std::vector<Token>& toks_;
  size_t pos_ = 0;
  bool in_vector_ = false;  // a bare '>' closes the vector instead of comparing
  // In a map entry a bare '<' begins the entry's vector: POV-Ray reads [0 <0, 1>] as a value
  // and a vector (it takes comparisons only inside parentheses).
  bool in_map_entry_ = false;
  int depth_ = 0;           // nesting of blocks, directives and expressions being parsed
  // Inside a function body: POV-Ray's function grammar binds & tighter than | (measured:
  // `x | y & z` at 1, 0, 0 is 1), where scene expressions give them one level.
  bool in_function_ = false;

  // Bounds the recursion (so deep input gives an error, not a stack overflow); the evaluator
  // and builder follow the tree, so this bounds them too.
  static constexpr int kMaxNesting = 256;  // deep enough for hand-written scenes, and safe for an 8 MB stack under ASan
  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser) : p(parser) {
      if (++p.depth_ > kMaxNesting) {
        --p.depth_;
        throw_error(p.cur().loc, "nesting too deep (limit " + std::to_string(kMaxNesting) + ")");
      }
    }
    ~DepthGuard() { --p.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
  };

  // ---- token helpers
  const Token& cur() const { return toks_[pos_]; }
  const Token& next_tok(size_t k = 1) const {
    return toks_[std::min(pos_ + k, toks_.size() - 1)];
  }
  void advance() {
    if (cur().kind != TokenKind::End) ++pos_;
  }
  bool accept_punct(const char* p);
  void expect_punct(const char* p, const std::string& what);
  // Expects `close` ending the construct `opener` that began at `open_loc`.
  void expect_close(const char* close, const std::string& opener, const FileLoc& open_loc);
  [[noreturn]] void fail_expected(const std::string& what) const;

  // ---- expressions
  ExprPtr binary(int min_prec);
  ExprPtr unary();
  ExprPtr postfix();
  ExprPtr primary();
  ExprPtr word_text();  // the current word or string token as a String expression; consumes it
  ExprPtr color_expr();
  void color_modifiers(Expr& e);
  ExprPtr vector_literal();
  bool starts_vector_component() const;
  ExprPtr call(const Token& name);
  // ---- functions (parser/function/parse_function.cpp)
  // function [(params)] { body }, from what follows the keyword `function` (at `loc`).
  ExprPtr function_rest(const FileLoc& loc);
  // ---- arrays and block values (language/parse_values.cpp)
  ExprPtr array_literal();
  ExprPtr array_list(int depth);
  // A value that may also be a block: pigment { }, sphere { }, transform { } (macro arguments,
  // array elements), else an expression.
  ExprPtr rvalue();
  bool starts_block_value() const;
  void subscripts(std::vector<ExprPtr>& out);
  ExprPtr bracketed_expr();  // inside [ ] or ( ): '<' and '>' compare again
  int binary_precedence(const Token& t) const;

  // ---- bodies and directives (parse_items.cpp)
  void items(const BodyCtx& bc, std::vector<Item>& out);
  void item(const BodyCtx& bc, std::vector<Item>& out);
  void keyword_item(const BodyCtx& bc, const Rule& rule, std::vector<Item>& out);
  Item expr_item();
  std::unique_ptr<Block> block(const std::string& word, const FileLoc& loc, const BodyCtx& bc);
  void positional_args(const BodyCtx& bc, Block& b);
  void image_file_args(Block& b);
  void leading_flags(const ShapeEntry& entry, Block& b);
  void value_list(const BodyCtx& bc, Block& b);
  void blob_component_args(Block& b);  // parser/shapes/parse_blob.cpp
  void height_field_args(Block& b);    // parser/shapes/parse_height_field.cpp
  // ---- patterns and maps (parse_patterns.cpp)
  void pattern_item(const BodyCtx& bc, Item it, std::vector<Item>& out);
  void pattern_positional(const BodyCtx& bc, const struct PatternEntry& entry, Item& it);
  void list_entries(const BodyCtx& bc, size_t count, Item& it);
  bool starts_list_entry(const BodyCtx& bc) const;
  Item entry_block(const std::string& word, Ctx ctx);
  void map_entry(const BodyCtx& bc, std::vector<Item>& out);
  void default_directive(const FileLoc& loc, std::vector<Item>& out);
  void directive(const BodyCtx& bc, std::vector<Item>& out);
  bool starts_conditional() const;  // #if, #ifdef, #ifndef or #switch
  ExprPtr conditional_value(const BodyCtx& bc, const std::string& what);
  bool conditional_holds_keyword(const BodyCtx& bc) const;
  void if_directive(const BodyCtx& bc, Item& it, const Token& open);
  std::vector<Item> directive_body(const BodyCtx& bc);
  std::vector<Item> conditional_body(const BodyCtx& bc);
  void expect_end(const Token& open);
  void skip_macro(Item& it);
  void macro_call(const BodyCtx& bc, std::vector<Item>& out);
  void switch_directive(const BodyCtx& bc, Item& it, const Token& open);
  void declare_value(Item& it);
  void file_io_directive(Item& it);  // #fopen #fclose #read #write (language/parse_file_io.cpp)
  void write_argument(std::vector<Item>& out);  // one value of #write (language/parse_file_io.cpp)
  void optional_semicolon() { accept_punct(";"); }
};

}  // namespace pss
