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
  LocalSurface fit(const Vec3& x, Neighbourhood& nb, FitUse use = FitUse::projection) const override;

 private:
  struct PlaneSums;  // one plane pass's weighted moments (mls_projection.cpp)
  // The reference plane: its fixed point q and normal n, iterated from q = x; q and xr (x)
  // are relative to nb.anchor, which a re-gather may move. The last pass's weights are left
  // in nb, for the points it ran over (`points`: nb.all or nb.near).
  struct PlaneFit {
    Vec3 xr, q, n;
    int passes = 0;  // plane passes taken (statistics)
    const NeighbourArrays* points = nullptr;
  };
  // Plane passes run over the points within the support plus this margin (in h) of the
  // plane's centre, picked again when the centre moves farther.
  static constexpr double kNearMargin = 0.1;
  // False where x has too few neighbours (outside the support). tol: the convergence of the
  // plane's fixed point (its centre's and, times h, its normal's last step).
  bool fit_plane(const Vec3& x, Neighbourhood& nb, double tol, PlaneFit& out) const;
  // The weights of `pts` around q, with the normal-agreement factor against n when `agree`,
  // into nb, and the moments they give.
  PlaneSums plane_sums(const NeighbourArrays& pts, Neighbourhood& nb, const Vec3& q, const Vec3& n,
                       bool agree) const;
};

// An orthonormal tangent frame (u, v) for unit n, a fixed function of n.
void tangent_frame(const Vec3& n, Vec3& u, Vec3& v);
// Its parts: the coordinate axis (0, 1, 2) u is made from, and the frame from a given axis (a
// cached fit keeps the axis, not u: a float-rounded n may pick another).
int tangent_axis(const Vec3& n);
void tangent_frame(const Vec3& n, int axis, Vec3& u, Vec3& v);

}  // namespace pss
