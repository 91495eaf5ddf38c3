// height_field's source: `function W, H { body }` (positionals W, H and the function) or an
// image file as image_map reads it ([type] "file" [gamma g] [premultiplied b]).
#include "parser/parser_impl.h"

namespace pss {

void Parser::height_field_args(Block& b) {
  if (!cur().is_word("function")) return image_file_args(b);
  const FileLoc loc = cur().loc;
  advance();
  b.positional.push_back(expr());
  accept_punct(",");
  b.positional.push_back(expr());
  b.positional.push_back(function_rest(loc));
}

}  // namespace pss
