// prism: closed planar curves in the x-z plane swept along y from h1 to h2, straight
// (linear_sweep) or towards the origin (conic_sweep: at height y the curve is scaled by y).
// The sides are the curve pieces' sweeps: along a ray each piece gives a polynomial in the
// piece's parameter of the piece's degree (POV-Ray's equations); the caps are the curves'
// insides at h1 and h2 (even-odd). `open` leaves the caps out as surfaces; the inside test
// stays the closed solid's, as in POV-Ray.
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/sweep/line_hits.h"
#include "core/shapes/sweep/spline_points.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using namespace sweep;

constexpr int kCapBase = 1, kCapTop = 2;  // surface ids; a side's id is 3 + its piece

class Prism final : public Shape {
 public:
  Prism(ClosedCurves curves, double h1, double h2, bool conic, bool open)
      : c_(std::move(curves)), h1_(h1), h2_(h2), conic_(conic), open_(open) {
    const Vec2 lo = c_.lo(), hi = c_.hi();
    if (c_.empty()) {
      box_ = {Vec3(0, h1_, 0), Vec3(0, h2_, 0)};
    } else if (!conic_) {
      box_ = {Vec3(lo[0], h1_, lo[1]), Vec3(hi[0], h2_, hi[1])};
    } else {  // the curve's box scaled by h1 and by h2
      box_.lo = Vec3(std::min({lo[0] * h1_, lo[0] * h2_, hi[0] * h1_, hi[0] * h2_}), h1_,
                     std::min({lo[1] * h1_, lo[1] * h2_, hi[1] * h1_, hi[1] * h2_}));
      box_.hi = Vec3(std::max({lo[0] * h1_, lo[0] * h2_, hi[0] * h1_, hi[0] * h2_}), h2_,
                     std::max({lo[1] * h1_, lo[1] * h2_, hi[1] * h1_, hi[1] * h2_}));
    }
  }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    LineFrame f;
    if (c_.empty()) return false;
    if (!f.set(ray, 0.5 * (box_.lo + box_.hi))) return inside(ray.origin);
    std::vector<LineHit>& hits = ctx.scratch.get<Scratch>().hits;
    hits.clear();
    sides(f, hits);
    caps(f, hits);
    return emit_by_parity(hits, f, tmin, tmax, out);
  }

  bool inside(const Vec3& p) const override {
    if (!(p.y() > h1_ && p.y() < h2_)) return false;
    if (!conic_) return c_.inside(p.x(), p.z());
    return c_.inside(p.x() / p.y(), p.z() / p.y());  // |y| > 0 here unless h1 < 0 < h2
  }

  AABB bounds() const override { return box_; }
  const char* name() const override { return "prism"; }

 private:
  struct Scratch {
    std::vector<LineHit> hits;
  };
  ClosedCurves c_;
  double h1_, h2_;
  bool conic_, open_;
  AABB box_;

  // The side crossings of the line o + s d: for each piece the polynomial in its parameter
  // whose roots are where the line meets the piece's swept surface.
  void sides(const LineFrame& f, std::vector<LineHit>& hits) const {
    const Vec3& o = f.o;
    const Vec3& d = f.d;
    // Conic: the plane through the origin, the line and the curve point (u, 1, v) holds the
    // point; linear: the vertical plane through the line.
    const double k1 = o.z() * d.y() - o.y() * d.z(), k2 = o.y() * d.x() - o.x() * d.y();
    const double k3 = o.x() * d.z() - o.z() * d.x();
    const auto& segs = c_.segments();
    for (size_t j = 0; j < segs.size(); ++j) {
      const CurveSegment& g = segs[j];
      double e[4];
      for (int i = 0; i < 4; ++i)
        e[i] = conic_ ? k1 * g.c[i][0] + k2 * g.c[i][1] : d.z() * g.c[i][0] - d.x() * g.c[i][1];
      e[0] += conic_ ? k3 : -(d.z() * o.x() - d.x() * o.z());
      double s[3];
      const int n = segment_roots(e, s);
      for (int i = 0; i < n; ++i) side_hit(f, g, s[i], static_cast<int>(j), hits);
    }
  }

  void side_hit(const LineFrame& f, const CurveSegment& g, double w, int j, std::vector<LineHit>& hits) const {
    const Vec3& o = f.o;
    const Vec3& d = f.d;
    const Vec2 q = g.at(w), tan = g.tangent(w);
    double k;
    if (!conic_) {
      k = std::abs(d.x()) > std::abs(d.z()) ? (q[0] - o.x()) / d.x() : (q[1] - o.z()) / d.z();
    } else {  // o + k d = y (q, 1): solve the better-conditioned coordinate
      const double hx = d.x() - q[0] * d.y(), hz = d.z() - q[1] * d.y();
      if (hx == 0 && hz == 0) return;
      k = std::abs(hx) > std::abs(hz) ? (q[0] * o.y() - o.x()) / hx : (q[1] * o.y() - o.z()) / hz;
    }
    if (!std::isfinite(k)) return;
    const Vec3 p = o + k * d;
    if (!(p.y() >= h1_ && p.y() <= h2_)) return;
    Vec3 n(tan[1], 0, -tan[0]);
    if (conic_) n.y() = p.y() != 0 ? -(p.x() * n.x() + p.z() * n.z()) / p.y() : 0;
    hits.push_back({k, n, 3 + j, true});
  }

  void caps(const LineFrame& f, std::vector<LineHit>& hits) const {
    if (f.d.y() == 0) return;
    for (const double h : {h1_, h2_}) {
      if (conic_ && h == 0) continue;  // the apex: a point, no surface
      const double k = (h - f.o.y()) / f.d.y();
      double u = f.o.x() + k * f.d.x(), v = f.o.z() + k * f.d.z();
      if (conic_) u /= h, v /= h;
      if (!c_.inside(u, v)) continue;
      hits.push_back({k, Vec3(0, 1, 0), h == h1_ ? kCapBase : kCapTop, !open_});
    }
  }
};

}  // namespace

std::unique_ptr<Shape> make_prism(ClosedCurves curves, double h1, double h2, bool conic, bool open) {
  if (h1 > h2) std::swap(h1, h2);  // POV-Ray swaps them
  return std::make_unique<Prism>(std::move(curves), h1, h2, conic, open);
}

std::unique_ptr<Shape> make_prism(const ShapeArgs& args) {
  constexpr int kMaxPoints = 1 << 24;  // far beyond any scene; a typo like 1e12 fails here
  if (args.count() < 3) shapes_detail::fail("prism", "needs two heights, a number of points and the points");
  const double h1 = args.components(0)[0], h2 = args.components(1)[0];
  const int n = read_count(args, 2, "prism", kMaxPoints);
  const SplineType type = spline_type(args);
  std::vector<CurveSegment> segs = prism_segments(type, read_points(args, 3, n, "prism"), args);
  return make_prism(ClosedCurves(std::move(segs)), h1, h2, args.flag("conic_sweep"), args.flag("open"));
}

}  // namespace pss
