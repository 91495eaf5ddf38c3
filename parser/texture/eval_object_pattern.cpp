// The object pattern: object { OBJECT_IDENTIFIER | OBJECT {}  LIST_ITEM_A [,] LIST_ITEM_B }
// (r3_4 "Object Pattern"): A outside the object, B inside. The object is built on its own
// (parser/builder.h) and tested in pattern space.
#include "core/texture/patterns/patterns.h"
#include "parser/builder.h"
#include "parser/evaluator.h"

namespace pss {

std::shared_ptr<const PatternFunction> Evaluator::eval_object_pattern(const Item& it, const std::string& entry_word,
                                                                      std::vector<const Item*>& entries) {
  const Block& b = *it.block;
  std::shared_ptr<const ObjectDesc> object;
  if (!b.positional.empty()) {
    const Value v = eval(*b.positional[0]);
    if (v.kind != ValueKind::Object)
      throw_error(b.positional[0]->loc,
                  std::string("the object pattern needs an object identifier, found ") + kind_name(v.kind));
    object = v.object;
  }
  walk(b.items, [&](const Item& sub) {
    if (sub.kind == ItemKind::Block && is_object_keyword(sub.word)) {
      if (object) throw_error(sub.loc, "the object pattern holds one object, then its two entries");
      object = eval_object(*sub.block);
      return;
    }
    if (!object) throw_error(sub.loc, "the object pattern needs its object (an identifier or an object) first");
    const bool right_kind = sub.kind == ItemKind::Block ? sub.word == entry_word : entry_word == "pigment";
    if (!right_kind)
      throw_error(sub.loc, "the object pattern of a " + entry_word + " takes '" + entry_word + " { }' entries" +
                               (entry_word == "pigment" ? " or colours" : ""));
    if (entries.size() == 2) throw_error(sub.loc, "the object pattern takes two entries (outside, inside)");
    entries.push_back(&sub);
  });
  if (!object) throw_error(b.loc, "the object pattern needs an object identifier or an object");
  if (object->kind == ObjectDesc::Kind::Light)
    throw_error(b.loc, "the object pattern needs an object, not a light_source");
  const FileFinder finder = [this](const std::string& name, const std::string& folder, const std::string& what) {
    return find_file(name, folder, what);
  };
  return make_object_pattern(build_pattern_object(*object, finder));
}

}  // namespace pss
