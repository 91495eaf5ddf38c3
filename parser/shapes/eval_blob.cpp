// blob { threshold t  sphere { c, r, s mods }  cylinder { a, b, r, s mods }  component s, r, c
//        hierarchy [b]  sturm [b]  modifiers }: the core blob (core/shapes/implicit/blob.h),
// built here because its components carry transforms and textures of their own.
#include "core/shapes/implicit/blob.h"
#include "parser/evaluator.h"

namespace pss {

// One sphere { } or cylinder { } of a blob; its texture (null: none) goes to *texture.
BlobComponent Evaluator::eval_blob_component(const Block& b, std::shared_ptr<const Texture>* texture) {
  BlobComponent c;
  c.cylinder = b.word == "cylinder";
  size_t i = 0;
  auto next_vector = [&] { return require_finite(eval_vec3(*b.positional.at(i++)), b.loc, "a blob component's point"); };
  auto next_float = [&] { return eval_float(*b.positional.at(i++)); };
  c.a = next_vector();
  if (c.cylinder) c.b = next_vector();
  c.radius = next_float();
  c.strength = next_float();
  ObjectDesc own;  // the component's transforms and texture
  walk(b.items, [&](const Item& it) {
    const bool allowed = is_transform_keyword(it.word) || it.word == "texture" || it.word == "pigment" ||
                         it.word == "normal" || it.word == "finish";
    if (!allowed) throw_error(it.loc, "'" + it.word + "' is not allowed in a blob's " + b.word);
    object_modifier(own, it, b.word);
  });
  c.xf = own.xf;
  *texture = own.texture;
  return c;
}

void Evaluator::eval_blob(const Block& b, ObjectDesc& d) {
  d.kind = ObjectDesc::Kind::Shape;
  d.shape = find_shape("blob");
  BlobParams params;
  std::vector<std::shared_ptr<const Texture>> textures;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Keyword && it.word == "threshold") {
      params.threshold = eval_float(*it.args[0]);
    } else if (it.kind == ItemKind::Keyword && (it.word == "hierarchy" || it.word == "sturm")) {
      // Accepted: every blob has its bounds, and its quartics are always solved exactly.
      if (it.has_arg) eval_float(*it.args[0]);
    } else if (it.kind == ItemKind::Keyword && it.word == "component") {  // component s, r, <c>
      BlobComponent c;
      c.strength = eval_float(*it.args[0]);
      c.radius = eval_float(*it.args[1]);
      c.a = require_finite(eval_vec3(*it.args[2]), it.args[2]->loc, "a blob component's centre");
      params.components.push_back(c);
      textures.emplace_back();
    } else if (it.kind == ItemKind::Block && (it.word == "sphere" || it.word == "cylinder")) {
      if (params.components.size() >= kMaxBlobComponents)
        throw_error(it.loc, "blob: more than " + std::to_string(kMaxBlobComponents) + " components");
      textures.emplace_back();
      params.components.push_back(eval_blob_component(*it.block, &textures.back()));
    } else {
      object_modifier(d, it, "blob");
    }
  });
  auto args = std::make_shared<ShapeValues>();
  try {
    args->built = make_blob(params);
  } catch (const ShapeError& e) {
    throw_error(b.loc, e.what());
  }
  // Per-component textures: the texture of the component whose field is strongest at a hit
  // (the crossing's surface_id); components without one use the blob's.
  bool any = false;
  for (const auto& t : textures) any = any || t;
  if (any) d.surface_textures = textures;
  d.args = args;
}

}  // namespace pss
