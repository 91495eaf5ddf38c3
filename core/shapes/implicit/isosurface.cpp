#include "core/shapes/implicit/isosurface.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "core/shapes/shape_util.h"

namespace pss {
namespace {

using namespace shapes_detail;

// A sample of the signed function along the ray: g = sign * (F - threshold), positive on the
// side the ray is in.
struct Sample {
  double t, g;
};

// Subdivision never goes deeper than this (2^60 steps across the span); with the bound on
// span / accuracy checked at construction it is never reached.
constexpr int kMaxDepth = 60;

class Isosurface final : public Shape {
 public:
  explicit Isosurface(IsosurfaceParams p) : p_(std::move(p)) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override;
  bool inside(const Vec3& p) const override;
  AABB bounds() const override { return p_.container.bounds(); }
  const char* name() const override { return "isosurface"; }
  void render_notes(std::vector<std::string>& out) const override;

 private:
  IsosurfaceParams p_;
  // The steepest difference quotient any ray met (POV-Ray's "maximum gradient found"); the
  // maximum of all rays', so the same for any thread count.
  mutable std::atomic<double> found_gradient_{0};

  struct Search {
    const Ray& ray;
    ThreadContext& ctx;
    double dlen;
    double sign = 1;
    double maxg;
    double gradient = 0;  // the steepest quotient seen on this ray
  };

  double value(const Search& s, double t) const {
    return s.sign * (p_.function->eval(s.ray.at(t), s.ctx) - p_.threshold);
  }
  bool first_root(Search& s, double t1, double t2, double& root) const;
  Vec3 gradient_normal(const Vec3& p, ThreadContext& ctx) const;
  void note_gradient(double g) const;
};

// POV-Ray's Function_Find_Root: the span [t1, t2] holds no root while g1 + g2 exceeds what
// the gradient bound lets the function fall over its length; otherwise it is halved, the
// nearer half first. A root is reported at the far end of the first span shorter than the
// accuracy whose end is on the other side (g < 0). Iterative, with a fixed stack.
bool Isosurface::first_root(Search& s, double t1, double t2, double& root) const {
  struct RootSpan {
    Sample a, b;
    int depth;
  };
  RootSpan stack[kMaxDepth + 2];
  int n = 0;
  stack[n++] = {{t1, value(s, t1)}, {t2, value(s, t2)}, 0};
  if (p_.evaluate && s.maxg > p_.eval[0]) s.maxg *= p_.eval[2];
  while (n > 0) {
    const RootSpan sp = stack[--n];
    const double len = sp.b.t - sp.a.t;
    const double quotient = std::abs(sp.b.g - sp.a.g) / (s.dlen * len);
    if (quotient > s.gradient) s.gradient = quotient;
    if (p_.evaluate && s.maxg < quotient * p_.eval[1]) s.maxg = quotient * p_.eval[1] * p_.eval[1];
    if (len < p_.accuracy || sp.depth >= kMaxDepth) {
      if (sp.b.g < 0) {
        root = sp.b.t;
        return true;
      }
      continue;
    }
    if (!(sp.a.g + sp.b.g - s.maxg * s.dlen * len < 0)) continue;  // no room for a root (or NaN)
    const double tm = sp.a.t + 0.5 * len;
    const Sample mid{tm, value(s, tm)};
    stack[n++] = {mid, sp.b, sp.depth + 1};
    stack[n++] = {sp.a, mid, sp.depth + 1};
  }
  return false;
}

bool Isosurface::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                           ThreadContext& ctx) const {
  double t_in, t_out;
  int side_in = 0, side_out = 0;
  const double dlen = ray.dir.norm();
  if (!(dlen > 0) || !p_.container.span(ray, t_in, t_out, side_in, side_out) || !(t_out > tmin))
    return false;
  Search s{ray, ctx, dlen, 1, p_.evaluate ? p_.eval[0] : p_.max_gradient, 0};
  const double skip = 5 * p_.accuracy;  // past a root before the search resumes, as POV-Ray
  double start = tmin;
  bool inside_start;
  if (t_in > tmin) {  // the ray enters the container in range
    inside_start = false;
    if (t_in >= tmax) return false;
    start = t_in;
  } else if (ray.leaves) {
    // The ray leaves one of our crossings: which side it goes to is known from its normal
    // (the root lies up to the accuracy past the surface, so F there says nothing).
    inside_start = ray.leaves->local_normal.dot(ray.dir) < 0;
    start = tmin + skip;
  } else {
    inside_start = p_.container.inside(ray.at(tmin)) &&
                   p_.function->eval(ray.at(tmin), ctx) - p_.threshold < 0;
  }
  bool state = inside_start;
  const double end = std::min(t_out, tmax);
  if (t_in > tmin && p_.function->eval(ray.at(t_in), ctx) - p_.threshold < 0) {
    state = true;  // the container cuts the solid: its face is the surface here
    out.push_back({t_in, p_.container.normal(ray.at(t_in), side_in), true, side_in, !p_.open});
    start = t_in + skip;
  }
  while (end - start >= p_.accuracy) {
    s.sign = state ? -1 : 1;
    double root;
    if (!first_root(s, start, end, root)) break;
    state = !state;
    out.push_back({root, gradient_normal(ray.at(root), ctx), state, 0, true});
    start = root + skip;
  }
  if (state && t_out < tmax)
    out.push_back({t_out, p_.container.normal(ray.at(t_out), side_out), false, side_out, !p_.open});
  note_gradient(s.gradient);
  return inside_start;
}

// POV-Ray's normal: forward differences with the accuracy as the step.
Vec3 Isosurface::gradient_normal(const Vec3& p, ThreadContext& ctx) const {
  const Function& f = *p_.function;
  const double h = p_.accuracy, f0 = f.eval(p, ctx);
  Vec3 n(f.eval(Vec3(p.x() + h, p.y(), p.z()), ctx) - f0, f.eval(Vec3(p.x(), p.y() + h, p.z()), ctx) - f0,
         f.eval(Vec3(p.x(), p.y(), p.z() + h), ctx) - f0);
  if (!(n.squaredNorm() > 0) || !n.allFinite()) n = Vec3(1, 0, 0);
  return n;
}

bool Isosurface::inside(const Vec3& p) const {
  if (!p_.container.inside(p)) return false;
  // Shape::inside has no thread context; the function's stack for these calls is this
  // thread's own (made once per thread, reused).
  thread_local ThreadContext ctx;
  return p_.function->eval(p, ctx) - p_.threshold < 0;
}

void Isosurface::note_gradient(double g) const {
  double seen = found_gradient_.load(std::memory_order_relaxed);
  while (g > seen && !found_gradient_.compare_exchange_weak(seen, g, std::memory_order_relaxed)) {
  }
}

// POV-Ray's end-of-render warnings, with its thresholds (they are not the manual's, which
// gives no numbers): too low a max_gradient may leave holes; one much too high is slow.
void Isosurface::render_notes(std::vector<std::string>& out) const {
  const double found = found_gradient_.load(), set = p_.max_gradient;
  constexpr double kEpsilon = 1e-10;
  if (p_.evaluate || !(found > kEpsilon) || !(set > kEpsilon)) return;
  const double diff = set - found, prop = std::abs(set / found);
  char text[320];
  if ((prop <= 0.9 && diff <= -0.5) || ((prop <= 0.95 || diff <= -0.1) && set < 10)) {
    std::snprintf(text, sizeof text,
                  "the maximum gradient found was %.3f, but max_gradient of the isosurface was set to %.3f: "
                  "the isosurface may contain holes (adjust max_gradient to render it properly)",
                  found, set);
  } else if (diff >= 10 || (prop >= 1.1 && diff >= 0.5)) {
    std::snprintf(text, sizeof text,
                  "the maximum gradient found was %.3f, but max_gradient of the isosurface was set to %.3f "
                  "(adjust max_gradient to render the isosurface faster)",
                  found, set);
  } else {
    return;
  }
  out.push_back(p_.where + text);
}

}  // namespace

std::unique_ptr<Shape> make_isosurface(IsosurfaceParams p) {
  if (!p.function) fail("isosurface", "needs a function");
  if (p.function->kind() != Function::Kind::Float || p.function->param_count() != 3)
    fail("isosurface", "the function must be a float function of x, y, z");
  if (!p.function->unavailable().empty()) fail("isosurface", p.function->unavailable());
  if (!(p.accuracy > 0) || !std::isfinite(p.accuracy))
    fail("isosurface", "accuracy must be positive, got " + num(p.accuracy));
  if (!(p.max_gradient > 0) || !std::isfinite(p.max_gradient))
    fail("isosurface", "max_gradient must be positive, got " + num(p.max_gradient));
  if (!std::isfinite(p.threshold)) fail("isosurface", "threshold must be finite");
  const double diag = p.container.diagonal();
  if (!(diag > 0) || !std::isfinite(diag)) fail("isosurface", "the container must have a positive, finite size");
  // Subdivision to the accuracy across the container: 2^40 steps would run for hours.
  if (diag / p.accuracy > 1e12)
    fail("isosurface", "accuracy " + num(p.accuracy) + " is too fine for a container " + num(diag) + " across");
  if (p.evaluate)
    for (double e : p.eval)
      if (!(e > 0) || !std::isfinite(e)) fail("isosurface", "evaluate's values must be positive and finite");
  return std::make_unique<Isosurface>(std::move(p));
}

}  // namespace pss

namespace pss {

std::unique_ptr<Shape> make_isosurface(const ShapeArgs& args) {
  IsosurfaceParams p;
  p.function = args.function(0);
  if (const auto c = args.keyword_object("contained_by")) p.container = container_of(*c, "isosurface");
  p.threshold = args.keyword_number("threshold").value_or(p.threshold);
  p.accuracy = args.keyword_number("accuracy").value_or(p.accuracy);
  p.max_gradient = args.keyword_number("max_gradient").value_or(p.max_gradient);
  if (const auto e = args.keyword_numbers("evaluate")) {
    p.evaluate = true;
    for (int i = 0; i < 3; ++i) p.eval[i] = e->at(static_cast<size_t>(i));
  }
  p.open = args.flag("open");
  // max_trace N / all_intersections: every crossing is always found (CSG needs them all).
  if (const auto m = args.keyword_number("max_trace"); m && !(*m >= 1))
    shapes_detail::fail("isosurface", "max_trace must be at least 1, got " + shapes_detail::num(*m));
  p.where = args.warning_prefix();
  return make_isosurface(std::move(p));
}

}  // namespace pss
