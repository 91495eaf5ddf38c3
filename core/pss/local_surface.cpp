#include "core/pss/local_surface.h"

namespace pss {

void LocalSurface::ray_quadratic(const Vec3& o, const Vec3& d, double& a, double& b, double& c0) const {
  const Vec3 r = o - origin;
  if (kind == Kind::height) {
    const double x0 = r.dot(u) * inv_h, y0 = r.dot(v) * inv_h, z0 = r.dot(n);
    const double dx = d.dot(u) * inv_h, dy = d.dot(v) * inv_h, dz = d.dot(n);
    const double A = c[3] * dx * dx + c[4] * dx * dy + c[5] * dy * dy;
    const double B = c[1] * dx + c[2] * dy + 2 * c[3] * x0 * dx + c[4] * (x0 * dy + y0 * dx) +
                     2 * c[5] * y0 * dy;
    const double C = c[0] + c[1] * x0 + c[2] * y0 + c[3] * x0 * x0 + c[4] * x0 * y0 + c[5] * y0 * y0;
    a = -A;
    b = dz - B;
    c0 = z0 - C;
  } else if (kind == Kind::sphere) {
    const Vec3 y = r * inv_h, e = d * inv_h;
    const Vec3 l(c[1], c[2], c[3]);
    a = c[4] * e.squaredNorm();
    b = l.dot(e) + 2 * c[4] * y.dot(e);
    c0 = c[0] + l.dot(y) + c[4] * y.squaredNorm();
  } else {
    a = b = 0;
    c0 = 1;
  }
}

Vec3 LocalSurface::gradient(const Vec3& p) const {
  const Vec3 r = p - origin;
  if (kind == Kind::height) {
    const double x = r.dot(u) * inv_h, y = r.dot(v) * inv_h;
    const double gx = (c[1] + 2 * c[3] * x + c[4] * y) * inv_h;
    const double gy = (c[2] + c[4] * x + 2 * c[5] * y) * inv_h;
    return n - gx * u - gy * v;
  }
  if (kind == Kind::sphere) return Vec3(c[1], c[2], c[3]) + 2 * c[4] * r * inv_h;
  return n;
}

int quadratic_roots_in(double a, double b, double c, double lo, double hi, double roots[2]) {
  double r[2];
  int count = 0;
  const double span = std::max(std::abs(hi - lo), 1e-300);
  // Treat the quadratic as linear when its curvature cannot move a root within the interval.
  if (std::abs(a) * span * span <= 1e-14 * (std::abs(b) * span + std::abs(c))) {
    if (b == 0) return 0;
    r[count++] = -c / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    // The stable pair of formulas: no cancellation between b and the square root.
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    r[0] = q / a;
    r[1] = q != 0 ? c / q : r[0];
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    count = 2;
  }
  int kept = 0;
  for (int i = 0; i < count; ++i)
    if (r[i] >= lo && r[i] <= hi) roots[kept++] = r[i];
  return kept;
}

}  // namespace pss
