#include "core/texture/texture.h"

#include <algorithm>

namespace pss {

bool Texture::opaque() const {
  auto all_opaque = [](const auto& range, auto get) {
    return std::all_of(range.begin(), range.end(), [&](const auto& e) { return get(e)->opaque(); });
  };
  switch (kind) {
    case Kind::Plain:
      return !pigment || pigment->opaque();
    case Kind::Map:
    case Kind::Average:
      return all_opaque(textures.entries, [](const auto& e) { return e.item; });
    case Kind::List:
      return all_opaque(list, [](const auto& e) { return e; });
    case Kind::Layered:  // light passes only through a point where every layer lets it through
      return std::any_of(list.begin(), list.end(), [](const auto& e) { return e->opaque(); });
  }
  return false;
}

std::shared_ptr<const Texture> Texture::uv_mapped() const {
  auto out = std::make_shared<Texture>(*this);
  if (pigment) out->pigment = pigment->uv_mapped();
  if (normal) out->normal = normal->uv_mapped();
  out->pattern.modifiers().uv_mapping = true;
  for (auto& e : out->textures.entries) e.item = e.item->uv_mapped();
  for (auto& e : out->list) e = e->uv_mapped();
  return out;
}

std::shared_ptr<const Texture> Texture::transformed(const Transform& t, bool by_object) const {
  auto out = std::make_shared<Texture>(*this);
  if (pigment) out->pigment = pigment->transformed(t, by_object);
  if (normal) out->normal = normal->transformed(t, by_object);
  if (!(by_object && pattern.modifiers().uv_mapping)) out->pattern.modifiers().space = pattern.modifiers().space.then(t);
  for (auto& e : out->textures.entries) e.item = e.item->transformed(t, by_object);
  for (auto& e : out->list) e = e->transformed(t, by_object);
  return out;
}

}  // namespace pss
