// The block (list) patterns of the x-z plane and brick: hexagon (3 entries), square (4),
// triangular (6), brick (mortar, brick).
#include <cmath>

#include "core/texture/patterns/cell_hash.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

double mod(double a, double m) { return a - m * std::floor(a / m); }
int imod(int64_t a, int m) { return int(((a % m) + m) % m); }

// hexagon: unit-side hexagons with two sides parallel to x (POV-Ray: entry 0 at the origin,
// 1 in +z, 2 to either side).
class Hexagon final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    // Axial coordinates of the nearest hexagon centre (centres at 1.5 a x + sqrt3 (b + a/2) z).
    const double s3 = std::sqrt(3.0);
    const double qf = p.x() / 1.5;
    const double rf = p.z() / s3 - qf / 2;
    // Cube rounding.
    double x = qf, z = rf, y = -x - z;
    double rx = std::round(x), ry = std::round(y), rz = std::round(z);
    const double dx = std::fabs(rx - x), dy = std::fabs(ry - y), dz = std::fabs(rz - z);
    if (dx > dy && dx > dz)
      rx = -ry - rz;
    else if (dy > dz)
      ry = -rx - rz;
    else
      rz = -rx - ry;
    (void)ry;
    const int64_t a = int64_t(rx), b = int64_t(rz);
    // Entry 0 at the origin, 1 at the neighbour in +z (b + 1), 2 beside them.
    return double(imod(b - a, 3));
  }
  int list_size() const override { return 3; }
};

class Square final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    const int ix = imod(cell_of(p.x()), 2), iz = imod(cell_of(p.z()), 2);
    return double(iz == 0 ? 3 * ix : 1 + ix);
  }
  int list_size() const override { return 4; }
};

// triangular: unit-side equilateral triangles with edges parallel to x, in rows along z,
// odd rows shifted half a side; six entries around each vertex (the entry of each triangle
// measured from POV-Ray's render, by row parity and position in the row).
class Triangular final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    static constexpr int kEntry[2][6] = {{0, 3, 4, 5, 2, 1}, {2, 1, 0, 3, 4, 5}};
    const double h = std::sqrt(3.0) / 2;
    const int64_t row = cell_of(p.z() / h);
    const double zr = p.z() / h - double(row);  // 0..1 within the row
    const int odd = imod(row, 2);
    const double xs = p.x() - (odd ? 0.5 : 0.0);
    const int64_t col = cell_of(xs);
    const double xr = xs - double(col);
    // In each unit of the row an upward triangle and halves of two downward ones.
    const bool up = zr <= 1 - 2 * std::fabs(xr - 0.5);
    const int64_t t = 2 * col + (up ? 0 : (xr < 0.5 ? -1 : 1));
    return double(kEntry[odd][imod(t, 6)]);
  }
  int list_size() const override { return 6; }
};

// brick: bricks of brick_size (mortar included) in rows along y, rows shifted by half a brick
// in x and z alternately; mortar of the given thickness on one side of each cell.
class Brick final : public PatternFunction {
 public:
  Brick(const Vec3& size, double mortar) : size_(size), mortar_(mortar) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    // Measured: the mortar lies on the upper side of each cell in x, y and z; odd rows are
    // shifted half a brick in x, even rows half a brick in z.
    // The tiny offset (as in checker) puts faces lying exactly on a mortar boundary (a box side
    // at x = 0.75 with scale 0.1: 7.5 = 8 - 0.5) on the mortar side, as POV-Ray does.
    const Vec3 q = p.array() + 1e-10;
    const double row = std::floor(q.y() / size_.y());
    const bool odd = mod(row, 2) == 1;
    const double x = mod(q.x() + (odd ? size_.x() / 2 : 0), size_.x());
    const double y = mod(q.y(), size_.y());
    const double z = mod(q.z() + (odd ? 0 : size_.z() / 2), size_.z());
    const bool in_mortar = x >= size_.x() - mortar_ || y >= size_.y() - mortar_ || z >= size_.z() - mortar_;
    return in_mortar ? 0 : 1;
  }
  int list_size() const override { return 2; }

 private:
  Vec3 size_;
  double mortar_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_hexagon(const PatternArgs&) { return std::make_shared<Hexagon>(); }
std::shared_ptr<const PatternFunction> make_square(const PatternArgs&) { return std::make_shared<Square>(); }
std::shared_ptr<const PatternFunction> make_triangular(const PatternArgs&) { return std::make_shared<Triangular>(); }
std::shared_ptr<const PatternFunction> make_brick(const PatternArgs& a) {
  const Vec3 size = a.vector("brick_size", Vec3(8, 3, 4.5));
  const double mortar = a.number("mortar", 0.5);
  if ((size.array() <= 0).any()) throw PatternError("brick_size components must be greater than 0");
  if (mortar < 0) throw PatternError("mortar must not be negative");
  return std::make_shared<Brick>(size, mortar);
}

}  // namespace pss
