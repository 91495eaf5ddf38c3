// The tilings from 7 on as lattices of polygons (tiling_polygons.h). Each one's lattice,
// origin, tile types and bevel were read back from POV-Ray 3.7 renders of `tiling N` on an
// ambient-only plane with the grey map [0 rgb 0] [1 rgb 1] (16-bit output), and its values
// compared pixel by pixel (tests/test_texture_patterns_tiling.cpp). The bevel is the smallest
// tile's inradius in every tiling measured.
#include <cmath>

#include "core/math.h"
#include "core/texture/patterns/tiling_polygons.h"

namespace pss {
namespace {

// 7: octagons (type 1) and squares standing on a corner (type 0), sides 1.
PeriodicTiling octagons_squares() {
  const double period = 1 + kTileSqrt2;
  return {{period, 0},
          {0, period},
          0.5,
          2,
          {tile_regular(1, 8, {0, 0}, 0.5 / std::sin(kPi / 8), 22.5),
           tile_regular(0, 4, {period / 2, period / 2}, kTileSqrt2 / 2, 0)}};
}

// 8: rows of unit squares (type 2) between rows of triangles pointing up (0) and down (1);
// each square row shifted half a side from the one below.
PeriodicTiling squares_triangles() {
  return {{1, 0},
          {0.5, 1 + kTileH},
          kTileSqrt3 / 6,
          3,
          {tile_rectangle(2, 0, 0, 1, 1), tile_polygon(0, {{0, 1}, {1, 1}, {0.5, 1 + kTileH}}),
           tile_polygon(1, {{0.5, 1 + kTileH}, {1, 1}, {1.5, 1 + kTileH}})}};
}

// 9: hexagons (type 2) and triangles up (0) and down (1), sides 1 (trihexagonal).
PeriodicTiling hexagons_triangles() {
  return {
      {2, 0},
      {1, 2 * kTileH},
      kTileSqrt3 / 6,
      3,
      {tile_polygon(2, {{0, 0}, {1, 0}, {1.5, kTileH}, {1, 2 * kTileH}, {0, 2 * kTileH}, {-0.5, kTileH}}),
       tile_polygon(0, {{1, 0}, {2, 0}, {1.5, kTileH}}), tile_polygon(1, {{0, 0}, {0.5, -kTileH}, {1, 0}})}};
}

// 10: unit squares in rows, each row shifted half a side, one type.
PeriodicTiling offset_squares() { return {{1, 0}, {0.5, 1}, 0.5, 1, {tile_rectangle(0, 0, 0, 1, 1)}}; }

// 11: 3 x 3 pinwheels: a unit square (type 0) inside four 1 x 2 bricks, along x (1) or z (2).
PeriodicTiling pinwheels() {
  return {{3, 0},
          {0, 3},
          0.5,
          3,
          {tile_rectangle(0, 1, 1, 2, 2), tile_rectangle(1, 0, 2, 2, 3), tile_rectangle(2, 0, 0, 1, 2),
           tile_rectangle(1, 1, 0, 3, 1), tile_rectangle(2, 2, 1, 3, 3)}};
}

// 12: 1 x 2 bricks along z (type 2) and along x (1) around unit squares (0), period 6 x 6.
PeriodicTiling bricks_squares() {
  PeriodicTiling t{{6, 0}, {0, 6}, 0.5, 3, {}};
  for (auto [x0, z0, x1, z1] : {std::array<double, 4>{0, 0, 1, 2},
                                {5, 0, 6, 2},
                                {2, 1, 3, 3},
                                {3, 1, 4, 3},
                                {2, 3, 3, 5},
                                {3, 3, 4, 5},
                                {0, 4, 1, 6},
                                {5, 4, 6, 6}})
    t.polygons.push_back(tile_rectangle(2, x0, z0, x1, z1));
  for (auto [x0, z0, x1, z1] : {std::array<double, 4>{1, 0, 3, 1},
                                {3, 0, 5, 1},
                                {0, 2, 2, 3},
                                {4, 2, 6, 3},
                                {0, 3, 2, 4},
                                {4, 3, 6, 4},
                                {1, 5, 3, 6},
                                {3, 5, 5, 6}})
    t.polygons.push_back(tile_rectangle(1, x0, z0, x1, z1));
  for (auto [x0, z0] : {std::array<double, 2>{1, 1}, {4, 1}, {1, 4}, {4, 4}})
    t.polygons.push_back(tile_rectangle(0, x0, z0, x0 + 1, z0 + 1));
  return t;
}

// 13 and 14: squares of side 2 sqrt2, each a centred square of side sqrt2 and four
// trapezoids; `type` gives the square and the trapezoids below, above, left and right of it.
PeriodicTiling framed_squares(std::array<int, 5> type, int types) {
  const double s = 2 * kTileSqrt2, a = kTileSqrt2 / 2, b = 3 * kTileSqrt2 / 2;
  return {{s, 0},
          {0, s},
          kTileSqrt2 / 4,
          types,
          {tile_polygon(type[0], {{a, a}, {b, a}, {b, b}, {a, b}}),
           tile_polygon(type[1], {{0, 0}, {s, 0}, {b, a}, {a, a}}),
           tile_polygon(type[2], {{0, s}, {a, b}, {b, b}, {s, s}}),
           tile_polygon(type[3], {{0, 0}, {a, a}, {a, b}, {0, s}}),
           tile_polygon(type[4], {{s, 0}, {s, s}, {b, b}, {b, a}})}};
}

// 15: squares of side 2 (type 1) and 1 (0), Pythagorean.
PeriodicTiling two_squares() {
  return {{5, 0}, {2, 1}, 0.5, 2, {tile_rectangle(0, 0, 0, 1, 1), tile_rectangle(1, 1, -1, 3, 1)}};
}

TilePoint toward(TilePoint c, double distance, double degrees) {
  return {c.x + distance * std::cos(degrees * kPi / 180), c.z + distance * std::sin(degrees * kPi / 180)};
}

// 16 and 17: hexagons of side 1 (a vertex along x, centred at <-1, 0>) with a square on every
// other edge and a triangle at every other vertex (3.4.6.4); `types` gives the square on the
// edge facing 30, 90 and 150 degrees, the triangle at the vertex 0 and 60 degrees, the hexagon.
PeriodicTiling hexagons_squares_triangles(std::array<int, 6> type, int types) {
  const TilePoint c{-1, 0};
  const double period = 1 + kTileSqrt3;
  PeriodicTiling t{toward({0, 0}, period, 30),
                   toward({0, 0}, period, -30),
                   kTileSqrt3 / 6,
                   types,
                   {tile_regular(type[5], 6, c, 1, 0)}};
  for (int k = 0; k < 3; ++k) {
    const double a = 30 + 60 * k;
    t.polygons.push_back(tile_regular(type[k], 4, toward(c, kTileH + 0.5, a), kTileSqrt2 / 2, a + 45));
  }
  for (int k = 0; k < 2; ++k) {
    const double a = 60 * k;
    t.polygons.push_back(
        tile_regular(type[3 + k], 3, toward(c, 1 + 1 / kTileSqrt3, a), 1 / kTileSqrt3, a + 180));
  }
  return t;
}

// 18: 2 x 2 blocks in a checkerboard, two 1 x 2 bricks along z (type 1) or along x (0).
PeriodicTiling brick_pairs() {
  return {{4, 0},
          {2, 2},
          0.5,
          2,
          {tile_rectangle(1, 0, 0, 1, 2), tile_rectangle(1, 1, 0, 2, 2), tile_rectangle(0, 2, 0, 4, 1),
           tile_rectangle(0, 2, 1, 4, 2)}};
}

// The triangles of the unit triangular grid (vertices i <1, 0> + j <1/2, sqrt3/2>) whose
// centroids lie in the lattice cell [0, 1) u + [0, 1) v and outside the hexagons of side 1
// centred on the lattice through `hexagon`: up (base below) of type `up`, down of type `down`.
void add_grid_triangles(PeriodicTiling& t, TilePoint hexagon, int up, int down) {
  const double det = t.u.x * t.v.z - t.u.z * t.v.x;
  auto in_cell = [&](TilePoint p) {
    const double a = (p.x * t.v.z - p.z * t.v.x) / det, b = (t.u.x * p.z - t.u.z * p.x) / det;
    return a >= 0 && a < 1 && b >= 0 && b < 1;
  };
  auto in_hexagon = [&](TilePoint p) {  // a grid triangle inside a hexagon has its centroid 1/sqrt3 from it
    for (int m = -2; m <= 2; ++m)
      for (int n = -2; n <= 2; ++n)
        if (std::hypot(p.x - hexagon.x - m * t.u.x - n * t.v.x, p.z - hexagon.z - m * t.u.z - n * t.v.z) <
            0.9)
          return true;
    return false;
  };
  for (int j = -12; j <= 12; ++j) {
    for (int i = -12; i <= 12; ++i) {
      const TilePoint b{i + 0.5 * j, kTileH * j};
      const TilePolygon up_triangle = tile_polygon(up, {b, {b.x + 1, b.z}, {b.x + 0.5, b.z + kTileH}});
      const TilePolygon down_triangle =
          tile_polygon(down, {{b.x + 0.5, b.z + kTileH}, {b.x + 1, b.z}, {b.x + 1.5, b.z + kTileH}});
      for (const TilePolygon& tri : {up_triangle, down_triangle}) {
        const TilePoint centroid{(tri.vertex[0].x + tri.vertex[1].x + tri.vertex[2].x) / 3,
                                 (tri.vertex[0].z + tri.vertex[1].z + tri.vertex[2].z) / 3};
        if (in_cell(centroid) && !in_hexagon(centroid)) t.polygons.push_back(tri);
      }
    }
  }
}

// 19 and 20: hexagons of side 1 (type 2, a vertex along x) in the unit triangular grid, the
// other grid triangles up (0) and down (1): the snub hexagonal tiling and its mirror image.
PeriodicTiling snub_hexagons(TilePoint u, TilePoint v, TilePoint hexagon) {
  PeriodicTiling t{u, v, kTileSqrt3 / 6, 3, {tile_regular(2, 6, hexagon, 1, 0)}};
  add_grid_triangles(t, hexagon, 0, 1);
  return t;
}

// 21: unit squares (types 4 and 5) and triangles (0 to 3), the snub square tiling (3.3.4.3.4):
// the triangles 0 and 2 share the edge from <0, -1/2> to <0, 1/2>.
PeriodicTiling snub_squares() {
  const double a = (1 + kTileSqrt3) / 2;
  return {
      {a, a},
      {-a, a},
      kTileSqrt3 / 6,
      6,
      {tile_polygon(4, {{0, 0.5}, {kTileH, 0}, {a, kTileH}, {0.5, a}}),
       tile_polygon(5, {{0, 0.5}, {-0.5, a}, {-a, kTileH}, {-kTileH, 0}}),
       tile_polygon(0, {{0, -0.5}, {kTileH, 0}, {0, 0.5}}),
       tile_polygon(2, {{0, -0.5}, {0, 0.5}, {-kTileH, 0}}), tile_polygon(1, {{0, 0.5}, {0.5, a}, {-0.5, a}}),
       tile_polygon(3, {{0, -0.5}, {-0.5, -a}, {0.5, -a}})}};
}

// 22: dodecagons of side 1 (type 2, centred at <0, -(1 + sqrt3) / 2>, an edge facing +z) and
// triangles up (0) and down (1) (3.12.12). The dodecagon's edges facing -x, -z and +x count
// their distance sqrt3/2 times (measured: its ramp there is wider; the other edges are exact).
PeriodicTiling dodecagons_triangles() {
  const double period = 2 + kTileSqrt3, r = 0.5 / std::sin(kPi / 12);
  TilePolygon dodecagon = tile_regular(2, 12, {0, -(1 + kTileSqrt3) / 2}, r, 15);
  for (int edge : {5, 8, 11}) dodecagon.edge_scale[edge] = kTileH;
  return {{period, 0},
          {period / 2, period * kTileH},
          kTileSqrt3 / 6,
          3,
          {dodecagon, tile_polygon(0, {{-0.5, 0.5}, {0.5, 0.5}, {0, 0.5 + kTileH}}),
           tile_polygon(1, {{period / 2 - 0.5, 0}, {period / 2 + 0.5, 0}, {period / 2, -kTileH}})}};
}

// 23 and 24: dodecagons, hexagons and squares of side 1 (4.6.12), the dodecagon centred at
// <0, -(1 + sqrt3) / 2>; `type` gives the dodecagon, the hexagons (at 30 and 90 degrees from
// it) and the squares at 0, 60 and 120 degrees.
PeriodicTiling dodecagons_hexagons_squares(std::array<int, 6> type, int types) {
  const double period = 3 + kTileSqrt3, r = 0.5 / std::sin(kPi / 12);
  const TilePoint c{0, -(1 + kTileSqrt3) / 2};
  PeriodicTiling t{
      {period, 0}, {period / 2, period * kTileH}, 0.5, types, {tile_regular(type[0], 12, c, r, 15)}};
  t.polygons.push_back(tile_regular(type[1], 6, toward(c, 1 + kTileSqrt3, 30), 1, 0));
  t.polygons.push_back(tile_regular(type[2], 6, toward(c, 1 + kTileSqrt3, 90), 1, 0));
  for (int k = 0; k < 3; ++k)
    t.polygons.push_back(
        tile_regular(type[3 + k], 4, toward(c, period / 2, 60 * k), kTileSqrt2 / 2, 60 * k + 45));
  return t;
}

}  // namespace

const PeriodicTiling* measured_tiling(int number) {
  static const std::array<PeriodicTiling, 28> tilings = [] {
    std::array<PeriodicTiling, 28> t{};
    t[7] = octagons_squares();
    t[8] = squares_triangles();
    t[9] = hexagons_triangles();
    t[10] = offset_squares();
    t[11] = pinwheels();
    t[12] = bricks_squares();
    t[13] = framed_squares({0, 1, 1, 2, 2}, 3);
    t[14] = framed_squares({4, 2, 3, 1, 0}, 5);
    t[15] = two_squares();
    t[16] = hexagons_squares_triangles({0, 0, 0, 1, 1, 2}, 3);
    t[17] = hexagons_squares_triangles({1, 0, 2, 4, 3, 5}, 6);
    t[18] = brick_pairs();
    t[19] = snub_hexagons({2, kTileSqrt3}, {2.5, -kTileH}, {-1, 0});
    t[20] = snub_hexagons({2, -kTileSqrt3}, {0.5, 3 * kTileH}, {0.5, -kTileH});
    t[21] = snub_squares();
    t[22] = dodecagons_triangles();
    t[23] = dodecagons_hexagons_squares({2, 0, 0, 1, 1, 1}, 3);
    t[24] = dodecagons_hexagons_squares({4, 0, 0, 1, 2, 3}, 5);
    return t;
  }();
  if (number < 0 || number >= static_cast<int>(tilings.size()) || tilings[number].polygons.empty())
    return nullptr;
  return &tilings[number];
}

}  // namespace pss
