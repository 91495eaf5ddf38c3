#include "core/shapes/mesh/bicubic_patch.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/shapes/mesh/mesh_shape.h"
#include "core/shapes/shape_util.h"

namespace pss {

namespace {

using namespace shapes_detail;

using Net = std::array<std::array<Vec3, 4>, 4>;  // [u index][v index]

// POV-Ray's tolerances for a degenerate corner or normal.
constexpr double kCornerEpsilon = 1e-10;
constexpr double kNormalEpsilon = 1e-10;

// de Casteljau at t = 1/2 of one cubic: the two halves' control points.
void halve(const std::array<Vec3, 4>& c, std::array<Vec3, 4>& lo, std::array<Vec3, 4>& hi) {
  const Vec3 a = 0.5 * (c[0] + c[1]), m = 0.5 * (c[1] + c[2]), b = 0.5 * (c[2] + c[3]);
  const Vec3 am = 0.5 * (a + m), mb = 0.5 * (m + b), mid = 0.5 * (am + mb);
  lo = {c[0], a, am, mid};
  hi = {mid, mb, b, c[3]};
}

void split_u(const Net& p, Net& lo, Net& hi) {
  for (int j = 0; j < 4; ++j) {
    std::array<Vec3, 4> c, l, h;
    for (int i = 0; i < 4; ++i) c[size_t(i)] = p[size_t(i)][size_t(j)];
    halve(c, l, h);
    for (int i = 0; i < 4; ++i) lo[size_t(i)][size_t(j)] = l[size_t(i)], hi[size_t(i)][size_t(j)] = h[size_t(i)];
  }
}

void split_v(const Net& p, Net& lo, Net& hi) {
  for (int i = 0; i < 4; ++i) halve(p[size_t(i)], lo[size_t(i)], hi[size_t(i)]);
}

// How far the piece's control points stray from the plane of three of its corners; negative
// when its corners do not span a plane (such a piece is never flat enough, as in POV-Ray).
double distance_from_plane(const Net& p) {
  const Vec3 c00 = p[0][0], c03 = p[0][3], c33 = p[3][3], c30 = p[3][0];
  auto same = [](const Vec3& a, const Vec3& b) { return (a - b).norm() < kCornerEpsilon; };
  Vec3 a = c00, b = c03, c = c30;
  if (same(c00, c03)) b = c33;
  else if (same(c00, c30)) c = c33;
  if (same(a, b) || same(a, c) || same(b, c)) return -1;
  const Vec3 e1 = a - b, e2 = c - b;
  Vec3 n = e1.cross(e2);
  const double len2 = n.squaredNorm();
  if (len2 <= kNormalEpsilon * e1.squaredNorm() * e2.squaredNorm()) return -1;
  n /= std::sqrt(len2);
  double most = 0;
  for (const auto& row : p)
    for (const Vec3& q : row) most = std::max(most, std::abs(n.dot(q - a)));
  return most;
}

// Builds the triangles piece by piece; vertices are shared by their (u, v), which are exact
// multiples of 2^-u_steps and 2^-v_steps.
class Tessellator {
 public:
  explicit Tessellator(const BicubicPatchSpec& s)
      : spec_(s), nu_((1 << s.u_steps) + 1), nv_((1 << s.v_steps) + 1),
        index_(size_t(nu_) * size_t(nv_), -1), mesh_(std::make_shared<MeshData>()) {}

  std::shared_ptr<MeshData> run() {
    Net net;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) net[size_t(i)][size_t(j)] = spec_.points[size_t(4 * i + j)];
    subdivide(net, 0, nu_ - 1, 0, nv_ - 1, 0);
    return mesh_;
  }

 private:
  const BicubicPatchSpec& spec_;
  int nu_, nv_;
  std::vector<int> index_;
  std::shared_ptr<MeshData> mesh_;

  // u and v as grid steps [u0, u1] x [v0, v1].
  void subdivide(const Net& p, int u0, int u1, int v0, int v1, int depth) {
    Net seen;  // the piece as POV-Ray measures it, in world space
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) seen[size_t(i)][size_t(j)] = spec_.world * p[size_t(i)][size_t(j)];
    const double flat = distance_from_plane(seen);
    const bool below_u = depth < spec_.u_steps, below_v = depth < spec_.v_steps;
    if ((flat >= 0 && flat < spec_.flatness) || (!below_u && !below_v)) return piece(p, u0, u1, v0, v1);
    const int um = (u0 + u1) / 2, vm = (v0 + v1) / 2;
    Net a, b;
    if (!below_u) {
      split_v(p, a, b);
      subdivide(a, u0, u1, v0, vm, depth + 1);
      subdivide(b, u0, u1, vm, v1, depth + 1);
      return;
    }
    split_u(p, a, b);
    if (!below_v) {
      subdivide(a, u0, um, v0, v1, depth + 1);
      subdivide(b, um, u1, v0, v1, depth + 1);
      return;
    }
    Net a0, a1, b0, b1;
    split_v(a, a0, a1);
    split_v(b, b0, b1);
    subdivide(a0, u0, um, v0, vm, depth + 1);
    subdivide(a1, u0, um, vm, v1, depth + 1);
    subdivide(b0, um, u1, v0, vm, depth + 1);
    subdivide(b1, um, u1, vm, v1, depth + 1);
  }

  // POV-Ray's two triangles of a piece: (u0 v0, u0 v1, u1 v1) and (u0 v0, u1 v1, u1 v0).
  void piece(const Net& p, int u0, int u1, int v0, int v1) {
    const int c00 = vertex(p[0][0], u0, v0), c03 = vertex(p[0][3], u0, v1);
    const int c33 = vertex(p[3][3], u1, v1), c30 = vertex(p[3][0], u1, v0);
    for (const std::array<int, 3>& t : {std::array<int, 3>{c00, c03, c33}, std::array<int, 3>{c00, c33, c30}}) {
      MeshTriangle tri{t};
      tri.n = t;
      tri.uv = t;
      mesh_->triangles.push_back(tri);
    }
  }

  int vertex(const Vec3& at, int iu, int iv) {
    int& slot = index_[size_t(iu) * size_t(nv_) + size_t(iv)];
    if (slot >= 0) return slot;
    slot = int(mesh_->vertices.size());
    const double u = double(iu) / (nu_ - 1), v = double(iv) / (nv_ - 1);
    Vec3 point, normal;
    bicubic_patch_point(spec_.points, u, v, point, normal);
    mesh_->vertices.push_back(at);
    mesh_->normals.push_back(normal);
    mesh_->uvs.emplace_back(v, u);  // POV-Ray's uv square: v first
    return slot;
  }
};

// The mesh of the patch, with POV-Ray's uv: the uv square mapped through uv_vectors.
class BicubicPatch final : public Shape {
 public:
  BicubicPatch(std::unique_ptr<Shape> mesh, const std::array<Eigen::Vector2d, 4>& st) : mesh_(std::move(mesh)), st_(st) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    return mesh_->intersect(ray, tmin, tmax, out, ctx);
  }
  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const override {
    return mesh_->occluded(ray, tmin, tmax, ctx);
  }
  bool inside(const Vec3&) const override { return false; }
  AABB bounds() const override { return mesh_->bounds(); }
  const char* name() const override { return "bicubic_patch"; }

  bool uv(const Vec3& p, int surface_id, double& u, double& v) const override {
    double s, t;
    if (!mesh_->uv(p, surface_id, s, t)) return false;
    const Eigen::Vector2d bottom = st_[0] + s * (st_[1] - st_[0]), top = st_[3] + s * (st_[2] - st_[3]);
    const Eigen::Vector2d r = bottom + t * (top - bottom);
    u = r.x(), v = r.y();
    return true;
  }

 private:
  std::unique_ptr<Shape> mesh_;
  std::array<Eigen::Vector2d, 4> st_;
};

// A number for a message; NaN without the sign printf gives it ("-nan" from sqrt(-1)).
std::string shown(double x) { return std::isnan(x) ? "nan" : num(x); }

// A keyword's number, finite, or the default.
double keyword(const ShapeArgs& args, const char* word, double otherwise) {
  const std::optional<double> x = args.keyword_number(word);
  if (!x) return otherwise;
  if (!std::isfinite(*x)) fail("bicubic_patch", std::string(word) + " must be finite, got " + shown(*x));
  return *x;
}

int steps(const ShapeArgs& args, const char* word) {
  const double x = keyword(args, word, 0);
  if (!(x >= 0 && x < kMaxPatchSteps + 1))
    fail("bicubic_patch", std::string(word) + " must be from 0 to " + std::to_string(kMaxPatchSteps) + ", got " + num(x));
  return int(x);  // POV-Ray truncates
}

}  // namespace

void bicubic_patch_point(const std::array<Vec3, 16>& points, double u, double v, Vec3& p, Vec3& n) {
  auto basis = [](double t, double b[4], double db[4]) {
    const double s = 1 - t;
    b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    db[0] = -3 * s * s, db[1] = 3 * s * s - 6 * t * s, db[2] = 6 * t * s - 3 * t * t, db[3] = 3 * t * t;
  };
  double bu[4], dbu[4], bv[4], dbv[4];
  basis(u, bu, dbu);
  basis(v, bv, dbv);
  p = Vec3::Zero();
  Vec3 du = Vec3::Zero(), dv = Vec3::Zero();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3& c = points[size_t(4 * i + j)];
      p += bu[i] * bv[j] * c;
      du += dbu[i] * bv[j] * c;
      dv += bu[i] * dbv[j] * c;
    }
  n = du.cross(dv);
  const double len2 = n.squaredNorm();
  if (len2 > kNormalEpsilon * du.squaredNorm() * dv.squaredNorm() && len2 > 0) n /= std::sqrt(len2);
  else n = Vec3(1, 0, 0);  // POV-Ray's choice where the tangents are parallel or vanish
}

std::shared_ptr<MeshData> tessellate_bicubic_patch(const BicubicPatchSpec& spec) {
  if (spec.u_steps < 0 || spec.u_steps > kMaxPatchSteps || spec.v_steps < 0 || spec.v_steps > kMaxPatchSteps)
    fail("bicubic_patch", "u_steps and v_steps must be from 0 to " + std::to_string(kMaxPatchSteps));
  return Tessellator(spec).run();
}

std::unique_ptr<Shape> make_bicubic_patch(const BicubicPatchSpec& spec) {
  for (const Vec3& p : spec.points)
    if (!p.allFinite()) fail("bicubic_patch", "control points must be finite, got " + vec(p));
  if (!std::isfinite(spec.flatness)) fail("bicubic_patch", "flatness must be finite, got " + shown(spec.flatness));
  return std::make_unique<BicubicPatch>(make_mesh(tessellate_bicubic_patch(spec), std::nullopt, "bicubic_patch"),
                                        spec.uv_corners);
}

std::unique_ptr<Shape> make_bicubic_patch(const ShapeArgs& args) {
  const std::optional<double> type = args.keyword_number("type");
  if (!type) fail("bicubic_patch", "needs its type: 'type 0' or 'type 1'");
  if (!(*type >= 0 && std::isfinite(*type))) fail("bicubic_patch", "type must be 0 or 1, got " + shown(*type));
  if (*type >= 2) args.warn("patch type " + num(std::trunc(*type)) + " is no longer supported, using type 1 (as POV-Ray does)");
  BicubicPatchSpec spec;
  spec.u_steps = steps(args, "u_steps");
  spec.v_steps = steps(args, "v_steps");
  spec.flatness = keyword(args, "flatness", 0);
  spec.world = args.world_linear();
  keyword(args, "accuracy", 0.01);  // read and checked; POV-Ray 3.7 keeps it unused
  const int corners = args.flag("uv_vectors") ? 4 : 0;
  if (args.count() != corners + 16)
    fail("bicubic_patch", "needs " + std::string(corners ? "4 uv_vectors and " : "") + "16 control points, got " +
                              std::to_string(args.count()) + " values");
  for (int i = 0; i < corners; ++i) {
    const std::vector<double> c = args.components(i);
    if (c.size() != 2) fail("bicubic_patch", "uv_vectors " + std::to_string(i + 1) + " must be a 2-D vector <u, v>");
    spec.uv_corners[size_t(i)] = {c[0], c[1]};
  }
  for (int i = 0; i < 16; ++i) {
    const std::vector<double> c = args.components(corners + i);
    if (c.size() != 3)
      fail("bicubic_patch", "control point " + std::to_string(i + 1) + " must be a 3-D vector, got " +
                                (c.size() == 1 ? std::string("a number") : std::to_string(c.size()) + " components"));
    spec.points[size_t(i)] = {c[0], c[1], c[2]};
  }
  return make_bicubic_patch(spec);
}

}  // namespace pss
