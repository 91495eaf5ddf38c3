// sky_sphere { pigment ... }: what a ray that meets nothing sees, POV-Ray 3.7's model. The
// pigments are evaluated at the ray's direction (moved back through the sky's transforms and
// normalised), so the sky does not depend on where the ray starts.
#pragma once

#include <memory>
#include <vector>

#include "core/color.h"
#include "core/texture/pigment.h"
#include "core/thread_context.h"
#include "core/transform.h"

namespace pss {

struct SkySphere {
  std::vector<std::shared_ptr<const Pigment>> pigments;  // bottom first, the last on top
  Transform xf;                                          // sky to world
  RGB emission = RGB::Ones();                            // scales the sky's own colour
  // #version < 3.7: POV-Ray 3.6's layering, where a layer's filter dims the layers below by
  // the product of the filter channels instead of by the colour (r3_4 "Sky Sphere").
  bool legacy_layers = false;

  // The colour seen along unit direction dir, over the background colour behind the sky.
  RGB color(const Vec3& dir, const RGB& background, ThreadContext& ctx) const;
};

}  // namespace pss
