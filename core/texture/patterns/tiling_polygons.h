// A periodic tiling of the x-z plane by convex polygons, for `tiling N` (tiling.cpp): the
// polygons of one cell of the lattice u, v, each with its tile type. A point's value is
// (type + 1 - min(d / bevel, 1)) / types, d its distance to the nearest edge of the polygon
// holding it: POV-Ray's ramp, measured on its renders (the bevel is one width for every tile
// of a tiling, so large tiles have a flat middle at type / types). An edge may count its
// distance scaled (edge_scale): tiling 22's dodecagons ramp sqrt3/2 as fast from three of
// their edges, as measured.
#pragma once

#include <array>
#include <cmath>
#include <vector>

namespace pss {

inline const double kTileSqrt2 = std::sqrt(2.0), kTileSqrt3 = std::sqrt(3.0);
inline const double kTileH = kTileSqrt3 / 2;  // the height of a unit triangle

struct TilePoint {
  double x, z;
};

struct TilePolygon {
  int type = 0;
  int count = 0;  // vertices used, 3..kMaxVertices, in order around the polygon
  std::array<TilePoint, 12> vertex{};
  std::array<double, 12> edge_scale = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};  // edge k: vertex k to k + 1
  static constexpr int kMaxVertices = 12;
};

struct PeriodicTiling {
  TilePoint u{1, 0}, v{0, 1};  // the lattice
  double bevel = 0.5;          // the width of the ramp from a tile's edge
  int types = 1;
  std::vector<TilePolygon> polygons;  // in the order that settles a point on a shared edge
};

// The tiling's value at (x, z); -1 if no polygon holds the point (a table error, tested).
double periodic_tiling_value(const PeriodicTiling& tiling, TilePoint p);

// The distance from p to the line through a and b.
double tile_line_distance(TilePoint p, TilePoint a, TilePoint b);

// Table builders: a polygon of the listed vertices; a rectangle; a regular n-gon of
// circumradius r around c with its first vertex at angle a0 (degrees).
TilePolygon tile_polygon(int type, std::initializer_list<TilePoint> vertices);
TilePolygon tile_rectangle(int type, double x0, double z0, double x1, double z1);
TilePolygon tile_regular(int type, int n, TilePoint c, double r, double a0);

// The tilings measured from 7 on (tiling_tables.cpp); nullptr when `number` is not built.
const PeriodicTiling* measured_tiling(int number);

}  // namespace pss
