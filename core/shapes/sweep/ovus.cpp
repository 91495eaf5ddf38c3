// ovus { bottom_radius, top_radius }: POV-Ray's egg. A bottom sphere (radius r1, centre the
// origin) and a top sphere (radius r2, centre <0, r1, 0>) joined by a band of a spindle torus's
// inner "lemon" surface: the revolved arc of a circle of radius 2 max(r1, r2) that touches both
// spheres from outside them (internally tangent), so the surface is smooth at both seams. The
// band spans the heights between the two touching circles, y in [y_low, y_high]; below it the
// surface is the bottom sphere, above it the top sphere. Inside: inside either sphere or
// inside the lemon within the band (POV-Ray's test). r2 >= 2 r1 swallows the bottom sphere:
// POV-Ray then substitutes the sphere of radius r2 at <0, r1, 0> (with a warning), r2 = 0
// leaves the bottom sphere; so do we.
#include <algorithm>
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

enum Piece { kBottom = 0, kTop = 1, kLemon = 2 };

class Ovus final : public Shape {
 public:
  Ovus(double r1, double r2) : r1_(r1), r2_(r2) {
    rc_ = 2 * std::max(r1, r2);
    // The connecting circle's centre (-h_, v_) in the (distance from the axis, y) half-plane:
    // rc - r1 from the bottom centre and rc - r2 from the top centre (internal tangency).
    v_ = (r1 * r1 + (r2 - r1) * (2 * rc_ - r1 - r2)) / (2 * r1);
    h_ = std::sqrt(std::max(0.0, (rc_ - r1) * (rc_ - r1) - v_ * v_));
    y_low_ = -v_ * r1 / (rc_ - r1);
    y_high_ = r1 + r2 * (r1 - v_) / (rc_ - r2);
    const double v = std::clamp(v_, y_low_, y_high_);
    const double widest = std::max({r1, r2, std::sqrt(std::max(0.0, rc_ * rc_ - (v - v_) * (v - v_))) - h_});
    lo_ = Vec3(-widest, -r1, -widest);
    hi_ = Vec3(widest, r1 + r2, widest);
    centre_ = Vec3(0, 0.5 * (lo_.y() + hi_.y()), 0);
    reach_ = (hi_ - centre_).norm();
  }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    const double dlen = ray.dir.norm();
    if (!(dlen > 0)) return inside(ray.origin);
    // As the torus: unit direction, origin at the line's closest point to the centre, so
    // every root s lies within the bounding sphere's radius.
    const Vec3 d = ray.dir / dlen;
    const Vec3 o0 = ray.origin - centre_;
    const double tc = -o0.dot(d) / dlen;
    const Vec3 o(std::fma(tc, ray.dir.x(), o0.x()), std::fma(tc, ray.dir.y(), o0.y()),
                 std::fma(tc, ray.dir.z(), o0.z()));
    if (!(o.squaredNorm() < reach_ * reach_)) return false;
    Root roots[8];
    int n = 0;
    sphere_roots(o, d, Vec3(0, -centre_.y(), 0), r1_, kBottom, roots, n);
    sphere_roots(o, d, Vec3(0, r1_ - centre_.y(), 0), r2_, kTop, roots, n);
    lemon_roots(o, d, roots, n);
    for (int i = 1; i < n; ++i)  // insertion sort: at most 8 roots
      for (int j = i; j > 0 && roots[j].s < roots[j - 1].s; --j) std::swap(roots[j], roots[j - 1]);
    n = drop_seam_twins(roots, n);
    // Far along the line the ray is outside: the start is inside iff an odd number of
    // crossings lies at or before tmin (the same roots, so the list always alternates).
    bool inside_start = false;
    for (int i = 0; i < n && tc + roots[i].s / dlen <= tmin; ++i) inside_start = !inside_start;
    bool state = inside_start;
    for (int i = 0; i < n; ++i) {
      const double t = tc + roots[i].s / dlen;
      if (t <= tmin) continue;
      if (!(t < tmax)) break;
      state = !state;
      out.push_back({t, normal(o + roots[i].s * d + centre_, roots[i].piece), state, roots[i].piece});
    }
    return inside_start;
  }

  bool inside(const Vec3& p) const override {
    if (p.squaredNorm() < r1_ * r1_) return true;
    if ((p - Vec3(0, r1_, 0)).squaredNorm() < r2_ * r2_) return true;
    return p.y() > y_low_ && p.y() < y_high_ && lemon_value(p) < 0;
  }

  AABB bounds() const override { return {lo_, hi_}; }
  const char* name() const override { return "ovus"; }

 private:
  struct Root {
    double s;
    int piece;
  };
  double r1_, r2_, rc_, v_, h_, y_low_, y_high_, reach_;
  Vec3 lo_, hi_, centre_;

  // (rho + h)^2 + (y - v)^2 - rc^2: negative inside the lemon (rho: distance from the y axis).
  double lemon_value(const Vec3& p) const {
    const double rho = std::hypot(p.x(), p.z()), dy = p.y() - v_;
    return (rho + h_) * (rho + h_) + dy * dy - rc_ * rc_;
  }

  // Roots of one sphere on its own part of the surface (below the band / above it).
  void sphere_roots(const Vec3& o, const Vec3& d, const Vec3& c, double r, int piece, Root* roots, int& n) const {
    const Vec3 oc = o - c;
    const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - r * r);
    if (!(disc > 0)) return;
    const double q = std::sqrt(disc);
    for (const double s : {-b - q, -b + q}) {
      const double y = o.y() + s * d.y() + centre_.y();
      if (piece == kBottom ? y < y_low_ : y > y_high_) roots[n++] = {s, piece};
    }
  }

  // The spindle torus (major radius h, minor rc, centred at <0, v, 0>) quartic's roots on its
  // lemon factor within the band.
  void lemon_roots(const Vec3& o, const Vec3& d, Root* roots, int& n) const {
    const Vec3 q(o.x(), o.y() + centre_.y() - v_, o.z());
    const double qq = q.squaredNorm(), qd = q.dot(d), dd = d.squaredNorm();
    const double H2 = h_ * h_, K = qq + H2 - rc_ * rc_;
    const double dxz = d.x() * d.x() + d.z() * d.z(), qxz = q.x() * d.x() + q.z() * d.z();
    const double c[5] = {K * K - 4 * H2 * (q.x() * q.x() + q.z() * q.z()), 4 * qd * K - 8 * H2 * qxz,
                         4 * qd * qd + 2 * dd * K - 4 * H2 * dxz, 4 * dd * qd, dd * dd};
    double s[4];
    const double bound = 1.0001 * (reach_ + std::abs(v_ - centre_.y()) + h_ + rc_);
    const int m = real_roots(c, 4, -bound, bound, s);
    for (int i = 0; i < m; ++i) {
      const Vec3 p = o + s[i] * d + centre_;
      if (!(p.y() >= y_low_ && p.y() <= y_high_)) continue;
      const double rho = std::hypot(p.x(), p.z()), dy2 = (p.y() - v_) * (p.y() - v_) - rc_ * rc_;
      if (std::abs((rho + h_) * (rho + h_) + dy2) <= std::abs((rho - h_) * (rho - h_) + dy2)) roots[n++] = {s[i], kLemon};
    }
  }

  // At a seam the sphere and the lemon meet tangentially, so one point of the surface may be
  // found by both solves (each on its own side of the seam height by a rounding error): keep one.
  int drop_seam_twins(Root* roots, int n) const {
    const double close = 1e-9 * reach_;
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      if (kept > 0 && roots[kept - 1].piece != roots[i].piece && (roots[kept - 1].piece == kLemon || roots[i].piece == kLemon) &&
          roots[i].s - roots[kept - 1].s < close)
        continue;
      roots[kept++] = roots[i];
    }
    return kept;
  }

  Vec3 normal(const Vec3& p, int piece) const {
    if (piece == kBottom) return p;
    if (piece == kTop) return p - Vec3(0, r1_, 0);
    const double rho = std::hypot(p.x(), p.z());
    if (!(rho > 0)) return {0, p.y() - v_, 0};
    const double f = 1 + h_ / rho;
    return {f * p.x(), p.y() - v_, f * p.z()};
  }
};

}  // namespace

// A number for a message; NaN without the sign printf gives it ("-nan" from sqrt(-1)).
static std::string shown(double x) { return std::isnan(x) ? "nan" : num(x); }

std::unique_ptr<Shape> make_ovus(const ShapeArgs& args) {
  const double r1 = args.number(0), r2 = args.number(1);
  if (!std::isfinite(r1) || !std::isfinite(r2))
    fail("ovus", "radii must be finite, got " + shown(r1) + " and " + shown(r2));
  if (r1 < 0 || r2 < 0) fail("ovus", "both radii must be positive, got " + num(r1) + " and " + num(r2));
  if (r1 == 0 && r2 == 0) fail("ovus", "both radii are 0 (no surface)");
  if (r2 >= 2 * r1) {
    args.warn("top radius " + num(r2) + " is at least twice the bottom radius " + num(r1) +
              ": a sphere of radius " + num(r2) + " at <0, " + num(r1) + ", 0> (as POV-Ray substitutes)");
    return make_sphere(Vec3(0, r1, 0), r2);
  }
  if (r2 == 0) return make_sphere(Vec3(0, 0, 0), r1);
  return std::make_unique<Ovus>(r1, r2);
}

}  // namespace pss
