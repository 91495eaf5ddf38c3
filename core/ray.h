// A ray: origin + t * dir. dir is not necessarily unit length (object-space rays keep
// the world-space t by carrying a transformed, unnormalised direction).
#pragma once

#include "core/math.h"

namespace pss {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 dir = Vec3::UnitZ();

  Vec3 at(double t) const { return origin + t * dir; }
};

}  // namespace pss
