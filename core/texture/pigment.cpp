#include "core/texture/pigment.h"

#include <algorithm>

namespace pss {

std::shared_ptr<const Pigment> Pigment::solid(const Color& c) {
  auto p = std::make_shared<Pigment>();
  p->color = c;
  return p;
}

Color Pigment::eval(const PatternPoint& at, ThreadContext& ctx) const {
  switch (kind) {
    case Kind::Solid:
      return color;
    case Kind::ColorMap: {
      const Color *lo, *hi;
      double w;
      colors.lookup(pattern.value(at, ctx), lo, hi, w);
      return w > 0 ? Color::mix(*lo, *hi, w) : *lo;
    }
    case Kind::PigmentMap: {
      const std::shared_ptr<const Pigment> *lo, *hi;
      double w;
      pigments.lookup(pattern.value(at, ctx), lo, hi, w);
      const Color a = (*lo)->eval(at, ctx);
      return w > 0 ? Color::mix(a, (*hi)->eval(at, ctx), w) : a;
    }
    case Kind::List:
      return list[static_cast<size_t>(pattern.index(at, ctx))]->eval(at, ctx);
    case Kind::Image:
      return image->lookup(pattern.pattern_point(at, ctx));
    case Kind::Average: {
      Color sum{RGB::Zero(), 0, 0};
      double total = 0;
      for (const auto& e : pigments.entries) {
        const Color c = e.item->eval(at, ctx);
        sum = {sum.rgb + e.value * c.rgb, sum.filter + e.value * c.filter, sum.transmit + e.value * c.transmit};
        total += e.value;
      }
      if (total <= 0) return sum;
      return {sum.rgb / total, sum.filter / total, sum.transmit / total};
    }
  }
  return color;
}

bool Pigment::opaque() const {
  auto clear = [](const Color& c) { return c.filter != 0 || c.transmit != 0; };
  switch (kind) {
    case Kind::Solid:
      return !clear(color);
    case Kind::ColorMap:
      return std::none_of(colors.entries.begin(), colors.entries.end(), [&](const auto& e) { return clear(e.item); });
    case Kind::PigmentMap:
    case Kind::Average:
      return std::all_of(pigments.entries.begin(), pigments.entries.end(), [](const auto& e) { return e.item->opaque(); });
    case Kind::List:
      return std::all_of(list.begin(), list.end(), [](const auto& e) { return e->opaque(); });
    case Kind::Image:
      return !image->clear_anywhere();
  }
  return false;
}

std::shared_ptr<const Pigment> Pigment::uv_mapped() const {
  auto out = std::make_shared<Pigment>(*this);
  out->pattern.modifiers().uv_mapping = true;
  for (auto& e : out->pigments.entries) e.item = e.item->uv_mapped();
  for (auto& e : out->list) e = e->uv_mapped();
  return out;
}

std::shared_ptr<const Pigment> Pigment::transformed(const Transform& t, bool by_object) const {
  auto out = std::make_shared<Pigment>(*this);
  if (kind == Kind::Solid) return out;
  if (!(by_object && pattern.modifiers().uv_mapping)) out->pattern.modifiers().space = pattern.modifiers().space.then(t);
  for (auto& e : out->pigments.entries) e.item = e.item->transformed(t, by_object);
  for (auto& e : out->list) e = e->transformed(t, by_object);
  return out;
}

}  // namespace pss
