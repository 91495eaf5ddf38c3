// Evaluation of a PeriodicTiling (tiling_polygons.h): the point is brought into the lattice
// cell, then the cell's polygons are tried at the neighbouring lattice offsets (a cell's
// polygons may reach into the next cells), nearest offsets first.
#include "core/texture/patterns/tiling_polygons.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/math.h"

namespace pss {
namespace {

// Inside or on the edge of a convex polygon, in either winding.
bool holds_convex(const TilePolygon& poly, TilePoint p) {
  constexpr double kOnEdge = 1e-9;
  int side = 0;
  for (int i = 0; i < poly.count; ++i) {
    const TilePoint a = poly.vertex[i], b = poly.vertex[(i + 1) % poly.count];
    const double cross = (b.x - a.x) * (p.z - a.z) - (b.z - a.z) * (p.x - a.x);
    const int s = cross > kOnEdge ? 1 : (cross < -kOnEdge ? -1 : 0);
    if (s != 0 && side != 0 && s != side) return false;
    if (s != 0) side = s;
  }
  return true;
}

// Inside a convex polygon the nearest edge point is the foot on an edge's line.
double convex_edge_distance(const TilePolygon& poly, TilePoint p) {
  double d = kInfinity;
  for (int i = 0; i < poly.count; ++i)
    d = std::min(
        d, poly.edge_scale[i] * tile_line_distance(p, poly.vertex[i], poly.vertex[(i + 1) % poly.count]));
  return d;
}

}  // namespace

double tile_line_distance(TilePoint p, TilePoint a, TilePoint b) {
  const double ex = b.x - a.x, ez = b.z - a.z;
  return std::fabs((p.x - a.x) * ez - (p.z - a.z) * ex) / std::hypot(ex, ez);
}

double periodic_tiling_value(const PeriodicTiling& t, TilePoint p) {
  const double det = t.u.x * t.v.z - t.u.z * t.v.x;
  const double a = std::floor((p.x * t.v.z - p.z * t.v.x) / det);
  const double b = std::floor((t.u.x * p.z - t.u.z * p.x) / det);
  const TilePoint q{p.x - a * t.u.x - b * t.v.x, p.z - a * t.u.z - b * t.v.z};
  static constexpr std::array<int, 5> kOffsets = {-1, 0, 1, -2, 2};
  for (int i : kOffsets) {
    for (int j : kOffsets) {
      const TilePoint s{q.x - i * t.u.x - j * t.v.x, q.z - i * t.u.z - j * t.v.z};
      for (const TilePolygon& poly : t.polygons) {
        if (!holds_convex(poly, s)) continue;
        return (poly.type + 1 - std::min(convex_edge_distance(poly, s) / t.bevel, 1.0)) / t.types;
      }
    }
  }
  return -1;
}

TilePolygon tile_polygon(int type, std::initializer_list<TilePoint> vertices) {
  if (vertices.size() < 3 || vertices.size() > TilePolygon::kMaxVertices)
    throw std::logic_error("tile_polygon: 3 to 12 vertices");
  TilePolygon poly;
  poly.type = type;
  for (TilePoint v : vertices) poly.vertex[poly.count++] = v;
  return poly;
}

TilePolygon tile_rectangle(int type, double x0, double z0, double x1, double z1) {
  return tile_polygon(type, {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}});
}

TilePolygon tile_regular(int type, int n, TilePoint c, double r, double a0) {
  if (n < 3 || n > TilePolygon::kMaxVertices) throw std::logic_error("tile_regular: 3 to 12 sides");
  TilePolygon poly;
  poly.type = type;
  for (int k = 0; k < n; ++k) {
    const double angle = (a0 + 360.0 * k / n) * kPi / 180;
    poly.vertex[poly.count++] = {c.x + r * std::cos(angle), c.z + r * std::sin(angle)};
  }
  return poly;
}

}  // namespace pss
