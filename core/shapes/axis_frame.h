// The axis of a cylinder or cone, base to cap, and a ray split into its axial and radial
// parts relative to it. Internal to core/shapes.
#pragma once

#include <cmath>

#include "core/math.h"
#include "core/ray.h"

namespace pss::shapes_detail {

struct AxisFrame {
  Vec3 base, u;  // u: unit axis from base to cap
  double h;      // axis length

  AxisFrame(const Vec3& b, const Vec3& cap) : base(b), u((cap - b).normalized()), h((cap - b).norm()) {}

  double axial(const Vec3& p) const { return (p - base).dot(u); }
  Vec3 radial(const Vec3& p) const {
    const Vec3 q = p - base;
    return q - q.dot(u) * u;
  }

  // Open slab 0 < z < h along the ray: (t0, t1) with the cap ids (1 = base, 2 = cap) of its
  // ends. Returns false when the ray never is strictly between the end planes.
  bool slab(const Ray& r, double& t0, double& t1, int& id0, int& id1) const {
    const double oz = axial(r.origin), dz = r.dir.dot(u);
    if (dz == 0) {
      t0 = -kInfinity, t1 = kInfinity, id0 = id1 = 0;
      return oz > 0 && oz < h;
    }
    t0 = -oz / dz, t1 = (h - oz) / dz, id0 = 1, id1 = 2;
    if (dz < 0) {
      std::swap(t0, t1);
      std::swap(id0, id1);
    }
    return true;
  }

  // Bounds of the disc of radius r around p perpendicular to u.
  AABB disc_bounds(const Vec3& p, double r) const {
    const Vec3 e = r * (Vec3::Ones() - u.cwiseAbs2()).cwiseMax(0).cwiseSqrt();
    return {p - e, p + e};
  }

  // Bounds of the solid between the base disc (radius r_base) and the cap disc (r_cap).
  AABB frustum_bounds(double r_base, double r_cap) const {
    AABB b = disc_bounds(base, r_base);
    b.extend(disc_bounds(base + h * u, r_cap));
    return b;
  }
};

}  // namespace pss::shapes_detail
