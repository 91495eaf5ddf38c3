// pigment { }: a colour, an identifier, or a pattern (any of the pattern registry) through a
// colour map, a pigment map, or a list pattern's entries; average; the shared pattern
// modifiers; transforms, which move what the body has given so far (map entries too).
#include "core/texture/patterns/patterns.h"
#include "parser/evaluator.h"
#include "parser/texture/pattern_build.h"

namespace pss {

namespace {

// POV-Ray's colour map when a continuous pattern has none: the pattern's own (registry
// default_map), else black at 0 to white at 1 (measured: `pigment { gradient x }` reads back
// as a linear grey ramp, 0 to 255).
BlendMap<Color> default_color_map(const PatternEntry* e) {
  BlendMap<Color> m;
  if (e && !e->default_map.empty()) {
    for (const auto& d : e->default_map)
      m.entries.push_back({d.value, Color{RGB(d.r, d.g, d.b), d.filter, d.transmit}});
    return m;
  }
  m.entries.push_back({0.0, Color{RGB::Zero(), 0, 0}});
  m.entries.push_back({1.0, Color{RGB::Ones(), 0, 0}});
  return m;
}

std::vector<std::shared_ptr<const Pigment>> default_list(const PatternEntry& e) {
  std::vector<std::shared_ptr<const Pigment>> out;
  for (const auto& rgb : e.default_list)
    out.push_back(Pigment::solid(Color{RGB(rgb.at(0), rgb.at(1), rgb.at(2)), 0, 0}));
  return out;
}

}  // namespace

// pigment -> '{' [colour | Identifier] [pattern [entries]] { pattern-modifier | color_map |
//            pigment_map | quick_color | average | transform } '}'
std::shared_ptr<const Pigment> Evaluator::eval_pigment(const Block& b, std::shared_ptr<const Pigment> start) {
  auto cur = std::make_shared<Pigment>(start ? *start : *default_texture_->pigment);
  PatternBuild pb(*this, "pigment");
  pb.start_from(cur->pattern);
  // Which map the body gave last (a map the identifier had counts too).
  auto map_of = [](const Pigment& p) {
    const bool is_map = p.kind == Pigment::Kind::ColorMap || p.kind == Pigment::Kind::PigmentMap ||
                        p.kind == Pigment::Kind::Image;
    return is_map ? p.kind : Pigment::Kind::Solid;
  };
  Pigment::Kind map = map_of(*cur);
  bool average = cur->kind == Pigment::Kind::Average;
  FileLoc average_loc = b.loc;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Expr) {
      const Value v = pb.value(it);
      *cur = v.kind == ValueKind::Pigment ? *v.pigment : *Pigment::solid(to_color(v, it.loc));
      pb.start_from(cur->pattern);
      map = map_of(*cur);
      average = false;
    } else if (pb.take(it)) {
      if (pb.pattern_item() != &it) return;
      map = Pigment::Kind::Solid;
      average = false;
      cur->list.clear();
      if (pb.entry()->default_list.empty()) return;
      cur->list = default_list(*pb.entry());
      for (size_t i = 0; i < it.body.size(); ++i) {
        const Item& e = it.body[i];
        if (e.kind == ItemKind::Block) {
          cur->list[i] = eval_pigment(*e.block, nullptr);
        } else {
          const Value v = eval(*e.args[0]);
          cur->list[i] = v.kind == ValueKind::Pigment ? v.pigment : Pigment::solid(to_color(v, e.loc));
        }
      }
    } else if (it.word == "color_map" || it.word == "colour_map" || it.word == "pigment_map") {
      // POV-Ray: "Cannot use color_map with this pattern type" (checker, hexagon, ...).
      if (pb.entry() && !pb.entry()->default_list.empty())
        throw_error(it.loc, "'" + it.word + "' cannot be used with the list pattern '" + pb.entry()->keyword +
                                "' (its entries follow the pattern keyword)");
      MapValue m = eval_map(*it.block);
      const bool colours = it.word != "pigment_map";
      if (colours) cur->colors = std::move(m.colors);
      else cur->pigments = std::move(m.pigments);
      map = colours ? Pigment::Kind::ColorMap : Pigment::Kind::PigmentMap;
    } else if (it.word == "image_map" || it.word == "image_pattern") {
      const bool image_map = it.word == "image_map";
      auto image = eval_image(*it.block, image_map ? ImageUse::ImageMap : ImageUse::ImagePattern);
      pb.set_function(make_image_pattern(image));
      cur->image = image_map ? image : nullptr;
      map = image_map ? Pigment::Kind::Image : Pigment::Kind::Solid;
      average = false;
      cur->list.clear();
    } else if (it.word == "pigment_pattern") {
      pb.set_function(make_pigment_pattern(eval_pigment(*it.block, nullptr)));
      cur->image = nullptr;
      map = Pigment::Kind::Solid;
      average = false;
      cur->list.clear();
    } else if (it.word == "object") {
      std::vector<const Item*> entries;
      pb.set_function(eval_object_pattern(it, "pigment", entries));
      cur->image = nullptr;
      map = Pigment::Kind::Solid;
      average = false;
      // POV-Ray's entries when none are written (measured): blue outside, green inside.
      cur->list = {Pigment::solid(Color{RGB(0, 0, 1), 0, 0}), Pigment::solid(Color{RGB(0, 1, 0), 0, 0})};
      for (size_t i = 0; i < entries.size(); ++i) {
        const Item& e = *entries[i];
        if (e.kind == ItemKind::Block) {
          cur->list[i] = eval_pigment(*e.block, nullptr);
        } else {
          const Value v = eval(*e.args[0]);
          cur->list[i] = v.kind == ValueKind::Pigment ? v.pigment : Pigment::solid(to_color(v, e.loc));
        }
      }
    } else if (it.word == "quick_color" || it.word == "quick_colour") {
      eval_color(*it.args[0]);  // for POV-Ray's quick previews; nothing to do here
    } else if (it.word == "average") {
      average = true;
      average_loc = it.loc;
    } else if (is_transform_keyword(it.word)) {
      // The pattern (pb) and the entries given so far move; later entries do not.
      const Transform t = eval_transform(it);
      pb.transform(t);
      for (auto& e : cur->pigments.entries) e.item = e.item->transformed(t);
      for (auto& e : cur->list) e = e->transformed(t);
    } else {
      not_allowed(it, "pigment");
    }
  });
  if (average) {
    if (cur->pigments.entries.empty())
      throw_error(average_loc, "'average' needs a pigment_map (the pigments and their weights)");
    cur->kind = Pigment::Kind::Average;
    cur->pattern = pb.build();
    return cur;
  }
  if (!pb.has_pattern()) {
    if (map != Pigment::Kind::Solid && cur->kind == Pigment::Kind::Solid)
      warn(b.loc, "pigment type unspecified or not first: its colour_map or pigment_map is ignored");
    if (cur->kind != Pigment::Kind::Solid) cur->pattern = pb.build();
    return cur;
  }
  cur->pattern = pb.build();
  if (cur->pattern.modifiers().uv_mapping) {  // the entries are mapped as their parent
    for (auto& e : cur->pigments.entries) e.item = e.item->uv_mapped();
    for (auto& e : cur->list) e = e->uv_mapped();
  }
  if (map != Pigment::Kind::Solid) cur->kind = map;
  else if (cur->pattern.is_list() && !cur->list.empty()) cur->kind = Pigment::Kind::List;
  else cur->kind = Pigment::Kind::ColorMap;
  // Every entry the pattern can pick exists (a registry default list shorter than the
  // pattern's count would leave some out).
  if (cur->kind == Pigment::Kind::List)
    while (cur->list.size() < static_cast<size_t>(cur->pattern.list_size())) cur->list.push_back(default_texture_->pigment);
  if (cur->kind == Pigment::Kind::ColorMap && cur->colors.entries.empty())
    cur->colors = default_color_map(pb.entry());
  if (cur->kind == Pigment::Kind::PigmentMap && cur->pigments.entries.empty())
    throw_error(b.loc, "the pigment_map has no entries");
  return cur;
}

}  // namespace pss
