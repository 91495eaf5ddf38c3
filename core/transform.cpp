#include "core/transform.h"

#include <stdexcept>

namespace pss {

Transform Transform::translate(const Vec3& v) {
  Mat4 m = Mat4::Identity(), inv = Mat4::Identity();
  m.topRightCorner<3, 1>() = v;
  inv.topRightCorner<3, 1>() = -v;
  return {m, inv};
}

Transform Transform::scale(const Vec3& s) {
  if (s.x() == 0 || s.y() == 0 || s.z() == 0) throw std::invalid_argument("scale by zero");
  Mat4 m = Mat4::Identity(), inv = Mat4::Identity();
  for (int i = 0; i < 3; ++i) {
    m(i, i) = s[i];
    inv(i, i) = 1.0 / s[i];
  }
  return {m, inv};
}

static Transform rotate_axis(int axis, double degrees) {
  // POV-Ray's rotation for row vectors p' = p * M equals, for column vectors, M^T.
  // Its rotate-about-x matrix maps y toward z for positive angles (left-handed clockwise).
  const double a = degrees * kPi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r = Mat3::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  r(i, i) = c;
  r(j, j) = c;
  r(j, i) = s;
  r(i, j) = -s;
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = r;
  Mat4 inv = Mat4::Identity();
  inv.topLeftCorner<3, 3>() = r.transpose();
  return {m, inv};
}

Transform Transform::rotate(const Vec3& degrees) {
  Transform t;
  for (int axis = 0; axis < 3; ++axis)
    if (degrees[axis] != 0) t = t.then(rotate_axis(axis, degrees[axis]));
  return t;
}

Transform Transform::from_pov_matrix(const double v[12]) {
  // POV-Ray: p' = [x y z 1] * M with M rows (v0 v1 v2 0)(v3 v4 v5 0)(v6 v7 v8 0)(v9 v10 v11 1).
  Mat4 m = Mat4::Identity();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 3; ++col) m(col, row) = v[row * 3 + col];
  const double det = m.topLeftCorner<3, 3>().determinant();
  if (!(std::abs(det) > 1e-14)) throw std::invalid_argument("singular matrix");
  return {m, m.inverse()};
}

AABB Transform::box(const AABB& b) const {
  if (b.empty()) return b;
  if (!b.is_finite()) return AABB::infinite();
  AABB out;
  for (int c = 0; c < 8; ++c)
    out.extend(point(Vec3(c & 1 ? b.hi.x() : b.lo.x(), c & 2 ? b.hi.y() : b.lo.y(),
                          c & 4 ? b.hi.z() : b.lo.z())));
  return out;
}

}  // namespace pss
