// POV-Ray runs directives on the token stream, so the branches of an #if may each carry half of
// a construct whose other half lies outside the #if, before or after it (shapes.inc's HFCreate_):
//   #if (W) #write (F, "vertex_vectors {", N, #else vertex_vectors { N, #end
//   ... loops giving the elements ...
//   #if (W) "}")              #else }                  #end
// The parser builds a tree and cannot take that as it stands. When the #if's condition cannot
// change over the directive body around it, running the condition first and then the whole body
// with that branch in place is what POV-Ray does; so this pass rewrites the body into one copy
// per branch, under the #if:
//   #if (W) <body with the first branch> #else <body with the second branch> #end
// and in each copy an #if on the same condition takes the branch the copy stands for (the
// condition has the same value throughout the body). A copy that does not parse becomes an
// error reported if that branch runs (Parser::conditional_body), located in the text as written.
#pragma once

#include <vector>

#include "parser/lexer.h"

namespace pss {

// One pass over `tokens`: each #if / #ifdef / #ifndef whose branches do not each balance their
// braces and parentheses (an #if inside a branch counts as balanced: it gets its own turn) is
// hoisted over its directive body when that is exact: its conditions use only variables and
// built-ins without side effects, and the body assigns none of those variables, includes no
// file and calls no macro. A hoist that would make the tokens more than max_tokens is not made.
// False (out untouched) when there is none.
// #if, #ifdef or #ifndef: the directives whose branches both passes rewrite.
inline bool is_if_directive(const Token& t) {
  return t.kind == TokenKind::Directive && (t.text == "if" || t.text == "ifdef" || t.text == "ifndef");
}

bool hoist_unbalanced_branches(const std::vector<Token>& tokens, std::vector<Token>& out, size_t max_tokens);

}  // namespace pss
