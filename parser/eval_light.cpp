// light_source { }: point lights, spotlight, cylinder, parallel, area lights, looks_like,
// projected_through.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

// light_source -> '{' position [','] colour { modifier } '}'
// modifier -> spotlight | cylinder | parallel | point_at v | radius f | falloff f
//           | tightness f | fade_distance f | fade_power f | shadowless | looks_like { object }
//           | projected_through { object }
//           | area_light a1, a2, n1, n2 | adaptive n | jitter | circular | orient
//           | media_interaction [b] | media_attenuation [b] | area_illumination [b] | transform
std::shared_ptr<ObjectDesc> Evaluator::eval_light(const Block& b) {
  auto d = std::make_shared<ObjectDesc>();
  d->kind = ObjectDesc::Kind::Light;
  d->loc = b.loc;
  d->keyword = b.word;
  d->light.position = require_finite(eval_vec3(*b.positional[0]), b.positional[0]->loc, "light_source position");
  walk(b.items, [&](const Item& it) { light_item(*d, it); });
  Light& l = d->light;
  // POV-Ray's corrections of orient, with its warnings.
  if (l.orient && !l.circular) {
    warn(b.loc, "orient needs a circular area light: this one is made circular");
    l.circular = true;
  }
  if (l.orient && l.axis1.norm() != l.axis2.norm())
    warn(b.loc, "orient needs area light axes of equal length: only the first axis's length is used");
  if (l.kind == Light::Kind::Cylinder && !(l.falloff > 0))
    throw_error(b.loc, "a cylinder light needs a falloff greater than 0");
  return d;
}

void Evaluator::light_item(ObjectDesc& d, const Item& it) {
  Light& l = d.light;
  const std::string& w = it.word;
  auto number = [&](const char* what) {
    return require_finite(eval_float(*it.args[0]), it.args[0]->loc, std::string("light_source ") + what);
  };
  if (it.kind == ItemKind::Expr) {
    l.color = require_finite(eval_color(*it.args[0]).rgb, it.args[0]->loc,
                             "light_source colour");  // only rgb matters for a light
  } else if (w == "spotlight") {
    l.kind = Light::Kind::Spot;  // POV-Ray's spotlight defaults come with the keyword
    l.radius = 30, l.falloff = 45;
  } else if (w == "cylinder") {
    l.kind = Light::Kind::Cylinder;
    l.radius = 0.75, l.falloff = 1;
  } else if (w == "parallel") {
    l.parallel = true;
  } else if (w == "point_at") {
    l.point_at = require_finite(eval_vec3(*it.args[0]), it.args[0]->loc, "light_source point_at");
  } else if (w == "radius") {
    l.radius = number("radius");
  } else if (w == "falloff") {
    l.falloff = number("falloff");
  } else if (w == "tightness") {
    l.tightness = number("tightness");
  } else if (w == "fade_distance") {
    l.fade_distance = eval_float(*it.args[0]);
  } else if (w == "fade_power") {
    l.fade_power = eval_float(*it.args[0]);
  } else if (w == "shadowless") {
    l.shadowless = true;
  } else if (w == "looks_like") {
    // POV-Ray places the shape at the light's position and lets it cast no shadow.
    auto shape = std::make_shared<ObjectDesc>();
    shape->loc = it.loc;
    shape->keyword = "object";
    eval_object_ref(*it.block, *shape);
    shape->no_shadow = true;
    d.children.clear();
    add_child(d, std::move(shape), it.loc);
  } else if (w == "projected_through") {
    // Only its surfaces matter (POV-Ray drops its texture and interior); it is not in the scene.
    if (d.projected_through) throw_error(it.loc, "a light_source takes only one projected_through");
    auto through = std::make_shared<ObjectDesc>();
    through->loc = it.loc;
    through->keyword = "object";
    eval_object_ref(*it.block, *through);
    if (through->kind == ObjectDesc::Kind::Light) throw_error(it.loc, "projected_through needs an object, not a light_source");
    d.projected_through = std::move(through);
  } else if (w == "area_light") {
    area_light_item(l, it);
  } else if (w == "adaptive") {
    // An integer, at least 0; POV-Ray takes a negative value as 0 without a word.
    const double n = number("adaptive");
    if (n < 0) warn(it.args[0]->loc, "adaptive below 0 is taken as 0");
    l.adaptive = n >= Light::kFullGrid ? Light::kFullGrid : static_cast<int>(std::max(n, 0.0));
  } else if (w == "circular") {
    l.circular = true;
  } else if (w == "orient") {
    l.orient = true;
  } else if (w == "jitter") {
    l.jitter = true;
  } else if (w == "media_attenuation") {
    l.media_attenuation = !it.has_arg || eval_float(*it.args[0]) != 0;
  } else if (w == "media_interaction" || w == "area_illumination") {
    if (it.has_arg) eval_float(*it.args[0]);  // accepted: there is no media yet to interact with
    if (w == "area_illumination") warn(it.loc, "'area_illumination' is ignored (area lights light as a point)");
  } else if (is_transform_keyword(w)) {
    d.xf = d.xf.then(eval_transform(it));
  } else {
    not_allowed(it, "light_source");
  }
}

// area_light <axis1>, <axis2>, n1, n2
void Evaluator::area_light_item(Light& l, const Item& it) {
  l.axis1 = require_finite(eval_vec3(*it.args[0]), it.args[0]->loc, "area_light axis");
  l.axis2 = require_finite(eval_vec3(*it.args[1]), it.args[1]->loc, "area_light axis");
  // Sizes are truncated as in POV-Ray; the bound keeps the grid (n1*n2 shadow rays per
  // hit) affordable and the int conversion defined (NaN fails the test too).
  int sizes[2];
  for (int k = 0; k < 2; ++k) {
    const Expr& a = *it.args[static_cast<size_t>(2 + k)];
    const double n = eval_float(a);
    if (!(n >= 1 && n < 257)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%g", std::isnan(n) ? std::fabs(n) : n);  // "nan", not "-nan"
      throw_error(a.loc, std::string("area_light sizes must be finite numbers from 1 to 256, found ") + buf);
    }
    sizes[k] = static_cast<int>(n);
  }
  l.size1 = sizes[0];
  l.size2 = sizes[1];
}

}  // namespace pss
