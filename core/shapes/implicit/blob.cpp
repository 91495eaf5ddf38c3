#include "core/shapes/implicit/blob.h"

#include <algorithm>
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"

namespace pss {
namespace {

using namespace shapes_detail;

// One piece of a component's field in its own frame, where the field is
// s (1 - q)^2 with q = (x^2 + y^2 [+ z^2 for a ball]) / r^2, acting where q < 1 and
// z_lo < z < z_hi. A sphere is one ball; a cylinder a tube along z from 0 to its length and
// two half balls (caps) beyond its ends.
struct Piece {
  Mat4 to_frame;  // blob space to the piece's frame
  Mat4 normal_to_blob;  // the frame's gradients back to blob space (transpose of to_frame's 3x3)
  bool ball = true;
  double z_centre = 0;  // a ball's centre on the frame's z axis
  double z_lo = -kInfinity, z_hi = kInfinity;
  double inv_r2 = 1, strength = 1;
  int component = 0;
};

// A frame with z along a -> b and the origin at a (any x, y completing it).
Mat4 axis_frame(const Vec3& a, const Vec3& b) {
  const Vec3 z = (b - a).normalized();
  const Vec3 helper = std::abs(z.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 x = z.cross(helper).normalized(), y = z.cross(x);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = x.transpose();
  m.block<1, 3>(1, 0) = y.transpose();
  m.block<1, 3>(2, 0) = z.transpose();
  m.block<3, 1>(0, 3) = -(m.topLeftCorner<3, 3>() * a);
  return m;
}

// One piece's part of a ray: where it acts, and its field there as a quartic in t.
struct Span {
  double t0, t1;
  double c[5];
  int piece;
};

class Blob final : public Shape {
 public:
  Blob(std::vector<Piece> pieces, std::vector<double> component_radii, double threshold, AABB box)
      : pieces_(std::move(pieces)), threshold_(threshold), box_(box), components_(component_radii.size()) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override;
  bool inside(const Vec3& p) const override { return field(p, nullptr) > threshold_; }
  AABB bounds() const override { return box_; }
  const char* name() const override { return "blob"; }
  // A crossing's surface_id is the component whose field is strongest there; its texture slot.
  int texture_slot(int surface_id) const override { return surface_id; }

  double field(const Vec3& p, std::vector<double>* weights) const;

 private:
  std::vector<Piece> pieces_;
  double threshold_;
  AABB box_;
  size_t components_;

  struct Scratch {
    std::vector<Span> spans;
    std::vector<std::pair<double, int>> events;  // t, +1 + piece (start) or -1 - piece (end)
    std::vector<int> active;
  };
  bool piece_span(const Piece& p, const Vec3& o, const Vec3& d, Span& s) const;
  Vec3 normal_at(const Vec3& p, int& strongest) const;
};

// The piece's span along the ray o + t d (t relative to the caller's reference point), and
// its field's quartic; false when the ray's line misses it.
bool Blob::piece_span(const Piece& p, const Vec3& o, const Vec3& d, Span& s) const {
  const Vec3 fo = (p.to_frame * o.homogeneous()).head<3>() - Vec3(0, 0, p.z_centre);
  const Vec3 fd = p.to_frame.topLeftCorner<3, 3>() * d;
  // q(t) = qa t^2 + qb t + qc
  const double zz = p.ball ? 1.0 : 0.0;
  const double qa = (fd.x() * fd.x() + fd.y() * fd.y() + zz * fd.z() * fd.z()) * p.inv_r2;
  const double qb = 2 * (fo.x() * fd.x() + fo.y() * fd.y() + zz * fo.z() * fd.z()) * p.inv_r2;
  const double qc = (fo.x() * fo.x() + fo.y() * fo.y() + zz * fo.z() * fo.z()) * p.inv_r2;
  double t0 = -kInfinity, t1 = kInfinity;
  if (qa > 0) {
    const double disc = qb * qb - 4 * qa * (qc - 1);
    if (!(disc > 0)) return false;
    const double root = std::sqrt(disc);
    // The numerically stable pair.
    const double qq = -0.5 * (qb + std::copysign(root, qb));
    double r0 = qq / qa, r1 = (qc - 1) / qq;
    if (r0 > r1) std::swap(r0, r1);
    t0 = r0, t1 = r1;
  } else if (!(qc < 1)) {
    return false;  // along a tube's axis, outside its radius
  }
  // The z range of a tube or a cap.
  const double z0 = fo.z() + p.z_centre, dz = fd.z();
  if (dz != 0) {
    double a = (p.z_lo - z0) / dz, b = (p.z_hi - z0) / dz;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  } else if (!(p.z_lo < z0 && z0 < p.z_hi)) {
    return false;
  }
  if (!(t0 < t1)) return false;
  // s (1 - q)^2 = s (1 - 2q + q^2)
  const double k = p.strength;
  s.t0 = t0, s.t1 = t1;
  s.c[0] = k * (1 - 2 * qc + qc * qc);
  s.c[1] = k * (-2 * qb + 2 * qb * qc);
  s.c[2] = k * (-2 * qa + qb * qb + 2 * qa * qc);
  s.c[3] = k * (2 * qa * qb);
  s.c[4] = k * (qa * qa);
  return true;
}

bool Blob::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                     ThreadContext& ctx) const {
  const double dd = ray.dir.squaredNorm();
  if (!(dd > 0)) return inside(ray.origin);
  // Solve around the ray's closest point to the blob's centre: the quartics' t stays small.
  const Vec3 centre = 0.5 * (box_.lo + box_.hi);
  const double t_ref = (centre - ray.origin).dot(ray.dir) / dd;
  const Vec3 o = ray.origin + t_ref * ray.dir;
  Scratch& sc = ctx.scratch.get<Scratch>();
  sc.spans.clear();
  sc.events.clear();
  for (size_t i = 0; i < pieces_.size(); ++i) {
    Span s;
    if (!piece_span(pieces_[i], o, ray.dir, s)) continue;
    s.piece = static_cast<int>(i);
    const int index = static_cast<int>(sc.spans.size());
    sc.spans.push_back(s);
    sc.events.push_back({s.t0, index + 1});
    sc.events.push_back({s.t1, -index - 1});
  }
  if (sc.spans.empty()) return false;
  // Ends before starts at the same t, so a span ending where another starts is never counted twice.
  std::sort(sc.events.begin(), sc.events.end());
  sc.active.clear();
  bool state = false, inside_start = false;  // no field before the first span: outside
  const double lo_limit = tmin - t_ref, hi_limit = tmax - t_ref;
  for (size_t e = 0; e + 1 < sc.events.size(); ++e) {
    const int id = sc.events[e].second;
    if (id > 0) sc.active.push_back(id - 1);
    else sc.active.erase(std::find(sc.active.begin(), sc.active.end(), -id - 1));
    const double a = sc.events[e].first, b = sc.events[e + 1].first;
    if (sc.active.empty() || !(a < b)) continue;
    if (a >= hi_limit) break;
    double c[5] = {-threshold_, 0, 0, 0, 0};
    for (int k : sc.active)
      for (int j = 0; j < 5; ++j) c[j] += sc.spans[static_cast<size_t>(k)].c[j];
    double roots[4];
    const int n = real_roots(c, 4, a, b, roots);
    for (int r = 0; r < n; ++r) {
      state = !state;
      if (roots[r] <= lo_limit) {
        inside_start = state;
        continue;
      }
      if (!(roots[r] < hi_limit)) break;
      int strongest = 0;
      const Vec3 p = ray.at(t_ref + roots[r]);
      const Vec3 nrm = normal_at(p, strongest);
      out.push_back({t_ref + roots[r], nrm, state, strongest});
    }
  }
  return inside_start;
}

Vec3 Blob::normal_at(const Vec3& p, int& strongest) const {
  Vec3 n = Vec3::Zero();
  double best = -kInfinity;
  for (const Piece& pc : pieces_) {
    Vec3 f = (pc.to_frame * p.homogeneous()).head<3>();
    if (!(pc.z_lo < f.z() && f.z() < pc.z_hi)) continue;
    f.z() = pc.ball ? f.z() - pc.z_centre : 0.0;
    const double q = f.squaredNorm() * pc.inv_r2;
    if (!(q < 1)) continue;
    // -grad of s (1 - q)^2 = 2 s (1 - q) grad q, grad q = 2 f / r^2 in the frame.
    n += pc.normal_to_blob.topLeftCorner<3, 3>() * (4 * pc.strength * (1 - q) * pc.inv_r2 * f);
    const double share = pc.strength * (1 - q) * (1 - q);
    if (share > best) best = share, strongest = pc.component;
  }
  if (!(n.squaredNorm() > 0)) n = Vec3(0, 1, 0);
  return n;
}

double Blob::field(const Vec3& p, std::vector<double>* weights) const {
  if (weights) weights->assign(components_, 0.0);
  double sum = 0;
  for (const Piece& pc : pieces_) {
    Vec3 f = (pc.to_frame * p.homogeneous()).head<3>();
    if (!(pc.z_lo < f.z() && f.z() < pc.z_hi)) continue;
    f.z() = pc.ball ? f.z() - pc.z_centre : 0.0;
    const double q = f.squaredNorm() * pc.inv_r2;
    if (!(q < 1)) continue;
    const double v = pc.strength * (1 - q) * (1 - q);
    sum += v;
    if (weights) (*weights)[static_cast<size_t>(pc.component)] += v;
  }
  return sum;
}

// The pieces of one component, and its blob-space bounds.
void add_pieces(const BlobComponent& c, int index, std::vector<Piece>& out, AABB& box) {
  const Mat4 inv = c.xf.inverse_matrix();
  Piece base;
  base.inv_r2 = 1 / (c.radius * c.radius);
  base.strength = c.strength;
  base.component = index;
  auto add = [&](const Mat4& frame, bool ball, double zc, double zlo, double zhi) {
    Piece p = base;
    p.to_frame = frame * inv;
    p.normal_to_blob = Mat4::Identity();
    p.normal_to_blob.topLeftCorner<3, 3>() = p.to_frame.topLeftCorner<3, 3>().transpose();
    p.ball = ball, p.z_centre = zc, p.z_lo = zlo, p.z_hi = zhi;
    out.push_back(p);
  };
  const Vec3 r = Vec3::Constant(c.radius);
  if (!c.cylinder) {
    Mat4 frame = Mat4::Identity();
    frame.block<3, 1>(0, 3) = -c.a;
    add(frame, true, 0, -kInfinity, kInfinity);
    box.extend(c.xf.box(AABB{c.a - r, c.a + r}));
    return;
  }
  const double len = (c.b - c.a).norm();
  const Mat4 frame = axis_frame(c.a, c.b);
  add(frame, false, 0, 0, len);
  add(frame, true, 0, -kInfinity, 0);
  add(frame, true, len, len, kInfinity);
  AABB local{c.a.cwiseMin(c.b) - r, c.a.cwiseMax(c.b) + r};
  box.extend(c.xf.box(local));
}

}  // namespace

std::unique_ptr<Shape> make_blob(const BlobParams& params) {
  if (!(params.threshold > 0) || !std::isfinite(params.threshold))
    fail("blob", "threshold must be positive, got " + num(params.threshold));
  if (params.components.empty()) fail("blob", "needs at least one component");
  if (params.components.size() > kMaxBlobComponents)
    fail("blob", "more than " + std::to_string(kMaxBlobComponents) + " components");
  std::vector<Piece> pieces;
  std::vector<double> radii;
  AABB box;
  for (size_t i = 0; i < params.components.size(); ++i) {
    const BlobComponent& c = params.components[i];
    const std::string which = "component " + std::to_string(i + 1) + ": ";
    if (!(c.radius > 0) || !std::isfinite(c.radius)) fail("blob", which + "radius must be positive, got " + num(c.radius));
    if (!std::isfinite(c.strength)) fail("blob", which + "strength must be finite");
    if (!finite(c.a) || !finite(c.b)) fail("blob", which + "its points must be finite");
    if (c.cylinder && !((c.b - c.a).norm() > 0)) fail("blob", which + "a cylinder's ends must differ");
    radii.push_back(c.radius);
    add_pieces(c, static_cast<int>(i), pieces, box);
  }
  return std::make_unique<Blob>(std::move(pieces), std::move(radii), params.threshold, box);
}

double blob_field(const Shape& blob, const Vec3& p, std::vector<double>* weights) {
  return static_cast<const Blob&>(blob).field(p, weights);
}

}  // namespace pss
