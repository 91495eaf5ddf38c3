#include "core/shapes/implicit/height_field.h"

#include <algorithm>
#include <cmath>

#include "core/shapes/shape_util.h"

namespace pss {
namespace {

using namespace shapes_detail;

// POV-Ray keeps heights as 16-bit values and computes smooth normals in that space (x, z in
// grid steps, y in 1/65536 units).
constexpr double kHeightUnits = 65536;
// POV-Ray counts every point below the surface as inside, however deep (measured with its
// inside()); a floor this far down keeps the bounds finite for the scene's BVH.
constexpr double kFloor = -1e4;
// Cells per side of a block: a ray whose height over a block stays clear of the block's range
// of heights crosses nothing there and skips it whole (POV-Ray's fields have such blocks too).
constexpr int kBlock = 8;

class HeightField final : public Shape {
 public:
  explicit HeightField(const HeightFieldParams& p);

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override;
  bool inside(const Vec3& p) const override;
  AABB bounds() const override { return {Vec3(0, kFloor, 0), Vec3(1, top_, 1)}; }
  const char* name() const override { return "height_field"; }

 private:
  int cols_, rows_;
  std::vector<float> h_;                 // [z * cols + x]
  std::vector<Eigen::Vector3f> normals_;  // smooth: object-space unit normals of the grid points
  double water_, top_;
  double sx_, sz_;  // object to grid: x * sx, z * sz
  int block_cols_ = 0;
  std::vector<std::pair<float, float>> block_range_;  // [bz * block_cols_ + bx]: lowest, highest height
  struct Walk;

  double at(int x, int z) const { return h_[static_cast<size_t>(z) * static_cast<size_t>(cols_) + static_cast<size_t>(x)]; }
  // The surface height over cell (i, j) at fractions (fx, fz), and its triangle's grid-space
  // normal (lower triangle when fx + fz <= 1).
  double surface(int i, int j, double fx, double fz, bool lower) const;
  Vec3 normal_at(int i, int j, double fx, double fz, bool lower) const;
  void smooth_normals();
  Vec3 vertex_normal(int x, int z) const;
  void make_blocks();
};

HeightField::HeightField(const HeightFieldParams& p)
    : cols_(p.columns), rows_(p.rows), h_(p.heights.begin(), p.heights.end()), water_(p.water_level),
      sx_(p.columns - 1), sz_(p.rows - 1) {
  top_ = 0;
  for (float v : h_) top_ = std::max(top_, double(v));
  top_ += 0.001;  // POV-Ray's HFIELD_OFFSET above the highest point
  if (p.smooth) smooth_normals();
  make_blocks();
}

// Each block's range over its grid points, its far edges included (they are the next
// block's near edges too).
void HeightField::make_blocks() {
  block_cols_ = (cols_ - 2) / kBlock + 1;
  const int block_rows = (rows_ - 2) / kBlock + 1;
  block_range_.resize(static_cast<size_t>(block_cols_) * static_cast<size_t>(block_rows));
  for (int bz = 0; bz < block_rows; ++bz)
    for (int bx = 0; bx < block_cols_; ++bx) {
      float lo = kInfinity, hi = -kInfinity;
      for (int z = bz * kBlock; z <= std::min(bz * kBlock + kBlock, rows_ - 1); ++z)
        for (int x = bx * kBlock; x <= std::min(bx * kBlock + kBlock, cols_ - 1); ++x) {
          const float v = h_[static_cast<size_t>(z) * static_cast<size_t>(cols_) + static_cast<size_t>(x)];
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
      block_range_[static_cast<size_t>(bz) * static_cast<size_t>(block_cols_) + static_cast<size_t>(bx)] = {lo, hi};
    }
}

double HeightField::surface(int i, int j, double fx, double fz, bool lower) const {
  if (lower) {
    const double y1 = at(i, j);
    return y1 + (at(i + 1, j) - y1) * fx + (at(i, j + 1) - y1) * fz;
  }
  const double y4 = at(i + 1, j + 1);
  return y4 + (at(i, j + 1) - y4) * (1 - fx) + (at(i + 1, j) - y4) * (1 - fz);
}

Vec3 HeightField::normal_at(int i, int j, double fx, double fz, bool lower) const {
  if (!normals_.empty()) {
    // POV-Ray: the four grid points' normals, bilinear over the cell.
    const auto n = [&](int x, int z) {
      return normals_[static_cast<size_t>(z) * static_cast<size_t>(cols_) + static_cast<size_t>(x)].cast<double>();
    };
    const Vec3 r = (1 - fz) * ((1 - fx) * n(i, j) + fx * n(i + 1, j)) + fz * ((1 - fx) * n(i, j + 1) + fx * n(i + 1, j + 1));
    if (r.squaredNorm() > 0) return r;
  }
  Vec3 g = lower ? Vec3(at(i, j) - at(i + 1, j), 1, at(i, j) - at(i, j + 1))
                 : Vec3(at(i, j + 1) - at(i + 1, j + 1), 1, at(i + 1, j) - at(i + 1, j + 1));
  return {g.x() * sx_, g.y(), g.z() * sz_};  // grid to object space
}

// POV-Ray's smoothing: each grid point's normal is the sum of the unit normals of the four
// triangles its axis neighbours make with it, in its 16-bit height space.
Vec3 HeightField::vertex_normal(int x, int z) const {
  const int dx[4] = {1, 0, -1, 0}, dz[4] = {0, 1, 0, -1};
  const Vec3 v0(x, at(x, z) * kHeightUnits, z);
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    const int x1 = x + dx[k], z1 = z + dz[k], x2 = x + dx[(k + 1) % 4], z2 = z + dz[(k + 1) % 4];
    if (x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x1 >= cols_ || x2 >= cols_ || z1 >= rows_ || z2 >= rows_) continue;
    const Vec3 v1(x1, at(x1, z1) * kHeightUnits, z1), v2(x2, at(x2, z2) * kHeightUnits, z2);
    Vec3 n = (v2 - v0).cross(v1 - v0);
    n = n.norm() > 1e-10 ? Vec3(n.normalized()) : Vec3(0, 1, 0);
    if (n.y() < 0) n = -n;
    sum += n;
  }
  sum = sum.norm() > 1e-10 ? Vec3(sum.normalized()) : Vec3(0, 1, 0);
  // To object space (the inverse transpose of the scale from that space).
  return Vec3(sum.x() * sx_, sum.y() * kHeightUnits, sum.z() * sz_).normalized();
}

void HeightField::smooth_normals() {
  normals_.resize(h_.size());
  for (int z = 0; z < rows_; ++z)
    for (int x = 0; x < cols_; ++x)
      normals_[static_cast<size_t>(z) * static_cast<size_t>(cols_) + static_cast<size_t>(x)] = vertex_normal(x, z).cast<float>();
}

bool HeightField::inside(const Vec3& p) const {
  const double X = p.x() * sx_, Z = p.z() * sz_;
  if (!(X > 0 && X < sx_ && Z > 0 && Z < sz_ && p.y() > kFloor)) return false;
  const int i = std::min(static_cast<int>(X), cols_ - 2), j = std::min(static_cast<int>(Z), rows_ - 2);
  const double fx = X - i, fz = Z - j;
  return p.y() < surface(i, j, fx, fz, fx + fz <= 1);
}

// Walks the cells the ray crosses inside the bounding box. Along the ray the surface is
// linear between breakpoints (cell edges and each cell's diagonal), so y - surface is too:
// its value at each breakpoint is computed once and carried on, and a crossing lies where it
// changes sign. That keeps the list alternating across shared triangle edges. A block the
// ray passes clear above or below is skipped; y - surface is computed afresh after it, its
// sign certain (the ray is clear of the heights there).
struct HeightField::Walk {
  const HeightField& hf;
  const Ray& ray;
  double tmin, tmax;
  std::vector<LocalCrossing>& out;
  double oX, oZ, dX, dZ;  // the ray in grid units
  int i = 0, j = 0;       // the cell
  int block_x = -1, block_z = -1;  // the block last tried for a skip
  bool state = false, inside_start = false;

  Walk(const HeightField& f, const Ray& r, double t_min, double t_max, std::vector<LocalCrossing>& o)
      : hf(f), ray(r), tmin(t_min), tmax(t_max), out(o), oX(r.origin.x() * f.sx_), oZ(r.origin.z() * f.sz_),
        dX(r.dir.x() * f.sx_), dZ(r.dir.z() * f.sz_) {}

  void emit(double t, const Vec3& n, bool seen) {
    state = !state;
    if (t <= tmin) inside_start = state;
    else if (t < tmax) out.push_back({t, n, state, 0, seen});
  }
  double g_at(double t, bool lower) const {
    const double fx = std::clamp(oX + t * dX - i, 0.0, 1.0), fz = std::clamp(oZ + t * dZ - j, 0.0, 1.0);
    return ray.origin.y() + t * ray.dir.y() - hf.surface(i, j, fx, fz, lower);
  }
  bool is_lower(double t) const { return (oX + t * dX - i) + (oZ + t * dZ - j) <= 1; }

  // One cell from ta: its crossings, then the next cell. False when the walk ends.
  bool cell(double& ta, double& ga, double t1);
  // Skips the rest of the cell's block when the ray is clear of it there (once per block).
  enum class Skip { No, Yes, End };
  Skip skip_block(double& ta, double& ga, double t1);
  // The cell along one axis that the ray is in at ta, near the guess c, within [lo, hi].
  static int cell_at(double guess, int lo, int hi, double o, double d, double ta);
};

bool HeightField::Walk::cell(double& ta, double& ga, double t1) {
  const double tx = dX > 0 ? (i + 1 - oX) / dX : dX < 0 ? (i - oX) / dX : kInfinity;
  const double tz = dZ > 0 ? (j + 1 - oZ) / dZ : dZ < 0 ? (j - oZ) / dZ : kInfinity;
  const double tc = std::min({tx, tz, t1});
  double breaks[2] = {tc, tc};
  int nb = 1;
  if (dX + dZ != 0) {
    const double td = (i + j + 1 - (oX + oZ)) / (dX + dZ);
    if (td > ta && td < tc) breaks[0] = td, nb = 2;
  }
  for (int b = 0; b < nb; ++b) {
    const double tb = breaks[b];
    const bool lower = is_lower(0.5 * (ta + tb));
    const double gb = g_at(tb, lower);
    if ((ga < 0) != (gb < 0)) {
      const double t = std::clamp(ta + (tb - ta) * ga / (ga - gb), ta, tb);
      const double fx = std::clamp(oX + t * dX - i, 0.0, 1.0), fz = std::clamp(oZ + t * dZ - j, 0.0, 1.0);
      emit(t, hf.normal_at(i, j, fx, fz, lower), ray.origin.y() + t * ray.dir.y() >= hf.water_);
    }
    ta = tb, ga = gb;
  }
  if (tc >= t1) return false;
  if (tx <= tc) i += dX > 0 ? 1 : -1;
  if (tz <= tc) j += dZ > 0 ? 1 : -1;
  return i >= 0 && j >= 0 && i <= hf.cols_ - 2 && j <= hf.rows_ - 2;
}

int HeightField::Walk::cell_at(double guess, int lo, int hi, double o, double d, double ta) {
  int c = std::clamp(static_cast<int>(std::floor(guess)), lo, hi);
  // As cell() steps: past a cell once the ray reaches its far edge.
  if (d > 0) {
    while (c < hi && (c + 1 - o) / d <= ta) ++c;
    while (c > lo && (c - o) / d > ta) --c;
  } else if (d < 0) {
    while (c > lo && (c - o) / d <= ta) --c;
    while (c < hi && (c + 1 - o) / d > ta) ++c;
  }
  return c;
}

HeightField::Walk::Skip HeightField::Walk::skip_block(double& ta, double& ga, double t1) {
  const int bx = i / kBlock, bz = j / kBlock;
  if (bx == block_x && bz == block_z) return Skip::No;
  block_x = bx, block_z = bz;
  const int ilo = bx * kBlock, ihi = std::min(ilo + kBlock, hf.cols_ - 1);  // the block's edges
  const int jlo = bz * kBlock, jhi = std::min(jlo + kBlock, hf.rows_ - 1);
  const double tx = dX > 0 ? (ihi - oX) / dX : dX < 0 ? (ilo - oX) / dX : kInfinity;
  const double tz = dZ > 0 ? (jhi - oZ) / dZ : dZ < 0 ? (jlo - oZ) / dZ : kInfinity;
  const double te = std::min({tx, tz, t1});
  const double ya = ray.origin.y() + ta * ray.dir.y(), yb = ray.origin.y() + te * ray.dir.y();
  const auto [lo, hi] = hf.block_range_[static_cast<size_t>(bz) * static_cast<size_t>(hf.block_cols_) + static_cast<size_t>(bx)];
  constexpr double kClear = 1e-9;  // heights lie in [0, 1)
  if (!(std::min(ya, yb) > hi + kClear || std::max(ya, yb) < lo - kClear)) return Skip::No;
  if (te >= t1) return Skip::End;
  ta = te;
  if (tx <= te) i = dX > 0 ? ihi : ilo - 1;
  else if (dX != 0) i = cell_at(oX + te * dX, ilo, ihi - 1, oX, dX, te);
  if (tz <= te) j = dZ > 0 ? jhi : jlo - 1;
  else if (dZ != 0) j = cell_at(oZ + te * dZ, jlo, jhi - 1, oZ, dZ, te);
  if (i < 0 || j < 0 || i > hf.cols_ - 2 || j > hf.rows_ - 2) return Skip::End;
  ga = g_at(ta, is_lower(ta));
  return Skip::Yes;
}

bool HeightField::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                            ThreadContext&) const {
  double t0 = -kInfinity, t1 = kInfinity;
  int face0 = 0, face1 = 0;
  const Vec3 lo(0, kFloor, 0), hi(1, top_, 1);
  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a], d = ray.dir[a];
    if (d == 0) {
      if (!(lo[a] <= o && o <= hi[a])) return false;
      continue;
    }
    double ta = (lo[a] - o) / d, tb = (hi[a] - o) / d;
    int fa = 2 * a, fb = 2 * a + 1;
    if (d < 0) std::swap(ta, tb), std::swap(fa, fb);
    if (ta > t0) t0 = ta, face0 = fa;
    if (tb < t1) t1 = tb, face1 = fb;
  }
  if (!(t0 < t1) || !(t1 > tmin) || !(t0 < tmax)) return false;  // the box is all before or after the range
  auto face_normal = [](int face) {
    Vec3 n = Vec3::Zero();
    n[face / 2] = (face & 1) ? 1.0 : -1.0;
    return n;
  };
  Walk w(*this, ray, tmin, tmax, out);
  const Vec3 p0 = ray.at(t0);
  w.i = std::clamp(static_cast<int>(std::floor(p0.x() * sx_)), 0, cols_ - 2);
  w.j = std::clamp(static_cast<int>(std::floor(p0.z() * sz_)), 0, rows_ - 2);
  double ta = t0, ga = w.g_at(t0, w.is_lower(t0));
  if (ga < 0) w.emit(t0, face_normal(face0), false);
  for (int steps = 0; steps < cols_ + rows_ + 4 && ta < t1; ++steps) {
    const Walk::Skip skip = w.skip_block(ta, ga, t1);
    if (skip == Walk::Skip::End) break;
    if (skip == Walk::Skip::No && !w.cell(ta, ga, t1)) break;
  }
  if (w.state) w.emit(t1, face_normal(face1), false);
  return w.inside_start;
}

}  // namespace

std::unique_ptr<Shape> make_height_field(HeightFieldParams p) {
  if (p.columns < 2 || p.rows < 2)
    fail("height_field", "needs at least 2 x 2 heights, got " + std::to_string(p.columns) + " x " + std::to_string(p.rows));
  if (static_cast<long long>(p.columns) * p.rows > kMaxHeightFieldPoints)
    fail("height_field", "more than " + std::to_string(kMaxHeightFieldPoints) + " heights");
  if (p.heights.size() != static_cast<size_t>(p.columns) * static_cast<size_t>(p.rows))
    fail("height_field", "the heights do not fill the grid");
  for (double& v : p.heights)
    if (!std::isfinite(v)) v = 0;  // a function's NaN: POV-Ray stores 0 there too
  if (!std::isfinite(p.water_level)) fail("height_field", "water_level must be finite");
  return std::make_unique<HeightField>(p);
}

}  // namespace pss
