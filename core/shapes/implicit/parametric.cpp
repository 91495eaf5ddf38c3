#include "core/shapes/implicit/parametric.h"

#include <algorithm>
#include <cmath>

#include "core/shapes/shape_util.h"

namespace pss {
namespace {

using namespace shapes_detail;

// A piece of the (u, v) rectangle, and its node in the precomputed tree (-1 below it).
struct Piece {
  double u0, u1, v0, v1;
  int level;
  long node;
};

struct Hit {
  double t, u, v;
};

// Halvings never go deeper (the factory bounds range / accuracy by 2^40 on each side).
constexpr int kMaxLevels = 96;
// A ray stops searching after this many pieces (a surface folded onto one point would
// otherwise take hours); real surfaces need a few thousand.
constexpr long kMaxPiecesPerRay = 100000;

class Parametric final : public Shape {
 public:
  explicit Parametric(ParametricParams p) : p_(std::move(p)) { precompute(); }

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override;
  bool first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext& ctx) const override;
  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const override {
    double ta, tb;
    Hit h;
    return window(ray, tmin, tmax, ta, tb) && search(ray, ta, tb, true, h, ctx);
  }
  bool inside(const Vec3&) const override { return false; }  // a surface: nothing is inside
  AABB bounds() const override { return p_.container.bounds(); }
  const char* name() const override { return "parametric"; }
  bool uv(const Vec3&, int, double&, double&) const override { return false; }

 private:
  ParametricParams p_;
  std::vector<float> tree_;  // per node: lo x, y, z, hi x, y, z

  Vec3 point(double u, double v, ThreadContext& ctx) const {
    const double args[3] = {u, v, 0};
    return {p_.f[0]->eval(args, ctx), p_.f[1]->eval(args, ctx), p_.f[2]->eval(args, ctx)};
  }
  void precompute();
  void piece_box(const Piece& pc, Vec3& lo, Vec3& hi, ThreadContext& ctx) const;
  bool small(const Piece& pc) const { return pc.u1 - pc.u0 < p_.accuracy && pc.v1 - pc.v0 < p_.accuracy; }
  void split(const Piece& pc, Piece& a, Piece& b) const;
  bool window(const Ray& ray, double tmin, double tmax, double& ta, double& tb) const;
  // The nearest small piece whose box the ray meets in [ta, tb] (any: the first found).
  bool search(const Ray& ray, double ta, double tb, bool any, Hit& hit, ThreadContext& ctx) const;
  LocalCrossing crossing(const Ray& ray, const Hit& h, ThreadContext& ctx) const;
};

bool slab(const Ray& ray, const Vec3& lo, const Vec3& hi, double& ta, double& tb) {
  for (int k = 0; k < 3; ++k) {
    const double d = ray.dir[k], o = ray.origin[k];
    if (d == 0) {
      if (!(o >= lo[k] && o <= hi[k])) return false;
      continue;
    }
    double t0 = (lo[k] - o) / d, t1 = (hi[k] - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    ta = std::max(ta, t0), tb = std::min(tb, t1);
  }
  return ta <= tb;
}

// The box of every point of the piece: its centre +- max_gradient times its half sizes,
// or the precomputed box where there is one.
void Parametric::piece_box(const Piece& pc, Vec3& lo, Vec3& hi, ThreadContext& ctx) const {
  const Vec3 c = point(0.5 * (pc.u0 + pc.u1), 0.5 * (pc.v0 + pc.v1), ctx);
  const double r = p_.max_gradient * 0.5 * ((pc.u1 - pc.u0) + (pc.v1 - pc.v0));
  lo = c - Vec3::Constant(r), hi = c + Vec3::Constant(r);
  if (pc.node < 0) return;
  const float* n = &tree_[static_cast<size_t>(pc.node) * 6];
  for (int k = 0; k < 3; ++k)
    if (p_.precompute_axis[k]) lo[k] = std::max(lo[k], double(n[k])), hi[k] = std::min(hi[k], double(n[3 + k]));
}

// Even levels halve u, odd ones v, as the precomputed tree does; below it the longer side.
void Parametric::split(const Piece& pc, Piece& a, Piece& b) const {
  bool along_u = pc.level % 2 == 0;
  if (pc.level >= p_.precompute_depth) along_u = pc.u1 - pc.u0 >= pc.v1 - pc.v0;
  a = b = pc;
  a.level = b.level = pc.level + 1;
  const bool in_tree = pc.node >= 0 && pc.level < p_.precompute_depth;
  a.node = in_tree ? 2 * pc.node + 1 : -1;
  b.node = in_tree ? 2 * pc.node + 2 : -1;
  if (along_u) a.u1 = b.u0 = 0.5 * (pc.u0 + pc.u1);
  else a.v1 = b.v0 = 0.5 * (pc.v0 + pc.v1);
}

// The boxes of the first precompute_depth levels: each leaf's centre box, then each node the
// union of its children's (rounded outward to float).
void Parametric::precompute() {
  const int depth = p_.precompute_depth;
  if (depth <= 0) return;
  const long nodes = (2L << depth) - 1, first_leaf = (1L << depth) - 1;
  tree_.assign(static_cast<size_t>(nodes) * 6, 0.f);
  ThreadContext ctx;
  // Walk to every leaf with the same halving as the search.
  struct Entry {
    Piece pc;
  };
  std::vector<Entry> stack{{{p_.u1, p_.u2, p_.v1, p_.v2, 0, 0}}};
  while (!stack.empty()) {
    const Piece pc = stack.back().pc;
    stack.pop_back();
    if (pc.node < first_leaf) {
      Piece a, b;
      split(pc, a, b);
      stack.push_back({a});
      stack.push_back({b});
      continue;
    }
    const Vec3 c = point(0.5 * (pc.u0 + pc.u1), 0.5 * (pc.v0 + pc.v1), ctx);
    const double r = p_.max_gradient * 0.5 * ((pc.u1 - pc.u0) + (pc.v1 - pc.v0));
    float* n = &tree_[static_cast<size_t>(pc.node) * 6];
    for (int k = 0; k < 3; ++k) {
      n[k] = std::nextafter(float(c[k] - r), -INFINITY);
      n[3 + k] = std::nextafter(float(c[k] + r), INFINITY);
    }
  }
  for (long i = first_leaf - 1; i >= 0; --i) {
    float* n = &tree_[static_cast<size_t>(i) * 6];
    const float* a = &tree_[static_cast<size_t>(2 * i + 1) * 6];
    const float* b = &tree_[static_cast<size_t>(2 * i + 2) * 6];
    for (int k = 0; k < 3; ++k) n[k] = std::min(a[k], b[k]), n[3 + k] = std::max(a[3 + k], b[3 + k]);
  }
}

bool Parametric::window(const Ray& ray, double tmin, double tmax, double& ta, double& tb) const {
  int side_in, side_out;
  const double dlen = ray.dir.norm();
  if (!(dlen > 0) || !p_.container.span(ray, ta, tb, side_in, side_out)) return false;
  // A ray leaving one of our hits starts past the boxes that found it; they reach further
  // along a ray that leaves at a grazing angle.
  double skip = 0;
  if (ray.leaves) {
    const Vec3& n = ray.leaves->local_normal;
    const double cosine = n.squaredNorm() > 0 ? std::abs(n.dot(ray.dir)) / (n.norm() * dlen) : 1;
    skip = 8 * p_.max_gradient * p_.accuracy / (dlen * std::max(cosine, 0.05));
  }
  ta = std::max(ta, tmin + skip), tb = std::min(tb, tmax);
  return ta < tb;
}

// Depth first, the nearer child first, so a hit found prunes every box behind it; `any`
// stops at the first hit (shadow rays).
bool Parametric::search(const Ray& ray, double ta, double tb, bool any, Hit& hit, ThreadContext& ctx) const {
  struct Entry {
    Piece pc;
    double t;  // where the ray enters the piece's box
  };
  Entry stack[kMaxLevels + 2];
  int n = 0;
  double best = tb;
  const auto enter = [&](const Piece& pc, double& t) {
    Vec3 lo, hi;
    piece_box(pc, lo, hi, ctx);
    double t1 = best;
    t = ta;
    return slab(ray, lo, hi, t, t1);
  };
  const Piece root{p_.u1, p_.u2, p_.v1, p_.v2, 0, p_.precompute_depth > 0 ? 0L : -1L};
  double t_root;
  if (enter(root, t_root)) stack[n++] = {root, t_root};
  bool found = false;
  for (long visited = 0; n > 0 && visited < kMaxPiecesPerRay; visited += 2) {
    const Entry e = stack[--n];
    if (e.t > best) continue;
    if (small(e.pc) || e.pc.level >= kMaxLevels) {
      hit = {e.t, 0.5 * (e.pc.u0 + e.pc.u1), 0.5 * (e.pc.v0 + e.pc.v1)};
      best = e.t;
      found = true;
      if (any) return true;
      continue;
    }
    Entry a, b;
    split(e.pc, a.pc, b.pc);
    const bool in_a = enter(a.pc, a.t), in_b = enter(b.pc, b.t);
    if (in_a && in_b && a.t > b.t) std::swap(a, b);
    if (in_b) stack[n++] = b;
    if (in_a) stack[n++] = a;
  }
  return found;
}

LocalCrossing Parametric::crossing(const Ray& ray, const Hit& h, ThreadContext& ctx) const {
  const double du = std::max(0.25 * p_.accuracy, 1e-9 * std::abs(p_.u2 - p_.u1));
  const double dv = std::max(0.25 * p_.accuracy, 1e-9 * std::abs(p_.v2 - p_.v1));
  const Vec3 pu = point(h.u + du, h.v, ctx) - point(h.u - du, h.v, ctx);
  const Vec3 pv = point(h.u, h.v + dv, ctx) - point(h.u, h.v - dv, ctx);
  Vec3 n = pu.cross(pv);
  if (!(n.squaredNorm() > 0) || !n.allFinite()) n = -ray.dir;
  return {h.t, n, false, 0, true};
}

bool Parametric::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                           ThreadContext& ctx) const {
  LocalCrossing c;
  if (first_hit(ray, tmin, tmax, c, ctx)) out.push_back(c);
  return false;
}

bool Parametric::first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext& ctx) const {
  double ta, tb;
  if (!window(ray, tmin, tmax, ta, tb)) return false;
  Hit h;
  if (!search(ray, ta, tb, false, h, ctx)) return false;
  hit = crossing(ray, h, ctx);
  return true;
}

bool usable(const std::shared_ptr<const Function>& f) {
  return f && f->kind() == Function::Kind::Float && f->param_count() >= 2 && f->param_count() <= 3;
}

}  // namespace

std::unique_ptr<Shape> make_parametric(ParametricParams p) {
  const char* shape = "parametric";
  for (const auto& f : p.f) {
    if (!usable(f)) fail(shape, "needs three float functions of u and v");
    if (!f->unavailable().empty()) fail(shape, f->unavailable());
  }
  for (double v : {p.u1, p.v1, p.u2, p.v2})
    if (!std::isfinite(v)) fail(shape, "the (u, v) range must be finite");
  if (p.u1 > p.u2) std::swap(p.u1, p.u2);
  if (p.v1 > p.v2) std::swap(p.v1, p.v2);
  if (!(p.accuracy > 0) || !std::isfinite(p.accuracy)) fail(shape, "accuracy must be positive, got " + num(p.accuracy));
  if (!(p.max_gradient > 0) || !std::isfinite(p.max_gradient))
    fail(shape, "max_gradient must be positive, got " + num(p.max_gradient));
  // Halving to the accuracy: 2^40 pieces a side is the most a ray may need to reach.
  if (!((p.u2 - p.u1) / p.accuracy <= 1e12 && (p.v2 - p.v1) / p.accuracy <= 1e12))
    fail(shape, "accuracy " + num(p.accuracy) + " is too fine for the (u, v) range");
  if (p.precompute_depth < 0 || p.precompute_depth > kMaxPrecomputeDepth)
    fail(shape, "precompute's depth must be from 0 to " + std::to_string(kMaxPrecomputeDepth) + ", got " +
                    std::to_string(p.precompute_depth));
  const double diag = p.container.diagonal();
  if (!(diag > 0) || !std::isfinite(diag)) fail(shape, "the container must have a positive, finite size");
  return std::make_unique<Parametric>(std::move(p));
}

}  // namespace pss
