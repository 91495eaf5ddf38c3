// pavement (r3_4 "Pavement Pattern"): the x-z plane paved with one polyform tile made of
// number_of_tiles triangles (number_of_sides 3), squares (4) or hexagons (6) of side 1; the
// value is 1 - min(d / bevel, 1), d the distance to the tile's outline, so 0 in the middle of
// a tile and 1 on its edges. With the default corners (exterior, interior and form 0, "a
// normal pointy angle") the lines of equal value keep the outline's corners, concave ones
// too: near a concave corner d is the larger of the distances to its two edges' lines.
// Each paving's lattice, outline and bevel were read back from POV-Ray 3.7 renders on an
// ambient-only plane (tests/test_texture_patterns_pavement.cpp); the ones not measured yet
// are refused with a clear message.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/texture/patterns/patterns.h"
#include "core/texture/patterns/tiling_polygons.h"

namespace pss {
namespace {

struct Paving {
  int sides, tiles, pattern;
  TilePoint u, v;
  double bevel;
  std::vector<TilePolygon> outlines;
};

TilePolygon outline(std::initializer_list<TilePoint> vertices) { return tile_polygon(0, vertices); }

const std::vector<Paving>& pavings() {
  static const std::vector<Paving> all = {
      {3,
       1,
       1,
       {1, 0},
       {0.5, kTileH},
       kTileH / 3,
       {outline({{0, 0}, {1, 0}, {0.5, kTileH}}), outline({{0.5, kTileH}, {1, 0}, {1.5, kTileH}})}},
      {3,
       2,
       1,
       {1, 0},
       {0.5, kTileH},
       kTileH / 3,
       {outline({{0, 0}, {1, 0}, {0.5, kTileH}, {-0.5, kTileH}})}},
      {3,
       3,
       1,
       {3, 0},
       {1.5, kTileH},
       kTileH / 3,  // trapezoids, long side down and up
       {outline({{0, 0}, {2, 0}, {1.5, kTileH}, {0.5, kTileH}}),
        outline({{2, 0}, {3, 0}, {3.5, kTileH}, {1.5, kTileH}})}},
      {4, 1, 1, {1, 0}, {0, 1}, 0.5, {tile_rectangle(0, 0, 0, 1, 1)}},
      {4, 2, 1, {1, 0}, {0, 2}, 0.5, {tile_rectangle(0, 0, 0, 1, 2)}},
      {4, 3, 1, {3, 0}, {0, 1}, 0.5, {tile_rectangle(0, 0, 0, 3, 1)}},
      {4,
       3,
       2,
       {3, 0},
       {0, 2},
       0.5,
       {outline({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {0, 2}}),
        outline({{1, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}})}},
      // Tetrominoes: I, L (two, turned half a turn), T, O, S.
      {4, 4, 1, {4, 0}, {0, 1}, 0.5, {tile_rectangle(0, 0, 0, 4, 1)}},
      {4,
       4,
       2,
       {4, 0},
       {0, 2},
       0.5,
       {outline({{0, 0}, {1, 0}, {1, 1}, {3, 1}, {3, 2}, {0, 2}}),
        outline({{1, 0}, {4, 0}, {4, 2}, {3, 2}, {3, 1}, {1, 1}})}},
      {4,
       4,
       3,
       {2, 1},
       {2, -1},
       0.5,
       {outline({{0, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}})}},
      {4, 4, 4, {2, 0}, {0, 2}, 0.5, {tile_rectangle(0, 0, 0, 2, 2)}},
      {4,
       4,
       5,
       {2, 0},
       {1, 2},
       0.5,
       {outline({{1, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 2}, {0, 2}, {0, 1}, {1, 1}})}},
      {6, 1, 1, {1.5, kTileH}, {0, 2 * kTileH}, kTileH / 3, {tile_regular(0, 6, {1, 0}, 1, 0)}},
      // Two hexagons of that lattice, centred at <1, 0, 2 sqrt3/2> and <2.5, 0, sqrt3/2>.
      {6,
       2,
       1,
       {0, 2 * kTileH},
       {3, 0},
       kTileH / 3,
       {outline({{2, 2 * kTileH},
                 {1.5, 3 * kTileH},
                 {0.5, 3 * kTileH},
                 {0, 2 * kTileH},
                 {0.5, kTileH},
                 {1.5, kTileH},
                 {2, 0},
                 {3, 0},
                 {3.5, kTileH},
                 {3, 2 * kTileH}})}},
  };
  return all;
}

// Inside a polygon, convex or not (crossings of a ray along +x).
bool holds_polygon(const TilePolygon& poly, TilePoint p) {
  bool inside = false;
  for (int i = 0, j = poly.count - 1; i < poly.count; j = i++) {
    const TilePoint a = poly.vertex[j], b = poly.vertex[i];
    if ((a.z > p.z) != (b.z > p.z) && p.x < a.x + (p.z - a.z) * (b.x - a.x) / (b.z - a.z)) inside = !inside;
  }
  return inside;
}

// The distance with pointy corners: to an edge where the point projects onto it, and at a
// concave corner the larger of the distances to its two edges' lines.
double pointy_distance(const TilePolygon& poly, TilePoint p) {
  const int n = poly.count;
  double area2 = 0;
  for (int i = 0; i < n; ++i) {
    const TilePoint a = poly.vertex[i], b = poly.vertex[(i + 1) % n];
    area2 += a.x * b.z - b.x * a.z;
  }
  double d = kInfinity;
  for (int i = 0; i < n; ++i) {
    const TilePoint a = poly.vertex[(i + n - 1) % n], b = poly.vertex[i], c = poly.vertex[(i + 1) % n];
    const double ex = c.x - b.x, ez = c.z - b.z;
    const double t = ((p.x - b.x) * ex + (p.z - b.z) * ez) / (ex * ex + ez * ez);
    if (t >= 0 && t <= 1) d = std::min(d, tile_line_distance(p, b, c));
    const double turn = (b.x - a.x) * (c.z - b.z) - (b.z - a.z) * (c.x - b.x);
    if (turn * area2 < 0) d = std::min(d, std::max(tile_line_distance(p, a, b), tile_line_distance(p, b, c)));
  }
  return d;
}

class Pavement final : public PatternFunction {
 public:
  explicit Pavement(const Paving& paving) : paving_(paving) {}
  double value(const Vec3& q, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    const Paving& t = paving_;
    const double det = t.u.x * t.v.z - t.u.z * t.v.x;
    const double a = std::floor((q.x() * t.v.z - q.z() * t.v.x) / det);
    const double b = std::floor((t.u.x * q.z() - t.u.z * q.x()) / det);
    const TilePoint cell{q.x() - a * t.u.x - b * t.v.x, q.z() - a * t.u.z - b * t.v.z};
    static constexpr std::array<int, 5> kOffsets = {-1, 0, 1, -2, 2};
    for (int i : kOffsets) {
      for (int j : kOffsets) {
        const TilePoint s{cell.x - i * t.u.x - j * t.v.x, cell.z - i * t.u.z - j * t.v.z};
        for (const TilePolygon& poly : t.outlines)
          if (holds_polygon(poly, s)) return 1 - std::min(pointy_distance(poly, s) / t.bevel, 1.0);
      }
    }
    return 1;  // on an outline exactly
  }

 private:
  const Paving& paving_;
};

// POV-Ray's count of patterns per number_of_tiles (r3_4's table; pattern 1 to the count).
int pattern_count(int sides, int tiles) {
  static constexpr std::array<int, 6> kTriangles = {1, 1, 1, 3, 4, 12}, kSquares = {1, 1, 2, 5, 12, 35},
                                      kHexagons = {1, 1, 3, 7, 22, 0};
  return (sides == 3 ? kTriangles : sides == 4 ? kSquares : kHexagons)[tiles - 1];
}

int whole_parameter(const PatternArgs& a, const char* name, double fallback) {
  return static_cast<int>(std::trunc(a.number(name, fallback)));
}

}  // namespace

std::shared_ptr<const PatternFunction> make_pavement(const PatternArgs& a) {
  const int sides = whole_parameter(a, "number_of_sides", 3);
  if (sides != 3 && sides != 4 && sides != 6) throw PatternError("number_of_sides must be 3, 4 or 6");
  const int tiles = whole_parameter(a, "number_of_tiles", 1);
  const int most = sides == 6 ? 5 : 6;
  if (tiles < 1 || tiles > most)
    throw PatternError("number_of_tiles must be between 1 and " + std::to_string(most) +
                       " for number_of_sides " + std::to_string(sides));
  const int pattern = whole_parameter(a, "pattern", 1), count = pattern_count(sides, tiles);
  if (pattern < 1 || pattern > count)
    throw PatternError("pattern must be between 1 and " + std::to_string(count) + " for number_of_sides " +
                       std::to_string(sides) + " number_of_tiles " + std::to_string(tiles));
  for (const char* corner : {"exterior", "interior", "form"})
    if (whole_parameter(a, corner, 0) != 0)
      throw PatternError(std::string(corner) + " " + std::to_string(whole_parameter(a, corner, 0)) +
                         " is not supported yet (only the default pointy corners, 0, are)");
  for (const Paving& p : pavings())
    if (p.sides == sides && p.tiles == tiles && p.pattern == pattern) return std::make_shared<Pavement>(p);
  throw PatternError("number_of_sides " + std::to_string(sides) + " number_of_tiles " +
                     std::to_string(tiles) + " pattern " + std::to_string(pattern) +
                     " is not supported yet (triangles 1 to 3, squares 1 to 4 and hexagons 1 and 2 are)");
}

}  // namespace pss
