// What a pigment, normal or texture body says about its pattern: the pattern keyword and its
// parameters (by the pattern registry), the pattern's own keywords, and the modifiers every
// pattern shares (turbulence, octaves, omega, lambda, warp, frequency, phase, the wave types,
// noise_generator). Transforms are given by the caller, which also moves the body's entries.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/texture/pattern.h"
#include "parser/ast.h"
#include "parser/texture/pattern_registry.h"
#include "parser/values.h"

namespace pss {

class Evaluator;

class PatternBuild {
 public:
  // owner: the body's keyword, for messages ("pigment", "normal", "texture").
  PatternBuild(Evaluator& ev, std::string owner);

  // Starts over from an identifier's pattern (its function and modifiers).
  void start_from(const Pattern& p);
  // A pattern the registry does not make (image_map, bump_map, image_pattern): it replaces
  // the pattern so far, keeping the modifiers given.
  void set_function(std::shared_ptr<const PatternFunction> fn);
  // A registry pattern without parameters, written as another construct at `at` (tiles { }:
  // a checker): it replaces the pattern so far, keeping the modifiers given.
  void set_pattern(const PatternEntry& entry, const Item& at);
  // A pattern keyword item, a pattern's own keyword or a shared modifier: recorded, true.
  // Anything else: false.
  bool take(const Item& it);
  void transform(const Transform& t) { mods_.space = mods_.space.then(t); }
  // The value of an expression item of the body; a bare word that names nothing is reported
  // as neither a pattern nor an identifier.
  Value value(const Item& it) const;

  // The pattern keyword item written in this body (its list entries are in body), or null.
  const Item* pattern_item() const { return item_; }
  const PatternEntry* entry() const { return entry_; }
  // Whether there is a pattern (written here or from the identifier started from).
  bool has_pattern() const { return entry_ || start_.function(); }
  // The pattern: the registry's factory run over the parameters given, with the modifiers.
  Pattern build() const;
  const PatternModifiers& modifiers() const { return mods_; }

 private:
  Evaluator& ev_;
  std::string owner_;
  const PatternEntry* entry_ = nullptr;
  const Item* item_ = nullptr;
  Pattern start_;  // the identifier's pattern started from (no function: none)
  PatternModifiers mods_;
  // The parameters, evaluated: numbers flattened, words, and which were given.
  std::map<std::string, std::vector<double>> numbers_;
  std::map<std::string, std::string> words_;
  std::map<std::string, FileLoc> word_locs_;  // where each string was written (file errors point there)
  std::set<std::string> given_;
  std::map<std::string, std::shared_ptr<const Function>> functions_;  // the function pattern's

  void set_param(const std::string& name, const Expr& e, bool append);
  bool take_modifier(const Item& it);
  Warp eval_warp(const Block& b);
};

}  // namespace pss
