// Tokens of the scene language. The lexer only splits text: directives come out as
// Directive tokens ("#declare" -> text "declare") and are interpreted by the parser.
#pragma once

#include <string>
#include <vector>

#include "parser/source.h"

namespace pss {

enum class TokenKind { Number, String, Word, Directive, Punct, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;   // the word, the punctuation, the string's contents, the number's spelling
  double number = 0;  // Number
  FileLoc loc;
  // A token a rewrite made (parser/language/hoisted_branches.h: the #else of an #if written
  // without one) is named in messages as the text at its place: '#end'.
  std::string shown;

  bool is(TokenKind k, const char* t) const { return kind == k && text == t; }
  bool is_punct(const char* p) const { return is(TokenKind::Punct, p); }
  bool is_word(const char* w) const { return is(TokenKind::Word, w); }
  // How the token is named in "found ..." messages.
  std::string describe() const;
};

// Splits a whole file; throws SceneError on an unterminated comment or string or a stray
// character. The last token is always End.
std::vector<Token> tokenize(const SourceFile& file);

}  // namespace pss
