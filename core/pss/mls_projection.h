// The MLS projection of Adamson & Alexa, "Ray Tracing Point Set Surfaces" (2003), section 3:
// the reference plane H minimising sum (<n, p_i> - D)^2 theta(|p_i - q|) with q the projection
// of x on H (a fixed point, iterated), then the degree-2 height polynomial g over H fitted
// with the same weights; rho(x) = q + g(0, 0) n.
#pragma once

#include "core/pss/projector.h"

namespace pss {

class MlsProjector final : public Projector {
 public:
  using Projector::Projector;
  using Projector::fit;
  LocalSurface fit(const Vec3& x, Neighbourhood& nb) const override;
};

// An orthonormal tangent frame (u, v) for unit n, a fixed function of n.
void tangent_frame(const Vec3& n, Vec3& u, Vec3& v);

}  // namespace pss
