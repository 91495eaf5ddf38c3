// Maps: color_map (colour_map), pigment_map, normal_map, slope_map, texture_map, with
// [value item] entries (color_map also takes the old [value1, value2 colour1 colour2] form),
// or a declared map of the same kind. At most 256 entries (POV-Ray's limit); sorted by value.
#include <algorithm>

#include "parser/evaluator.h"

namespace pss {

namespace {

constexpr size_t kMaxMapEntries = 256;

ValueKind map_kind(const std::string& word) {
  if (word == "pigment_map") return ValueKind::PigmentMap;
  if (word == "normal_map") return ValueKind::NormalMap;
  if (word == "slope_map") return ValueKind::SlopeMap;
  if (word == "texture_map") return ValueKind::TextureMap;
  return ValueKind::ColorMap;
}

template <class T>
void sort_entries(BlendMap<T>& m) {
  std::stable_sort(m.entries.begin(), m.entries.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
}

size_t entry_count(const MapValue& m) {
  return m.colors.entries.size() + m.pigments.entries.size() + m.normals.entries.size() +
         m.slopes.entries.size() + m.textures.entries.size();
}

}  // namespace

MapValue Evaluator::eval_map(const Block& b) {
  const ValueKind kind = map_kind(b.word);
  MapValue out;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::MapEntry) {
      eval_map_entry(it, b.word, out);
      if (entry_count(out) > kMaxMapEntries)
        throw_error(it.loc, "'" + b.word + "' has more than " + std::to_string(kMaxMapEntries) + " entries");
      return;
    }
    if (it.kind != ItemKind::Expr) not_allowed(it, b.word);
    const Value v = eval(*it.args[0]);
    if (v.kind == ValueKind::Float || v.kind == ValueKind::Vector || v.kind == ValueKind::Color)
      throw_error(it.loc, "expected '[' to begin a '" + b.word + "' entry, found " + kind_name(v.kind));
    if (v.kind != kind)
      throw_error(it.loc, std::string("expected ") + kind_name(kind) + " identifier or '[' entries in '" + b.word +
                              "', found " + kind_name(v.kind));
    out = *v.map;
  });
  sort_entries(out.colors), sort_entries(out.pigments), sort_entries(out.normals);
  sort_entries(out.slopes), sort_entries(out.textures);
  return out;
}

// entry -> '[' value colour ']' | '[' value1 [','] value2 colour1 colour2 ']'   (color_map)
//        | '[' value [','] <height, slope> ']'                               (slope_map)
void Evaluator::eval_map_entry(const Item& entry, const std::string& map, MapValue& out) {
  const ValueKind kind = map_kind(map);
  if (kind != ValueKind::ColorMap && kind != ValueKind::SlopeMap) return eval_body_entry(entry, map, out);
  const std::vector<Item>& parts = entry.body;
  auto value_of = [&](const Item& p) {
    if (p.kind != ItemKind::Expr)
      throw_error(p.loc, "the value of a '" + map + "' entry must be a float, found '" + p.word + " { }'");
    const Value v = eval(*p.args[0]);
    if (v.kind != ValueKind::Float)
      throw_error(p.loc, "the value of a '" + map + "' entry must be a float, found " + kind_name(v.kind));
    return require_finite(v.v[0], p.loc, "the entry's value");
  };
  const bool old_form = kind == ValueKind::ColorMap && parts.size() == 4;
  if (parts.size() != 2 && !old_form)
    throw_error(entry.loc, "a '" + map + "' entry is [value " + (kind == ValueKind::SlopeMap ? "<height, slope>" : "colour") + "]" +
                               (kind == ValueKind::ColorMap ? " or [value1, value2 colour1 colour2]" : "") +
                               ", found " + std::to_string(parts.size()) + " part" + (parts.size() == 1 ? "" : "s"));
  const double value = value_of(parts[0]);
  if (kind == ValueKind::SlopeMap) {
    const Item& item = parts[1];
    if (item.kind != ItemKind::Expr)
      throw_error(item.loc, "'" + item.word + " { }' is not allowed in a 'slope_map' entry (a <height, slope> vector is required)");
    const Value v = eval(*item.args[0]);
    if (v.kind != ValueKind::Vector || v.v.size() < 2)
      throw_error(item.loc, "a 'slope_map' entry needs a <height, slope> vector, found " + std::string(kind_name(v.kind)));
    out.slopes.entries.push_back({value, Eigen::Vector2d(v.v[0], v.v[1])});
    return;
  }
  auto colour = [&](const Item& p) {
    if (p.kind != ItemKind::Expr)
      throw_error(p.loc, "'" + p.word + " { }' is not allowed in a '" + map +
                             "' entry (a colour is required; pigments go in a pigment_map)");
    const Value v = eval(*p.args[0]);
    if (v.kind != ValueKind::Float && v.kind != ValueKind::Vector && v.kind != ValueKind::Color)
      throw_error(p.loc, "a '" + map + "' entry needs a colour, found " + kind_name(v.kind));
    return to_color(v, p.loc);
  };
  out.colors.entries.push_back({value, colour(parts[old_form ? 2 : 1])});
  if (old_form) out.colors.entries.push_back({value_of(parts[1]), colour(parts[3])});
}

// entry -> '[' [value [',']] BODY ']' for pigment_map, normal_map and texture_map. Without a
// value (average's weights default to 1) the body may begin with an identifier.
void Evaluator::eval_body_entry(const Item& entry, const std::string& map, MapValue& out) {
  const ValueKind kind = map_kind(map);
  double value = 1.0;
  Value start;  // an identifier written where the value would be
  bool has_start = false;
  if (entry.has_arg) {
    start = eval(*entry.args[0]);
    if (start.kind == ValueKind::Float) value = require_finite(start.v[0], entry.args[0]->loc, "the entry's value");
    else has_start = true;
  }
  auto wrong = [&](const char* needs) {
    throw_error(entry.args[0]->loc, "a '" + map + "' entry needs a float value or " + needs + ", found " +
                                        kind_name(start.kind));
  };
  const Block& body = *entry.block;
  if (kind == ValueKind::PigmentMap) {
    std::shared_ptr<const Pigment> p;
    if (has_start) {
      if (start.kind == ValueKind::Pigment) p = start.pigment;
      else if (start.kind == ValueKind::Color || start.kind == ValueKind::Vector) p = Pigment::solid(to_color(start, entry.loc));
      else wrong("a pigment");
    }
    out.pigments.entries.push_back({value, eval_pigment(body, p)});
  } else if (kind == ValueKind::NormalMap) {
    std::shared_ptr<const Normal> n;
    if (has_start) {
      if (start.kind != ValueKind::Normal) wrong("a normal");
      n = start.normal;
    }
    n = eval_normal(body, n);
    if (!n) {  // [0.5] or [0.5 ] alone: a flat normal
      auto flat = std::make_shared<Normal>();
      flat->amount = 0;
      n = flat;
    }
    out.normals.entries.push_back({value, n});
  } else {
    std::shared_ptr<const Texture> t;
    if (has_start) {
      if (start.kind != ValueKind::Texture) wrong("a texture");
      t = start.texture;
    }
    out.textures.entries.push_back({value, eval_texture(body, t)});
  }
}

}  // namespace pss
