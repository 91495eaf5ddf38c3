// How the behaviour in julia_fractal.h was measured (POV-Ray 3.7, scenes printing with #debug):
// - escape radius: bisection with inside() along rays from the origin, max_iteration 1 .. 5:
//   the boundary lies where h(max_iteration - 1) reaches 1 + |p| (|p| from 0 to 0.75; 2 from
//   |p| = 1 on) for quaternions, 4 for hypercomplex numbers whatever p and the function;
// - algebras: inside() at 400 random points agrees with quaternion sqr and cube and
//   hypercomplex sqr and reciprocal as defined in julia_algebra.h, and with a slice;
// - slice: the extents of a 4-D ball's slices along +-x, +-y, +-z for several normals;
// - sampling: trace() along chords of a ball of known length: a chord is hit exactly when it
//   is at least 1 / precision long, wherever the ray starts;
// - normal: trace()'s normals equal grad |h(max_iteration)|^2 to 1e-11.
#include "core/shapes/implicit/julia_fractal.h"

#include <algorithm>
#include <cmath>

#include "core/shapes/shape_util.h"

namespace pss {
namespace {

using namespace shapes_detail;

// Bisection of a change of state down to this length (object units): POV-Ray's hit points
// lie within 1e-7 of the exact boundary.
constexpr double kRefineLength = 1e-10;
constexpr int kMaxRefineSteps = 80;
// A ray leaving one of our crossings starts sampling this far past it.
constexpr double kLeaveSkip = 1e-7;

class JuliaFractal final : public Shape {
 public:
  explicit JuliaFractal(const JuliaFractalParams& p) : p_(p) {
    const Quat& n = p.slice_normal;
    for (int k = 0; k < 3; ++k) {
      dirs_[k] = {0, 0, 0, -n[static_cast<size_t>(k)] / n[3]};
      dirs_[k][static_cast<size_t>(k)] = 1;
    }
    radius_ = std::sqrt(p.iteration.bailout2);
    step_ = 1 / std::max(1.0, p.precision);
  }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    return march(ray, tmin, tmax, [&](const LocalCrossing& c) {
      out.push_back(c);
      return true;
    });
  }
  bool first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext&) const override {
    bool found = false;
    march(ray, tmin, tmax, [&](const LocalCrossing& c) {
      hit = c;
      found = true;
      return false;
    });
    return found;
  }
  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const override {
    LocalCrossing c;
    return first_hit(ray, tmin, tmax, c, ctx);
  }
  bool inside(const Vec3& q) const override { return p_.iteration.inside(lift(q)); }
  AABB bounds() const override { return {Vec3::Constant(-radius_), Vec3::Constant(radius_)}; }
  const char* name() const override { return "julia_fractal"; }

 private:
  JuliaFractalParams p_;
  Quat dirs_[3];  // the 4-D directions of the slice's x, y and z
  double radius_ = 2, step_ = 0.05;

  // The 4-D point of the slice n.h = d over the 3-D point q.
  Quat lift(const Vec3& q) const {
    const Quat& n = p_.slice_normal;
    return {q.x(), q.y(), q.z(), (p_.slice_distance - n[0] * q.x() - n[1] * q.y() - n[2] * q.z()) / n[3]};
  }

  LocalCrossing crossing(const Ray& ray, double t, bool entering) const {
    double g[3];
    Vec3 n;
    if (p_.iteration.gradient(lift(ray.at(t)), dirs_, g) && (g[0] != 0 || g[1] != 0 || g[2] != 0))
      n = Vec3(g[0], g[1], g[2]);
    else
      n = entering ? Vec3(-ray.dir) : ray.dir;  // the orbit overflowed: face the ray
    return {t, n, entering, 0, true};
  }

  // The boundary between ta (state `from`) and tb (the other state), as its inside end.
  double refine(const Ray& ray, double ta, double tb, bool from, double dlen) const {
    for (int i = 0; i < kMaxRefineSteps && (tb - ta) * dlen > kRefineLength; ++i) {
      const double tm = 0.5 * (ta + tb);
      if (inside(ray.at(tm)) == from) ta = tm;
      else tb = tm;
    }
    return from ? ta : tb;
  }

  template <class Visit>
  bool march(const Ray& ray, double tmin, double tmax, Visit&& visit) const;
};

// Samples every step_ from the ray's entry into the escape sphere (so the grid is the same
// for any tmin), a change of state between two samples bisected to a crossing. Visit returns
// false to stop. Returns whether ray.at(tmin) is inside.
template <class Visit>
bool JuliaFractal::march(const Ray& ray, double tmin, double tmax, Visit&& visit) const {
  const double dlen = ray.dir.norm();
  if (!(dlen > 0)) return false;
  const double a = dlen * dlen, b = ray.origin.dot(ray.dir), c = ray.origin.squaredNorm() - radius_ * radius_;
  const double disc = b * b - a * c;
  if (!(disc > 0)) return false;
  const double root = std::sqrt(disc), t0 = (-b - root) / a, t1 = (-b + root) / a;
  if (!(t1 > tmin) || !(t0 < tmax)) return false;
  bool state = false;
  double start = t0;
  if (tmin >= t0) {
    state = ray.leaves ? ray.leaves->local_normal.dot(ray.dir) < 0 : inside(ray.at(tmin));
    start = ray.leaves ? tmin + kLeaveSkip / dlen : tmin;
  }
  const bool inside_at_start = tmin >= t0 && state;
  const double dt = step_ / dlen, end = std::min(t1, tmax);
  double prev = start;
  // The first grid point past start; the last sample is the end of the span.
  for (double k = std::floor((start - t0) / dt) + 1;; ++k) {
    const double t = std::min(t0 + k * dt, end);
    if (t > prev) {
      const bool s = inside(ray.at(t));
      if (s != state) {
        const double tc = refine(ray, prev, t, state, dlen);
        state = s;
        if (tc > tmin && tc < tmax && !visit(crossing(ray, tc, s))) return inside_at_start;
      }
      prev = t;
    }
    if (t >= end) break;
  }
  if (state && t1 < tmax) visit(crossing(ray, t1, false));  // only on the escape sphere itself
  return inside_at_start;
}

}  // namespace

std::unique_ptr<Shape> make_julia_fractal(JuliaFractalParams p) {
  const char* shape = "julia_fractal";
  JuliaIteration& it = p.iteration;
  for (double v : it.p)
    if (!std::isfinite(v)) fail(shape, "the julia parameter must be finite");
  if (it.algebra == JuliaAlgebra::Quaternion && it.function != JuliaFunction::Sqr && it.function != JuliaFunction::Cube)
    fail(shape, std::string("quaternion has only sqr and cube, not ") +
                    julia_function_names()[static_cast<int>(it.function)] + " (use hypercomplex)");
  if (!(it.max_iteration >= 1 && it.max_iteration <= kMaxJuliaIterations))
    fail(shape, "max_iteration must be from 1 to " + std::to_string(kMaxJuliaIterations) + ", got " +
                    std::to_string(it.max_iteration));
  if (!(p.precision > 0) || !std::isfinite(p.precision))
    fail(shape, "precision must be positive, got " + (std::isnan(p.precision) ? std::string("NaN") : num(p.precision)));
  if (!std::isfinite(it.power.real()) || !std::isfinite(it.power.imag())) fail(shape, "pwr's values must be finite");
  double n2 = 0;
  for (double v : p.slice_normal) {
    if (!std::isfinite(v)) fail(shape, "the slice normal must be finite");
    n2 += v * v;
  }
  if (!(n2 > 0) || p.slice_normal[3] == 0 || !std::isfinite(p.slice_distance))
    fail(shape, "the slice normal must not be zero nor have a zero fourth component, and its distance must be finite");
  for (double& v : p.slice_normal) v /= std::sqrt(n2);
  const double pn = std::sqrt(it.p[0] * it.p[0] + it.p[1] * it.p[1] + it.p[2] * it.p[2] + it.p[3] * it.p[3]);
  const double radius = it.algebra == JuliaAlgebra::Hypercomplex ? 4 : std::min(2.0, 1 + pn);
  it.bailout2 = radius * radius;
  // Samples along the longest chord times iterations per sample: a ray must end.
  const double work = 2 * radius * std::max(1.0, p.precision) * it.max_iteration;
  if (!(work <= kMaxJuliaWork))
    fail(shape, "precision " + num(p.precision) + " with max_iteration " + std::to_string(it.max_iteration) +
                    " would take over " + num(kMaxJuliaWork) + " iterations per ray");
  return std::make_unique<JuliaFractal>(p);
}

}  // namespace pss
