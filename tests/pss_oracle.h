// An inside test for point set surfaces that does not go through the intersector: the sign of
// the surface's implicit function f(p) = n(p) . (p - rho(p)), the offset of p from its
// projection along the local normal (> 0 outside; Adamson & Alexa 2003, section 3). It is
// defined only where p has neighbours within the weights' support, and trusted only where |f|
// is well above the projection's precision, so it answers near the surface and is silent
// elsewhere (std::nullopt).
#pragma once

#include <cmath>
#include <optional>

#include "core/pss/point_set_shape.h"

namespace pss::test {

inline std::optional<bool> implicit_inside(const PointSetShape& s, const Vec3& p, double min_offset) {
  const LocalSurface f = s.projector().fit(p);
  if (!f.valid() || !(std::abs(f.offset) > min_offset)) return std::nullopt;
  return f.offset < 0;
}

}  // namespace pss::test
