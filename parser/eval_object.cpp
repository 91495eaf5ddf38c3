// Objects: primitives (arguments per the shape registry), CSG, object { Name }, light_source,
// and the modifiers they share (transforms, texture, interior, flags).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "parser/evaluator.h"
#include "parser/grammar.h"
#include "parser/shapes/eval_mesh.h"

namespace pss {

namespace {
constexpr int kMaxCsgDepth = 256;  // 1000 overflowed the 8 MB stack in the builder under ASan
}  // namespace

Transform Evaluator::to_transform(const Value& v, const FileLoc& loc) {
  if (v.kind != ValueKind::Transform)
    throw_error(loc, std::string("expected a transform identifier, found ") + kind_name(v.kind));
  return *v.transform;
}

// transform { translate .. rotate .. Identifier transform { } .. [inverse] }: POV-Ray inverts
// the whole block when it holds `inverse`, wherever the word stands.
Transform Evaluator::eval_transform_block(const Block& b) {
  Transform t;
  bool inverse = false;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Expr) t = t.then(to_transform(eval(*it.args[0]), it.loc));
    else if (it.word == "inverse") inverse = true;
    else if (is_transform_keyword(it.word)) t = t.then(eval_transform(it));
    else not_allowed(it, "transform");
  });
  return inverse ? Transform(t.inverse_matrix(), t.matrix()) : t;
}

Transform Evaluator::eval_transform(const Item& it) {
  if (it.word == "transform") {  // transform Identifier | transform { ... }
    if (it.block) return eval_transform_block(*it.block);
    return to_transform(eval(*it.args[0]), it.args[0]->loc);
  }
  const Expr& arg = *it.args[0];
  try {
    const std::string what = "'" + it.word + "' value";
    if (it.word == "translate") return Transform::translate(require_finite(eval_vec3(arg), arg.loc, what));
    if (it.word == "rotate") return Transform::rotate(require_finite(eval_vec3(arg), arg.loc, what));
    if (it.word == "scale") {
      Vec3 s = require_finite(eval_vec3(arg), arg.loc, what);
      // POV-Ray turns a zero scale component into 1 with a warning rather than failing.
      for (int i = 0; i < 3; ++i)
        if (s[i] == 0) {
          warn(arg.loc, "scale by 0 changed to 1");
          s[i] = 1;
        }
      return Transform::scale(s);
    }
    // matrix <12 values>
    const Value v = eval(arg);
    if (v.kind != ValueKind::Vector || v.v.size() != 12)
      throw_error(arg.loc, "'matrix' needs 12 values");
    for (double x : v.v) require_finite(x, arg.loc, what);
    return Transform::from_pov_matrix(v.v.data());
  } catch (const std::invalid_argument& e) {
    throw_error(arg.loc, std::string("'") + it.word + "': " + e.what());
  }
}

void Evaluator::apply_transform(ObjectDesc& d, const Transform& t) {
  d.xf = d.xf.then(t);
  if (d.texture) d.texture = transformed(d.texture, t);
  if (d.interior_texture) d.interior_texture = transformed(d.interior_texture, t);
  for (auto& s : d.surface_textures)
    if (s) s = transformed(s, t);
}

// modifier -> transform | texture | pigment | normal | finish | material | interior
//           | interior_texture | no_shadow | hollow | inverse | no_image | no_reflection
//           | double_illuminate | no_radiosity
void Evaluator::object_modifier(ObjectDesc& d, const Item& it, const std::string& owner) {
  const std::string& w = it.word;
  if (is_transform_keyword(w)) {
    apply_transform(d, eval_transform(it));
  } else if (w == "texture") {
    std::shared_ptr<const Texture> t = eval_texture(*it.block, nullptr);
    add_texture_layer(d, std::exchange(d.uv_mapping_next, false) ? t->uv_mapped() : t);
  } else if (w == "pigment" || w == "finish" || w == "normal") {
    // Edits the object's top texture layer, creating one from the #default if needed.
    std::shared_ptr<Texture> top = editable_top(d);
    if (w == "pigment") top->pigment = eval_pigment(*it.block, top->pigment);
    else if (w == "normal") top->normal = eval_normal(*it.block, top->normal);
    else top->finish = *eval_finish(*it.block, top->finish);
    if (w != "finish" && std::exchange(d.uv_mapping_next, false)) {
      if (w == "pigment") top->pigment = top->pigment->uv_mapped();
      else if (top->normal) top->normal = top->normal->uv_mapped();
    }
  } else if (w == "uv_mapping") {
    d.uv_mapping_next = true;
    d.uv_mapping_loc = it.loc;
  } else if (w == "material") {
    const std::shared_ptr<const MaterialDesc> m = eval_material(*it.block);
    if (m->texture) add_texture_layer(d, m->texture);
    if (m->interior_texture) d.interior_texture = m->interior_texture;
    if (m->interior) d.interior = m->interior;
  } else if (w == "interior_texture") {
    d.interior_texture = eval_texture(*it.block, nullptr);
  } else if (w == "interior") {
    d.interior = eval_interior(*it.block, d.interior ? *d.interior : Interior{});
  } else if (w == "no_shadow") {
    d.no_shadow = true;
  } else if (w == "hollow") {
    d.hollow = it.has_arg ? eval_float(*it.args[0]) != 0 : true;
  } else if (w == "no_image") {
    d.visibility.no_image = it.has_arg ? eval_float(*it.args[0]) != 0 : true;
  } else if (w == "no_reflection") {
    d.visibility.no_reflection = it.has_arg ? eval_float(*it.args[0]) != 0 : true;
  } else if (w == "double_illuminate") {
    d.visibility.double_illuminate = it.has_arg ? eval_float(*it.args[0]) != 0 : true;
  } else if (w == "no_radiosity") {
    // Accepted: pssray has no radiosity rays to hide the object from.
    if (it.has_arg) eval_float(*it.args[0]);
  } else if (w == "inverse") {
    d.inverse = !d.inverse;
  } else if (w == "sturm") {
    // object { Quartic sturm }: accepted anywhere, as POV-Ray does; our polynomial root finder
    // always brackets every sign change, so there is nothing to switch.
  } else if (w == "clipped_by" || w == "bounded_by") {
    clip_or_bound(d, it);
  } else {
    not_allowed(it, owner);
  }
}

// clipped_by { objects } | bounded_by { objects }; `clipped_by { bounded_by }` and
// `bounded_by { clipped_by }` reuse the other's objects.
void Evaluator::clip_or_bound(ObjectDesc& d, const Item& it) {
  const bool clip = it.word == "clipped_by";
  std::vector<std::shared_ptr<const ObjectDesc>>& list = clip ? d.clipped_by : d.bounded_by;
  list.clear();
  const Transform undo = d.xf.inverse();
  walk(it.block->items, [&](const Item& sub) {
    if (sub.kind == ItemKind::Keyword) {  // the other modifier's objects
      list = clip ? d.bounded_by : d.clipped_by;
      return;
    }
    if (!(sub.kind == ItemKind::Block && is_object_keyword(sub.word)) || sub.word == "light_source")
      throw_error(sub.loc, "'" + it.word + "' holds objects, found '" + sub.word + "'");
    std::shared_ptr<ObjectDesc> o = eval_object(*sub.block);
    o->xf = o->xf.then(undo);
    if (o->depth >= kMaxCsgDepth)
      throw_error(sub.loc, "CSG nested deeper than " + std::to_string(kMaxCsgDepth) + " levels");
    d.depth = std::max(d.depth, o->depth + 1);
    d.parts += o->parts;
    list.push_back(std::move(o));
  });
  if (list.empty()) throw_error(it.loc, "'" + it.word + "' needs at least one object");
  if (!clip && d.kind == ObjectDesc::Kind::Shape && !d.shape->takes_bounded_by)
    warn(it.loc, std::string("unnecessary bounding object removed (as POV-Ray does for a ") + d.shape->keyword + ")");
}

// POV-Ray layers every texture given to an object over the one it has (several texture { }
// in a row, or object { Textured texture { } }).
void Evaluator::add_texture_layer(ObjectDesc& d, std::shared_ptr<const Texture> t) {
  if (!d.texture) {
    d.texture = std::move(t);
    return;
  }
  auto layered = std::make_shared<Texture>();
  layered->kind = Texture::Kind::Layered;
  for (const auto* tex : {&d.texture, &t}) {
    if ((*tex)->kind == Texture::Kind::Layered) layered->list.insert(layered->list.end(), (*tex)->list.begin(), (*tex)->list.end());
    else layered->list.push_back(*tex);
  }
  d.texture = layered;
}

std::shared_ptr<ObjectDesc> Evaluator::eval_object(const Block& b) {
  if (b.word == "light_source") return eval_light(b);
  auto d = std::make_shared<ObjectDesc>();
  d->loc = b.loc;
  d->keyword = b.word;
  if (b.word == "blob") {
    eval_blob(b, *d);
  } else if (b.word == "height_field") {
    eval_height_field(b, *d);
  } else if (const ShapeEntry* entry = find_shape(b.word)) {
    eval_shape(b, *entry, *d);
  } else if (b.word == "object") {
    eval_object_ref(b, *d);
  } else if (is_mesh_keyword(b.word)) {
    eval_mesh_object(*this, b, *d);
  } else if (b.word == "light_group") {
    eval_light_group(b, *d);
  } else {  // union | merge | intersection | difference
    d->kind = ObjectDesc::Kind::Csg;
    d->op = b.word == "merge" ? CsgOp::Merge : b.word == "union" ? CsgOp::Union : CsgOp::Intersection;
    d->difference = b.word == "difference";
    walk(b.items, [&](const Item& it) {
      if (it.kind == ItemKind::Block && is_object_keyword(it.word)) {
        add_child(*d, eval_object(*it.block), it.loc);
        return;
      }
      object_modifier(*d, it, b.word);
    });
    warn_patch_in_intersection(*d);
  }
  // POV-Ray refuses a uv_mapping that nothing follows (measured).
  if (d->uv_mapping_next) throw_error(d->uv_mapping_loc, "'uv_mapping' must be followed by a texture, pigment or normal");
  return d;
}

// A primitive: positional arguments and keywords in the types its registry entry declares.
void Evaluator::eval_shape(const Block& b, const ShapeEntry& entry, ObjectDesc& d) {
  d.kind = ObjectDesc::Kind::Shape;
  d.shape = &entry;
  auto args = std::make_shared<ShapeValues>();
  for (size_t i = 0; i < b.positional.size(); ++i) {
    // A Values list (the last entry) holds the rest of the values.
    const PositionalArg& a = entry.positional[std::min(i, entry.positional.size() - 1)];
    const Expr& e = *b.positional[i];
    if (a.optional_keyword[0] != '\0') {
      args->numbers[a.optional_keyword] = eval_float(e);
      continue;
    }
    switch (a.type) {
      case ArgType::Float:
        args->positional.push_back(Value::number(eval_float(e)));
        break;
      case ArgType::Vector: {
        const Vec3 v = eval_vec3(e);
        args->positional.push_back(Value::vec({v.x(), v.y(), v.z()}));
        break;
      }
      case ArgType::String:
        args->positional.push_back(Value::string(eval_string(e)));
        break;
      case ArgType::Coefficients:
        args->positional.push_back(eval_coefficients(e));
        break;
      case ArgType::Values:
        args->positional.push_back(eval_shape_value(e));
        break;
      case ArgType::Function:
        args->positional.push_back(eval_function_arg(e, b.word, i));
        break;
    }
    args->positional_locs.push_back(e.loc);
  }
  walk(b.items, [&](const Item& it) {
    if (shape_keyword_value(it, entry, *args)) return;
    if (it.kind == ItemKind::Keyword)
      if (const KeywordArg* k = entry.find_keyword(it.word)) {
        if (k->type == KeywordType::Flag) args->flags.insert(it.word);
        else if (k->type == KeywordType::Word) args->words[it.word] = it.args[0]->text;
        else args->numbers[it.word] = eval_float(*it.args[0]);
        return;
      }
    object_modifier(d, it, b.word);
  });
  d.args = args;
}

// POV-Ray 3.7 warns of a parametric (a "patch object": a surface, nothing inside) in an
// intersection or a difference ("Patch objects not allowed in intersection") and renders
// it there as a surface of which only the nearest hit counts (core/shapes/implicit/parametric.h).
void Evaluator::warn_patch_in_intersection(const ObjectDesc& d) {
  if (d.op != CsgOp::Intersection) return;
  for (const auto& c : d.children)
    if (c->keyword == "parametric")
      warn(c->loc, "a parametric is a surface, not a solid: in an intersection or difference only its nearest "
                   "hit counts (POV-Ray: \"Patch objects not allowed in intersection\")");
}

// One value of a shape's Values list: a finite number or vector (a colour is neither).
Value Evaluator::eval_shape_value(const Expr& e) {
  Value v = eval(e);
  if (v.kind != ValueKind::Float && v.kind != ValueKind::Vector)
    throw_error(e.loc, std::string("expected a number or a vector, found ") + kind_name(v.kind));
  for (double c : v.v)
    if (!std::isfinite(c)) throw_error(e.loc, "values must be finite");
  return v;
}

// object { Identifier | object-statement  modifiers }: a copy, then modified.
void Evaluator::eval_object_ref(const Block& b, ObjectDesc& d) {
  bool have = false;
  if (!b.positional.empty()) {
    const Value v = eval(*b.positional[0]);
    if (v.kind != ValueKind::Object)
      throw_error(b.positional[0]->loc, std::string("expected an object identifier, found ") + kind_name(v.kind));
    d = *v.object;
    d.copied_group = d.light_group;
    have = true;
  }
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Block && is_object_keyword(it.word)) {
      if (have) throw_error(it.loc, "'object' holds only one object");
      d = *eval_object(*it.block);
      have = true;
      return;
    }
    if (!have) throw_error(it.loc, "expected an object identifier or an object first in 'object'");
    object_modifier(d, it, "object");
  });
  if (!have) throw_error(b.loc, "'object' needs an object identifier or an object");
}

// CSG nests through the builder, the render objects and every ray's traversal, each level a
// stack frame, so its depth is bounded; copies multiply, so the objects they make are counted.
void Evaluator::add_child(ObjectDesc& parent, std::shared_ptr<const ObjectDesc> child, const FileLoc& loc) {
  if (child->depth >= kMaxCsgDepth)
    throw_error(parent.loc, "CSG nested deeper than " + std::to_string(kMaxCsgDepth) +
                                " levels (to collect objects in a loop, put the loop inside one union)");
  parent.depth = std::max(parent.depth, child->depth + 1);
  parent.parts += child->parts;
  if (parent.parts > options_.max_objects)
    throw_error(loc, "'" + parent.keyword + "' would hold more than " + std::to_string(options_.max_objects) +
                         " objects (primitives, CSG and lights, each copy counted)");
  parent.children.push_back(std::move(child));
}

}  // namespace pss
