// finish { } and interior { }: POV-Ray's finish and interior keywords. Each body starts from
// a given value (an identifier or the object's current one) and edits it.
#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

RGB Evaluator::eval_rgb_or_float(const Expr& e) {
  const Value v = eval(e);
  if (v.kind == ValueKind::Float) return RGB::Constant(v.v[0]);
  return to_color(v, e.loc).rgb;
}

// finish -> '{' [Identifier] { ambient | diffuse | brilliance | phong | phong_size | specular
//                              | roughness | reflection | metallic | emission } '}'
std::shared_ptr<const Finish> Evaluator::eval_finish(const Block& b, const Finish& start) {
  auto f = std::make_shared<Finish>(start);
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Finish)
        throw_error(it.loc, std::string("expected a finish identifier, found ") + kind_name(v.kind));
      *f = *v.finish;
    } else if (w == "ambient") {
      f->ambient = eval_rgb_or_float(*it.args[0]);
    } else if (w == "diffuse") {
      f->diffuse = eval_float(*it.args[0]);
    } else if (w == "brilliance") {
      f->brilliance = eval_float(*it.args[0]);
    } else if (w == "phong") {
      f->phong = eval_float(*it.args[0]);
    } else if (w == "phong_size") {
      f->phong_size = eval_float(*it.args[0]);
    } else if (w == "specular") {
      f->specular = eval_float(*it.args[0]);
    } else if (w == "roughness") {
      const double r = eval_float(*it.args[0]);
      if (r <= 0) throw_error(it.args[0]->loc, "roughness must be positive");
      f->roughness = r;
    } else if (w == "metallic") {
      f->metallic = it.has_arg ? eval_float(*it.args[0]) : 1.0;
    } else if (w == "emission") {
      f->emission = eval_rgb_or_float(*it.args[0]);
    } else if (w == "reflection") {
      if (!it.block) {
        f->reflection = eval_rgb_or_float(*it.args[0]);
        return;
      }
      int colours = 0;
      walk(it.block->items, [&](const Item& r) {
        if (r.kind == ItemKind::Expr) {
          if (++colours > 1)
            throw_error(r.loc, "variable reflection (a minimum and a maximum) is not supported");
          f->reflection = eval_rgb_or_float(*r.args[0]);
        } else if (r.word == "metallic") {
          warn(r.loc, "'metallic' inside 'reflection' is ignored");
        } else {
          not_allowed(r, "reflection");
        }
      });
    } else {
      not_allowed(it, "finish");
    }
  });
  return f;
}

// interior -> '{' [Identifier] { ior f } '}'
std::shared_ptr<const Interior> Evaluator::eval_interior(const Block& b, const Interior& start) {
  auto in = std::make_shared<Interior>(start);
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Interior)
        throw_error(it.loc, std::string("expected an interior identifier, found ") + kind_name(v.kind));
      *in = *v.interior;
    } else if (it.word == "ior") {
      const double ior = require_finite(eval_float(*it.args[0]), it.args[0]->loc, "ior");
      if (ior <= 0) throw_error(it.args[0]->loc, "ior must be positive");
      in->ior = ior;
    } else {
      not_allowed(it, "interior");
    }
  });
  return in;
}

}  // namespace pss
