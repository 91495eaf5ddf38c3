// The shape arguments richer than numbers and words: `function { }` positionals (isosurface,
// parametric), keywords holding an object (contained_by { box { } }), keywords taking
// three numbers (evaluate P0, P1, P2) or two values (slice <n>, d; pwr(X, Y)), and
// precompute's depth and axes.
#include "parser/evaluator.h"

namespace pss {

Value Evaluator::eval_function_arg(const Expr& e, const std::string& shape, size_t index) {
  Value v = eval(e);
  if (v.kind != ValueKind::Function)
    throw_error(e.loc, "argument " + std::to_string(index + 1) + " of '" + shape + "' must be a function, found " +
                           kind_name(v.kind));
  return v;
}

bool Evaluator::shape_keyword_value(const Item& it, const ShapeEntry& entry, ShapeValues& args) {
  const KeywordArg* k = entry.find_keyword(it.word);
  if (!k) return false;
  if (k->type == KeywordType::Floats3) {
    std::vector<double>& list = args.lists[it.word];
    list.clear();
    for (const ExprPtr& e : it.args) list.push_back(eval_float(*e));
    return true;
  }
  if (k->type == KeywordType::Values2 || k->type == KeywordType::Call2) {  // slice <n>, d; pwr(X, Y)
    std::vector<double>& list = args.lists[it.word];
    list.clear();
    for (const ExprPtr& e : it.args) {
      const Value v = eval_shape_value(*e);
      list.insert(list.end(), v.v.begin(), v.v.end());
    }
    return true;
  }
  if (k->type == KeywordType::FloatAxes) {  // precompute 10 x, y, z
    args.numbers[it.word] = eval_float(*it.args[0]);
    std::string& axes = args.words[it.word];
    axes.clear();
    for (size_t i = 1; i < it.args.size(); ++i) axes += it.args[i]->text;
    return true;
  }
  if (k->type != KeywordType::Object) return false;
  std::shared_ptr<const ObjectDesc> found;
  walk(it.block->items, [&](const Item& sub) {
    if (!(sub.kind == ItemKind::Block && is_object_keyword(sub.word)) || sub.word == "light_source")
      throw_error(sub.loc, "'" + it.word + "' holds an object, found '" + sub.word + "'");
    if (found) throw_error(sub.loc, "'" + it.word + "' holds only one object");
    found = eval_object(*sub.block);
  });
  if (!found) throw_error(it.loc, "'" + it.word + "' needs an object");
  args.objects[it.word] = found;
  return true;
}

}  // namespace pss
