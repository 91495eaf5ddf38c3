#include "core/texture/normal.h"

namespace pss {

std::shared_ptr<const Normal> Normal::transformed(const Transform& t) const {
  auto out = std::make_shared<Normal>(*this);
  out->pattern.modifiers().space = pattern.modifiers().space.then(t);
  for (auto& e : out->normals.entries) e.item = e.item->transformed(t);
  for (auto& e : out->list) e = e->transformed(t);
  return out;
}

}  // namespace pss
