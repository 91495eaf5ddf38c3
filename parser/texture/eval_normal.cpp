// normal { }: a pattern with an optional amount (`normal { bumps 0.5 }`, bump_size), a list
// pattern with normal entries, a normal_map, average, slope_map, accuracy, no_bump_scale, the
// shared pattern modifiers and transforms.
#include "core/texture/patterns/patterns.h"
#include "parser/evaluator.h"
#include "parser/texture/pattern_build.h"

namespace pss {

// normal -> '{' [Identifier] [pattern [entries] [amount]] { pattern-modifier | bump_size |
//           accuracy | no_bump_scale | slope_map | normal_map | average | transform } '}'
std::shared_ptr<const Normal> Evaluator::eval_normal(const Block& b, std::shared_ptr<const Normal> start) {
  if (!start) start = default_texture_->normal;
  auto cur = std::make_shared<Normal>(start ? *start : Normal{});
  bool given = start != nullptr;  // something to perturb with
  PatternBuild pb(*this, "normal");
  pb.start_from(cur->pattern);
  bool map = cur->kind == Normal::Kind::NormalMap, average = cur->kind == Normal::Kind::Average;
  bool bump_map = cur->kind == Normal::Kind::BumpMap;
  FileLoc average_loc = b.loc;
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    auto number = [&] { return require_finite(eval_float(*it.args[0]), it.args[0]->loc, "'" + w + "'"); };
    if (it.kind == ItemKind::Expr) {
      const Value v = pb.value(it);
      if (v.kind != ValueKind::Normal)
        throw_error(it.loc, std::string("expected a normal identifier, found ") + kind_name(v.kind));
      *cur = *v.normal;
      pb.start_from(cur->pattern);
      map = cur->kind == Normal::Kind::NormalMap;
      average = cur->kind == Normal::Kind::Average;
      bump_map = cur->kind == Normal::Kind::BumpMap;
      given = true;
    } else if (pb.take(it)) {
      if (pb.pattern_item() != &it) return;
      given = true;
      map = average = bump_map = false;
      cur->list.clear();
      for (const Item& e : it.body) cur->list.push_back(eval_normal(*e.block, nullptr));
    } else if (w == "bump_map" || w == "image_pattern") {
      bump_map = w == "bump_map";
      double size = cur->amount;
      auto image = eval_image(*it.block, bump_map ? ImageUse::BumpMap : ImageUse::ImagePattern, &size);
      cur->amount = size;
      pb.set_function(make_image_pattern(image));
      cur->image = bump_map ? image : nullptr;
      given = true;
      map = average = false;
      cur->list.clear();
    } else if (w == "pigment_pattern") {
      pb.set_function(make_pigment_pattern(eval_pigment(*it.block, nullptr)));
      cur->image = nullptr;
      given = true;
      map = average = false;
      cur->list.clear();
    } else if (w == "object") {
      std::vector<const Item*> entries;
      pb.set_function(eval_object_pattern(it, "normal", entries));
      if (entries.size() != 2) throw_error(it.loc, "the object pattern of a normal needs two 'normal { }' entries");
      cur->image = nullptr;
      given = true;
      map = average = bump_map = false;
      cur->list.clear();
      for (const Item* e : entries) cur->list.push_back(eval_normal(*e->block, nullptr));
    } else if (w == "bump_size") {
      cur->amount = number();
    } else if (w == "accuracy") {
      const double a = number();
      if (a <= 0) throw_error(it.args[0]->loc, "accuracy must be positive");
      cur->accuracy = a;
    } else if (w == "no_bump_scale") {
      cur->no_bump_scale = it.has_arg ? eval_float(*it.args[0]) != 0 : true;
    } else if (w == "slope_map") {
      cur->slopes = eval_map(*it.block).slopes;
    } else if (w == "normal_map") {
      cur->normals = eval_map(*it.block).normals;
      map = true;
    } else if (w == "average") {
      average = true;
      average_loc = it.loc;
    } else if (is_transform_keyword(w)) {
      const Transform t = eval_transform(it);
      *cur = *cur->transformed(t);
      pb.transform(t);
    } else {
      not_allowed(it, "normal");
    }
  });
  if (!given && !average) return nullptr;  // normal { } with no pattern: nothing to perturb
  cur->pattern = pb.build();
  if (cur->pattern.modifiers().uv_mapping) {  // the entries are mapped as their parent
    for (auto& e : cur->normals.entries) e.item = e.item->uv_mapped();
    for (auto& e : cur->list) e = e->uv_mapped();
  }
  if (average) {
    if (cur->normals.entries.empty())
      throw_error(average_loc, "'average' needs a normal_map (the normals and their weights)");
    cur->kind = Normal::Kind::Average;
  } else if (bump_map) {
    cur->kind = Normal::Kind::BumpMap;
  } else if (map) {
    if (!pb.has_pattern()) throw_error(b.loc, "a normal_map needs a pattern");
    if (cur->normals.entries.empty()) throw_error(b.loc, "the normal_map has no entries");
    cur->kind = Normal::Kind::NormalMap;
  } else if (cur->pattern.is_list() && !cur->list.empty()) {
    // Entries left out are flat (no perturbation), as a list pattern's missing normals.
    while (cur->list.size() < static_cast<size_t>(cur->pattern.list_size())) {
      auto flat = std::make_shared<Normal>();
      flat->amount = 0;
      flat->pattern = cur->pattern;
      cur->list.push_back(flat);
    }
    cur->kind = Normal::Kind::List;
  } else {
    if (!pb.has_pattern()) throw_error(b.loc, "'normal' needs a pattern (bumps, dents, ripples, ...) or a normal identifier");
    cur->kind = Normal::Kind::Pattern;
  }
  return cur;
}

}  // namespace pss
