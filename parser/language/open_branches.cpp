#include "parser/language/open_branches.h"

#include "parser/language/hoisted_branches.h"

namespace pss {

namespace {

bool opens_directive(const Token& t) {
  if (t.kind != TokenKind::Directive) return false;
  const std::string& d = t.text;
  return d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" || d == "switch" || d == "macro";
}

// A directive that ends or divides the one around it.
bool ends_directive(const Token& t) {
  if (t.kind != TokenKind::Directive) return false;
  const std::string& d = t.text;
  return d == "end" || d == "else" || d == "elseif" || d == "case" || d == "range" || d == "break";
}

// Where an #if that opens a block in every branch has its parts.
struct OpenIf {
  std::vector<size_t> bounds;  // the #if, each #elseif / #else, the #end
  size_t rest_end = 0;         // the '}' after the #end that closes the block the branches open
};

// From `from` (just after the #end), the '}' closing one open block, before any directive
// that ends one around the #if.
bool rest_closes(const std::vector<Token>& t, size_t from, size_t& close) {
  int braces = 1, depth = 0;
  for (size_t j = from; j < t.size(); ++j) {
    const Token& x = t[j];
    if (x.kind == TokenKind::End) return false;
    if (x.is_punct("{")) ++braces;
    if (x.is_punct("}") && --braces == 0) {
      close = j;
      return true;
    }
    if (opens_directive(x)) ++depth;
    else if (ends_directive(x)) {
      if (depth == 0) return false;
      if (x.text == "end") --depth;
    }
  }
  return false;
}

// The #if at t[i] when each of its branches (an #else among them) opens one block more than
// it closes and the rest closes that block.
bool open_if_at(const std::vector<Token>& t, size_t i, OpenIf& out) {
  out.bounds.assign(1, i);
  int depth = 0, braces = 0;
  bool has_else = false;
  for (size_t j = i + 1; j < t.size(); ++j) {
    const Token& x = t[j];
    if (x.kind == TokenKind::End) return false;
    if (x.is_punct("{")) ++braces;
    if (x.is_punct("}") && --braces < 0) return false;
    if (opens_directive(x)) {
      ++depth;
    } else if (depth > 0) {
      if (x.kind == TokenKind::Directive && x.text == "end") --depth;
    } else if (ends_directive(x)) {
      if (braces != 1) return false;  // most #ifs: balanced branches, found at the first #else or #end
      out.bounds.push_back(j);
      if (x.text == "end") return has_else && rest_closes(t, j + 1, out.rest_end);
      if (x.text != "else" && x.text != "elseif") return false;
      has_else = has_else || x.text == "else";
      braces = 0;
    }
  }
  return false;
}

// One pass: each open #if found outside the copies this pass makes is rewritten into out;
// false (out untouched) when there is none.
bool splice_pass(const std::vector<Token>& t, std::vector<Token>& out) {
  bool changed = false;
  size_t copied = 0;  // t[0, copied) is in out
  OpenIf s;
  auto copy = [&](size_t from, size_t to) {
    out.insert(out.end(), t.begin() + static_cast<std::ptrdiff_t>(from), t.begin() + static_cast<std::ptrdiff_t>(to));
  };
  for (size_t i = 0; i < t.size(); ++i) {
    if (!is_if_directive(t[i]) || !open_if_at(t, i, s)) continue;
    if (!changed) {
      out.clear();
      out.reserve(t.size() + t.size() / 4);
      changed = true;
    }
    copy(copied, i);
    const size_t end = s.bounds.back();
    for (size_t b = 0; b + 1 < s.bounds.size(); ++b) {
      copy(s.bounds[b], s.bounds[b + 1]);
      copy(end + 1, s.rest_end + 1);
    }
    out.push_back(t[end]);
    copied = s.rest_end + 1;
    i = s.rest_end;
  }
  if (changed) copy(copied, t.size());
  return changed;
}

}  // namespace

bool splice_open_branches(const std::vector<Token>& tokens, std::vector<Token>& out) {
  // Nested open #ifs are rewritten by later passes (a pass copies what it rewrites as is).
  // The tail copy above needs nothing of the condition, so it goes first; an #if it cannot
  // take is hoisted over its body when that is exact (language/hoisted_branches.h).
  constexpr int kMaxPasses = 16;
  const size_t limit = 4 * tokens.size() + 4096;
  auto pass = [limit](const std::vector<Token>& in, std::vector<Token>& to) {
    return splice_pass(in, to) || hoist_unbalanced_branches(in, to, limit);
  };
  if (!pass(tokens, out)) return false;
  std::vector<Token> next;
  for (int p = 1; p < kMaxPasses && out.size() <= limit; ++p) {
    if (!pass(out, next) || next.size() > limit) break;
    out.swap(next);
  }
  return true;
}

}  // namespace pss
