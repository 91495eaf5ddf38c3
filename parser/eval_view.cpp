// camera { }, background { }, global_settings { }.
#include <cmath>
#include <optional>

#include "core/cameras/registry.h"
#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

// What a camera body says, before POV-Ray's fixed order resolves it.
struct Evaluator::CameraItems {
  std::optional<Vec3> right, direction, up, sky, location, look_at;
  std::optional<double> angle, v_angle;
  FileLoc angle_loc, look_at_loc;
};

// camera -> '{' [Name { transform }] | { projection | mesh_camera { } | location v | look_at v | angle f [, f]
//                 | right v | up v | sky v | direction v | aperture f | focal_point v
//                 | blur_samples [n,] n | confidence f | variance f | normal { } | transform } '}'
// POV-Ray 3.5+ applies the items in a fixed order whatever the order written: right,
// direction, angle, up, sky, location, look_at, then the transforms in the order written. A
// declared camera takes only transforms (POV-Ray: the rest is resolved already).
Camera Evaluator::eval_camera(const Block& b) {
  Camera c;
  CameraItems items;
  std::vector<Transform> xfs;
  bool first = true, from_name = false;
  FileLoc mesh_loc;
  auto fin = [&](const Item& it, const char* what) {
    return require_finite(eval_vec3(*it.args[0]), it.args[0]->loc, what);
  };
  walk(b.items, [&](const Item& it) {
    const bool was_first = first;
    first = false;
    const std::string& w = it.word;
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (!was_first || v.kind != ValueKind::Camera) not_allowed(it, "camera");
      c = *v.camera;
      from_name = true;
      return;
    }
    if (is_transform_keyword(w)) return xfs.push_back(eval_transform(it));
    if (from_name) throw_error(it.loc, "'" + w + "' cannot follow a declared camera (only transforms can)");
    if (const CameraType* t = find_camera_type(w)) {
      if (t->takes_number) {
        const double n = eval_float(*it.args[0]);
        t = find_camera_type(w, static_cast<int>(n));
        if (!t || n != std::floor(n)) throw_error(it.args[0]->loc, "camera '" + w + "' takes a type of 1, 2, 3 or 4");
      }
      c.type = t->type;
      c.mesh = nullptr;  // the last projection given wins, as in POV-Ray
    } else if (w == "mesh_camera" && it.kind == ItemKind::Block) {
      c.mesh = eval_mesh_camera(*it.block);
      mesh_loc = it.loc;
    } else if (w == "location") items.location = fin(it, "camera location");
    else if (w == "look_at") {
      items.look_at = fin(it, "camera look_at");
      items.look_at_loc = it.loc;
    } else if (w == "angle") {
      if (it.args.empty()) throw_error(it.loc, "expected a number after 'angle'");
      items.angle = require_finite(eval_float(*it.args[0]), it.args[0]->loc, "camera angle");
      items.angle_loc = it.args[0]->loc;
      if (it.args.size() > 1)
        items.v_angle = require_finite(eval_float(*it.args[1]), it.args[1]->loc, "camera angle");
    } else if (w == "right") items.right = fin(it, "camera right");
    else if (w == "up") items.up = fin(it, "camera up");
    else if (w == "sky") items.sky = fin(it, "camera sky");
    else if (w == "direction") items.direction = fin(it, "camera direction");
    else if (w == "normal" && it.kind == ItemKind::Block) c.normal = eval_normal(*it.block, nullptr);
    else eval_focal_blur_item(c, it);
  });
  if (c.mesh && !from_name) check_mesh_camera(c, items, mesh_loc);
  if (!from_name) resolve_camera(c, items);
  for (const Transform& t : xfs) {
    c.location = t.point(c.location);
    c.direction = t.vector(c.direction);
    c.right = t.vector(c.right);
    c.up = t.vector(c.up);
    c.focal_point = t.point(c.focal_point);
  }
  return c;
}

// aperture f | focal_point v | blur_samples [min,] max | confidence f | variance f
void Evaluator::eval_focal_blur_item(Camera& c, const Item& it) {
  const std::string& w = it.word;
  const FileLoc& at = it.args.empty() ? it.loc : it.args[0]->loc;
  if (w == "aperture") {
    c.aperture = require_finite(eval_float(*it.args[0]), at, "camera aperture");
    if (c.aperture < 0) throw_error(at, "camera aperture must not be negative");
  } else if (w == "focal_point") {
    c.focal_point = require_finite(eval_vec3(*it.args[0]), at, "camera focal_point");
  } else if (w == "blur_samples") {
    if (it.args.empty()) throw_error(it.loc, "expected a number after 'blur_samples'");
    std::vector<int> n;
    for (const ExprPtr& e : it.args) {
      const double v = eval_float(*e);
      if (!(v >= 1 && v <= 4096)) throw_error(e->loc, "blur_samples must be between 1 and 4096");
      n.push_back(static_cast<int>(v));
    }
    c.blur_samples = n.back();
    c.blur_samples_min = n.size() > 1 ? n[0] : 0;
    if (c.blur_samples_min > c.blur_samples)
      throw_error(it.args[0]->loc, "blur_samples: the minimum must not exceed the maximum");
  } else if (w == "confidence") {
    c.confidence = eval_float(*it.args[0]);
    if (!(c.confidence >= 0 && c.confidence < 1)) throw_error(at, "camera confidence must be at least 0 and less than 1");
  } else if (w == "variance") {
    c.variance = eval_float(*it.args[0]);
    if (!(c.variance >= 0 && c.variance <= 1)) throw_error(at, "camera variance must be between 0 and 1");
    if (c.variance == 1) c.variance = 1.0 / 128;  // POV-Ray: 1 means the default
  } else {
    not_allowed(it, "camera");
  }
}

// What a mesh camera refuses: angle (POV-Ray: not a mesh camera modifier) and focal blur
// (POV-Ray's lens samples would index its meshes).
void Evaluator::check_mesh_camera(const Camera& c, const CameraItems& items, const FileLoc& at) {
  if (items.angle) throw_error(items.angle_loc, "a mesh_camera takes no 'angle' (its meshes give the view)");
  if (c.focal_blur()) throw_error(at, "a mesh_camera takes no focal blur (aperture with blur_samples)");
}

void Evaluator::resolve_camera(Camera& c, const CameraItems& items) {
  const AngleRule rule = camera_type(c.type).angle_rule;
  if (items.right) c.right = *items.right;
  if (items.direction) c.direction = *items.direction;
  if (items.angle) {
    const double a = *items.angle;
    if (rule == AngleRule::DirectionLength) {  // orthographic cameras use it too, through the scaling below
      if (a <= 0 || a >= 180) throw_error(items.angle_loc, "camera angle must be between 0 and 180 degrees");
      c.direction = c.direction.normalized() * (0.5 * c.right.norm() / std::tan(a * kPi / 360.0));
    } else {
      if (a <= 0 || a > 360) throw_error(items.angle_loc, "camera angle must be between 0 and 360 degrees");
      c.angle = a;
      c.v_angle = items.v_angle ? *items.v_angle : a / 2;
    }
  }
  else if (rule == AngleRule::TwoAngles) {  // spherical: all round by default
    c.angle = 360;
    c.v_angle = 180;
  }
  if (items.up) c.up = *items.up;
  const Vec3 sky_v = items.sky ? *items.sky : Vec3::UnitY();
  if (items.location) c.location = *items.location;
  const Vec3 target = items.look_at ? *items.look_at : Vec3::UnitZ();
  if (items.look_at) {
    // New basis from look_at; every vector keeps its length and right its handedness.
    const double dlen = c.direction.norm(), ulen = c.up.norm(), rlen = c.right.norm();
    const double handedness = c.up.cross(c.direction).dot(c.right);
    const Vec3 d = target - c.location;
    if (d.norm() == 0) throw_error(items.look_at_loc, "camera look_at must differ from location");
    const Vec3 dn = d.normalized();
    Vec3 r = sky_v.cross(dn);
    if (r.norm() < 1e-10) {
      warn(items.look_at_loc, "camera look_at direction and sky are parallel; keeping the right vector");
      r = c.right;
    }
    r.normalize();
    c.direction = dn * dlen;
    c.up = dn.cross(r) * ulen;
    c.right = r * (handedness > 0 ? rlen : -rlen);
  }
  if (c.type == Camera::Type::Orthographic && (items.angle || (!items.up && !items.right))) {
    // The view matches the perspective view at the look_at plane.
    const double k = (target - c.location).norm() / c.direction.norm();
    if (k > 0) {
      c.right *= k;
      c.up *= k;
    }
  }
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
//                          | ambient_light colour | noise_generator n | charset w
//                          | hf_gray_16 [b] | number_of_waves n | irid_wavelength colour } '}'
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
    } else if (w == "hf_gray_16") {  // POV-Ray 3.7 ignores it with a warning (measured)
      if (it.has_arg) eval_float(*it.args[0]);
      warn(it.loc, "'hf_gray_16' is ignored (POV-Ray 3.7 takes grey output from its command line, +FNg)");
    } else if (w == "number_of_waves") {
      // POV-Ray takes a count below 1 as 1, with a warning; past kMaxWaves we refuse it
      // (each centre costs every lookup of the pattern).
      constexpr double kMaxWaves = 1000;
      const double n = std::trunc(require_finite(eval_float(*it.args[0]), it.args[0]->loc, "number_of_waves"));
      if (n > kMaxWaves) throw_error(it.args[0]->loc, "number_of_waves must be at most 1000");
      if (n < 1) warn(it.args[0]->loc, "number_of_waves must be greater than 0; 1 is used");
      number_of_waves_ = n < 1 ? 1 : static_cast<int>(n);
    } else if (w == "irid_wavelength") {  // only rgb matters (POV-Ray ignores filter and transmit)
      const RGB wl = require_finite(eval_rgb_or_float(*it.args[0]), it.args[0]->loc, "irid_wavelength");
      // irid divides by it; POV-Ray blackens a channel of wavelength 0 without a word.
      if ((wl == 0).any()) throw_error(it.args[0]->loc, "irid_wavelength must have no component equal to 0");
      g.irid_wavelength = wl;
    } else {
      not_allowed(it, "global_settings");
    }
  });
}

}  // namespace pss
