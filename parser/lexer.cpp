#include "parser/lexer.h"

#include <cctype>
#include <cstdlib>

namespace pss {

std::string Token::describe() const {
  if (!shown.empty()) return shown;
  switch (kind) {
    case TokenKind::End:
      return "end of file";
    case TokenKind::String:
      return "string \"" + printable(text, 60) + "\"";
    case TokenKind::Directive:
      return "'#" + text + "'";
    default:
      return "'" + text + "'";
  }
}

namespace {

class Lexer {
 public:
  explicit Lexer(const SourceFile& f) : file_(f), s_(f.text) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.loc = here();
      if (pos_ >= s_.size()) {
        out.push_back(t);
        return out;
      }
      const char c = s_[pos_];
      if (std::isdigit(static_cast<unsigned char>(c)) ||
          (c == '.' && std::isdigit(static_cast<unsigned char>(peek(1))))) {
        lex_number(t);
      } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        t.kind = TokenKind::Word;
        t.text = lex_word();
      } else if (c == '"') {
        lex_string(t);
      } else if (c == '#') {
        advance();
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) advance();
        // POV-Ray ignores a '#' with no name after it (measured; Orthographic_scene.pov has
        // `look_at <0,2,0>#`).
        if (pos_ >= s_.size() || !(std::isalpha(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
          continue;
        t.kind = TokenKind::Directive;
        t.text = lex_word();
      } else {
        lex_punct(t);
      }
      out.push_back(std::move(t));
    }
  }

 private:
  const SourceFile& file_;
  const std::string& s_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;

  FileLoc here() const { return {&file_, line_, col_}; }
  char peek(size_t k) const { return pos_ + k < s_.size() ? s_[pos_ + k] : '\0'; }
  void advance() {
    if (s_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }

  void skip_space_and_comments() {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else if (c == '/' && peek(1) == '/') {
        while (pos_ < s_.size() && s_[pos_] != '\n') advance();
      } else if (c == '/' && peek(1) == '*') {
        skip_block_comment();
      } else {
        return;
      }
    }
  }

  // POV-Ray block comments nest.
  void skip_block_comment() {
    const FileLoc start = here();
    int depth = 0;
    while (pos_ < s_.size()) {
      if (s_[pos_] == '/' && peek(1) == '*') {
        ++depth;
        advance();
        advance();
      } else if (s_[pos_] == '*' && peek(1) == '/') {
        advance();
        advance();
        if (--depth == 0) return;
      } else {
        advance();
      }
    }
    throw_error(start, "no '*/' closing this comment");
  }

  std::string lex_word() {
    const size_t b = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
      advance();
    return s_.substr(b, pos_ - b);
  }

  void lex_number(Token& t) {
    const size_t b = pos_;
    auto digits = [&] {
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) advance();
    };
    digits();
    if (peek(0) == '.' && !std::isalpha(static_cast<unsigned char>(peek(1)))) {
      advance();
      digits();
    }
    if ((peek(0) == 'e' || peek(0) == 'E') &&
        (std::isdigit(static_cast<unsigned char>(peek(1))) ||
         ((peek(1) == '+' || peek(1) == '-') && std::isdigit(static_cast<unsigned char>(peek(2)))))) {
      advance();
      if (peek(0) == '+' || peek(0) == '-') advance();
      digits();
    }
    t.kind = TokenKind::Number;
    t.text = s_.substr(b, pos_ - b);
    t.number = std::strtod(t.text.c_str(), nullptr);
  }

  void lex_string(Token& t) {
    advance();  // opening quote
    t.kind = TokenKind::String;
    // POV-Ray strings may span lines (measured; shapes3.inc has one).
    while (pos_ < s_.size() && s_[pos_] != '"') {
      char c = s_[pos_];
      if (c == '\\' && pos_ + 1 < s_.size()) {
        advance();
        c = s_[pos_];
        switch (c) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          default: break;  // \" \\ and anything else: the character itself
        }
      }
      t.text += c;
      advance();
    }
    if (pos_ >= s_.size() || s_[pos_] != '"') throw_error(t.loc, "no end quote for this string");
    advance();
  }

  void lex_punct(Token& t) {
    static const char* two[] = {"<=", ">=", "!="};
    t.kind = TokenKind::Punct;
    for (const char* p : two)
      if (s_[pos_] == p[0] && peek(1) == p[1]) {
        t.text = p;
        advance();
        advance();
        return;
      }
    static const std::string single = "{}()<>[],;.+-*/=!?:&|";
    if (single.find(s_[pos_]) == std::string::npos)
      throw_error(t.loc, std::string("unexpected character '") + s_[pos_] + "'");
    t.text = std::string(1, s_[pos_]);
    advance();
  }
};

}  // namespace

std::vector<Token> tokenize(const SourceFile& file) { return Lexer(file).run(); }

}  // namespace pss
