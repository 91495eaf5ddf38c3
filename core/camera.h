// The camera after the scene language has resolved it: final location and basis vectors.
// Ray generation follows POV-Ray 3.7 exactly (tests/test_render_reference.cpp compares
// renders with POV-Ray's own).
#pragma once

#include "core/math.h"
#include "core/ray.h"

namespace pss {

struct Camera {
  enum class Type { Perspective, Orthographic };
  Type type = Type::Perspective;
  Vec3 location = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  Vec3 right = Vec3(1.33, 0, 0);
  Vec3 up = Vec3::UnitY();

  // Ray through image-plane offsets x0, y0 in [-0.5, 0.5] (x to the right, y up).
  // The direction is unit length.
  Ray ray(double x0, double y0) const;
};

}  // namespace pss
