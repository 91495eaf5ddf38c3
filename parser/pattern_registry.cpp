#include "parser/pattern_registry.h"

#include "core/texture/patterns/patterns.h"

namespace pss {

namespace {

using P = PatternParamKind;

}  // namespace

const std::vector<PatternEntry>& all_patterns() {
  static const std::vector<PatternEntry> entries = {
      {"checker", {}, {}, &make_checker, {{0, 0, 1}, {0, 1, 0}}},
  };
  return entries;
}

const PatternParam* PatternEntry::find_keyword(const std::string& w) const {
  for (const auto& k : keywords)
    if (w == k.name) return &k;
  return nullptr;
}

const PatternEntry* find_pattern(const std::string& keyword) {
  for (const auto& e : all_patterns())
    if (keyword == e.keyword) return &e;
  return nullptr;
}

}  // namespace pss
