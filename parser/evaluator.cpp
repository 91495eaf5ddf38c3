// Items and directives: the walk over item lists, #declare/#local scopes, #if/#while/#for,
// #include, #version bookkeeping, and the top-level statements.
#include "parser/evaluator.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "parser/grammar.h"
#include "parser/lexer.h"
#include "parser/parser.h"

namespace pss {

namespace {

constexpr int kMaxLoopIterations = 100000;
constexpr size_t kMaxIncludeDepth = 64;
constexpr int kMaxEvalDepth = 1024;
constexpr size_t kMaxWarnings = 1000;

std::string folder_of(const std::string& path) {
  const std::string f = std::filesystem::path(path).parent_path().string();
  return f.empty() ? "." : f;
}

}  // namespace

Evaluator::EvalDepthGuard::EvalDepthGuard(Evaluator& e, const FileLoc& loc) : ev(e) {
  if (ev.eval_depth_ >= kMaxEvalDepth)
    throw_error(loc, "nesting too deep while evaluating (limit " + std::to_string(kMaxEvalDepth) +
                         " levels, counting macro calls and include files)");
  ++ev.eval_depth_;
}

void Evaluator::count_work(const FileLoc& loc) {
  if (++work_ > options_.max_loop_work)
    throw_error(loc, "scene exceeded " + std::to_string(options_.max_loop_work) +
                         " loop iterations and macro calls in total");
}

double Evaluator::require_finite(double v, const FileLoc& loc, const std::string& what) {
  if (!std::isfinite(v)) throw_error(loc, what + " must be finite");
  return v;
}
Vec3 Evaluator::require_finite(const Vec3& v, const FileLoc& loc, const std::string& what) {
  if (!v.allFinite()) throw_error(loc, what + " must be finite");
  return v;
}
RGB Evaluator::require_finite(const RGB& v, const FileLoc& loc, const std::string& what) {
  if (!v.allFinite()) throw_error(loc, what + " must be finite");
  return v;
}

void Evaluator::warn(const FileLoc& loc, const std::string& message) {
  // A warning in a loop would repeat once per iteration (millions of lines, and memory): each
  // text is given once, and after kMaxWarnings the rest are counted only.
  std::string w = format_warning(loc, message);
  if (!warned_.insert(w).second) return;
  if (desc_.warnings.size() < kMaxWarnings) {
    desc_.warnings.push_back(std::move(w));
  } else if (desc_.warnings.size() == kMaxWarnings) {
    desc_.warnings.push_back(format_warning(loc, "more than " + std::to_string(kMaxWarnings) +
                                                     " warnings; the rest are not shown"));
  }
}

SceneDesc Evaluator::run(const std::string& text, const std::string& file_name) {
  sources_.push_back(std::make_unique<SourceFile>(SourceFile{file_name, text}));
  const SourceFile& main = *sources_.back();
  try {
    const std::vector<Item> tree = parse_file(tokenize(main));
    scopes_.assign(1, {});
    dirs_.assign(1, folder_of(file_name));
    access_ = FileAccess(options_, dirs_.front());
    for (const auto& [name, value] : options_.declares) store(scopes_.front()[name], Value::number(value), {&main, 1, 1});
    walk(tree, [this](const Item& it) { top_item(it); });
    close_files_at_end({&main, 1, 1});
  } catch (const SceneError& e) {
    if (desc_.warnings.empty()) throw;
    throw SceneError(std::move(desc_.warnings), e);
  }
  finish_versions({&main, 1, 1});
  return std::move(desc_);
}

const Value* Evaluator::lookup(const std::string& name) const {
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
    if (auto it = s->find(name); it != s->end()) return it->second.get();
  return nullptr;
}

Evaluator::Slot* Evaluator::find_slot(const std::string& name) {
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
    if (auto it = s->find(name); it != s->end()) return &it->second;
  return nullptr;
}

void Evaluator::store(Slot& slot, Value v, const FileLoc& loc) {
  if (v.kind == ValueKind::Array && v.array.use_count() > 1) {
    count_array_work(loc, static_cast<long long>(v.array->elements.size()));
    v.array = v.array->deep_copy();
  }
  if (slot) *slot = std::move(v);
  else slot = std::make_shared<Value>(std::move(v));
}

void Evaluator::assign(const Item& it, Value v) {
  if (!it.subscripts.empty()) return declare_element(it, std::move(v));
  Slot* slot = it.local ? nullptr : find_slot(it.word);
  if (it.local) slot = &scopes_.back()[it.word];
  if (!slot) slot = &scopes_.front()[it.word];
  store(*slot, std::move(v), it.loc);
}

// Every item list goes through walk: directives run here, everything else goes to fn.
void Evaluator::walk(const std::vector<Item>& items, const ItemFn& fn) {
  for (const Item& it : items) {
    const EvalDepthGuard guard(*this, it.loc);
    switch (it.kind) {
      case ItemKind::Expr:
      case ItemKind::Keyword:
      case ItemKind::Block:
      case ItemKind::MapEntry:
        if (!version_set_) items_before_version_ = true;
        fn(it);
        break;
      default:
        directive(it, fn);
    }
  }
}

void Evaluator::directive(const Item& it, const ItemFn& fn) {
  if (it.kind != ItemKind::Version && it.kind != ItemKind::Macro && !version_set_)
    items_before_version_ = true;
  switch (it.kind) {
    case ItemKind::Declare:
      assign(it, declared_value(it));
      break;
    case ItemKind::Undef:  // the innermost variable of the name only (measured)
      for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
        if (s->erase(it.word)) break;
      break;
    case ItemKind::FileIo:
      file_io(it);
      break;
    case ItemKind::If: {
      const bool defined = it.defined_test && (it.subscripts.empty()
                                                   ? lookup(it.word) != nullptr
                                                   : element_defined(it.word, it.subscripts, it.loc));
      const bool cond = it.defined_test ? defined != it.negate : eval_float(*it.args[0]) != 0;
      walk(cond ? it.body : it.else_body, fn);
      break;
    }
    case ItemKind::While:
      while_loop(it, fn);
      break;
    case ItemKind::For:
      for_loop(it, fn);
      break;
    case ItemKind::Version:
      version(it);
      break;
    case ItemKind::Include:
      include(it, fn);
      break;
    case ItemKind::Message: {
      const std::string msg = eval_string(*it.args[0]);
      if (it.word == "error") throw_error(it.loc, "#error: " + msg);
      if (it.word == "warning") warn(it.loc, msg);
      // #render and #statistics are POV-Ray's other text streams; all go to the console.
      if (it.word == "debug" || it.word == "render" || it.word == "statistics") debug_message(msg);
      break;
    }
    case ItemKind::Macro: {
      Value m;
      m.kind = ValueKind::Macro;
      m.macro = &it;
      store(scopes_.front()[it.word], m, it.loc);  // macros are global, as in POV-Ray
      break;
    }
    case ItemKind::MacroCall: {
      const Value* m = lookup(it.word);
      if (!m) throw_error(it.loc, "unknown macro '" + it.word + "'");
      if (m->kind != ValueKind::Macro)
        throw_error(it.loc, "'" + it.word + "' is " + kind_name(m->kind) + ", not a macro");
      call_macro(*m->macro, it.loc, it.args, static_cast<Ctx>(it.call_ctx), it.call_shape, fn);
      break;
    }
    case ItemKind::Switch:
      switch_cases(it, fn);
      break;
    case ItemKind::Default:
      eval_default(*it.block);
      break;
    case ItemKind::Error:
      throw SceneError(it.word);
    default:
      break;
  }
}

void Evaluator::while_loop(const Item& it, const ItemFn& fn) {
  int n = 0;
  while (eval_float(*it.args[0]) != 0) {
    if (++n > kMaxLoopIterations)
      throw_error(it.loc, "#while loop exceeded " + std::to_string(kMaxLoopIterations) + " iterations");
    count_work(it.loc);
    walk(it.body, fn);
  }
}

// The body may change the loop variable; the next value is what it holds plus the step.
void Evaluator::for_loop(const Item& it, const ItemFn& fn) {
  const double start = eval_float(*it.args[0]), end = eval_float(*it.args[1]);
  const double step = it.args.size() > 2 ? eval_float(*it.args[2]) : 1.0;
  if (step == 0) throw_error(it.args[2]->loc, "#for step must not be zero");
  int n = 0;
  for (double i = start; step > 0 ? i <= end : i >= end;) {
    if (++n > kMaxLoopIterations)
      throw_error(it.loc, "#for loop exceeded " + std::to_string(kMaxLoopIterations) + " iterations");
    count_work(it.loc);
    store(scopes_.back()[it.word], Value::number(i), it.loc);
    walk(it.body, fn);
    const Value* cur = lookup(it.word);
    i = (cur && cur->kind == ValueKind::Float ? cur->v[0] : i) + step;
    store(scopes_.back()[it.word], Value::number(i), it.loc);
  }
}

void Evaluator::version(const Item& it) {
  const double v = eval_float(*it.args[0]);
  if (!version_set_) {
    version_loc_ = it.loc;
    if (items_before_version_)
      warn(it.loc, "this scene had other declarations before the first #version directive; "
                   "#version is expected as the first declaration of a scene");
  }
  version_ = v;
  version_set_ = true;
}

void Evaluator::switch_cases(const Item& it, const ItemFn& fn) {
  const double v = eval_float(*it.args[0]);
  bool running = false;  // a matched clause without #break runs on into the next
  for (const Item& c : it.body) {
    if (!running) {
      if (c.word == "case") running = eval_float(*c.args[0]) == v;
      else if (c.word == "range") running = eval_float(*c.args[0]) <= v && v <= eval_float(*c.args[1]);
      else running = true;  // #else
    }
    if (!running) continue;
    walk(c.body, fn);
    if (c.has_break) break;
  }
}

void Evaluator::call_macro(const Item& macro, const FileLoc& loc, const std::vector<ExprPtr>& args,
                           Ctx ctx, const std::string& shape, const ItemFn& fn) {
  constexpr int kMaxMacroDepth = 200;
  if (macro_depth_ >= kMaxMacroDepth)
    throw_error(loc, "too many nested macro calls (limit " + std::to_string(kMaxMacroDepth) + ")");
  const std::vector<Slot> slots = argument_slots(macro, loc, args);
  count_work(loc);
  std::map<std::string, Slot> frame;
  for (size_t i = 0; i < slots.size(); ++i) frame[macro.params[i]] = slots[i];
  auto key = std::make_tuple(&macro, static_cast<int>(ctx), shape);
  auto found = macro_trees_.find(key);
  if (found == macro_trees_.end())
    found = macro_trees_.emplace(key, parse_macro_body(*macro.macro_body, ctx, shape, macro.word)).first;
  scopes_.push_back(std::move(frame));
  ++macro_depth_;
  try {
    walk(found->second, fn);
  } catch (const SceneError& e) {
    throw with_context(e, "in macro " + macro.word + " called at ", loc);
  }
  --macro_depth_;
  scopes_.pop_back();
}

// An error inside a macro or include file, with a line saying where that was called or
// included from; the chain shows the innermost call first and at most kMaxContextLines
// lines (a recursion 200 deep would otherwise print 200).
SceneError Evaluator::with_context(const SceneError& e, const std::string& what, const FileLoc& at) {
  constexpr int kMaxContextLines = 8;
  const std::string& text = e.error;
  int lines = 0;
  for (size_t p = text.find("\nin "); p != std::string::npos; p = text.find("\nin ", p + 1)) ++lines;
  if (lines > kMaxContextLines) return e;
  const std::string line = lines == kMaxContextLines ? "in ... (more calls and includes)"
                                                     : what + printable(at.file_name(), 1000) + ":" +
                                                           std::to_string(at.line) + ":" + std::to_string(at.col);
  return SceneError(text + "\n" + line);
}

// The arguments' slots, one per parameter. POV-Ray ends an argument where an object (or any
// value that is not a number) ends, comma or not: in `Align_Object(Center_Object(T, x) -y, 0)`
// (incdemo/shapes.pov) the object and -y are two arguments, where our expression parser read
// one difference. So when there are fewer arguments than parameters, an argument `A - b` or
// `A + b` whose A is not numeric passes A and then -b (or b).
std::vector<Evaluator::Slot> Evaluator::argument_slots(const Item& macro, const FileLoc& loc,
                                                       const std::vector<ExprPtr>& args) {
  auto count_error = [&](size_t found) {
    throw_error(loc, "macro '" + macro.word + "' takes " + std::to_string(macro.params.size()) + " argument" +
                         (macro.params.size() == 1 ? "" : "s") + ", found " + std::to_string(found));
  };
  auto may_join = [](const Expr& a) {
    return a.kind == ExprKind::Binary && (a.text == "-" || a.text == "+") && a.args[0]->kind == ExprKind::Call;
  };
  if (args.size() > macro.params.size() ||
      (args.size() < macro.params.size() && std::none_of(args.begin(), args.end(), [&](const ExprPtr& a) { return may_join(*a); })))
    count_error(args.size());
  std::vector<Slot> slots;
  size_t missing = macro.params.size() - args.size();
  for (const ExprPtr& arg : args) {
    if (missing == 0 || !may_join(*arg)) {
      slots.push_back(argument_slot(*arg, macro));
      continue;
    }
    auto numeric = [](const Value& v) {
      return v.kind == ValueKind::Float || v.kind == ValueKind::Vector || v.kind == ValueKind::Color;
    };
    Value left = eval(*arg->args[0]);
    Value right = eval(*arg->args[1]);
    if (numeric(left)) {
      slots.push_back(std::make_shared<Value>(binary_op(*arg, left, right)));
      continue;
    }
    if (!numeric(right)) count_error(args.size());
    if (arg->text == "-")
      for (double& c : right.v) c = -c;
    slots.push_back(std::make_shared<Value>(std::move(left)));
    slots.push_back(std::make_shared<Value>(std::move(right)));
    --missing;
  }
  if (missing > 0) count_error(macro.params.size() - missing);
  return slots;
}

// POV-Ray passes an identifier (or an array element) by reference: the parameter is the
// caller's variable, and #declare or #local of it inside the macro changes that variable
// (measured). Any other expression is passed by value.
Evaluator::Slot Evaluator::argument_slot(const Expr& arg, const Item& macro) {
  if (arg.kind == ExprKind::Ident) {
    if (Slot* s = find_slot(arg.text)) return *s;
    if (!is_reserved(arg.text))
      throw_error(arg.loc, "'" + arg.text + "' is not declared and cannot be passed to macro '" + macro.word +
                               "' (an identifier argument is passed by reference; declare it first)");
  } else if (arg.kind == ExprKind::Index) {
    Value holder;
    Slot& s = indexed_slot(arg, holder);
    if (!s) throw_error(arg.loc, "an uninitialized array element cannot be passed to macro '" + macro.word + "'");
    if (!holder.array) return s;  // an element of a variable's array: by reference
  }
  return std::make_shared<Value>(eval(arg));
}

// A macro called inside an expression: the value of the last expression or block its body
// yields (directives in the body run as usual).
Value Evaluator::macro_value(const Expr& call, const Item& macro) {
  std::optional<Value> result;
  call_macro(macro, call.loc, call.args, Ctx::MacroExpr, "", [&](const Item& it) {
    if (it.kind == ItemKind::Expr) result = eval(*it.args[0]);
    else if (it.kind == ItemKind::Block) result = eval_declared_block(*it.block);
    else not_allowed(it, "macro " + macro.word);
  });
  if (!result) throw_error(call.loc, "macro '" + macro.word + "' gives no value");
  return *result;
}

void Evaluator::include(const Item& it, const ItemFn& fn) {
  const std::string name = eval_string(*it.args[0]);
  if (dirs_.size() >= kMaxIncludeDepth)
    throw_error(it.loc, "too many nested include files (limit " + std::to_string(kMaxIncludeDepth) + ")");
  const FileLookup found = find_file(name, dirs_.back(), "include file");
  if (found.path.empty()) throw_error(it.args[0]->loc, found.error);
  const std::string& path = found.path;
  const std::vector<Item>& tree = included_tree(path, it.args[0]->loc);
  scopes_.emplace_back();
  dirs_.push_back(folder_of(path));
  try {
    walk(tree, fn);
  } catch (const SceneError& e) {
    throw with_context(e, "in file included from ", it.loc);
  }
  dirs_.pop_back();
  scopes_.pop_back();
}

// An include file is read and parsed once: its tree stays alive (macros point into it), and
// an #include in a loop would otherwise keep one more copy per iteration.
const std::vector<Item>& Evaluator::included_tree(const std::string& path, const FileLoc& loc) {
  if (auto cached = include_trees_.find(path); cached != include_trees_.end()) return *cached->second;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in) throw_error(loc, "cannot read include file \"" + path + "\"");
  // A binary file (a .ply, an image) would fail in the lexer, whose message quotes the line.
  if (ss.view().find('\0') != std::string_view::npos)
    throw_error(loc, "include file \"" + path + "\" is not a scene file (it contains NUL bytes)");
  sources_.push_back(std::make_unique<SourceFile>(SourceFile{path, ss.str()}));
  auto tree = std::make_unique<const std::vector<Item>>(parse_file(tokenize(*sources_.back())));
  return *include_trees_.emplace(path, std::move(tree)).first->second;
}

// #declare's value: an expression, a block, or texture layers (texture { A } texture { B }).
Value Evaluator::declared_value(const Item& it) {
  if (it.value_from_items)
    return value_of_items(it.body, it.loc, "#declare " + it.word, "'#declare " + it.word + "' gets");
  if (!it.block) return eval(*it.args[0]);
  if (it.body.empty()) return eval_declared_block(*it.block);
  std::vector<const Block*> layers{it.block.get()};
  for (const Item& layer : it.body) layers.push_back(layer.block.get());
  Value v = Value::of(ValueKind::Texture);
  v.texture = eval_layers(layers);
  return v;
}

// The value that directives yield (`#declare X = #if ...`, a shape's argument written in #if):
// the last expression or block their branches that run give.
// owner: for what is not allowed there; none: the message's start when nothing gives a value.
Value Evaluator::value_of_items(const std::vector<Item>& items, const FileLoc& loc, const std::string& owner,
                                const std::string& none) {
  std::optional<Value> result;
  walk(items, [&](const Item& x) {
    if (x.kind == ItemKind::Expr) result = eval(*x.args[0]);
    else if (x.kind == ItemKind::Block) result = eval_declared_block(*x.block);
    else not_allowed(x, owner);
  });
  if (!result) throw_error(loc, none + " no value from its directive");
  return *result;
}

Value Evaluator::eval_declared_block(const Block& b) {
  Value v;
  Ctx ctx = Ctx::Top;
  if (!declarable_top_block(b.word, ctx)) appearance_block_context(b.word, ctx);
  switch (ctx) {
    case Ctx::Camera:
      v.kind = ValueKind::Camera;
      v.camera = std::make_shared<Camera>(eval_camera(b));
      break;
    case Ctx::SkySphere:
      v.kind = ValueKind::SkySphere;
      v.sky = eval_sky_sphere(b);
      break;
    case Ctx::Fog:
      v.kind = ValueKind::Fog;
      v.fog = std::make_shared<Fog>(eval_fog(b));
      break;
    case Ctx::Texture:
      v.kind = ValueKind::Texture;
      v.texture = eval_texture(b, nullptr);
      break;
    case Ctx::Pigment:
      v.kind = ValueKind::Pigment;
      v.pigment = eval_pigment(b, nullptr);
      break;
    case Ctx::Finish:
      v.kind = ValueKind::Finish;
      v.finish = eval_finish(b, default_texture_->finish);  // POV-Ray copies the #default finish
      break;
    case Ctx::Interior:
      v.kind = ValueKind::Interior;
      v.interior = eval_interior(b, Interior{});
      break;
    case Ctx::Normal:
      v.kind = ValueKind::Normal;
      v.normal = eval_normal(b, nullptr);
      if (!v.normal) {  // normal { } with nothing in it: a normal that leaves the surface flat
        auto flat = std::make_shared<Normal>();
        flat->amount = 0;
        v.normal = flat;
      }
      break;
    case Ctx::Material:
      v.kind = ValueKind::Material;
      v.material = eval_material(b);
      break;
    case Ctx::Map: {
      static const std::pair<const char*, ValueKind> kinds[] = {
          {"color_map", ValueKind::ColorMap},     {"colour_map", ValueKind::ColorMap},
          {"pigment_map", ValueKind::PigmentMap}, {"normal_map", ValueKind::NormalMap},
          {"slope_map", ValueKind::SlopeMap},     {"texture_map", ValueKind::TextureMap}};
      for (const auto& [word, kind] : kinds)
        if (b.word == word) v.kind = kind;
      v.map = std::make_shared<MapValue>(eval_map(b));
      break;
    }
    case Ctx::Transform:
      v.kind = ValueKind::Transform;
      v.transform = std::make_shared<const Transform>(eval_transform_block(b));
      break;
    case Ctx::Spline:
      v.kind = ValueKind::Spline;
      v.spline = eval_spline(b);
      break;
    default:  // the parser lets only objects through otherwise
      v.kind = ValueKind::Object;
      v.object = eval_object(b);
  }
  return v;
}

void Evaluator::not_allowed(const Item& it, const std::string& owner) {
  if (it.kind == ItemKind::Expr)
    throw_error(it.loc, "unexpected expression inside '" + owner + "'");
  throw_error(it.loc, "'" + it.word + "' is not allowed inside '" + owner + "'");
}

void Evaluator::top_item(const Item& it) {
  if (it.kind != ItemKind::Block) not_allowed(it, "the scene");
  const Block& b = *it.block;
  if (b.word == "camera") {
    desc_.camera = eval_camera(b);
  } else if (b.word == "background") {
    desc_.background = eval_background(b);
  } else if (b.word == "global_settings") {
    eval_globals(b);
  } else if (b.word == "sky_sphere") {
    desc_.sky = eval_sky_sphere(b);  // POV-Ray keeps the last one
  } else if (b.word == "fog") {
    desc_.fogs.push_back(eval_fog(b));
  } else if (b.word == "rainbow") {
    desc_.rainbows.push_back(eval_rainbow(b));
  } else if (is_object_keyword(b.word)) {
    std::shared_ptr<ObjectDesc> d = eval_object(b);
    // POV-Ray gives an object left without a texture the #default texture in force where
    // the object is placed (a declared one: where it is used), in world space.
    if (!d->texture && d->kind != ObjectDesc::Kind::Light) d->texture = default_texture_;
    objects_ += d->parts;
    if (objects_ > options_.max_objects)
      throw_error(b.loc, "the scene would hold more than " + std::to_string(options_.max_objects) +
                             " objects (primitives, CSG and lights, each copy counted)");
    desc_.objects.push_back(std::move(d));
  } else {
    not_allowed(it, "the scene");
  }
}

// POV-Ray 3.7: without #version the language is 3.62 and gamma handling is off; a 3.7 scene
// without assumed_gamma behaves as assumed_gamma 1.
void Evaluator::finish_versions(const FileLoc& main_start) {
  GlobalSettings& g = desc_.globals;
  const double effective = version_set_ ? version_ : 3.62;
  g.language_version = effective;
  if (assumed_gamma_given_) {
    g.legacy_gamma = false;
  } else if (effective < 3.7) {
    g.legacy_gamma = true;
    g.assumed_gamma = 1.0;
    warn(version_set_ ? version_loc_ : main_start,
         "assumed_gamma not specified, so gamma correction is turned off for compatibility with "
         "this pre POV-Ray 3.7 scene");
  } else {
    g.legacy_gamma = false;
    g.assumed_gamma = 1.0;
    warn(version_loc_, "assumed_gamma not specified in this POV-Ray 3.7 or later scene; "
                       "assuming 'assumed_gamma 1.0' (say so in global_settings)");
  }
  if (!version_set_)
    warn(main_start, "this scene did not contain a #version directive; language version 3.62 "
                     "(legacy) semantics apply (put '#version 3.7;' first)");
}

}  // namespace pss
