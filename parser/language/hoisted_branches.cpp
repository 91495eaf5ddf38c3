#include "parser/language/hoisted_branches.h"

#include <algorithm>
#include <set>
#include <string>

#include "parser/grammar.h"

namespace pss {

namespace {

constexpr size_t kNone = static_cast<size_t>(-1);
constexpr int kMaxResolveDepth = 256;  // the parser's nesting bound: deeper input is refused there

bool is_directive(const Token& t, const char* d) { return t.kind == TokenKind::Directive && t.text == d; }

// A directive closed by its own #end.
bool opens(const Token& t) {
  if (t.kind != TokenKind::Directive) return false;
  const std::string& d = t.text;
  return d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" || d == "switch" ||
         d == "macro";
}

// A directive that divides the one around it into bodies.
bool divides(const Token& t) {
  if (t.kind != TokenKind::Directive) return false;
  const std::string& d = t.text;
  return d == "else" || d == "elseif" || d == "case" || d == "range" || d == "break";
}

// Directives whose body begins after a parenthesised header.
bool has_header(const Token& t) {
  return opens(t) || t.text == "elseif" || t.text == "case" || t.text == "range";
}

// Built-ins whose value depends on more than their arguments: a condition calling them may not move.
bool has_side_effect(const std::string& fn) { return fn == "rand" || fn == "seed" || fn == "file_exists"; }

// The variables a directive at t[j] may set (its name, a loop variable, what #read fills).
std::vector<std::string> assigned_names(const std::vector<Token>& t, size_t j) {
  const std::string& d = t[j].text;
  size_t k = j + 1;
  if (d == "declare" || d == "local") {
    while (t[k].is_word("deprecated") || t[k].is_word("once") || t[k].kind == TokenKind::String) ++k;
  } else if (d == "for" || d == "read") {
    if (!t[k].is_punct("(")) return {};
    ++k;
  } else if (d == "version") {
    return {"version"};
  } else if (d != "undef" && d != "fopen" && d != "fclose") {
    return {};
  }
  std::vector<std::string> names;
  for (; t[k].kind == TokenKind::Word || (d == "read" && t[k].is_punct(",")); ++k) {
    if (t[k].kind == TokenKind::Word) names.push_back(t[k].text);
    if (d != "read") break;
  }
  return names;
}

// What one hoisted copy knows: a condition (#if / #elseif expression, or #ifdef's name) and
// whether it holds there (for #ifdef: whether the name is defined).
struct Fact {
  size_t from = 0, to = 0;  // the condition's tokens, parentheses included
  bool defined_test = false;
  bool holds = false;
};

class BranchHoister {
 public:
  BranchHoister(const std::vector<Token>& t, size_t max_tokens) : t_(t), max_tokens_(max_tokens) {
    match_ends();
  }
  bool run(std::vector<Token>& out);

 private:
  const std::vector<Token>& t_;
  const size_t max_tokens_;
  std::vector<size_t> end_of_;            // an opener's #end (kNone: none, or not an opener)
  std::vector<size_t> start_of_;          // an #end's opener
  std::vector<size_t> owner_;             // an #if's body: the opener or divider it begins after
  std::vector<size_t> next_part_;         // an opener's or divider's next divider or #end
  std::vector<size_t> macro_around_;      // an #if's or #macro's innermost enclosing #macro
  // Token visits of the scans per #if, bounded per pass so that many #ifs that cannot be
  // hoisted cost linear time; past the budget the rest of the pass leaves them as they are.
  mutable size_t work_ = 0;
  std::vector<size_t> parts_;             // the #if being hoisted: #if, each #elseif / #else, #end
  size_t body_begin_ = 0, body_end_ = 0;  // its directive body [begin, end)
  size_t span_begin_ = 0, span_end_ = 0;  // the part of the body each copy takes in
  bool resolves_ = false;                 // whether the span leaves the conditions as they are
  std::set<std::string> params_;          // parameters of the macros around it

  void match_ends();
  size_t header_end(size_t j) const;
  bool if_parts(size_t i, std::vector<size_t>& parts) const;
  bool balanced(size_t from, size_t to) const;
  bool unbalanced_if(size_t i);
  bool find_body(size_t i);
  bool opaque(size_t j) const;
  size_t closes_outside(size_t from, size_t to) const;
  long depth_change(size_t from, size_t to) const;
  size_t statement_start(size_t o) const;
  size_t find_span_end() const;
  void find_span();
  bool condition_reads(size_t from, size_t to, std::set<std::string>& reads) const;
  bool may_change(size_t from, size_t to, const std::set<std::string>& reads) const;
  bool hoistable();
  Fact fact_of(size_t p) const;
  void emit_copies(std::vector<Token>& out) const;
  bool matches(const Fact& f, size_t from, size_t to) const;
  void resolve(size_t from, size_t to, const std::vector<Fact>& facts, std::vector<Token>& out,
               int depth) const;
};

// One scan: each directive's #end, each #if's body and enclosing macro.
void BranchHoister::match_ends() {
  for (auto* v : {&end_of_, &start_of_, &owner_, &next_part_, &macro_around_}) v->assign(t_.size(), kNone);
  struct Open {
    size_t opener, part, macro;  // the directive, its current opener or divider, the macro around it
  };
  std::vector<Open> open;
  for (size_t j = 0; j < t_.size(); ++j) {
    const size_t macro = open.empty() ? kNone : open.back().macro;
    if (is_if_directive(t_[j]) || is_directive(t_[j], "macro")) {
      owner_[j] = open.empty() ? kNone : open.back().part;
      macro_around_[j] = macro;
    }
    if (opens(t_[j])) {
      open.push_back({j, j, is_directive(t_[j], "macro") ? j : macro});
    } else if (!open.empty() && (divides(t_[j]) || is_directive(t_[j], "end"))) {
      next_part_[open.back().part] = j;
      open.back().part = j;
      if (is_directive(t_[j], "end")) {
        end_of_[open.back().opener] = j;
        start_of_[j] = open.back().opener;
        open.pop_back();
      }
    }
  }
}

// Where the body of the directive at t[j] begins: after its parenthesised header, or after
// #macro's name and parameters; kNone when a header is not one parenthesised group.
size_t BranchHoister::header_end(size_t j) const {
  const Token& d = t_[j];
  if (!has_header(d)) return j + 1;
  size_t k = j + 1;
  if (d.text == "macro" && t_[k].kind == TokenKind::Word) ++k;
  if (!t_[k].is_punct("(")) return kNone;
  int depth = 0;
  for (; t_[k].kind != TokenKind::End; ++k) {
    if (t_[k].is_punct("(")) ++depth;
    else if (t_[k].is_punct(")") && --depth == 0) break;
  }
  if (t_[k].kind == TokenKind::End) return kNone;
  // `#if (A) | (B)`: the condition goes on past the parentheses (POV-Ray reads an expression)
  const Token& after = t_[k + 1];
  if (after.kind == TokenKind::Punct && std::string("|&+-*/<>=!?.:").find(after.text[0]) != std::string::npos)
    return kNone;
  return k + 1;
}

// The #if at t[i] divided: the #if, each #elseif and #else, and its #end.
bool BranchHoister::if_parts(size_t i, std::vector<size_t>& parts) const {
  const size_t end = end_of_[i];
  if (end == kNone) return false;
  parts.assign(1, i);
  for (size_t j = i + 1; j < end; ++j) {
    if (opens(t_[j])) j = end_of_[j] == kNone ? end : end_of_[j];
    else if (is_directive(t_[j], "else") || is_directive(t_[j], "elseif")) parts.push_back(j);
    else if (divides(t_[j])) return false;
  }
  parts.push_back(end);
  return true;
}

// Whether t[from, to) closes every brace and parenthesis it opens, and no other. Conditionals
// and macro definitions inside count as balanced: they are judged on their own.
bool BranchHoister::balanced(size_t from, size_t to) const {
  std::vector<char> open;
  for (size_t j = from; j < to; ++j) {
    const Token& x = t_[j];
    if (is_if_directive(x) || is_directive(x, "switch") || is_directive(x, "macro")) {
      if (end_of_[j] == kNone || end_of_[j] >= to) return false;
      j = end_of_[j];
    } else if (x.is_punct("{") || x.is_punct("(")) {
      open.push_back(x.text[0]);
    } else if (x.is_punct("}") || x.is_punct(")")) {
      if (open.empty() || open.back() != (x.text[0] == '}' ? '{' : '(')) return false;
      open.pop_back();
    }
  }
  return open.empty();
}

bool BranchHoister::unbalanced_if(size_t i) {
  if (!is_if_directive(t_[i]) || !if_parts(i, parts_)) return false;
  for (size_t b = 0; b + 1 < parts_.size(); ++b) {
    const size_t h = header_end(parts_[b]);
    if (h == kNone || h > parts_[b + 1]) return false;  // the parser reports it
    if (!balanced(h, parts_[b + 1])) return true;
  }
  return false;
}

// The directive body around the #if at t[i] (a branch, a loop's or a macro's body, or the
// file) and the parameters of the macros around it.
bool BranchHoister::find_body(size_t i) {
  params_.clear();
  const size_t owner = owner_[i];
  body_begin_ = owner == kNone ? 0 : header_end(owner);
  if (body_begin_ == kNone || body_begin_ > i) return false;
  body_end_ = owner == kNone ? t_.size() - 1 : next_part_[owner];
  if (body_end_ == kNone) body_end_ = t_.size() - 1;
  for (size_t m = macro_around_[i]; m != kNone; m = macro_around_[m])
    for (size_t k = m + 3; t_[k].kind == TokenKind::Word || t_[k].is_punct(","); ++k)
      if (t_[k].kind == TokenKind::Word) params_.insert(t_[k].text);
  return true;
}

// The variables a condition reads; false when it calls a macro, a user function or a built-in
// with side effects.
bool BranchHoister::condition_reads(size_t from, size_t to, std::set<std::string>& reads) const {
  for (size_t j = from; j < to; ++j) {
    const Token& x = t_[j];
    if (x.kind == TokenKind::Directive) return false;
    if (x.kind != TokenKind::Word) continue;
    if (!t_[j + 1].is_punct("(")) reads.insert(x.text);
    else if (!is_reserved(x.text) || has_side_effect(x.text)) return false;
  }
  return true;
}

// Whether running the body may change what the conditions read. A macro call (or a user
// function, which looks the same) or an #include may change anything; when a condition reads
// a macro parameter, which may be the caller's variable by reference, so may a #declare or an
// assignment to another parameter.
bool BranchHoister::may_change(size_t from, size_t to, const std::set<std::string>& reads) const {
  bool reads_param = false;
  for (const std::string& r : reads) reads_param = reads_param || params_.count(r) > 0;
  for (size_t j = from; j < to; ++j, ++work_) {
    const Token& x = t_[j];
    if (x.kind == TokenKind::Word && t_[j + 1].is_punct("(") && !is_reserved(x.text) &&
        !(j > 0 && is_directive(t_[j - 1], "macro")))
      return true;
    if (x.kind != TokenKind::Directive) continue;
    if (x.text == "include") return true;
    for (const std::string& n : assigned_names(t_, j))
      if (reads.count(n) || (reads_param && (x.text == "declare" || params_.count(n)))) return true;
  }
  return false;
}

// Exact when the conditions are pure and the span before the #if cannot change them; an #if
// on the same condition in a copy is resolved when the whole span cannot.
bool BranchHoister::hoistable() {
  std::set<std::string> reads;
  for (size_t b = 0; b + 1 < parts_.size(); ++b)
    if (!is_directive(t_[parts_[b]], "else") && !condition_reads(parts_[b] + 1, header_end(parts_[b]), reads))
      return false;
  if (may_change(span_begin_, parts_.front(), reads)) return false;
  resolves_ = !may_change(span_begin_, span_end_, reads);
  return true;
}

// A conditional or macro definition, judged on its own.
bool BranchHoister::opaque(size_t j) const {
  const Token& x = t_[j];
  return (is_if_directive(x) || is_directive(x, "switch") || is_directive(x, "macro")) && end_of_[j] != kNone;
}

// How many braces and parentheses t[from, to) closes that it did not open.
size_t BranchHoister::closes_outside(size_t from, size_t to) const {
  size_t open = 0, outside = 0;
  for (size_t j = from; j < to; ++j) {
    const Token& x = t_[j];
    if (opaque(j) && end_of_[j] < to) j = end_of_[j];
    else if (x.is_punct("{") || x.is_punct("(")) ++open;
    else if (x.is_punct("}") || x.is_punct(")")) open > 0 ? --open : ++outside;
  }
  return outside;
}

// Braces and parentheses t[from, to) opens, less those it closes.
long BranchHoister::depth_change(size_t from, size_t to) const {
  long depth = 0;
  for (size_t j = from; j < to; ++j) {
    const Token& x = t_[j];
    if (opaque(j) && end_of_[j] < to) j = end_of_[j];
    else if (x.is_punct("{") || x.is_punct("(")) ++depth;
    else if (x.is_punct("}") || x.is_punct(")")) --depth;
  }
  return depth;
}

// Where the statement holding the bracket at t[o] begins: its keyword (`mesh2 {`), its
// directive (`#write (`), or the `#declare Name =` a block is the value of.
size_t BranchHoister::statement_start(size_t o) const {
  size_t s = o;
  if (s > body_begin_ &&
      (t_[s - 1].kind == TokenKind::Word || (t_[o].is_punct("(") && t_[s - 1].kind == TokenKind::Directive)))
    --s;
  if (s > body_begin_ && t_[s - 1].is_punct("="))  // back over the name and its subscripts
    for (size_t k = s - 1; k-- > body_begin_;) {
      if (is_directive(t_[k], "declare") || is_directive(t_[k], "local")) return k;
      if (t_[k].kind == TokenKind::Directive || t_[k].is_punct("{") || t_[k].is_punct("}")) break;
    }
  return s;
}

// From the #if back to the statement holding the last bracket a branch closes that it did not
// open; on to where every branch has closed that statement, or the body's end.
void BranchHoister::find_span() {
  const size_t i = parts_.front();
  size_t need = 0;
  for (size_t b = 0; b + 1 < parts_.size(); ++b)
    need = std::max(need, closes_outside(header_end(parts_[b]), parts_[b + 1]));
  span_begin_ = need > 0 ? body_begin_ : i;
  size_t pending = 0, found = 0;
  for (size_t j = i; need > 0 && j-- > body_begin_;) {
    ++work_;
    const Token& x = t_[j];
    if (is_directive(x, "end") && start_of_[j] != kNone && opaque(start_of_[j])) j = start_of_[j];
    else if (x.is_punct("}") || x.is_punct(")")) ++pending;
    else if ((x.is_punct("{") || x.is_punct("(")) && pending > 0) --pending;
    else if ((x.is_punct("{") || x.is_punct("(")) && ++found == need) {
      span_begin_ = statement_start(j);
      break;
    }
  }
  span_end_ = find_span_end();
}

// After the bracket that closes the span's statement, when every branch closes it at the same
// place with no conditional before; else the body's end.
size_t BranchHoister::find_span_end() const {
  const size_t end = parts_.back();
  const size_t branches = parts_.size() - 1;
  const bool has_else = is_directive(t_[parts_[branches - 1]], "else");
  size_t common = kNone;
  for (size_t b = 0; b < branches + (has_else ? 0 : 1); ++b) {
    long depth = depth_change(span_begin_, parts_.front());
    if (b < branches) depth += depth_change(header_end(parts_[b]), parts_[b + 1]);
    size_t r = end + 1;
    for (; depth > 0 && r < body_end_; ++r, ++work_) {
      if (opaque(r)) return body_end_;
      if (t_[r].is_punct("{") || t_[r].is_punct("(")) ++depth;
      else if (t_[r].is_punct("}") || t_[r].is_punct(")")) --depth;
    }
    if (depth != 0 || (common != kNone && common != r)) return body_end_;
    common = r;
  }
  return common;
}

// The condition of the branch at t[p] as a fact of the copy that takes it.
Fact BranchHoister::fact_of(size_t p) const {
  Fact f;
  f.from = p + 1;
  f.to = header_end(p);
  f.defined_test = t_[p].text == "ifdef" || t_[p].text == "ifndef";
  f.holds = t_[p].text != "ifndef";  // #ifdef's fact is "defined"
  return f;
}

// Whether the #if at t[j] (its condition ending at h) tests what the fact says.
bool BranchHoister::matches(const Fact& f, size_t j, size_t h) const {
  if (f.defined_test != (t_[j].text != "if") || h - (j + 1) != f.to - f.from) return false;
  for (size_t k = 0; k < f.to - f.from; ++k) {
    const Token& a = t_[j + 1 + k];
    const Token& b = t_[f.from + k];
    if (a.kind != b.kind || a.text != b.text) return false;
  }
  return true;
}

// Copies t[from, to) into out, an #if (with at most an #else) on a known condition replaced by
// the branch it takes. Macro definitions are copied as they are: they run elsewhere.
void BranchHoister::resolve(size_t from, size_t to, const std::vector<Fact>& facts, std::vector<Token>& out,
                            int depth) const {
  for (size_t j = from; j < to; ++j) {
    const Token& x = t_[j];
    if (is_directive(x, "macro") && end_of_[j] != kNone && end_of_[j] < to) {
      out.insert(out.end(), t_.begin() + static_cast<std::ptrdiff_t>(j),
                 t_.begin() + static_cast<std::ptrdiff_t>(end_of_[j] + 1));
      j = end_of_[j];
      continue;
    }
    std::vector<size_t> p;
    const size_t h = is_if_directive(x) && depth < kMaxResolveDepth ? header_end(j) : kNone;
    const Fact* known = nullptr;
    if (h != kNone && if_parts(j, p) && p.back() < to &&
        (p.size() == 2 || (p.size() == 3 && is_directive(t_[p[1]], "else"))))
      for (const Fact& f : facts)
        if (matches(f, j, h)) known = &f;
    if (!known) {
      out.push_back(x);
      continue;
    }
    if (known->holds != (x.text == "ifndef")) resolve(h, p[1], facts, out, depth + 1);
    else if (p.size() == 3) resolve(p[1] + 1, p[2], facts, out, depth + 1);
    j = p.back();
  }
}

// One copy of the body per branch (and one for a missing #else), each under its branch's
// directive and condition, then the #end.
void BranchHoister::emit_copies(std::vector<Token>& out) const {
  const size_t first = parts_.front(), end = parts_.back();
  const size_t branches = parts_.size() - 1;
  const bool has_else = is_directive(t_[parts_[branches - 1]], "else");
  std::vector<Fact> facts;
  for (size_t b = 0; b < branches + (has_else ? 0 : 1); ++b) {
    size_t h = end;  // the synthesized #else's branch is empty
    if (b < branches) {
      h = header_end(parts_[b]);
      out.insert(out.end(), t_.begin() + static_cast<std::ptrdiff_t>(parts_[b]),
                 t_.begin() + static_cast<std::ptrdiff_t>(h));
      if (!is_directive(t_[parts_[b]], "else") && resolves_) facts.push_back(fact_of(parts_[b]));
    } else {
      Token e = t_[end];
      e.text = "else";
      e.shown = "'#end'";
      out.push_back(e);
    }
    resolve(span_begin_, first, facts, out, 0);
    if (b < branches) resolve(h, parts_[b + 1], facts, out, 0);
    resolve(end + 1, span_end_, facts, out, 0);
    if (b < branches && !is_directive(t_[parts_[b]], "else") && resolves_)
      facts.back().holds = !facts.back().holds;
  }
  out.push_back(t_[end]);
}

bool BranchHoister::run(std::vector<Token>& out) {
  bool changed = false;
  size_t copied = 0;  // t[0, copied) is in out
  auto copy = [&](size_t from, size_t to) {
    out.insert(out.end(), t_.begin() + static_cast<std::ptrdiff_t>(from),
               t_.begin() + static_cast<std::ptrdiff_t>(to));
  };
  const size_t budget = 8 * t_.size() + 1'000'000;
  for (size_t i = 0; i < t_.size() && work_ <= budget; ++i) {
    if (!unbalanced_if(i) || !find_body(i)) continue;
    find_span();
    if (span_begin_ < copied) continue;  // in a span hoisted in this pass: the next pass sees it
    if (span_begin_ == i && span_end_ == parts_.back() + 1) continue;  // nothing around it to take in
    if (!hoistable()) continue;
    const size_t copies = parts_.size() - (is_directive(t_[parts_[parts_.size() - 2]], "else") ? 1 : 0);
    const size_t projected = (changed ? out.size() : 0) + (span_begin_ - copied) +
                             copies * (span_end_ - span_begin_) + (t_.size() - span_end_);
    if (projected > max_tokens_) continue;
    if (!changed) {
      out.clear();
      changed = true;
    }
    copy(copied, span_begin_);
    emit_copies(out);
    copied = span_end_;
    i = span_end_ - 1;
  }
  if (changed) copy(copied, t_.size());
  return changed;
}

}  // namespace

bool hoist_unbalanced_branches(const std::vector<Token>& tokens, std::vector<Token>& out, size_t max_tokens) {
  return BranchHoister(tokens, max_tokens).run(out);
}

}  // namespace pss
