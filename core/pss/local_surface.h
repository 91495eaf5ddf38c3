// A local implicit surface fitted around one point: the MLS height polynomial over its
// reference plane, or the APSS algebraic sphere. Both are quadrics, so a ray meets them in
// the roots of one quadratic; the intersector needs nothing else from a fit.
#pragma once

#include <array>
#include <cstdint>

#include "core/math.h"

namespace pss {

struct LocalSurface {
  enum class Kind : uint8_t { invalid, height, sphere };
  Kind kind = Kind::invalid;

  // height: frame origin q (the fit point projected on the plane), axes u, v, outward n;
  //         z = g(x, y) = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2, x and y in units of h.
  // sphere: origin = the fit point; f(y) = c0 + (c1,c2,c3).y + c4 |y|^2, y = (p - origin)/h,
  //         f < 0 inside, |grad f| ~ 1 near the origin.
  Vec3 origin = Vec3::Zero();
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY(), n = Vec3::UnitZ();
  std::array<double, 6> c{};
  double inv_h = 1;

  // Results for the fit point x itself.
  Vec3 projected = Vec3::Zero();  // rho(x), the projection of x
  Vec3 normal = Vec3::UnitZ();    // outward unit normal of the local surface at rho(x)
  double offset = 0;              // signed distance x - rho(x) along normal (> 0 outside)
  double residual = 0;            // weighted RMS residual of the fit (units of length)
  int plane_passes = 0;           // passes over the neighbours the fit took (statistics)

  bool valid() const { return kind != Kind::invalid; }

  // f(origin + t dir) = a t^2 + b t + c; f < 0 inside, f > 0 outside.
  void ray_quadratic(const Vec3& o, const Vec3& d, double& a, double& b, double& c0) const;
  // Outward (unnormalised) gradient of f at p.
  Vec3 gradient(const Vec3& p) const;
};

// Roots of a t^2 + b t + c in [lo, hi], ascending; returns how many (0..2).
int quadratic_roots_in(double a, double b, double c, double lo, double hi, double roots[2]);

}  // namespace pss
