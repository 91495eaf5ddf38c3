#include "core/material.h"

namespace pss {

Color Pigment::eval(const Vec3& world_p) const {
  switch (kind) {
    case Kind::Solid:
      return color;
    case Kind::Checker: {
      const Vec3 p = pattern_space.inv_point(world_p);
      // POV-Ray's checker: parity of the sum of floors, with a tiny offset so that faces lying
      // exactly on integer planes (a floor at y = 0) pick a consistent cell.
      const long s = static_cast<long>(std::floor(p.x() + 1e-10)) +
                     static_cast<long>(std::floor(p.y() + 1e-10)) +
                     static_cast<long>(std::floor(p.z() + 1e-10));
      const auto& e = entries[static_cast<size_t>(s & 1)];
      return e->eval(world_p);
    }
  }
  return color;
}

}  // namespace pss
