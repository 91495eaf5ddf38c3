// #fopen Id "file" read|write|append, #fclose Id, #read (Id, Var, ...), #write (Id, [type] item, ...)
// as POV-Ray 3.7 writes them; the evaluator (language/eval_file_io.cpp) runs them.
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
  // The commas are optional, as POV-Ray reads them (html_gen.inc: `#write(HTMLFile Header1)`).
  while (accept_punct(",") || (!cur().is_punct(")") && cur().kind != TokenKind::End)) {
    if (d == "write" && cur().kind == TokenKind::Word && is_binary_word_type(cur().text)) {
      auto type = std::make_unique<Expr>();  // an Ident naming the type; the next item is its value
      type->kind = ExprKind::Ident;
      type->loc = cur().loc;
      type->text = cur().text;
      advance();
      it.args.push_back(std::move(type));
    }
    it.args.push_back(expr());
  }
  if (it.args.empty()) fail_expected(d == "read" ? "',' and an identifier to read into" : "',' and a value to write");
  expect_close(")", "#" + d + " (", paren);
}

}  // namespace pss
