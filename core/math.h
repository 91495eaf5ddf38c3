// Basic math types shared by every module: vectors, colours, axis-aligned boxes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace pss {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

// Linear RGB; component-wise arithmetic (Eigen arrays multiply element by element).
using RGB = Eigen::Array3d;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kPi = 3.14159265358979323846;
// POV-Ray's EPSILON: the tolerance its documented comparisons (fade, fog, rainbow) use.
inline constexpr double kPovrayEpsilon = 1e-10;

// The fractional part, in [0, 1) for any finite v (patterns that repeat every unit).
inline double fract(double v) { return v - std::floor(v); }

// Axis-aligned bounding box; an empty box has lo > hi, an unbounded one infinite extents.
struct AABB {
  Vec3 lo = Vec3::Constant(kInfinity);
  Vec3 hi = Vec3::Constant(-kInfinity);

  static AABB infinite() { return {Vec3::Constant(-kInfinity), Vec3::Constant(kInfinity)}; }
  bool empty() const { return (lo.array() > hi.array()).any(); }
  bool is_finite() const { return lo.allFinite() && hi.allFinite(); }
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const AABB& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  AABB intersected(const AABB& b) const { return {lo.cwiseMax(b.lo), hi.cwiseMin(b.hi)}; }
  Vec3 center() const { return 0.5 * (lo + hi); }

  // Slab test; returns false when the ray misses the box within [tmin, tmax].
  // inv_dir holds 1/d per component (inf for zero components).
  bool hit(const Vec3& origin, const Vec3& inv_dir, double tmin, double tmax) const {
    for (int a = 0; a < 3; ++a) {
      double t0 = (lo[a] - origin[a]) * inv_dir[a];
      double t1 = (hi[a] - origin[a]) * inv_dir[a];
      if (inv_dir[a] < 0) std::swap(t0, t1);
      // NaN (0 * inf when the origin lies on a slab plane) must not reject the ray.
      if (t0 > tmin) tmin = t0;
      if (t1 < tmax) tmax = t1;
      if (tmin > tmax) return false;
    }
    return true;
  }
};

// The angle of <x, z> around the y axis from +x towards +z, in [0, 1) turns (0 at the
// axis itself): POV-Ray's u of spherical, cylindrical and torus image maps and uv mappings.
inline double angle_around_y(double x, double z) {
  const double len = std::sqrt(x * x + z * z);
  if (!(len > 0)) return 0;
  double theta = z == 0 ? (x > 0 ? 0 : kPi) : std::acos(std::clamp(x / len, -1.0, 1.0));
  if (z < 0) theta = 2 * kPi - theta;
  return theta / (2 * kPi);
}

}  // namespace pss
