// texture { }: plain (pigment, normal, finish), a pattern with a texture_map or a list
// pattern's texture entries, average; layers (texture { A } texture { B }); material { };
// #default; and how an object's texture is edited by pigment/normal/finish.
#include "core/texture/patterns/patterns.h"
#include "parser/evaluator.h"
#include "parser/texture/pattern_build.h"
#include "parser/texture/pattern_registry.h"

namespace pss {

std::shared_ptr<const Texture> Evaluator::plain_black_texture() {
  auto t = std::make_shared<Texture>();
  t->pigment = std::make_shared<Pigment>();  // POV-Ray's default pigment is black
  return t;
}

namespace {

// The layers of a texture, bottom first (a plain or pattern texture is one layer).
void append_layers(const std::shared_ptr<const Texture>& t, std::vector<std::shared_ptr<const Texture>>& out) {
  if (t->kind == Texture::Kind::Layered) out.insert(out.end(), t->list.begin(), t->list.end());
  else out.push_back(t);
}

}  // namespace

// texture -> '{' [Identifier] { pigment | normal | finish | pattern [entries] | texture_map |
//            average | pattern-modifier | transform } '}'
std::shared_ptr<const Texture> Evaluator::eval_texture(const Block& b, std::shared_ptr<const Texture> start) {
  auto cur = std::make_shared<Texture>(start ? *start : *default_texture_);
  PatternBuild pb(*this, "texture");
  pb.start_from(cur->pattern);
  bool map = cur->kind == Texture::Kind::Map, average = false;
  FileLoc average_loc = b.loc;
  // What pigment, normal and finish edit: the texture, or a layered one's top layer (POV-Ray
  // edits the head of its layer list, the top: measured, the lower layers keep their finish).
  auto plain = [&](const Item& it) -> Texture& {
    if (cur->kind == Texture::Kind::Layered && !cur->list.empty() && cur->list.back()->kind == Texture::Kind::Plain) {
      auto top = std::make_shared<Texture>(*cur->list.back());
      cur->list.back() = top;
      return *top;
    }
    if (cur->kind != Texture::Kind::Plain)
      throw_error(it.loc, "'" + it.word + "' cannot edit a texture made of other textures (a pattern)");
    return *cur;
  };
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (it.kind == ItemKind::Expr) {
      const Value v = pb.value(it);
      if (v.kind != ValueKind::Texture)
        throw_error(it.loc, std::string("expected a texture identifier, found ") + kind_name(v.kind));
      *cur = *v.texture;
      pb.start_from(cur->pattern);
      map = cur->kind == Texture::Kind::Map;
      average = false;
    } else if (w == "pigment" && it.kind == ItemKind::Block) {
      Texture& t = plain(it);
      t.pigment = eval_pigment(*it.block, t.pigment);
    } else if (w == "normal") {
      Texture& t = plain(it);
      t.normal = eval_normal(*it.block, t.normal);
    } else if (w == "finish") {
      Texture& t = plain(it);
      t.finish = *eval_finish(*it.block, t.finish);
    } else if (pb.take(it)) {
      if (pb.pattern_item() != &it) return;
      map = average = false;
      cur->list.clear();
      for (const Item& e : it.body) cur->list.push_back(eval_texture(*e.block, nullptr));
    } else if (w == "image_pattern" || w == "pigment_pattern") {
      pb.set_function(w == "image_pattern" ? make_image_pattern(eval_image(*it.block, ImageUse::ImagePattern))
                                           : make_pigment_pattern(eval_pigment(*it.block, nullptr)));
      map = average = false;
      cur->list.clear();
    } else if (w == "object") {
      std::vector<const Item*> entries;
      pb.set_function(eval_object_pattern(it, "texture", entries));
      if (entries.size() != 2) throw_error(it.loc, "the object pattern of a texture needs two 'texture { }' entries");
      map = average = false;
      cur->list.clear();
      for (const Item* e : entries) cur->list.push_back(eval_texture(*e->block, nullptr));
    } else if (w == "material_map") {
      cur->list = eval_material_map(*it.block, pb);
      map = average = false;
    } else if (w == "tiles") {
      cur->list = eval_tiles(*it.block);
      pb.set_pattern(*find_pattern("checker"), it);
      map = average = false;
    } else if (w == "texture_map") {
      cur->textures = eval_map(*it.block).textures;
      map = true;
    } else if (w == "average") {
      average = true;
      average_loc = it.loc;
    } else if (is_transform_keyword(w)) {
      const Transform t = eval_transform(it);
      *cur = *cur->transformed(t);
      pb.transform(t);
    } else {
      not_allowed(it, "texture");
    }
  });
  // texture { uv_mapping ... }: the texture's pigment and normal are uv-mapped too.
  const bool uv = pb.modifiers().uv_mapping;
  if (!pb.has_pattern() && !average) {
    if (map) throw_error(b.loc, "a texture_map needs a pattern");
    return uv ? std::const_pointer_cast<Texture>(cur->uv_mapped()) : cur;
  }
  if (average) {  // the weighted mean of the texture_map's textures, each lit on its own
    if (!map || cur->textures.entries.empty())
      throw_error(average_loc, "'average' needs a texture_map (the textures and their weights)");
    cur->kind = Texture::Kind::Average;
    return uv ? std::const_pointer_cast<Texture>(cur->uv_mapped()) : cur;
  }
  cur->pattern = pb.build();
  if (uv) cur = std::const_pointer_cast<Texture>(cur->uv_mapped());
  if (map) {
    if (cur->textures.entries.empty()) throw_error(b.loc, "the texture_map has no entries");
    cur->kind = Texture::Kind::Map;
  } else if (cur->pattern.is_list()) {
    if (cur->list.empty()) throw_error(b.loc, "a list pattern in a texture needs its 'texture { }' entries");
    while (cur->list.size() < static_cast<size_t>(cur->pattern.list_size())) cur->list.push_back(default_texture_);
    cur->kind = Texture::Kind::List;
  } else {
    throw_error(b.loc, "a pattern in a texture needs a texture_map");
  }
  return cur;
}

// material_map -> '{' image-file { map_type | once | interpolate | texture | transform } '}':
// a transform moves the image and the textures given before it.
std::vector<std::shared_ptr<const Texture>> Evaluator::eval_material_map(const Block& b, PatternBuild& pb) {
  auto image = eval_image(b, ImageUse::MaterialMap);
  std::vector<std::shared_ptr<const Texture>> textures;
  Transform moved;
  walk(b.items, [&](const Item& it) {
    if (it.word == "texture" && it.kind == ItemKind::Block) {
      textures.push_back(eval_texture(*it.block, nullptr));
    } else if (is_transform_keyword(it.word)) {
      const Transform t = eval_transform(it);
      for (auto& e : textures) e = e->transformed(t);
      moved = moved.then(t);
    }
  });
  if (textures.empty()) throw_error(b.loc, "a material_map needs its textures (one 'texture { }' per index)");
  pb.set_function(make_material_map_pattern(image, static_cast<int>(textures.size())));
  pb.transform(moved);
  return textures;
}

// tiles -> '{' texture { texture } tile2 texture { texture } '}': a checker whose first entry
// is the textures after tile2 (measured: tiles { A tile2 B } = checker texture { B } texture { A }),
// each side's textures layered.
std::vector<std::shared_ptr<const Texture>> Evaluator::eval_tiles(const Block& b) {
  std::vector<const Block*> sides[2];
  bool second = false;
  walk(b.items, [&](const Item& it) {
    if (it.word == "tile2") {
      if (second) throw_error(it.loc, "'tiles' takes one 'tile2'");
      second = true;
    } else if (it.word == "texture" && it.kind == ItemKind::Block) {
      sides[second ? 1 : 0].push_back(it.block.get());
    } else {
      not_allowed(it, "tiles");
    }
  });
  if (sides[0].empty() || sides[1].empty())
    throw_error(b.loc, "'tiles' needs a texture, 'tile2' and another texture");
  return {eval_layers(sides[1]), eval_layers(sides[0])};
}

std::shared_ptr<const Texture> Evaluator::eval_layers(const std::vector<const Block*>& blocks) {
  if (blocks.size() == 1) return eval_texture(*blocks[0], nullptr);
  auto layered = std::make_shared<Texture>();
  layered->kind = Texture::Kind::Layered;
  for (const Block* b : blocks) append_layers(eval_texture(*b, nullptr), layered->list);
  return layered;
}

// material -> '{' [Identifier] { texture | interior | interior_texture | transform } '}'
std::shared_ptr<const MaterialDesc> Evaluator::eval_material(const Block& b) {
  auto m = std::make_shared<MaterialDesc>();
  walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Material)
        throw_error(it.loc, std::string("expected a material identifier, found ") + kind_name(v.kind));
      *m = *v.material;
    } else if (w == "texture") {
      // Several textures in a row are layers, as in an object.
      auto t = eval_texture(*it.block, nullptr);
      if (m->texture) {
        auto layered = std::make_shared<Texture>();
        layered->kind = Texture::Kind::Layered;
        append_layers(m->texture, layered->list);
        append_layers(t, layered->list);
        t = layered;
      }
      m->texture = t;
    } else if (w == "interior_texture") {
      m->interior_texture = eval_texture(*it.block, nullptr);
    } else if (w == "interior") {
      m->interior = eval_interior(*it.block, m->interior ? *m->interior : Interior{});
    } else if (is_transform_keyword(w)) {
      const Transform t = eval_transform(it);
      if (m->texture) m->texture = m->texture->transformed(t);
      if (m->interior_texture) m->interior_texture = m->interior_texture->transformed(t);
    } else {
      not_allowed(it, "material");
    }
  });
  return m;
}

// #default { texture | pigment | finish | normal }: what later ones start from.
void Evaluator::eval_default(const Block& b) {
  walk(b.items, [&](const Item& it) {
    auto def = std::make_shared<Texture>(*default_texture_);
    const std::string& w = it.word;
    if (w == "texture") {
      auto t = eval_texture(*it.block, default_texture_);
      if (t->kind != Texture::Kind::Plain)
        throw_error(it.loc, "the #default texture must be a plain texture (pigment, normal, finish)");
      def = std::make_shared<Texture>(*t);
    } else if (w == "pigment") {
      def->pigment = eval_pigment(*it.block, def->pigment);
    } else if (w == "normal") {
      def->normal = eval_normal(*it.block, def->normal);
    } else if (w == "finish") {
      def->finish = *eval_finish(*it.block, def->finish);
    } else {
      not_allowed(it, "#default");
    }
    default_texture_ = def;
  });
}

std::shared_ptr<Texture> Evaluator::editable_top(ObjectDesc& d) {
  if (!d.texture) {
    auto t = std::make_shared<Texture>(*default_texture_);
    d.texture = t;
    return t;
  }
  std::shared_ptr<Texture> out;
  if (d.texture->kind == Texture::Kind::Layered) {
    auto layered = std::make_shared<Texture>(*d.texture);
    if (layered->list.back()->kind == Texture::Kind::Plain) {
      out = std::make_shared<Texture>(*layered->list.back());
      layered->list.back() = out;
    } else {
      out = std::make_shared<Texture>(*default_texture_);
      layered->list.push_back(out);
    }
    d.texture = layered;
    return out;
  }
  if (d.texture->kind == Texture::Kind::Plain) {
    out = std::make_shared<Texture>(*d.texture);
    d.texture = out;
    return out;
  }
  // A pattern texture cannot take a pigment of its own: a new plain layer goes over it.
  auto layered = std::make_shared<Texture>();
  layered->kind = Texture::Kind::Layered;
  layered->list.push_back(d.texture);
  out = std::make_shared<Texture>(*default_texture_);
  layered->list.push_back(out);
  d.texture = layered;
  return out;
}

}  // namespace pss
