// The projection operator interface shared by MLS (Adamson & Alexa 2003) and APSS
// (Guennebaud & Gross 2007): fit a local surface at a point x from the weighted neighbours of
// x; the fit gives rho(x) (the projection), the local normal, and a quadric the intersector
// can cut with a ray.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "core/math.h"
#include "core/pss/kd_tree.h"
#include "core/pss/local_surface.h"
#include "core/pss/pss_params.h"
#include "core/pss/simd.h"

namespace pss {

// Points of a neighbourhood, relative to its anchor, as structure of arrays padded to a whole
// number of SIMD lanes (simd.h) with points far outside any support (weight 0), so the
// projections' loops run over whole vectors.
struct NeighbourArrays {
  size_t size = 0;                 // real points; the arrays hold padded() entries
  std::vector<double> px, py, pz;  // p_i - anchor
  std::vector<double> nx, ny, nz;  // unit, outward
  double far = 0;                  // the padding's coordinates

  size_t padded() const { return px.size(); }
  Vec3 point(size_t i) const { return {px[i], py[i], pz[i]}; }
  Vec3 normal(size_t i) const { return {nx[i], ny[i], nz[i]}; }
  // Room for n points (contents unspecified) ...
  void reserve_points(size_t n);
  // ... then, once `n` are written, the size and the padding after them.
  void finish(size_t n);
};

// Neighbours gathered once around `anchor` (e.g. a ball centre) and reused by every projection
// whose weight support lies inside the gathered sphere. Positions relative to the anchor keep
// the sums well conditioned for clouds far from the origin.
struct Neighbourhood {
  Vec3 anchor = Vec3::Zero();
  double radius = -1;  // gathered radius; < 0 = nothing gathered
  NeighbourArrays all;
  // Scratch of an MLS fit: the points of `all` near its plane's centre (mls_projection.cpp).
  NeighbourArrays near;
  std::vector<uint32_t> indices;  // scratch of the kd-tree search
  // Scratch of a fit, one per padded point of the arrays its last pass used: MLS keeps its
  // last plane pass's weights and their derivatives for the polynomial pass.
  std::vector<double> weights, weight_slopes;

  bool covers(const Vec3& centre, double support) const {
    return radius >= 0 && (centre - anchor).norm() + support <= radius;
  }
};

// What a fit is for. A projection gives rho and the offset, which a hit must have within
// epsilon, so its reference plane is converged to a fraction of epsilon. A seed is a ball's
// cached centre fit: it only gives rays their first points (~1e-3 h off the surface) and
// signs, kept in floats, and projections refine those to epsilon, so its plane stops at
// kSeedPlaneTolerance h (MLS; APSS has no iteration).
enum class FitUse { projection, seed };
constexpr double kSeedPlaneTolerance = 2e-4;

class Projector {
 public:
  // points, normals and tree must outlive the projector. normals: one unit outward normal
  // per point (MLS orients its plane with them, APSS fits them).
  Projector(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
            const PointKdTree& tree, const PssParams& params);
  virtual ~Projector() = default;

  // The local surface fitted at x, a function of x alone (no warm start: where two sheets
  // share a support a warm start can land on another fixed point, and the hit would not be
  // within epsilon of its own projection). `nb` holds neighbours gathered by the caller; the
  // fit re-gathers into it when they do not cover its weight support. Returns kind == invalid
  // where x has too few neighbours (outside the surface's support).
  virtual LocalSurface fit(const Vec3& x, Neighbourhood& nb, FitUse use = FitUse::projection) const = 0;

  // Convenience forms that gather their own neighbours (allocating: for tests and tools; the
  // intersector passes its thread's neighbourhood).
  LocalSurface fit(const Vec3& x) const;
  Vec3 project(const Vec3& x) const { return fit(x).projected; }

  // Gathers the neighbours within `radius` of `centre` into nb.
  void gather(const Vec3& centre, double radius, Neighbourhood& nb) const;
  // Gathers when nb does not cover a weight support at centre, with slack for later nearby
  // projections (one ball radius).
  void ensure(const Vec3& centre, Neighbourhood& nb) const {
    if (!nb.covers(centre, params_.support())) gather(centre, params_.support() + params_.ball(), nb);
  }

  const PssParams& params() const { return params_; }

 protected:
  // Weight of a neighbour at squared distance d2 (0 at and beyond the support). The Gaussian
  // is tapered to reach 0 with zero slope at the cutoff: exp(-u) - exp(-c^2) (1 + c^2 - u),
  // u = d^2/h^2 (see pss_params.h for why).
  double weight(double d2) const {
    if (d2 >= support2_) return 0;
    if (params_.weight == WeightKind::gaussian) {
      const double u = d2 * inv_h2_;
      return std::exp(-u) - tail_ * (tail_at_ - u);
    }
    const double t = 1 - d2 / support2_;
    const double t2 = t * t;
    return t2 * t2;
  }
  // The same weight and, in `slope`, its derivative with respect to d2 (for the derivative of
  // a fit with respect to its weight centre).
  double weight(double d2, double& slope) const {
    if (d2 >= support2_) {
      slope = 0;
      return 0;
    }
    if (params_.weight == WeightKind::gaussian) {
      const double u = d2 * inv_h2_;
      const double e = std::exp(-u);
      slope = (tail_ - e) * inv_h2_;
      return e - tail_ * (tail_at_ - u);
    }
    const double t = 1 - d2 / support2_;
    const double t2 = t * t;
    slope = -4 * t2 * t / support2_;
    return t2 * t2;
  }
  // The same weight and slope for four squared distances at once; lanes at or beyond the
  // support get 0 for both.
  void weights(simd::Vd d2, simd::Vd& w, simd::Vd& slope) const {
    using namespace simd;
    if (params_.weight == WeightKind::gaussian) {
      const Vd u = d2 * splat(inv_h2_);
      const Vd e = exp_neg(u);
      slope = (splat(tail_) - e) * splat(inv_h2_);
      w = e - splat(tail_) * (splat(tail_at_) - u);
    } else {
      const Vd t = splat(1.0) - d2 / splat(support2_);
      const Vd t2 = t * t;
      slope = splat(-4.0) * t2 * t / splat(support2_);
      w = t2 * t2;
    }
    const Vm in = d2 < splat(support2_);
    w = select(in, w, splat(0.0));
    slope = select(in, slope, splat(0.0));
  }
  double support2() const { return support2_; }

  const std::vector<Vec3>& points_;
  const std::vector<Vec3>& normals_;
  const PointKdTree& tree_;
  PssParams params_;
  double support2_;
  double inv_h2_;
  // The Gaussian's C1 taper to zero at the cutoff c (see pss_params.h): exp(-c^2) and 1 + c^2.
  double tail_ = 0, tail_at_ = 0;
};

std::unique_ptr<Projector> make_projector(const std::vector<Vec3>& points,
                                          const std::vector<Vec3>& normals,
                                          const PointKdTree& tree, const PssParams& params);

}  // namespace pss
