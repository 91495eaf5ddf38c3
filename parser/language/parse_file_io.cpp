// #fopen Id "file" read|write|append, #fclose Id, #read (Id, Var, ...), #write (Id, [type] item, ...)
// as POV-Ray 3.7 writes them (#write's values as items: directives may give them); the evaluator
// (language/eval_file_io.cpp) runs them.
#include "parser/language/scene_files.h"
#include "parser/parser_impl.h"

namespace pss {

void Parser::file_io_directive(Item& it) {
  it.kind = ItemKind::FileIo;
  const std::string d = it.word;
  auto handle = [&] {
    if (cur().kind != TokenKind::Word) fail_expected("a file handle identifier after '#" + d + "'");
    if (is_reserved(cur().text))
      throw_error(cur().loc, "'" + cur().text + "' is a reserved word and cannot be a file handle");
    it.file_handle = cur().text;
    advance();
  };
  if (d == "fopen") {
    handle();
    it.args.push_back(expr());  // the file name: any string expression
    if (!(cur().is_word("read") || cur().is_word("write") || cur().is_word("append")))
      fail_expected("'read', 'write' or 'append' after the file name of '#fopen'");
    it.file_mode = cur().text;
    advance();
    return;
  }
  if (d == "fclose") return handle();
  const FileLoc paren = cur().loc;
  expect_punct("(", "'(' after '#" + d + "'");
  handle();
  if (d == "write") {
    // The values are items, so directives may give them (shapes.inc's HFCreate_ writes a mesh
    // from #while loops inside the argument list).
    items({Ctx::FileWrite, "", "#write (", paren}, it.body);
    if (it.body.empty()) fail_expected("',' and a value to write");
    return expect_close(")", "#write (", paren);
  }
  // The commas are optional, as POV-Ray reads them (html_gen.inc: `#write(HTMLFile Header1)`).
  while (accept_punct(",") || (!cur().is_punct(")") && cur().kind != TokenKind::End)) it.args.push_back(expr());
  if (it.args.empty()) fail_expected("',' and an identifier to read into");
  expect_close(")", "#" + d + " (", paren);
}

// One value of #write: [type] expression (a binary type makes a Keyword item of the type).
void Parser::write_argument(std::vector<Item>& out) {
  if (cur().kind == TokenKind::Word && is_binary_word_type(cur().text)) {
    Item typed;
    typed.kind = ItemKind::Keyword;
    typed.loc = cur().loc;
    typed.word = cur().text;
    advance();
    typed.args.push_back(expr());
    out.push_back(std::move(typed));
    return;
  }
  Item value;
  value.kind = ItemKind::Expr;
  value.loc = cur().loc;
  value.args.push_back(expr());
  out.push_back(std::move(value));
}

}  // namespace pss
