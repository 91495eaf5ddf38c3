// A ray: origin + t * dir. dir is not necessarily unit length (object-space rays keep
// the world-space t by carrying a transformed, unnormalised direction).
#pragma once

#include "core/math.h"

namespace pss {

struct Crossing;

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 dir = Vec3::UnitZ();
  // A secondary ray (shadow, reflected, refracted) says which crossing it leaves: its origin
  // is that crossing's point. A primitive passes it on to its shape only when the crossing is
  // its own (core/object.cpp), so a kernel sees only crossings it returned itself. Kernels
  // whose crossings are not exact (point sets) use it to know the ray starts on them.
  const Crossing* leaves = nullptr;

  Vec3 at(double t) const { return origin + t * dir; }
};

}  // namespace pss
