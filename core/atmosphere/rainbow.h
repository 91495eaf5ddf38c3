// rainbow { }: POV-Ray 3.7's fog-like arcs. A ray whose angle from the antisolar direction
// falls in [angle, angle + width] takes the colour map's colour at the fraction of that span,
// blended in like a fog of the rainbow's distance; arc_angle and falloff_angle cut the arc
// round the up vector and fade its ends.
#pragma once

#include <vector>

#include "core/color.h"
#include "core/math.h"
#include "core/ray.h"
#include "core/texture/blend_map.h"

namespace pss {

struct Rainbow {
  Vec3 antisolar = Vec3::UnitZ();     // unit: `direction`, away from the virtual sun
  Vec3 up = Vec3::UnitY(), right = Vec3::UnitX();  // unit, perpendicular to antisolar
  double angle = 0, width = 0;        // radians: where the arc starts (its inner edge) and its width
  double distance = 1e7;              // as a fog's distance (large: not seen on objects)
  double jitter = 0;                  // noise added to the colour map index
  double arc_half = kPi;              // radians: half the arc round up (arc_angle / 2; 360 default)
  double falloff_half = kPi;          // radians: where the arc starts fading (falloff_angle / 2)
  BlendMap<Color> colors;
};

// The rainbows over `color`, the light arriving along the ray from `length` away.
RGB apply_rainbows(const std::vector<Rainbow>& rainbows, const Ray& ray, double length, const RGB& color);

}  // namespace pss
