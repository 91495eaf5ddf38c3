// torus { major, minor }: the points within `minor` of the circle of radius `major` in the x-z
// plane around the y axis. minor > major (a spindle torus) is allowed, as in POV-Ray; its
// solid is the whole swept tube, so the quartic's roots on the inner "lemon" surface (which
// lies inside the tube) are dropped to keep the crossings consistent with inside().
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Torus final : public Shape {
 public:
  Torus(double major, double minor)
      : R_(major), r_(minor), R2_(major * major), r2_(minor * minor), L_(major + minor) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    const double dlen = ray.dir.norm();
    if (!(dlen > 0)) return inside(ray.origin);
    // Solve in a well-scaled frame: unit direction, origin moved to the ray's closest point to
    // the centre. Then every real root s satisfies |s| <= major + minor (the bounding sphere),
    // the cubic term (almost) vanishes, and rays from far away lose no precision to a huge t.
    const Vec3 d = ray.dir / dlen;
    const double tc = -ray.origin.dot(d) / dlen;
    // fma rounds origin + tc * dir once, so o is on the ray's line to within an ulp of |o|
    // (<= major + minor) instead of an ulp of |origin|: from 1e6 away the plain expression
    // displaces the line by ~1e-10, which a thin tube crossed lengthwise turns into 1e-8.
    const Vec3 o(std::fma(tc, ray.dir.x(), ray.origin.x()), std::fma(tc, ray.dir.y(), ray.origin.y()),
                 std::fma(tc, ray.dir.z(), ray.origin.z()));
    const double oo = o.squaredNorm();
    if (!(oo < L_ * L_)) return false;  // misses the bounding sphere: always outside
    // (|o + s d|^2 + R^2 - r^2)^2 - 4 R^2 |(o + s d)_xz|^2. o.d and d.d - 1 are only rounding
    // residues, but dropping them (the cubic term) costs 1e-8 from 1e6 away, so keep them.
    const double dd = d.squaredNorm(), od = o.dot(d);
    const double dxz = d.x() * d.x() + d.z() * d.z();
    const double oxz = o.x() * d.x() + o.z() * d.z();
    const double K = oo + R2_ - r2_;
    const double c[5] = {
        K * K - 4 * R2_ * (o.x() * o.x() + o.z() * o.z()),
        4 * od * K - 8 * R2_ * oxz,
        4 * od * od + 2 * dd * K - 4 * R2_ * dxz,
        4 * dd * od,
        dd * dd,
    };
    double s[4];
    const double bound = 1.0001 * L_ + std::abs(od);
    const int n = real_roots(c, 4, -bound, bound, s);

    // Keep the roots on the tube surface (all of them for a ring torus), in t, ascending.
    double t[4], kept[4];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      if (r_ > R_ && !on_tube(o + s[i] * d)) continue;
      kept[m] = s[i];
      t[m++] = tc + s[i] / dlen;
    }
    // The quartic is positive far away (outside), so the start is inside iff an odd number of
    // crossings lies at or before tmin; deriving it from the same roots keeps the list
    // alternating even when tmin is within rounding distance of the surface.
    bool inside_start = false;
    for (int i = 0; i < m && t[i] <= tmin; ++i) inside_start = !inside_start;
    bool state = inside_start;
    for (int i = 0; i < m; ++i) {
      if (t[i] <= tmin) continue;
      if (!(t[i] < tmax)) break;
      state = !state;
      out.push_back({t[i], normal(o + kept[i] * d), state, 0});
    }
    return inside_start;
  }

  bool inside(const Vec3& p) const override {
    const double rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
    return (rho - R_) * (rho - R_) + p.y() * p.y() < r2_;
  }

  AABB bounds() const override { return {Vec3(-L_, -r_, -L_), Vec3(L_, r_, L_)}; }

  const char* name() const override { return "torus"; }

  // POV-Ray's torus uv (measured on its renders of uv-mapped gradients): u around the y axis,
  // 0.5 at +x and rising towards -z; v around the tube, 0 at its inner side and rising
  // towards +y on the outer side (0.5 there).
  bool uv(const Vec3& p, int, double& u, double& v) const override {
    const double rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
    u = 0.5 + std::atan2(-p.z(), p.x()) / (2 * kPi);
    v = 0.5 + std::atan2(p.y(), rho - R_) / (2 * kPi);
    return true;
  }

 private:
  double R_, r_, R2_, r2_, L_;

  // The quartic is the product of (rho - R)^2 + y^2 - r^2 (the tube) and (rho + R)^2 + y^2 -
  // r^2 (the inner surface of a spindle torus); a root belongs to the factor nearer zero.
  bool on_tube(const Vec3& p) const {
    const double rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
    const double yy = p.y() * p.y() - r2_;
    return std::abs((rho - R_) * (rho - R_) + yy) <= std::abs((rho + R_) * (rho + R_) + yy);
  }

  // Outward: from the nearest point of the centre circle to p.
  Vec3 normal(const Vec3& p) const {
    const double rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
    if (rho > 0) {
      const double f = 1 - R_ / rho;
      return {f * p.x(), p.y(), f * p.z()};
    }
    return {0, p.y() != 0 ? p.y() : 1.0, 0};  // on the axis (spindle or horn torus only)
  }
};

}  // namespace

std::unique_ptr<Shape> make_torus(double major, double minor) {
  if (!(major > 0) || !std::isfinite(major))
    fail("torus", "major radius must be positive, got " + num(major));
  if (!(minor > 0) || !std::isfinite(minor))
    fail("torus", "minor radius must be positive, got " + num(minor));
  return std::make_unique<Torus>(major, minor);
}

std::unique_ptr<Shape> make_torus(const ShapeArgs& args) { return make_torus(args.number(0), args.number(1)); }

}  // namespace pss
