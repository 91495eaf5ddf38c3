// light_group { }: a union of objects and the lights that light only them (POV-Ray 3.7).
#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

// light_group -> '{' { object | light_source | object-identifier | global_lights [b]
//                      | transform } '}'
void Evaluator::eval_light_group(const Block& b, ObjectDesc& d) {
  d.kind = ObjectDesc::Kind::Csg;
  d.op = CsgOp::Union;
  d.light_group = true;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Block && is_object_keyword(it.word)) {
      add_child(d, eval_object(*it.block), it.loc);
    } else if (it.kind == ItemKind::Expr) {  // a declared object, light or group, copied
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Object)
        throw_error(it.loc, std::string("expected an object identifier in 'light_group', found ") + kind_name(v.kind));
      auto copy = std::make_shared<ObjectDesc>(*v.object);
      copy->copied_group = copy->light_group;
      add_child(d, std::move(copy), it.loc);
    } else if (it.word == "global_lights") {
      d.global_lights = !it.has_arg || eval_float(*it.args[0]) != 0;
    } else if (is_transform_keyword(it.word)) {
      d.xf = d.xf.then(eval_transform(it));
    } else {
      not_allowed(it, "light_group");
    }
  });
}

}  // namespace pss
