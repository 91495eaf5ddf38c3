// Light sources, POV-Ray's model: point lights with optional fading and area-light shadows.
#pragma once

#include "core/math.h"

namespace pss {

struct Light {
  Vec3 position = Vec3::Zero();
  RGB color = RGB::Ones();
  double fade_distance = 0;  // fading applies when fade_power > 0 and fade_distance != 0
  double fade_power = 0;
  bool shadowless = false;
  // Area light: a grid of size1 x size2 points spanning axis1 x axis2 around position;
  // only shadow visibility is sampled (POV-Ray semantics). size1 = size2 = 1: point light.
  Vec3 axis1 = Vec3::Zero(), axis2 = Vec3::Zero();
  int size1 = 1, size2 = 1;

  bool is_area() const { return size1 > 1 || size2 > 1; }
  // Attenuation at distance d from the light (POV-Ray: 2 / (1 + (d/fd)^fp)).
  double attenuation(double d) const;
  Vec3 grid_point(int u, int v) const;
};

}  // namespace pss
