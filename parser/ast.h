// The syntax tree the parser produces and the evaluator walks. It records what was written,
// with locations; nothing here is evaluated or knows about render objects.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "parser/lexer.h"
#include "parser/source.h"

namespace pss {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;
struct Block;

// The word of the Block that a conditional value holds (an Expr of kind Block whose directives
// yield the value: Parser::conditional_value).
inline constexpr const char* kConditionalValue = "#if";

enum class ExprKind {
  Number,    // number
  String,    // text
  Ident,     // name (a declared identifier or a built-in constant such as pi, x, version)
  Vector,    // <args...>
  Unary,     // op args[0]: "-", "+", "!"
  Binary,    // args[0] op args[1]
  Ternary,   // args[0] ? args[1] : args[2]
  Call,      // name(args...)
  Member,    // args[0].name
  Color,     // [color] [args[0] = base] then modifiers: mod_words[i] args[i+1]
  Function,  // function [(mod_words: parameters)] { args[0] } | { block: pattern/pigment { } }
  Array,     // array [mixed] [args[0]]..[args[n-1]] [args[n] = List initializer]; number = n,
             // text = "mixed" for a mixed array
  List,      // { args... }: an array initializer (elements, or Lists for the inner dimensions)
  Index,     // args[0] [ args[1] ]
  Block,     // a block as a value (pigment { }, sphere { }, transform { }): block
};

struct Block;

struct Expr {
  // Held by ExprPtr only. The destructor is iterative: a flat sum of many terms is a
  // left-leaning tree as deep as it is long, which the default (recursive) destruction would
  // follow down the stack.
  Expr() = default;
  Expr(const Expr&) = delete;
  Expr& operator=(const Expr&) = delete;
  ~Expr();

  ExprKind kind = ExprKind::Number;
  FileLoc loc;
  double number = 0;
  std::string text;  // String contents, Ident/Call/Member name, operator
  std::vector<ExprPtr> args;
  bool has_base = false;                // Color
  std::vector<std::string> mod_words;   // Color: rgb, rgbf, red, filter, ...; Function: parameters
  std::shared_ptr<const Block> block;   // Function: its pattern { } or pigment { } body; Block
};

enum class ItemKind {
  Expr,      // a bare expression (identifier, colour, vector) inside a body
  Keyword,   // word args...  (translate <1,0,0>, phong 0.5, open, area_light a, b, n1, n2)
  Block,     // word { ... }  (pigment { }, sphere { }, camera { })
  Declare,   // #declare / #local word = args[0] | block
  Undef,     // #undef word
  If,        // #if (args[0]) body [#else else_body] #end; #ifdef/#ifndef use word
  While,     // #while (args[0]) body #end
  For,       // #for (word, args[0], args[1] [, args[2]]) body #end
  Version,   // #version args[0]
  Include,   // #include args[0]
  Message,   // #debug / #warning / #error / #render / #statistics args[0] (word says which)
  Macro,     // #macro word (params) ... #end: the body is kept as tokens (macro_body)
  MacroCall, // word(args...) where an item may stand; parsed in the caller's context
  Switch,    // #switch (args[0]) body = Case items #end
  Case,      // #case (args[0]) | #range (args[0], args[1]) | #else (word says which), body
  MapEntry,  // [ ... ] in a map body (word: the map): color_map/slope_map: the parts as items in
             // body; pigment/normal/texture_map: args[0] the value (has_arg), block the body
  Default,   // #default { texture | pigment | finish | normal }: block
  FileIo,    // #fopen / #fclose / #read / #write (word says which; parser/language/parse_file_io.cpp)
  Error,     // a conditional branch that did not parse: word = the diagnostic, given if it runs
};

struct Item {
  ItemKind kind = ItemKind::Expr;
  FileLoc loc;
  std::string word;
  std::vector<ExprPtr> args;
  std::unique_ptr<Block> block;
  std::vector<Item> body, else_body;
  std::vector<ExprPtr> subscripts;  // Declare / If with defined_test: word[i][j]...
  bool local = false;       // #local
  bool negate = false;      // #ifndef
  bool defined_test = false;  // #ifdef / #ifndef
  bool has_arg = false;     // Keyword with an optional argument that was given
  bool has_break = false;   // Case ended by #break
  bool value_from_items = false;  // Declare: the value is what the conditional in body yields
  // Macro: parameter names and the body's tokens (ending with an End token). A macro body is
  // parsed where it is called, in the caller's context, as POV-Ray substitutes it there.
  std::vector<std::string> params;
  std::shared_ptr<const std::vector<Token>> macro_body;
  // MacroCall: the context it was written in (grammar.h Ctx as int, and the shape keyword).
  int call_ctx = 0;
  std::string call_shape;
  // FileIo: the file handle's name; #fopen's mode (read, write, append) in file_mode.
  std::string file_handle, file_mode;
};

// word { positional... items... }.
struct Block {
  std::string word;
  FileLoc loc;
  std::vector<ExprPtr> positional;
  std::vector<Item> items;
};

}  // namespace pss
