// The lexer on its own: token kinds, numbers, strings, comments, locations.
#include <doctest/doctest.h>

#include "parser/lexer.h"

using namespace pss;

TEST_CASE("parser lexer: tokens and locations") {
  SourceFile f{"l.pss", "#declare A=1.5e-3; // comment\n  .5 <=\"s\\\"q\" /* c */ x.y 2.\n"};
  const auto t = tokenize(f);
  REQUIRE(t.size() == 13);
  CHECK(t[0].kind == TokenKind::Directive);
  CHECK(t[0].text == "declare");
  CHECK(t[1].kind == TokenKind::Word);
  CHECK(t[1].loc.col == 10);
  CHECK(t[2].is_punct("="));
  CHECK(t[3].kind == TokenKind::Number);
  CHECK(t[3].number == doctest::Approx(1.5e-3));
  CHECK(t[4].is_punct(";"));
  CHECK(t[5].number == 0.5);
  CHECK(t[5].loc.line == 2);
  CHECK(t[5].loc.col == 3);
  CHECK(t[6].is_punct("<="));
  CHECK(t[7].kind == TokenKind::String);
  CHECK(t[7].text == "s\"q");
  CHECK(t[8].is_word("x"));
  CHECK(t[9].is_punct("."));
  CHECK(t[10].is_word("y"));
  CHECK(t[11].number == 2);
  CHECK(t[12].kind == TokenKind::End);
}

TEST_CASE("parser lexer: '# version' with a space is a directive") {
  SourceFile f{"l.pss", "# version 3.7"};
  const auto t = tokenize(f);
  CHECK(t[0].kind == TokenKind::Directive);
  CHECK(t[0].text == "version");
}
