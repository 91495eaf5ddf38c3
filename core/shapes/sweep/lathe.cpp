// lathe: a profile curve (u = radius, v = height) turned about the y axis. Along a ray
// o + s d with d.y != 0 the height fixes s = (v(w) - o.y) / d.y, and the radius condition
// |o_xz + s d_xz|^2 = u(w)^2 becomes a polynomial in the piece's parameter w of twice the
// piece's degree (up to 6), solved with the shared root finder; a level ray meets the
// heights v(w) = o.y and then a circle. Inside: POV-Ray's even-odd count of the profile's
// crossings outward from the point's radius at its height.
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/sweep/line_hits.h"
#include "core/shapes/sweep/spline_points.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using namespace sweep;
using shapes_detail::real_roots;

// a * b for polynomials of degree 3 (ascending), into out (degree 6).
void multiply_add(const double* a, const double* b, double scale, double* out) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i + j] += scale * a[i] * b[j];
}

class Lathe final : public Shape {
 public:
  explicit Lathe(std::vector<CurveSegment> profile) : segs_(std::move(profile)) {
    double r = 0, lo = kInfinity, hi = -kInfinity;
    for (const CurveSegment& g : segs_) {
      r = std::max({r, std::abs(g.lo[0]), std::abs(g.hi[0])});
      lo = std::min(lo, g.lo[1]), hi = std::max(hi, g.hi[1]);
    }
    box_ = {Vec3(-r, lo, -r), Vec3(r, hi, r)};
  }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    LineFrame f;
    if (!f.set(ray, Vec3(0, 0.5 * (box_.lo.y() + box_.hi.y()), 0))) return inside(ray.origin);
    std::vector<LineHit>& hits = ctx.scratch.get<Scratch>().hits;
    hits.clear();
    for (size_t j = 0; j < segs_.size(); ++j) {
      // A piece on the axis is no surface; its near-double roots would only add noise.
      if (on_axis(segs_[j])) continue;
      if (std::abs(f.d.y()) > 1e-9) slanted(f, segs_[j], static_cast<int>(j), hits);
      else level(f, segs_[j], static_cast<int>(j), hits);
    }
    return emit_by_parity(hits, f, tmin, tmax, out);
  }

  bool inside(const Vec3& p) const override {
    const double r = std::sqrt(p.x() * p.x() + p.z() * p.z());
    bool in = false;
    for (const CurveSegment& g : segs_) {
      if (p.y() < g.lo[1] || p.y() > g.hi[1] || r > g.hi[0]) continue;
      const double e[4] = {g.c[0][1] - p.y(), g.c[1][1], g.c[2][1], g.c[3][1]};
      double w[3];
      const int n = segment_roots(e, w);
      for (int i = 0; i < n; ++i)
        if (g.at(w[i])[0] > r) in = !in;
    }
    return in;
  }

  AABB bounds() const override { return box_; }
  const char* name() const override { return "lathe"; }

  // POV-Ray's lathe uv: u the angle from +x towards +z over 2 pi, v the profile parameter
  // over the pieces (piece + w) / pieces.
  bool uv(const Vec3& p, int surface_id, double& u, double& v) const override {
    const double a = std::atan2(p.z(), p.x());
    u = (a < 0 ? a + 2 * kPi : a) / (2 * kPi);
    const int j = surface_id >> 20;
    v = std::min(1.0, (j + (surface_id & 0xFFFFF) / double(0xFFFFF)) / static_cast<double>(segs_.size()));
    return true;
  }

 private:
  struct Scratch {
    std::vector<LineHit> hits;
  };
  std::vector<CurveSegment> segs_;
  AABB box_;

  static bool on_axis(const CurveSegment& g) {
    return g.c[0][0] == 0 && g.c[1][0] == 0 && g.c[2][0] == 0 && g.c[3][0] == 0;
  }

  // The piece's parameter w, kept in the surface id (20 bits) for uv.
  static int id_of(int j, double w) { return (j << 20) | static_cast<int>(std::clamp(w, 0.0, 1.0) * 0xFFFFF); }

  void add(const LineFrame& f, const CurveSegment& g, int j, double w, double s, std::vector<LineHit>& hits) const {
    const Vec3 p = f.o + s * f.d;
    const Vec2 tan = g.tangent(w);
    const double r = std::sqrt(p.x() * p.x() + p.z() * p.z());
    // The profile's normal (v', -u') turned about the axis.
    const Vec3 n = r > 0 ? Vec3(tan[1] * p.x() / r, -tan[0], tan[1] * p.z() / r) : Vec3(0, -tan[0], 0);
    hits.push_back({s, n.squaredNorm() > 0 ? n : Vec3(0, 1, 0), id_of(j, w), true});
  }

  void slanted(const LineFrame& f, const CurveSegment& g, int j, std::vector<LineHit>& hits) const {
    const Vec3& o = f.o;
    const Vec3& d = f.d;
    const double dy = d.y();
    // Y(w) = v(w) - o.y; |dy o_xz + Y d_xz|^2 - dy^2 u(w)^2 = 0.
    const double Y[4] = {g.c[0][1] - o.y(), g.c[1][1], g.c[2][1], g.c[3][1]};
    const double U[4] = {g.c[0][0], g.c[1][0], g.c[2][0], g.c[3][0]};
    const double oo = o.x() * o.x() + o.z() * o.z(), m = o.x() * d.x() + o.z() * d.z();
    const double dd = d.x() * d.x() + d.z() * d.z();
    double e[7] = {dy * dy * oo, 0, 0, 0, 0, 0, 0};
    for (int i = 0; i < 4; ++i) e[i] += 2 * dy * m * Y[i];
    multiply_add(Y, Y, dd, e);
    multiply_add(U, U, -dy * dy, e);
    double w[6];
    const int n = real_roots(e, 6, -1e-12, 1 - 1e-12, w);
    for (int i = 0; i < n; ++i) add(f, g, j, w[i], (g.at(w[i])[1] - o.y()) / dy, hits);
  }

  void level(const LineFrame& f, const CurveSegment& g, int j, std::vector<LineHit>& hits) const {
    const double e[4] = {g.c[0][1] - f.o.y(), g.c[1][1], g.c[2][1], g.c[3][1]};
    double w[3];
    const int n = segment_roots(e, w);
    const double dd = f.d.x() * f.d.x() + f.d.z() * f.d.z();
    if (!(dd > 0)) return;
    const double m = f.o.x() * f.d.x() + f.o.z() * f.d.z();
    const double oo = f.o.x() * f.o.x() + f.o.z() * f.o.z();
    for (int i = 0; i < n; ++i) {
      const double r = g.at(w[i])[0];
      const double disc = m * m - dd * (oo - r * r);
      if (!(disc > 0)) continue;
      const double q = std::sqrt(disc);
      add(f, g, j, w[i], (-m - q) / dd, hits);
      add(f, g, j, w[i], (-m + q) / dd, hits);
    }
  }
};

}  // namespace

std::unique_ptr<Shape> make_lathe(std::vector<CurveSegment> profile) {
  return std::make_unique<Lathe>(std::move(profile));
}

std::unique_ptr<Shape> make_lathe(const ShapeArgs& args) {
  constexpr int kMaxPoints = 1 << 24;
  if (args.count() < 1) shapes_detail::fail("lathe", "needs a number of points and the points");
  const int n = read_count(args, 0, "lathe", kMaxPoints);
  return make_lathe(lathe_segments(spline_type(args), read_points(args, 1, n, "lathe")));
}

}  // namespace pss
