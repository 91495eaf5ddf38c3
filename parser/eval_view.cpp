// camera { }, background { }, global_settings { }.
#include <cmath>
#include <optional>

#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

// camera -> '{' { perspective | orthographic | location v | look_at v | angle f | right v
//                 | up v | sky v | direction v | transform } '}'
// POV-Ray 3.5+ applies the items in a fixed order whatever the order written: right,
// direction, angle, up, sky, location, look_at, then the transforms in the order written.
Camera Evaluator::eval_camera(const Block& b) {
  Camera c;
  std::optional<Vec3> right, direction, up, sky, location, look_at;
  std::optional<double> angle;
  FileLoc angle_loc, look_at_loc;
  std::vector<Transform> xfs;
  auto fin = [&](const Item& it, const char* what) {
    return require_finite(eval_vec3(*it.args[0]), it.args[0]->loc, what);
  };
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (w == "perspective") c.type = Camera::Type::Perspective;
    else if (w == "orthographic") c.type = Camera::Type::Orthographic;
    else if (w == "location") location = fin(it, "camera location");
    else if (w == "look_at") {
      look_at = fin(it, "camera look_at");
      look_at_loc = it.loc;
    } else if (w == "angle") {
      angle = require_finite(eval_float(*it.args[0]), it.args[0]->loc, "camera angle");
      angle_loc = it.args[0]->loc;
    } else if (w == "right") right = fin(it, "camera right");
    else if (w == "up") up = fin(it, "camera up");
    else if (w == "sky") sky = fin(it, "camera sky");
    else if (w == "direction") direction = fin(it, "camera direction");
    else if (is_transform_keyword(w)) xfs.push_back(eval_transform(it));
    else not_allowed(it, "camera");
  });
  if (right) c.right = *right;
  if (direction) c.direction = *direction;
  if (angle) {  // orthographic cameras use it too, through the scaling below
    if (*angle <= 0 || *angle >= 180) throw_error(angle_loc, "camera angle must be between 0 and 180 degrees");
    c.direction = c.direction.normalized() * (0.5 * c.right.norm() / std::tan(*angle * kPi / 360.0));
  }
  if (up) c.up = *up;
  const Vec3 sky_v = sky ? *sky : Vec3::UnitY();
  if (location) c.location = *location;
  const Vec3 target = look_at ? *look_at : Vec3::UnitZ();
  if (look_at) {
    // New basis from look_at; every vector keeps its length and right its handedness.
    const double dlen = c.direction.norm(), ulen = c.up.norm(), rlen = c.right.norm();
    const double handedness = c.up.cross(c.direction).dot(c.right);
    const Vec3 d = target - c.location;
    if (d.norm() == 0) throw_error(look_at_loc, "camera look_at must differ from location");
    const Vec3 dn = d.normalized();
    Vec3 r = sky_v.cross(dn);
    if (r.norm() < 1e-10) {
      warn(look_at_loc, "camera look_at direction and sky are parallel; keeping the right vector");
      r = c.right;
    }
    r.normalize();
    c.direction = dn * dlen;
    c.up = dn.cross(r) * ulen;
    c.right = r * (handedness > 0 ? rlen : -rlen);
  }
  if (c.type == Camera::Type::Orthographic && (angle || (!up && !right))) {
    // The view matches the perspective view at the look_at plane.
    const double k = (target - c.location).norm() / c.direction.norm();
    if (k > 0) {
      c.right *= k;
      c.up *= k;
    }
  }
  for (const Transform& t : xfs) {
    c.location = t.point(c.location);
    c.direction = t.vector(c.direction);
    c.right = t.vector(c.right);
    c.up = t.vector(c.up);
  }
  return c;
}

// background -> '{' colour '}'
Color Evaluator::eval_background(const Block& b) {
  Color c;
  walk(b.items, [&](const Item& it) {
    if (it.kind != ItemKind::Expr) not_allowed(it, "background");
    c = eval_color(*it.args[0]);
  });
  return c;
}

// global_settings -> '{' { max_trace_level n | adc_bailout f | assumed_gamma f
//                          | ambient_light colour | noise_generator n } '}'
void Evaluator::eval_globals(const Block& b) {
  GlobalSettings& g = desc_.globals;
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (w == "max_trace_level") {
      const double n = eval_float(*it.args[0]);
      if (!(n >= 1 && n <= 256)) throw_error(it.args[0]->loc, "max_trace_level must be between 1 and 256");
      g.max_trace_level = static_cast<int>(n);
    } else if (w == "adc_bailout") {
      g.adc_bailout = require_finite(eval_float(*it.args[0]), it.args[0]->loc, "adc_bailout");
    } else if (w == "assumed_gamma") {
      const double ga = eval_float(*it.args[0]);
      if (!(ga > 0 && std::isfinite(ga))) throw_error(it.args[0]->loc, "assumed_gamma must be positive and finite");
      g.assumed_gamma = ga;
      assumed_gamma_given_ = true;
    } else if (w == "ambient_light") {
      g.ambient_light = require_finite(eval_rgb_or_float(*it.args[0]), it.args[0]->loc, "ambient_light");
    } else if (w == "noise_generator") {
      const double n = eval_float(*it.args[0]);
      if (n != 1 && n != 2 && n != 3) throw_error(it.args[0]->loc, "noise_generator must be 1, 2 or 3");
      noise_generator_ = static_cast<int>(n);
    } else if (w == "charset") {  // how text objects read strings; nothing else reads it
      const std::string& cs = it.args[0]->text;
      if (cs != "ascii" && cs != "utf8" && cs != "sys")
        throw_error(it.args[0]->loc, "charset must be ascii, utf8 or sys, found '" + cs + "'");
    } else {
      not_allowed(it, "global_settings");
    }
  });
}

}  // namespace pss
