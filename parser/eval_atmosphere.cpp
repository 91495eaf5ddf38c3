// sky_sphere { } and fog { }: POV-Ray 3.7's atmosphere statements (core/atmosphere/).
#include <algorithm>
#include <cmath>

#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

// sky_sphere -> '{' [Name] { pigment { } | emission colour | transform } '}'
std::shared_ptr<const SkySphere> Evaluator::eval_sky_sphere(const Block& b) {
  auto sky = std::make_shared<SkySphere>();
  bool first = true;
  walk(b.items, [&](const Item& it) {
    const bool was_first = first;
    first = false;
    const std::string& w = it.word;
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (!was_first || v.kind != ValueKind::SkySphere) not_allowed(it, "sky_sphere");
      *sky = *v.sky;
    } else if (w == "pigment") {
      sky->pigments.push_back(eval_pigment(*it.block, nullptr));
    } else if (w == "emission") {
      sky->emission = require_finite(eval_rgb_or_float(*it.args[0]), it.args[0]->loc, "sky_sphere emission");
    } else if (is_transform_keyword(w)) {
      sky->xf = sky->xf.then(eval_transform(it));
    } else {
      not_allowed(it, "sky_sphere");
    }
  });
  if (sky->pigments.empty()) throw_error(b.loc, "sky_sphere needs at least one pigment");
  sky->legacy_layers = version_ < 3.7;
  return sky;
}

// fog -> '{' [Name] { colour | distance f | f | fog_type 1|2 | fog_offset f | fog_alt f | up v
//                   | turbulence v | turb_depth f | octaves n | omega f | lambda f
//                   | transform } '}'
Fog Evaluator::eval_fog(const Block& b) {
  Fog f;
  f.noise_generator = noise_generator_;
  bool first = true;
  walk(b.items, [&](const Item& it) {
    const bool was_first = first;
    first = false;
    if (it.kind != ItemKind::Expr) return fog_item(f, it);
    const Value v = eval(*it.args[0]);
    if (v.kind == ValueKind::Fog && was_first) f = *v.fog;
    else if (v.kind == ValueKind::Float) f.distance = require_finite(v.v[0], it.loc, "fog distance");
    else f.color = to_color(v, it.loc);  // POV-Ray: a bare float is the distance
  });
  if (f.type == Fog::Type::Ground && f.alt == 0)
    throw_error(b.loc, "ground fog (fog_type 2) needs a fog_alt other than 0");
  const double n = f.up.norm();
  if (!(n > 0) || !std::isfinite(n)) throw_error(b.loc, "fog up vector must not be zero");
  f.up /= n;
  return f;
}

void Evaluator::fog_item(Fog& f, const Item& it) {
  const std::string& w = it.word;
  if (is_transform_keyword(w)) {
    // POV-Ray turns the up vector (a translation cannot move it) and the turbulence.
    const Transform t = eval_transform(it);
    f.up = t.vector(f.up);
    f.xf = f.xf.then(t);
    return;
  }
  const FileLoc& at = it.args[0]->loc;
  if (w == "fog_type") {
    const double n = eval_float(*it.args[0]);
    if (n != 1 && n != 2) throw_error(at, "fog_type must be 1 (constant) or 2 (ground fog)");
    f.type = n == 2 ? Fog::Type::Ground : Fog::Type::Constant;
  } else if (w == "distance") {
    f.distance = require_finite(eval_float(*it.args[0]), at, "fog distance");
  } else if (w == "fog_offset") {
    f.offset = require_finite(eval_float(*it.args[0]), at, "fog_offset");
  } else if (w == "fog_alt") {
    f.alt = require_finite(eval_float(*it.args[0]), at, "fog_alt");
  } else if (w == "up") {
    f.up = require_finite(eval_vec3(*it.args[0]), at, "fog up");
  } else if (w == "turbulence") {
    f.turbulent = true;
    f.turbulence.amount = require_finite(eval_vec3(*it.args[0]), at, "fog turbulence");
  } else if (w == "turb_depth") {
    f.turb_depth = require_finite(eval_float(*it.args[0]), at, "fog turb_depth");
  } else if (w == "octaves") {
    // POV-Ray clamps the octaves of a fog's turbulence to 1..10.
    const double n = require_finite(eval_float(*it.args[0]), at, "fog octaves");
    f.turbulence.octaves = static_cast<int>(std::clamp(n, 1.0, 10.0));
  } else if (w == "omega") {
    f.turbulence.omega = require_finite(eval_float(*it.args[0]), at, "fog omega");
  } else if (w == "lambda") {
    f.turbulence.lambda = require_finite(eval_float(*it.args[0]), at, "fog lambda");
  } else {
    not_allowed(it, "fog");
  }
}

}  // namespace pss

namespace pss {

// rainbow -> '{' { direction v | angle f | width f | distance f | color_map { } | jitter f
//                | up v | arc_angle f | falloff_angle f } '}'
Rainbow Evaluator::eval_rainbow(const Block& b) {
  Rainbow r;
  Vec3 direction = Vec3::Zero(), up = Vec3::UnitY();
  double arc = 360, falloff = 360;  // the full circle (the docs table says 180; measured)
  FileLoc arc_loc = b.loc, falloff_loc = b.loc;
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (w == "color_map" || w == "colour_map") return void(r.colors = eval_map(*it.block).colors);
    if (it.kind != ItemKind::Keyword) not_allowed(it, "rainbow");
    const FileLoc& at = it.args[0]->loc;
    const std::string what = "rainbow " + w;
    if (w == "direction") direction = require_finite(eval_vec3(*it.args[0]), at, what);
    else if (w == "up") up = require_finite(eval_vec3(*it.args[0]), at, what);
    else {
      const double v = require_finite(eval_float(*it.args[0]), at, what);
      if (w == "angle") r.angle = v * kPi / 180;
      else if (w == "width") r.width = v * kPi / 180;
      else if (w == "distance") r.distance = v;
      else if (w == "jitter") r.jitter = v;
      else if (w == "arc_angle") arc = v, arc_loc = at;
      else falloff = v, falloff_loc = at;
    }
  });
  if (arc < 0 || arc > 360) throw_error(arc_loc, "rainbow arc_angle must be between 0 and 360 degrees");
  if (falloff < 0 || falloff > 360) throw_error(falloff_loc, "rainbow falloff_angle must be between 0 and 360 degrees");
  if (falloff > arc) throw_error(falloff_loc, "rainbow falloff_angle must not exceed arc_angle");
  if (r.colors.entries.empty()) throw_error(b.loc, "rainbow needs a color_map");
  if (direction.norm() == 0) throw_error(b.loc, "rainbow needs a direction other than 0");
  if (up.norm() == 0) throw_error(b.loc, "rainbow up vector must not be zero");
  r.angle -= r.width / 2;  // the arc is centred on `angle` (r3_4 "Rainbow")
  r.antisolar = direction.normalized();
  if (std::abs(1 - std::abs(up.normalized().dot(r.antisolar))) < 1e-10)
    throw_error(b.loc, "rainbow up and direction vectors must not be parallel");
  // POV-Ray makes up perpendicular to the direction.
  r.right = up.cross(r.antisolar).normalized();
  r.up = r.antisolar.cross(r.right).normalized();
  r.arc_half = arc * kPi / 360;
  r.falloff_half = falloff * kPi / 360;
  return r;
}

}  // namespace pss
