#include "core/texture/warp.h"

#include <cmath>
#include <cstdint>

#include "core/texture/noise.h"

namespace pss {
namespace {

// warp { repeat <d> offset <o> flip <f> }: pattern space cut into slabs of width |d| along
// d's axis; slab n reads slab 0 moved by n*offset, odd slabs mirrored along the flip axes.
Vec3 repeat_warp(const Warp& w, Vec3 p) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(w.direction[k]) > std::fabs(w.direction[axis])) axis = k;
  const double width = std::fabs(w.direction[axis]);
  if (width == 0) return p;
  const double n = std::floor(p[axis] / width);
  p[axis] -= n * width;
  const bool odd = std::fmod(std::fabs(n), 2.0) == 1.0;
  if (odd)
    for (int k = 0; k < 3; ++k)
      if (w.flip[k] != 0) p[k] = k == axis ? width - p[k] : -p[k];
  return p + n * w.offset;
}

// A fixed pseudo-random number in [0,1) per black hole cell (its repeat jitter).
double cell_random(double a, double b, double c, int k) {
  uint64_t h = uint64_t(int64_t(a)) * 0x9e3779b97f4a7c15ull ^ uint64_t(int64_t(b)) * 0xc2b2ae3d27d4eb4full ^
               uint64_t(int64_t(c)) * 0x165667b19e3779f9ull ^ uint64_t(k + 1) * 0x27d4eb2f165667c5ull;
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  return double(h >> 11) / double(1ull << 53);
}

// warp { black_hole <c>, r ... }: the pattern inside the sphere drawn toward its centre, so
// the lookup point moves away from the centre (toward it with inverse) by
// (1 - d/r)^falloff * strength of its distance d, at most d (measured: pixel-exact).
Vec3 black_hole_warp(const Warp& w, const Vec3& p) {
  Vec3 c = w.center;
  for (int k = 0; k < 3; ++k)
    if (w.repeat[k] > 0) c[k] += std::floor(p[k] / w.repeat[k]) * w.repeat[k];
  if ((w.jitter.array() != 0).any()) {
    const Vec3 cell = (c - w.center);
    for (int k = 0; k < 3; ++k) c[k] += w.jitter[k] * cell_random(cell.x(), cell.y(), cell.z(), k);
  }
  const Vec3 d = p - c;
  const double len = d.norm();
  if (len >= w.radius || len == 0 || w.radius <= 0) return p;
  const double closeness = 1 - len / w.radius;
  const double force = std::min(std::pow(closeness, w.falloff) * w.strength, 1.0);
  return w.inverse ? Vec3(p - d * force) : Vec3(p + d * force);
}

double fraction_turn(double y, double x) {
  double u = std::atan2(y, x) / (2 * kPi);
  return u < 0 ? u + 1 : u;
}

// The mapping warps, measured against POV-Ray 3.7 (tests/test_texture_patterns_warps.cpp):
// each maps around the y axis, u = atan2(z, x) / 2 pi in [0,1):
//   cylindrical (u r^e, y, r)          r the distance from the y axis
//   spherical   (u r^e, v r^e, r)      v = asin(y / r) / pi + 1/2, r the distance from 0
//   toroidal    (u r^e, v r^e, r)      v = atan2(y, ring) / 2 pi + 1/2, ring the distance
//                                      from the y axis minus major_radius, r = |(ring, y)|
// with e = dist_exp, and the result turned from the default orientation z to the one given
// (orientation y sends (a, b, c) to (a, -c, b), orientation x to (c, b, -a): a turn about y
// by the orientation's azimuth, then about x by its elevation).
Vec3 base_mapping(const Warp& w, const Vec3& p) {
  const double u = fraction_turn(p.z(), p.x());
  const double axial = std::hypot(p.x(), p.z());
  switch (w.kind) {
    case Warp::Kind::Cylindrical: return Vec3(u * std::pow(axial, w.dist_exp), p.y(), axial);
    case Warp::Kind::Spherical: {
      const double r = p.norm();
      const double v = r > 0 ? std::asin(std::clamp(p.y() / r, -1.0, 1.0)) / kPi + 0.5 : 0.5;
      const double k = std::pow(r, w.dist_exp);
      return Vec3(u * k, v * k, r);
    }
    case Warp::Kind::Toroidal: {
      const double ring = axial - w.major_radius;
      const double r = std::hypot(ring, p.y());
      const double v = std::atan2(p.y(), ring) / (2 * kPi) + 0.5;
      const double k = std::pow(r, w.dist_exp);
      return Vec3(u * k, v * k, r);
    }
    default: break;
  }
  return p;
}

Vec3 mapping_warp(const Warp& w, const Vec3& p) {
  const Vec3 m = base_mapping(w, p);
  const Vec3 o = w.orientation.norm() > 0 ? w.orientation.normalized() : Vec3(0, 0, 1);
  const double azimuth = std::atan2(o.x(), o.z()), elevation = std::asin(std::clamp(o.y(), -1.0, 1.0));
  const double ca = std::cos(azimuth), sa = std::sin(azimuth), ce = std::cos(elevation), se = std::sin(elevation);
  const Vec3 a(ca * m.x() + sa * m.z(), m.y(), -sa * m.x() + ca * m.z());  // about y
  return Vec3(a.x(), ce * a.y() - se * a.z(), se * a.y() + ce * a.z());    // about x
}

// warp { planar <n>, d }: the pattern of the plane with normal n at distance d, extruded
// along z (measured for n = z; other normals: the plane's own axes).
Vec3 planar_warp(const Warp& w, const Vec3& p) {
  const Vec3 n = w.orientation.norm() > 0 ? w.orientation.normalized() : Vec3(0, 0, 1);
  const Vec3 ref = std::fabs(n.y()) < 0.999 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 a = ref.cross(n).normalized(), b = n.cross(a);
  return a * p.x() + b * p.y() + n * w.plane_distance;
}

}  // namespace

Vec3 apply_warp(const Warp& w, const Vec3& p, int noise_generator) {
  switch (w.kind) {
    case Warp::Kind::Turbulence: return noise::turbulate(p, w.turbulence, noise_generator);
    case Warp::Kind::Repeat: return repeat_warp(w, p);
    case Warp::Kind::BlackHole: return black_hole_warp(w, p);
    case Warp::Kind::Planar: return planar_warp(w, p);
    case Warp::Kind::Transform: return w.transform.inv_point(p);
    case Warp::Kind::Cylindrical:
    case Warp::Kind::Spherical:
    case Warp::Kind::Toroidal: return mapping_warp(w, p);
  }
  return p;
}

}  // namespace pss
