// sor: a surface of revolution about the y axis whose squared radius is, between each two
// consecutive points, a cubic in the height (POV-Ray's Hermite pieces: through points i+1
// and i+2, slopes from points i and i+3; N points make N - 3 pieces). The ends are flat discs
// unless `open`. Along a ray the squared radius condition is a cubic in the ray parameter.
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/sweep/line_hits.h"
#include "core/shapes/sweep/spline_points.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using namespace sweep;
using shapes_detail::fail;
using shapes_detail::real_roots;

// r^2 = c[0] + c[1] t + c[2] t^2 + c[3] t^3 with t = y - y0, for y in [y0, y1].
struct SorPiece {
  double y0, y1;
  double c[4];
  double r2(double y) const { return shapes_detail::poly_eval(c, 3, y - y0); }
  double slope(double y) const {
    const double t = y - y0;
    return c[1] + t * (2 * c[2] + 3 * t * c[3]);
  }
};

constexpr int kBase = 1, kCap = 2;  // surface ids; a piece's is 3 + its index

class Sor final : public Shape {
 public:
  Sor(std::vector<SorPiece> pieces, bool open) : p_(std::move(pieces)), open_(open) {
    double r2 = 0;
    for (const SorPiece& q : p_) {
      r2 = std::max({r2, q.r2(q.y0), q.r2(q.y1)});
      const double d[3] = {q.c[1], 2 * q.c[2], 3 * q.c[3]};
      double t[2];
      const int n = real_roots(d, 2, 0, q.y1 - q.y0, t);
      for (int i = 0; i < n; ++i) r2 = std::max(r2, q.r2(q.y0 + t[i]));
    }
    const double r = std::sqrt(r2);
    box_ = {Vec3(-r, p_.front().y0, -r), Vec3(r, p_.back().y1, r)};
    base_r2_ = std::max(0.0, p_.front().r2(p_.front().y0));
    cap_r2_ = std::max(0.0, p_.back().r2(p_.back().y1));
  }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    LineFrame f;
    if (!f.set(ray, 0.5 * (box_.lo + box_.hi))) return inside(ray.origin);
    std::vector<LineHit>& hits = ctx.scratch.get<Scratch>().hits;
    hits.clear();
    const double reach = 1.0001 * 0.5 * (box_.hi - box_.lo).norm() + 1e-9;
    for (size_t j = 0; j < p_.size(); ++j) piece_hits(f, p_[j], static_cast<int>(j), reach, hits);
    if (f.d.y() != 0) {
      disc(f, box_.lo.y(), base_r2_, kBase, hits);
      disc(f, box_.hi.y(), cap_r2_, kCap, hits);
    }
    return emit_by_parity(hits, f, tmin, tmax, out);
  }

  bool inside(const Vec3& p) const override {
    if (!(p.y() > box_.lo.y() && p.y() < box_.hi.y())) return false;
    const double rr = p.x() * p.x() + p.z() * p.z();
    for (const SorPiece& q : p_)
      if (p.y() >= q.y0 && p.y() < q.y1) return rr < q.r2(p.y());
    return false;
  }

  AABB bounds() const override { return box_; }
  const char* name() const override { return "sor"; }

  // POV-Ray's sor uv: u the angle from +x towards +z over 2 pi; v the height within its
  // piece, over the pieces (the discs: from the rim in).
  bool uv(const Vec3& p, int id, double& u, double& v) const override {
    const double a = std::atan2(p.z(), p.x());
    u = (a < 0 ? a + 2 * kPi : a) / (2 * kPi);
    const double rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
    const double n = static_cast<double>(p_.size());
    if (id == kBase) v = base_r2_ > 0 ? rho / std::sqrt(base_r2_) - 1 : 0;
    else if (id == kCap) v = cap_r2_ > 0 ? 2 - rho / std::sqrt(cap_r2_) : 1;
    else {
      const SorPiece& q = p_[static_cast<size_t>(id - 3)];
      v = ((p.y() - q.y0) / (q.y1 - q.y0) + (id - 3)) / n;
    }
    return true;
  }

 private:
  struct Scratch {
    std::vector<LineHit> hits;
  };
  std::vector<SorPiece> p_;
  bool open_;
  AABB box_;
  double base_r2_ = 0, cap_r2_ = 0;

  // |o_xz + s d_xz|^2 - r2(o.y + s d.y) = 0: a cubic in s.
  void piece_hits(const LineFrame& f, const SorPiece& q, int j, double reach, std::vector<LineHit>& hits) const {
    const Vec3& o = f.o;
    const Vec3& d = f.d;
    const double y0 = o.y() - q.y0, dy = d.y();
    // r2 composed with t = y0 + s dy (Horner on polynomials).
    double e[4] = {q.c[3], 0, 0, 0};
    for (int k = 2; k >= 0; --k) {
      for (int i = 3; i >= 1; --i) e[i] = e[i] * y0 + e[i - 1] * dy;
      e[0] = e[0] * y0 + q.c[k];
    }
    for (double& c : e) c = -c;
    e[0] += o.x() * o.x() + o.z() * o.z();
    e[1] += 2 * (o.x() * d.x() + o.z() * d.z());
    e[2] += d.x() * d.x() + d.z() * d.z();
    double lo = -reach, hi = reach;
    if (dy != 0) {
      const double a = (q.y0 - o.y()) / dy, b = (q.y1 - o.y()) / dy;
      lo = std::max(lo, std::min(a, b) - 1e-9), hi = std::min(hi, std::max(a, b) + 1e-9);
    }
    if (!(lo < hi)) return;
    double s[3];
    const int n = real_roots(e, 3, lo, hi, s);
    for (int i = 0; i < n; ++i) {
      const Vec3 p = o + s[i] * d;
      if (!(p.y() >= q.y0 && p.y() < q.y1)) continue;
      hits.push_back({s[i], Vec3(2 * p.x(), -q.slope(p.y()), 2 * p.z()), 3 + j, true});
    }
  }

  void disc(const LineFrame& f, double y, double r2, int id, std::vector<LineHit>& hits) const {
    const double s = (y - f.o.y()) / f.d.y();
    const Vec3 p = f.o + s * f.d;
    if (p.x() * p.x() + p.z() * p.z() < r2) hits.push_back({s, Vec3(0, 1, 0), id, !open_});
  }
};

// POV-Ray's pieces: r^2 Hermite-interpolated in y between points i+1 and i+2.
std::vector<SorPiece> sor_pieces(const std::vector<Vec2>& p) {
  std::vector<SorPiece> out;
  for (size_t i = 0; i + 3 < p.size(); ++i) {
    const double dy02 = p[i + 2][1] - p[i][1], dy13 = p[i + 3][1] - p[i + 1][1];
    const double h = p[i + 2][1] - p[i + 1][1];
    if (std::abs(dy02) < 1e-10 || std::abs(dy13) < 1e-10 || !(h > 0))
      fail("sor", "point " + std::to_string(i + 3) + ": the heights must increase");
    const double k0 = p[i + 1][0] * p[i + 1][0], k1 = p[i + 2][0] * p[i + 2][0];
    const double k2 = 2 * p[i + 1][0] * (p[i + 2][0] - p[i][0]) / dy02;
    const double k3 = 2 * p[i + 2][0] * (p[i + 3][0] - p[i + 1][0]) / dy13;
    SorPiece q{p[i + 1][1], p[i + 2][1], {k0, k2, (3 * (k1 - k0) / h - 2 * k2 - k3) / h, (k2 + k3 - 2 * (k1 - k0) / h) / (h * h)}};
    out.push_back(q);
  }
  return out;
}

}  // namespace

std::unique_ptr<Shape> make_sor(const ShapeArgs& args) {
  constexpr int kMaxPoints = 1 << 24;
  if (args.count() < 1) fail("sor", "needs a number of points and the points");
  const int n = read_count(args, 0, "sor", kMaxPoints);
  if (n < 4) fail("sor", "needs at least four points, got " + std::to_string(n));
  const std::vector<Vec2> p = read_points(args, 1, n, "sor");
  for (int i = 0; i < n; ++i) {
    const Vec2& q = p[static_cast<size_t>(i)];
    if (q[0] < 0) fail("sor", "point " + std::to_string(i + 1) + " has a negative radius " + shapes_detail::num(q[0]));
    if (i > 1 && i < n - 1 && !(q[1] > p[static_cast<size_t>(i - 1)][1]))
      fail("sor", "point " + std::to_string(i + 1) + ": the heights must increase");
  }
  return std::make_unique<Sor>(sor_pieces(p), args.flag("open"));
}

}  // namespace pss
