// tiling N: tiles in the x-z plane (r3_4 "Tiling Pattern"). With T tile types, a tile of type t
// is t/T at its centre, rising linearly to (t+1)/T at its edges (the bevel covers the whole tile:
// 1 - distance to the nearest edge / the tile's inradius). Each tiling's geometry, origin and
// type order were read back from POV-Ray renders of `tiling N` (tests/reference/patterns).
// Tilings 1 (squares), 2 (hexagons), 3 (triangles), 4 (rhombi, one type), 5 (rhombi, three
// types) and 6 (herringbone bricks, two types) are here; the ones from 7 on are lattices of
// polygons (tiling_tables.cpp); the numbers not built yet are refused with a clear message.
#include <array>
#include <cmath>
#include <string>

#include "core/texture/patterns/patterns.h"
#include "core/texture/patterns/tiling_polygons.h"

namespace pss {
namespace {

const double kSqrt3 = std::sqrt(3.0);

struct P2 {
  double x, z;
};

// Distance from p to the line through a and b.
double line_distance(P2 p, P2 a, P2 b) {
  const double ex = b.x - a.x, ez = b.z - a.z;
  return std::fabs((p.x - a.x) * ez - (p.z - a.z) * ex) / std::hypot(ex, ez);
}

P2 unit(double degrees) { return {std::cos(degrees * kPi / 180), std::sin(degrees * kPi / 180)}; }
P2 plus(P2 a, P2 b) { return {a.x + b.x, a.z + b.z}; }

// The centre of the hexagon (side 1, a vertex at angle 0) holding p, in the lattice
// a <1.5, sqrt3/2> + b <0, sqrt3> + origin: the nearest lattice point.
P2 hexagon_centre(P2 p, P2 origin) {
  const double x = p.x - origin.x, z = p.z - origin.z;
  const double a0 = std::round(x / 1.5);
  P2 best{0, 0};
  double best_d = kInfinity;
  for (double a = a0 - 1; a <= a0 + 1; ++a) {
    const double b0 = std::round((z - a * kSqrt3 / 2) / kSqrt3);
    for (double b = b0 - 1; b <= b0 + 1; ++b) {
      const double cx = a * 1.5, cz = a * kSqrt3 / 2 + b * kSqrt3;
      const double d = (x - cx) * (x - cx) + (z - cz) * (z - cz);
      if (d < best_d) best_d = d, best = {cx + origin.x, cz + origin.z};
    }
  }
  return best;
}

// Angle of p seen from c, degrees in [0, 360).
double angle_from(P2 c, P2 p) {
  const double a = std::atan2(p.z - c.z, p.x - c.x) * 180 / kPi;
  return a < 0 ? a + 360 : a;
}

// 1: unit squares, one type.
double squares(P2 p) {
  const double fx = p.x - std::floor(p.x), fz = p.z - std::floor(p.z);
  return std::max(std::fabs(2 * fx - 1), std::fabs(2 * fz - 1));
}

// 2: hexagons of side 1 centred on the lattice through <0.5, sqrt3/2>, one type.
double hexagons(P2 p) {
  const P2 c = hexagon_centre(p, {0.5, kSqrt3 / 2});
  double d = 0;
  for (int k = 0; k < 3; ++k) {
    const P2 n = unit(30 + 60 * k);
    d = std::max(d, std::fabs((p.x - c.x) * n.x + (p.z - c.z) * n.z));
  }
  return d / (kSqrt3 / 2);
}

// 3: triangles of side 1 (each hexagon of the lattice through the origin cut in six), two
// types alternating around each hexagon, the first at angles 0 to 60.
double triangles(P2 p) {
  const P2 c = hexagon_centre(p, {0, 0});
  const int k = std::min(5, static_cast<int>(angle_from(c, p) / 60));
  const P2 a = plus(c, unit(60 * k)), b = plus(c, unit(60 * (k + 1)));
  const double d = std::min({line_distance(p, c, a), line_distance(p, c, b), line_distance(p, a, b)});
  return ((k % 2) + 1 - d / (kSqrt3 / 6)) / 2;
}

// 4: rhombi of side 1 all alike, edges along x and at 60 degrees, one type: in the lattice
// coordinates p = a <1, 0> + b <1/2, sqrt3/2>, max(|2 fract(a) - 1|, |2 fract(b) - 1|).
double parallel_rhombi(P2 p) {
  const double b = p.z / (kSqrt3 / 2), a = p.x - 0.5 * b;
  const double fa = a - std::floor(a), fb = b - std::floor(b);
  return std::max(std::fabs(2 * fa - 1), std::fabs(2 * fb - 1));
}

// 5: rhombi of side 1 (each hexagon of the lattice through <1, 0> cut in three, the rhombus
// centres at angles 0, 120 and 240), three types in the order 1, 0, 2.
double rhombi(P2 p) {
  static constexpr std::array<int, 3> kType = {1, 0, 2};
  const P2 c = hexagon_centre(p, {1, 0});
  const int k = static_cast<int>(std::fmod(angle_from(c, p) + 60, 360) / 120) % 3;
  const double mid = 120.0 * k;
  const P2 v0 = plus(c, unit(mid - 60)), v1 = plus(c, unit(mid)), v2 = plus(c, unit(mid + 60));
  const double d = std::min({line_distance(p, c, v0), line_distance(p, v0, v1), line_distance(p, v1, v2),
                             line_distance(p, v2, c)});
  return (kType[k] + 1 - d / (kSqrt3 / 4)) / 3;
}

// 6: 1 x 2 bricks in a herringbone, two types. Unit cell (i, k), m = (i - k) mod 4: cells m = 1
// and 2 (left to right) make a brick along x (type 0), cells m = 0 and 3 (bottom to top) a
// brick along z (type 1).
double herringbone(P2 p) {
  const double i = std::floor(p.x), k = std::floor(p.z);
  double m = std::fmod(i - k, 4.0);
  if (m < 0) m += 4;
  const bool along_x = m == 1 || m == 2;
  const double x0 = along_x ? (m == 1 ? i : i - 1) : i;
  const double z0 = along_x ? k : (m == 0 ? k : k - 1);
  const double x1 = x0 + (along_x ? 2 : 1), z1 = z0 + (along_x ? 1 : 2);
  const double d = std::min({p.x - x0, x1 - p.x, p.z - z0, z1 - p.z});
  return ((along_x ? 0 : 1) + 1 - d / 0.5) / 2;
}

class PolygonTiling final : public PatternFunction {
 public:
  explicit PolygonTiling(const PeriodicTiling& tiling) : tiling_(tiling) {}
  double value(const Vec3& q, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return periodic_tiling_value(tiling_, {q.x(), q.z()});
  }

 private:
  const PeriodicTiling& tiling_;  // a static table's
};

class Tiling final : public PatternFunction {
 public:
  explicit Tiling(int number) : number_(number) {}
  double value(const Vec3& q, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    const P2 p{q.x(), q.z()};
    switch (number_) {
      case 1: return squares(p);
      case 2: return hexagons(p);
      case 3: return triangles(p);
      case 4: return parallel_rhombi(p);
      case 6: return herringbone(p);
      default: return rhombi(p);  // 5
    }
  }

 private:
  int number_;
};

// Said in the refusal of a tiling not built yet.
const char* const kBuiltTilings = "tilings 1 to 24";

}  // namespace

std::shared_ptr<const PatternFunction> make_tiling(const PatternArgs& a) {
  const double n = std::trunc(a.number("number", 0));  // POV-Ray takes tiling 2.5 as 2
  if (!(n >= 1 && n <= 27)) throw PatternError("tiling number must be between 1 and 27");
  const int number = static_cast<int>(n);
  if (number <= 6) return std::make_shared<Tiling>(number);
  if (const PeriodicTiling* tiling = measured_tiling(number))
    return std::make_shared<PolygonTiling>(*tiling);
  throw PatternError("tiling " + std::to_string(number) + " is not supported yet (" + kBuiltTilings + " are)");
}

}  // namespace pss
