// POV-Ray runs directives on the token stream, so an #if branch may open a block that the text
// after its #end closes (shapes.inc's Bevelled_Text and Round_Box):
//   #if (UseMerge) merge { #else union { #end  sphere { ... } ... }
// The parser builds a tree per body and cannot take that as it stands. This pass copies the
// shared rest, up to the brace that closes the block, into every branch:
//   #if (UseMerge) merge { sphere { ... } ... } #else union { sphere { ... } ... } #end
// which is what POV-Ray reads whichever branch runs. Tokens keep their locations, so errors
// still point at the text as written.
#pragma once

#include <vector>

#include "parser/lexer.h"

namespace pss {

// Gives in `out` the tokens with every such #if / #ifdef / #ifndef rewritten (all its branches, #else
// included, open exactly one more '{' than they close, and the rest closes it before any
// directive that ends an enclosing one), and every other #if whose branches do not balance
// hoisted over its body where that is exact (language/hoisted_branches.h). Anything else is
// left as it is, for the parser to report. The copies are bounded: past a few times the input's size the rest stays as is.
// False (out untouched) when there is no such #if.
bool splice_open_branches(const std::vector<Token>& tokens, std::vector<Token>& out);

}  // namespace pss
