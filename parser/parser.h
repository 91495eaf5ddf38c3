// Recursive-descent parser: tokens -> syntax tree (parser/ast.h). It checks syntax only;
// names, types and values are the evaluator's business.
#pragma once

#include <vector>

#include "parser/ast.h"
#include "parser/grammar.h"
#include "parser/lexer.h"

namespace pss {

// A whole file as a list of top-level items. Throws SceneError on a syntax error.
std::vector<Item> parse_file(const std::vector<Token>& tokens);

// A macro body as items of the context it is called in (shape = the primitive's keyword).
std::vector<Item> parse_macro_body(const std::vector<Token>& tokens, Ctx ctx, const std::string& shape,
                                   const std::string& macro_name);

}  // namespace pss
