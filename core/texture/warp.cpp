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

// warp { black_hole <c>, r ... }: points inside the sphere pulled toward its centre (pushed
// away with inverse) by (1 - d/r)^falloff * strength of their distance d, at most d.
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
  return w.inverse ? Vec3(p + d * force) : Vec3(p - d * force);
}

// The axis frame of a mapping warp: `axis` the orientation, (a, b) the plane across it. For
// the default orientation z the frame is x, y, z itself.
struct Frame {
  Vec3 a, b, axis;
  explicit Frame(const Vec3& orientation) {
    axis = orientation.norm() > 0 ? orientation.normalized() : Vec3(0, 0, 1);
    const Vec3 ref = std::fabs(axis.y()) < 0.999 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
    a = ref.cross(axis).normalized();
    b = axis.cross(a);
  }
};

double fraction_turn(double y, double x) {
  double u = std::atan2(y, x) / (2 * kPi);
  return u < 0 ? u + 1 : u;
}

Vec3 mapping_warp(const Warp& w, const Vec3& p) {
  const Frame f(w.orientation);
  const double x = p.dot(f.a), y = p.dot(f.b), h = p.dot(f.axis);
  switch (w.kind) {
    case Warp::Kind::Cylindrical: {
      const double r = std::hypot(x, y);
      return Vec3(fraction_turn(y, x), h, std::pow(r, w.dist_exp));
    }
    case Warp::Kind::Spherical: {
      const double r = p.norm();
      const double v = r > 0 ? std::acos(std::clamp(h / r, -1.0, 1.0)) / kPi : 0;
      return Vec3(fraction_turn(y, x), v, std::pow(r, w.dist_exp));
    }
    case Warp::Kind::Toroidal: {
      const double ring = std::hypot(x, y) - w.major_radius;
      const double r = std::hypot(ring, h);
      return Vec3(fraction_turn(y, x), fraction_turn(h, ring), std::pow(r, w.dist_exp));
    }
    default: break;
  }
  return p;
}

// warp { planar <n>, d }: the pattern of the plane with normal n at distance d, extruded
// along z.
Vec3 planar_warp(const Warp& w, const Vec3& p) {
  const Frame f(w.orientation);
  return f.a * p.x() + f.b * p.y() + f.axis * w.plane_distance;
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
