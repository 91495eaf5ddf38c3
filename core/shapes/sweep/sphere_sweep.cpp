// sphere_sweep: a sphere moved along a spline through its centres, its radius interpolated by
// the same spline. linear_spline: the union of the spheres and, between each two, the cone
// frustum tangent to both (exact, POV-Ray's construction). b_spline (uniform cubic B-spline)
// and cubic_spline (Catmull-Rom): each piece is followed by kPieces such sphere-and-frustum
// steps, an approximation of the swept envelope whose error shrinks with the square of the
// step (documented in docs/language.md). The union is taken on the ray: every convex part
// gives its span, the spans are merged, and the merged ends are the crossings.
#include <algorithm>
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using shapes_detail::fail;

constexpr int kPieces = 24;  // steps per b_spline / cubic_spline piece

struct Ball {
  Vec3 c;
  double r;
};

struct Part {
  std::unique_ptr<Shape> shape;
  Vec3 centre;  // bounding sphere, for a quick miss test
  double radius;
};

class SphereSweep final : public Shape {
 public:
  explicit SphereSweep(const std::vector<Ball>& balls) {
    for (size_t i = 0; i < balls.size(); ++i) {
      parts_.push_back({make_sphere(balls[i].c, balls[i].r), balls[i].c, balls[i].r});
      box_.extend(balls[i].c - Vec3::Constant(balls[i].r));
      box_.extend(balls[i].c + Vec3::Constant(balls[i].r));
      if (i + 1 < balls.size()) add_frustum(balls[i], balls[i + 1]);
    }
  }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    Scratch& s = ctx.scratch.get<Scratch>();
    s.spans.clear();
    const double dd = ray.dir.squaredNorm();
    if (!(dd > 0)) return inside(ray.origin);
    for (const Part& p : parts_) {
      const Vec3 oc = p.centre - ray.origin;
      const double tc = oc.dot(ray.dir) / dd;
      if ((oc - tc * ray.dir).squaredNorm() > p.radius * p.radius * (1 + 1e-9)) continue;
      s.found.clear();
      const bool in = p.shape->intersect(ray, -kInfinity, kInfinity, s.found, ctx);
      if (in || s.found.size() != 2) continue;  // convex and bounded: one span, entered first
      s.spans.push_back({s.found[0], s.found[1]});
    }
    std::sort(s.spans.begin(), s.spans.end(), [](const Span& a, const Span& b) { return a.in.t < b.in.t; });
    // Merge, then clip to (tmin, tmax).
    bool inside_start = false;
    for (size_t i = 0; i < s.spans.size();) {
      LocalCrossing in = s.spans[i].in, end = s.spans[i].out;
      size_t j = i + 1;
      for (; j < s.spans.size() && s.spans[j].in.t <= end.t; ++j)
        if (s.spans[j].out.t > end.t) end = s.spans[j].out;
      i = j;
      if (in.t <= tmin && tmin < end.t) inside_start = true;
      if (in.t > tmin && in.t < tmax) out.push_back(in);
      if (end.t > tmin && end.t < tmax) out.push_back(end);
    }
    return inside_start;
  }

  bool inside(const Vec3& p) const override {
    for (const Part& q : parts_)
      if (q.shape->inside(p)) return true;
    return false;
  }
  AABB bounds() const override { return box_; }
  const char* name() const override { return "sphere_sweep"; }

 private:
  struct Span {
    LocalCrossing in, out;
  };
  struct Scratch {
    std::vector<Span> spans;
    std::vector<LocalCrossing> found;
  };
  std::vector<Part> parts_;
  AABB box_;

  // The frustum tangent to both spheres (none when one holds the other).
  void add_frustum(const Ball& a, const Ball& b) {
    const Vec3 axis = b.c - a.c;
    const double d = axis.norm();
    if (!(d > std::abs(a.r - b.r) * (1 + 1e-12))) return;
    const Vec3 u = axis / d;
    const double k = (a.r - b.r) / d, s = std::sqrt(1 - k * k);
    const Vec3 p0 = a.c + u * (a.r * k), p1 = b.c + u * (b.r * k);
    if (!((p1 - p0).dot(u) > 1e-12 * d)) return;
    parts_.push_back({make_cone(p0, a.r * s, p1, b.r * s, false), 0.5 * (a.c + b.c), 0.5 * d + std::max(a.r, b.r)});
  }
};

// Uniform cubic B-spline and Catmull-Rom weights of points i..i+3 at w in [0, 1].
void weights(bool bspline, double w, double (&k)[4]) {
  const double w2 = w * w, w3 = w2 * w;
  if (bspline) {
    k[0] = (1 - 3 * w + 3 * w2 - w3) / 6, k[1] = (4 - 6 * w2 + 3 * w3) / 6;
    k[2] = (1 + 3 * w + 3 * w2 - 3 * w3) / 6, k[3] = w3 / 6;
  } else {
    k[0] = 0.5 * (-w + 2 * w2 - w3), k[1] = 0.5 * (2 - 5 * w2 + 3 * w3);
    k[2] = 0.5 * (w + 4 * w2 - 3 * w3), k[3] = 0.5 * (-w2 + w3);
  }
}

std::vector<Ball> spline_balls(const std::vector<Ball>& p, bool bspline) {
  std::vector<Ball> out;
  for (size_t i = 0; i + 3 < p.size(); ++i)
    for (int step = (i == 0 ? 0 : 1); step <= kPieces; ++step) {
      double k[4];
      weights(bspline, step / double(kPieces), k);
      Ball b{Vec3::Zero(), 0};
      for (int j = 0; j < 4; ++j) b.c += k[j] * p[i + static_cast<size_t>(j)].c, b.r += k[j] * p[i + static_cast<size_t>(j)].r;
      if (b.r > 0) out.push_back(b);
    }
  return out;
}

}  // namespace

std::unique_ptr<Shape> make_sphere_sweep(const ShapeArgs& args) {
  constexpr int kMaxSpheres = 1 << 20;
  const bool bspline = args.flag("b_spline"), cubic = args.flag("cubic_spline");
  if (!bspline && !cubic && !args.flag("linear_spline"))
    fail("sphere_sweep", "needs linear_spline, b_spline or cubic_spline");
  if (args.count() < 1) fail("sphere_sweep", "needs a number of spheres and the spheres");
  const std::vector<double> nv = args.components(0);
  if (nv.size() != 1 || !(nv[0] >= 0) || nv[0] > kMaxSpheres)
    fail("sphere_sweep", "the number of spheres must be in [0, " + std::to_string(kMaxSpheres) + "]");
  const int n = static_cast<int>(nv[0]);
  const int least = bspline || cubic ? 4 : 2;
  if (n < least) fail("sphere_sweep", "needs at least " + std::to_string(least) + " spheres, got " + std::to_string(n));
  if (args.count() - 1 != 2 * n)
    fail("sphere_sweep", std::to_string(n) + " spheres declared, " + std::to_string((args.count() - 1) / 2) + " given");
  std::vector<Ball> balls;
  for (int i = 0; i < n; ++i) {
    const std::vector<double> c = args.components(1 + 2 * i), r = args.components(2 + 2 * i);
    if (c.size() != 3 || r.size() != 1)
      fail("sphere_sweep", "sphere " + std::to_string(i + 1) + " must be a centre <x, y, z> and a radius");
    if (!(r[0] > 0)) fail("sphere_sweep", "sphere " + std::to_string(i + 1) + " has radius " + shapes_detail::num(r[0]));
    balls.push_back({Vec3(c[0], c[1], c[2]), r[0]});
  }
  return std::make_unique<SphereSweep>(bspline || cubic ? spline_balls(balls, bspline) : balls);
}

}  // namespace pss
