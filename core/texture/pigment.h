// A pigment evaluates to a colour at a point: a solid colour, a pattern through a colour map
// or a pigment map, a list pattern's entries, an image, or an average of pigments.
//
// Every pigment carries its complete pattern space (pattern space -> world), so an entry of
// a map is moved with its parent: transformed() composes the transform into every level.
#pragma once

#include <memory>
#include <vector>

#include "core/color.h"
#include "core/texture/blend_map.h"
#include "core/texture/image_map.h"
#include "core/texture/pattern.h"

namespace pss {

class Pigment {
 public:
  enum class Kind { Solid, ColorMap, PigmentMap, List, Image, Average };
  Kind kind = Kind::Solid;
  Color color;                      // Solid
  Pattern pattern;                  // every kind but Solid and Average; Image: its space, warps
  BlendMap<Color> colors;           // ColorMap
  BlendMap<std::shared_ptr<const Pigment>> pigments;  // PigmentMap; Average: value = weight
  std::vector<std::shared_ptr<const Pigment>> list;   // List (checker, hexagon, brick, ...)
  std::shared_ptr<const ImageMap> image;              // Image

  Color eval(const PatternPoint& at, ThreadContext& ctx) const;
  // This pigment moved by t (after its own transforms), entries included. by_object: t is
  // an object's transform, which leaves uv-mapped patterns where they are (measured).
  std::shared_ptr<const Pigment> transformed(const Transform& t, bool by_object = false) const;
  // Whether every colour it can take has no filter and no transmit.
  bool opaque() const;

  // This pigment with uv_mapping in every pattern, entries included.
  std::shared_ptr<const Pigment> uv_mapped() const;

  static std::shared_ptr<const Pigment> solid(const Color& c);
};

}  // namespace pss
