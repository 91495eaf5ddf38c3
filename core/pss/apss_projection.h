// APSS (Guennebaud & Gross, "Algebraic Point Set Surfaces", 2007): an algebraic sphere
// f(y) = u0 + u_l.y + u_q |y|^2 fitted to the weighted neighbours of x and to their normals
// (the closed form with normal constraints, beta = 1). The surface is where the sphere fitted
// at x passes through x; rho(x) is the point of that sphere nearest x.
#pragma once

#include "core/pss/projector.h"

namespace pss {

class ApssProjector final : public Projector {
 public:
  using Projector::Projector;
  using Projector::fit;
  LocalSurface fit(const Vec3& x, Neighbourhood& nb, FitUse use = FitUse::projection) const override;
};

}  // namespace pss
