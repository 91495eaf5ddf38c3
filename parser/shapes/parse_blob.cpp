// blob components: sphere { <Center>, Radius, [strength] Strength  mods } and
// cylinder { <End1>, <End2>, Radius, [strength] Strength  mods } (the commas as POV-Ray
// reads them: required between the values, optional before `strength`).
#include "parser/parser_impl.h"

namespace pss {

void Parser::blob_component_args(Block& b) {
  const int count = b.word == "cylinder" ? 4 : 3;
  const BodyCtx bc{Ctx::BlobComponent, "", b.word, b.loc};
  for (int i = 0; i < count; ++i) {
    if (i > 0) accept_punct(",");
    if (i == count - 1 && cur().is_word("strength")) advance();
    if (!starts_expression(bc)) {
      static const char* const sphere_args[] = {"centre", "radius", "strength"};
      static const char* const cylinder_args[] = {"first end", "second end", "radius", "strength"};
      fail_expected("the " + std::string(count == 4 ? cylinder_args[i] : sphere_args[i]) + " of a blob's " + b.word);
    }
    b.positional.push_back(expr());
  }
}

}  // namespace pss
