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

// reflection -> '{' [min [',']] max { fresnel [b] | falloff f | exponent e | metallic [m] } '}'
void Evaluator::eval_reflection(const Block& b, Finish& f) {
  int colours = 0;
  auto number = [&](const Expr& e) { return require_finite(eval_float(e), e.loc, "reflection value"); };
  walk(b.items, [&](const Item& r) {
    if (r.kind == ItemKind::Expr) {
      if (++colours > 2) throw_error(r.loc, "reflection takes at most two colours (minimum, maximum)");
      const RGB c = require_finite(eval_rgb_or_float(*r.args[0]), r.args[0]->loc, "reflection colour");
      if (colours == 2) f.reflection_min = f.reflection;  // the first was the minimum
      f.reflection = c;
    } else if (r.word == "fresnel") {
      f.reflection_fresnel = !r.has_arg || eval_float(*r.args[0]) != 0;
    } else if (r.word == "falloff") {
      f.reflection_falloff = number(*r.args[0]);
    } else if (r.word == "exponent") {
      const double e = number(*r.args[0]);
      if (e <= 0) throw_error(r.args[0]->loc, "reflection exponent must be positive");
      f.reflection_exponent = e;
    } else if (r.word == "metallic") {
      f.reflection_metallic = r.has_arg ? number(*r.args[0]) : 1.0;
    } else {
      not_allowed(r, "reflection");
    }
  });
  if (colours == 0) throw_error(b.loc, "reflection { } needs a reflection colour");
  // One colour is the reflection at every angle, or with fresnel the maximum over a minimum
  // of 0 (POV-Ray: `reflection { 1 fresnel }` facing an ior 1.5 surface reflects 0.04).
  f.reflection_variable = colours == 2 || f.reflection_fresnel;
  if (colours == 1) f.reflection_min = RGB::Zero();
}

// irid -> '{' amount { thickness t | turbulence t } '}'
void Evaluator::eval_irid(const Block& b, Finish& f) {
  bool amount = false;
  walk(b.items, [&](const Item& r) {
    if (r.kind != ItemKind::Expr && r.word != "thickness" && r.word != "turbulence") not_allowed(r, "irid");
    const double v = require_finite(eval_float(*r.args[0]), r.args[0]->loc, "irid value");
    if (r.kind == ItemKind::Expr) {
      if (amount) throw_error(r.loc, "irid takes one amount");
      f.irid = v;
      amount = true;
    } else if (r.word == "thickness") {
      f.irid_thickness = v;
    } else {
      f.irid_turbulence = v;
    }
  });
  if (!amount) throw_error(b.loc, "irid { } needs an amount");
}

// finish -> '{' [Identifier] { ambient | diffuse [albedo] a [, b] | brilliance | phong [albedo]
//   | phong_size | specular [albedo] | roughness | reflection | reflection_exponent | metallic
//   | emission | crand | conserve_energy | irid } '}'
std::shared_ptr<const Finish> Evaluator::eval_finish(const Block& b, const Finish& start) {
  auto f = std::make_shared<Finish>(start);
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    auto number = [&](size_t i) { return require_finite(eval_float(*it.args[i]), it.args[i]->loc, w); };
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Finish)
        throw_error(it.loc, std::string("expected a finish identifier, found ") + kind_name(v.kind));
      *f = *v.finish;
    } else if (w == "ambient") {
      f->ambient = eval_rgb_or_float(*it.args[0]);
    } else if (w == "diffuse") {
      f->diffuse = number(0);
      f->diffuse_albedo = it.has_arg;
      if (it.args.size() > 1) f->diffuse_back = number(1);
    } else if (w == "brilliance") {
      f->brilliance = eval_float(*it.args[0]);
    } else if (w == "phong") {
      f->phong = number(0);
      f->phong_albedo = it.has_arg;
    } else if (w == "phong_size") {
      f->phong_size = eval_float(*it.args[0]);
    } else if (w == "specular") {
      f->specular = number(0);
      f->specular_albedo = it.has_arg;
    } else if (w == "roughness") {
      const double r = eval_float(*it.args[0]);
      if (r <= 0) throw_error(it.args[0]->loc, "roughness must be positive");
      f->roughness = r;
    } else if (w == "metallic") {
      f->metallic = it.has_arg ? eval_float(*it.args[0]) : 1.0;
    } else if (w == "emission") {
      f->emission = eval_rgb_or_float(*it.args[0]);
    } else if (w == "reflection") {
      if (it.block) {
        eval_reflection(*it.block, *f);
      } else {
        f->reflection = eval_rgb_or_float(*it.args[0]);
        f->reflection_variable = false;
      }
    } else if (w == "reflection_exponent") {
      const double e = number(0);
      if (e <= 0) throw_error(it.args[0]->loc, "reflection_exponent must be positive");
      f->reflection_exponent = e;
    } else if (w == "crand") {
      const double c = number(0);
      if (c < 0) throw_error(it.args[0]->loc, "crand must not be negative");
      f->crand = c;
    } else if (w == "conserve_energy") {
      f->conserve_energy = true;  // POV-Ray 3.7 takes no value here (`conserve_energy on` is an error)
    } else if (w == "irid") {
      eval_irid(*it.block, *f);
    } else {
      not_allowed(it, "finish");
    }
  });
  return f;
}

// interior -> '{' [Identifier] { ior | fade_distance | fade_power | fade_color | dispersion
//   | dispersion_samples | caustics } '}'
std::shared_ptr<const Interior> Evaluator::eval_interior(const Block& b, const Interior& start) {
  auto in = std::make_shared<Interior>(start);
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    auto number = [&]() { return require_finite(eval_float(*it.args[0]), it.args[0]->loc, w); };
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Interior)
        throw_error(it.loc, std::string("expected an interior identifier, found ") + kind_name(v.kind));
      *in = *v.interior;
    } else if (w == "ior") {
      const double ior = require_finite(eval_float(*it.args[0]), it.args[0]->loc, "ior");
      if (ior <= 0) throw_error(it.args[0]->loc, "ior must be positive");
      in->ior = ior;
    } else if (w == "fade_distance") {
      in->fade_distance = number();
    } else if (w == "fade_power") {
      const double p = number();
      if (p < 0) throw_error(it.args[0]->loc, "fade_power must not be negative");
      in->fade_power = p;
    } else if (w == "fade_color" || w == "fade_colour") {
      in->fade_color = require_finite(eval_rgb_or_float(*it.args[0]), it.args[0]->loc, w);
    } else if (w == "dispersion") {
      const double d = number();
      if (d <= 0) throw_error(it.args[0]->loc, "dispersion must be positive");
      in->dispersion = d;
    } else if (w == "dispersion_samples") {
      const double n = number();
      if (n < 2 || n > 100) throw_error(it.args[0]->loc, "dispersion_samples must be between 2 and 100");
      in->dispersion_samples = static_cast<int>(n);
    } else if (w == "caustics") {
      in->caustics = number();
    } else {
      not_allowed(it, "interior");
    }
  });
  return in;
}

}  // namespace pss
