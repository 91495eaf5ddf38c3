// A texture: a plain texture (pigment, normal, finish), a pattern choosing or blending
// textures (texture_map, list patterns), or layers (several textures in a row, each over the
// ones before it, showing through where it is transparent).
#pragma once

#include <memory>
#include <vector>

#include "core/material.h"
#include "core/texture/blend_map.h"
#include "core/texture/normal.h"
#include "core/texture/pattern.h"
#include "core/texture/pigment.h"

namespace pss {

class Texture {
 public:
  enum class Kind { Plain, Map, List, Layered, Average };
  Kind kind = Kind::Plain;
  std::shared_ptr<const Pigment> pigment;  // Plain: never null once built
  std::shared_ptr<const Normal> normal;    // Plain: null leaves the normal as it is
  Finish finish;                           // Plain
  Pattern pattern;                         // Map, List
  // Map; Average: the entries' values are their weights.
  BlendMap<std::shared_ptr<const Texture>> textures;
  // List: a list pattern's entries. Layered: the layers as written, bottom first.
  std::vector<std::shared_ptr<const Texture>> list;

  // This texture with uv_mapping in every pattern: its own, its pigment's and normal's, its
  // entries' (POV-Ray: texture { uv_mapping ... }).
  std::shared_ptr<const Texture> uv_mapped() const;
  // by_object: as Pigment::transformed.
  std::shared_ptr<const Texture> transformed(const Transform& t, bool by_object = false) const;
  // Whether no point of it lets light through (shadow rays may stop at it).
  bool opaque() const;
};

}  // namespace pss
