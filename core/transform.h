// Affine transform with its inverse kept alongside, POV-Ray conventions:
// points are row vectors in POV-Ray, so "rotate <a,b,c>" is x then y then z, left-handed.
#pragma once

#include "core/math.h"
#include "core/ray.h"

namespace pss {

class Transform {
 public:
  Transform() : m_(Mat4::Identity()), inv_(Mat4::Identity()) {}
  Transform(const Mat4& m, const Mat4& inv) : m_(m), inv_(inv) {}

  static Transform translate(const Vec3& v);
  static Transform scale(const Vec3& s);  // throws std::invalid_argument on a zero component
  // POV-Ray rotate: degrees about x, then y, then z; positive = clockwise looking from +axis.
  static Transform rotate(const Vec3& degrees);
  // POV-Ray "matrix <m00..m32>": 12 values, rows of a 4x3 matrix applied to row vectors.
  static Transform from_pov_matrix(const double v[12]);  // throws if singular

  // this followed by next (apply this first, then next).
  Transform then(const Transform& next) const { return {next.m_ * m_, inv_ * next.inv_}; }
  bool is_identity() const { return m_.isIdentity(0.0); }
  Transform inverse() const { return {inv_, m_}; }

  Vec3 point(const Vec3& p) const { return (m_ * p.homogeneous()).head<3>(); }
  Vec3 vector(const Vec3& v) const { return m_.topLeftCorner<3, 3>() * v; }
  // Normals transform by the inverse transpose.
  Vec3 normal(const Vec3& n) const { return inv_.topLeftCorner<3, 3>().transpose() * n; }
  Vec3 inv_point(const Vec3& p) const { return (inv_ * p.homogeneous()).head<3>(); }
  Vec3 inv_vector(const Vec3& v) const { return inv_.topLeftCorner<3, 3>() * v; }
  // World ray to object ray; t values are preserved because dir is not renormalised.
  Ray inv_ray(const Ray& r) const { return {inv_point(r.origin), inv_vector(r.dir)}; }
  AABB box(const AABB& b) const;  // bounds of the transformed box

  const Mat4& matrix() const { return m_; }
  const Mat4& inverse_matrix() const { return inv_; }

 private:
  Mat4 m_;
  Mat4 inv_;
};

}  // namespace pss
