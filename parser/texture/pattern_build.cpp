#include "parser/texture/pattern_build.h"

#include <algorithm>
#include <filesystem>

#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

namespace {

// PatternArgs over the parameters a body gave.
class GivenPatternArgs final : public PatternArgs {
 public:
  GivenPatternArgs(Evaluator& ev, const FileLoc& loc, const std::map<std::string, std::vector<double>>& numbers,
                   const std::map<std::string, std::string>& words, const std::map<std::string, FileLoc>& word_locs,
                   const std::set<std::string>& given,
                   const std::map<std::string, std::shared_ptr<const Function>>& functions)
      : ev_(ev), loc_(loc), numbers_(numbers), words_(words), word_locs_(word_locs), given_(given),
        functions_(functions) {}

  bool has(const std::string& name) const override { return given_.count(name) > 0; }
  double number(const std::string& name, double fallback) const override {
    auto it = numbers_.find(name);
    return it == numbers_.end() || it->second.empty() ? fallback : it->second[0];
  }
  Vec3 vector(const std::string& name, const Vec3& fallback) const override {
    auto it = numbers_.find(name);
    if (it == numbers_.end() || it->second.empty()) return fallback;
    const std::vector<double>& v = it->second;
    if (v.size() == 1) return Vec3::Constant(v[0]);
    return {v[0], v[1], v.size() > 2 ? v[2] : 0.0};
  }
  std::vector<double> numbers(const std::string& name) const override {
    auto it = numbers_.find(name);
    return it == numbers_.end() ? std::vector<double>{} : it->second;
  }
  std::string word(const std::string& name) const override {
    auto it = words_.find(name);
    return it == words_.end() ? std::string() : it->second;
  }
  std::string resolve_path(const std::string& path) const override {
    const std::filesystem::path folder = std::filesystem::path(loc_.file_name()).parent_path();
    const FileLookup found = ev_.find_file(path, folder.empty() ? std::string(".") : folder.string(), "file");
    if (found.path.empty()) {
      FileLoc at = loc_;  // the string that names the file, when it is one of the parameters
      for (const auto& [name, word] : words_)
        if (word == path)
          if (auto l = word_locs_.find(name); l != word_locs_.end()) at = l->second;
      throw_error(at, found.error);
    }
    return found.path;
  }
  void warn(const std::string& message) const override { ev_.warn(loc_, message); }
  int number_of_waves() const override { return ev_.number_of_waves(); }
  std::shared_ptr<const Function> function(const std::string& name) const override {
    auto it = functions_.find(name);
    return it == functions_.end() ? nullptr : it->second;
  }

 private:
  Evaluator& ev_;
  FileLoc loc_;
  const std::map<std::string, std::vector<double>>& numbers_;
  const std::map<std::string, std::string>& words_;
  const std::map<std::string, FileLoc>& word_locs_;
  const std::set<std::string>& given_;
  const std::map<std::string, std::shared_ptr<const Function>>& functions_;
};

// Whether some registered pattern takes `word` as its own keyword.
bool any_pattern_keyword(const std::string& word) {
  for (const PatternEntry& p : all_patterns())
    if (p.find_keyword(word)) return true;
  return false;
}

}  // namespace

PatternBuild::PatternBuild(Evaluator& ev, std::string owner) : ev_(ev), owner_(std::move(owner)) {
  mods_.noise_generator = ev.default_noise_generator();
}

Value PatternBuild::value(const Item& it) const {
  const Expr& e = *it.args[0];
  if (e.kind == ExprKind::Ident && !ev_.lookup(e.text) && !is_reserved(e.text))
    throw_error(e.loc, "unknown identifier '" + e.text + "' (nor is it a pattern)");
  return ev_.eval(e);
}

void PatternBuild::start_from(const Pattern& p) {
  entry_ = nullptr;
  item_ = nullptr;
  start_ = p;
  mods_ = p.modifiers();
  if (!p.function()) mods_.noise_generator = ev_.default_noise_generator();  // nothing to inherit
  numbers_.clear();
  words_.clear();
  word_locs_.clear();
  given_.clear();
  functions_.clear();
}

void PatternBuild::set_function(std::shared_ptr<const PatternFunction> fn) {
  entry_ = nullptr;
  item_ = nullptr;
  start_ = Pattern(std::move(fn), {});
  numbers_.clear();
  words_.clear();
  word_locs_.clear();
  given_.clear();
}

void PatternBuild::set_param(const std::string& name, const Expr& e, bool append) {
  const Value v = ev_.eval(e);
  std::vector<double>& nums = numbers_[name];
  if (!append) nums.clear();
  given_.insert(name);
  switch (v.kind) {
    case ValueKind::Float:
    case ValueKind::Vector:
    case ValueKind::Color:
      for (double x : v.v) nums.push_back(Evaluator::require_finite(x, e.loc, "'" + name + "'"));
      break;
    case ValueKind::String:
      words_[name] = v.s;
      word_locs_[name] = e.loc;
      break;
    case ValueKind::Function:
      functions_[name] = v.function;
      break;
    default:
      throw_error(e.loc, "'" + name + "' needs a number, a vector, a string or a function, found " + kind_name(v.kind));
  }
}

void PatternBuild::set_pattern(const PatternEntry& entry, const Item& at) {
  set_function(nullptr);
  functions_.clear();
  start_ = Pattern();
  entry_ = &entry;
  item_ = &at;
}

bool PatternBuild::take(const Item& it) {
  if (it.kind == ItemKind::Block) return it.word == "warp" && take_modifier(it);
  if (it.kind != ItemKind::Keyword) return false;
  if (const PatternEntry* e = find_pattern(it.word)) {
    entry_ = e;
    item_ = &it;
    start_ = Pattern();
    numbers_.clear();
    words_.clear();
    word_locs_.clear();
    given_.clear();
    functions_.clear();
    for (size_t i = 0; i < it.args.size(); ++i)
      set_param(it.params[i], *it.args[i], i > 0 && it.params[i] == it.params[i - 1]);
    return true;
  }
  if (take_modifier(it)) return true;
  if (!any_pattern_keyword(it.word)) return false;
  if (!entry_)
    throw_error(it.loc, "'" + it.word + "' must follow the pattern it belongs to in this '" + owner_ + "'");
  const PatternParam* k = entry_->find_keyword(it.word);
  if (!k) throw_error(it.loc, "'" + it.word + "' is not a keyword of the pattern '" + entry_->keyword + "'");
  given_.insert(it.word);
  if (k->kind == PatternParamKind::Word) words_[it.word] = it.args[0]->text;
  for (size_t i = 0; i < it.args.size(); ++i) set_param(it.word, *it.args[i], i > 0);
  return true;
}

// The modifiers every pattern shares (pattern.h PatternModifiers).
bool PatternBuild::take_modifier(const Item& it) {
  const std::string& w = it.word;
  auto number = [&](const char* what) {
    return Evaluator::require_finite(ev_.eval_float(*it.args[0]), it.args[0]->loc, std::string("'") + what + "'");
  };
  if (w == "turbulence") {
    mods_.turbulence.amount = Evaluator::require_finite(ev_.eval_vec3(*it.args[0]), it.args[0]->loc, "'turbulence'");
  } else if (w == "octaves") {
    // POV-Ray clips octaves to 1 .. 10.
    mods_.turbulence.octaves = static_cast<int>(std::clamp(number("octaves"), 1.0, 10.0));
  } else if (w == "omega") {
    mods_.turbulence.omega = number("omega");
  } else if (w == "lambda") {
    mods_.turbulence.lambda = number("lambda");
  } else if (w == "frequency") {
    mods_.frequency = number("frequency");
  } else if (w == "phase") {
    mods_.phase = number("phase");
  } else if (w == "ramp_wave" || w == "triangle_wave" || w == "sine_wave" || w == "scallop_wave" ||
             w == "cubic_wave" || w == "poly_wave") {
    static const std::pair<const char*, WaveType> waves[] = {
        {"ramp_wave", WaveType::Ramp},       {"triangle_wave", WaveType::Triangle},
        {"sine_wave", WaveType::Sine},       {"scallop_wave", WaveType::Scallop},
        {"cubic_wave", WaveType::Cubic},     {"poly_wave", WaveType::Poly}};
    for (const auto& [name, type] : waves)
      if (w == name) mods_.wave = type;
    if (w == "poly_wave") mods_.wave_exponent = it.has_arg ? number("poly_wave") : 1.0;
  } else if (w == "uv_mapping") {
    mods_.uv_mapping = true;
  } else if (w == "noise_generator") {
    const double g = number("noise_generator");
    if (g != 1 && g != 2 && g != 3) throw_error(it.args[0]->loc, "noise_generator must be 1, 2 or 3");
    mods_.noise_generator = static_cast<int>(g);
  } else if (w == "warp") {
    // The transforms written before a warp act before it: they become a Transform entry of
    // the warp list, and `space` holds only what is written after the last warp.
    if (!mods_.space.is_identity()) {
      Warp t;
      t.kind = Warp::Kind::Transform;
      t.transform = mods_.space;
      mods_.warps.push_back(t);
      mods_.space = Transform{};
    }
    mods_.warps.push_back(eval_warp(*it.block));
  } else {
    return false;
  }
  return true;
}

Pattern PatternBuild::build() const {
  if (!entry_) {
    Pattern p = start_;
    p.modifiers() = mods_;
    return p;
  }
  try {
    GivenPatternArgs args(ev_, item_->loc, numbers_, words_, word_locs_, given_, functions_);
    return Pattern(entry_->factory(args), mods_);
  } catch (const PatternError& e) {
    throw_error(item_->loc, std::string(entry_->keyword) + ": " + e.what());
  }
}

}  // namespace pss
