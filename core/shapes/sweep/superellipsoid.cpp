// superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) < 1, in the unit
// cube. The function has no polynomial form, so the ray is cut at the planes where it is not
// smooth (x = 0, y = 0, z = 0, |x| = |y|, as POV-Ray does) and each piece is sampled and its
// sign changes refined by bisection; every crossing is a sign change of the same function
// inside() tests, so the list always agrees with it (a tangent touch between samples is
// missed on both sides).
#include <algorithm>
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/sweep/line_hits.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using namespace sweep;

constexpr int kSamples = 24;  // per smooth piece of the ray

class Superellipsoid final : public Shape {
 public:
  Superellipsoid(double e, double n) : pxy_(2 / e), pr_(e / n), pz_(2 / n) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    LineFrame f;
    if (!f.set(ray, Vec3::Zero())) return inside(ray.origin);
    double lo, hi;
    if (!clip_to_cube(f, lo, hi)) return false;
    // The cuts: where the ray meets the planes of non-smoothness.
    double cut[8];
    int m = 0;
    cut[m++] = lo;
    auto add_cut = [&](double num, double den) {
      if (den == 0) return;
      const double s = num / den;
      if (s > lo && s < hi) cut[m++] = s;
    };
    for (int a = 0; a < 3; ++a) add_cut(-f.o[a], f.d[a]);
    add_cut(-(f.o.x() - f.o.y()), f.d.x() - f.d.y());
    add_cut(-(f.o.x() + f.o.y()), f.d.x() + f.d.y());
    cut[m++] = hi;
    for (int i = 1; i < m; ++i)  // insertion sort (std::sort on 7 values trips g++'s -Warray-bounds)
      for (int j = i; j > 0 && cut[j] < cut[j - 1]; --j) std::swap(cut[j], cut[j - 1]);
    std::vector<LineHit>& hits = ctx.scratch.get<Scratch>().hits;
    hits.clear();
    for (int i = 0; i + 1 < m; ++i) piece(f, cut[i], cut[i + 1], hits);
    return emit_by_parity(hits, f, tmin, tmax, out);
  }

  bool inside(const Vec3& p) const override { return value(p) < 0; }
  AABB bounds() const override { return {Vec3(-1, -1, -1), Vec3(1, 1, 1)}; }
  const char* name() const override { return "superellipsoid"; }

 private:
  struct Scratch {
    std::vector<LineHit> hits;
  };
  double pxy_, pr_, pz_;

  double value(const Vec3& p) const {
    const double ax = std::abs(p.x()), ay = std::abs(p.y()), az = std::abs(p.z());
    if (ax > 1 || ay > 1 || az > 1) return 1;  // also keeps the powers finite
    const double sxy = std::pow(ax, pxy_) + std::pow(ay, pxy_);
    // e = n (the usual case) makes the outer power 1, which pow returns exactly anyway.
    return (pr_ == 1 ? sxy : std::pow(sxy, pr_)) + std::pow(az, pz_) - 1;
  }

  Vec3 gradient(const Vec3& p) const {
    const double ax = std::abs(p.x()), ay = std::abs(p.y()), az = std::abs(p.z());
    const double sxy = std::pow(ax, pxy_) + std::pow(ay, pxy_);
    const double outer = sxy > 0 ? pr_ * std::pow(sxy, pr_ - 1) * pxy_ : 0;
    auto part = [](double a, double pw) { return a > 0 ? std::pow(a, pw - 1) : 0.0; };
    Vec3 g(std::copysign(outer * part(ax, pxy_), p.x()), std::copysign(outer * part(ay, pxy_), p.y()),
           std::copysign(pz_ * part(az, pz_), p.z()));
    if (!g.allFinite() || g.squaredNorm() == 0) g = p;  // an edge or corner: any outward choice
    return g;
  }

  static bool clip_to_cube(const LineFrame& f, double& lo, double& hi) {
    lo = -kInfinity, hi = kInfinity;
    for (int a = 0; a < 3; ++a) {
      if (f.d[a] == 0) {
        if (std::abs(f.o[a]) >= 1) return false;
        continue;
      }
      double s0 = (-1 - f.o[a]) / f.d[a], s1 = (1 - f.o[a]) / f.d[a];
      if (s0 > s1) std::swap(s0, s1);
      lo = std::max(lo, s0), hi = std::min(hi, s1);
    }
    return lo < hi;
  }

  void piece(const LineFrame& f, double a, double b, std::vector<LineHit>& hits) const {
    double s0 = a, v0 = value(f.o + a * f.d);
    for (int k = 1; k <= kSamples; ++k) {
      const double s1 = a + (b - a) * k / kSamples, v1 = value(f.o + s1 * f.d);
      if ((v0 < 0) != (v1 < 0)) {
        const double s = refine(f, s0, s1, v0 < 0);
        hits.push_back({s, gradient(f.o + s * f.d), 0, true});
      }
      s0 = s1, v0 = v1;
    }
  }

  // Bisection to full precision: the sign change lies in [lo, hi].
  double refine(const LineFrame& f, double lo, double hi, bool lo_inside) const {
    for (int it = 0; it < 100 && hi - lo > 1e-13 * (1 + std::abs(lo)); ++it) {
      const double mid = 0.5 * (lo + hi);
      if ((value(f.o + mid * f.d) < 0) == lo_inside) lo = mid;
      else hi = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace

std::unique_ptr<Shape> make_superellipsoid(const ShapeArgs& args) {
  const Vec3 v = args.vector(0);
  // POV-Ray divides by both; values near 0 make the powers overflow.
  if (!(v.x() >= 1e-4) || !(v.y() >= 1e-4) || !std::isfinite(v.x()) || !std::isfinite(v.y()))
    shapes_detail::fail("superellipsoid", "e and n must be at least 0.0001, got <" + shapes_detail::num(v.x()) + ", " +
                                              shapes_detail::num(v.y()) + ">");
  return std::make_unique<Superellipsoid>(v.x(), v.y());
}

}  // namespace pss
