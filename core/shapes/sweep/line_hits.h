// What the sweep kernels share: a well-scaled frame for the ray's line, and turning every
// crossing of the whole line into a crossing list by parity. Internal to core/shapes.
//
// The kernels find all crossings of the ray's infinite line with the boundary (the solid is
// bounded, so the line starts outside); the inside state after each one follows by parity,
// and each normal is turned to agree with it. Deriving the start state from the same roots
// keeps the list alternating even when tmin sits on the surface (a secondary ray), and the
// curve's own orientation (clockwise or not) does not matter.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/shape.h"

namespace pss::sweep {

struct LineHit {
  double s;      // along the unit direction from the frame's origin
  Vec3 normal;   // either orientation
  int id = 0;    // surface_id
  bool surface = true;  // false: a change of the inside state only (an open end)
};

// The ray's line as o + s d, d of unit length and o its point closest to `centre`; a ray
// point at s is at t = t0 + s / dlen. False for a zero direction.
struct LineFrame {
  Vec3 o, d;
  double t0 = 0, dlen = 0;

  bool set(const Ray& ray, const Vec3& centre) {
    dlen = ray.dir.norm();
    if (!(dlen > 0)) return false;
    d = ray.dir / dlen;
    const double s0 = (centre - ray.origin).dot(d);
    t0 = s0 / dlen;
    o = Vec3(std::fma(s0, d.x(), ray.origin.x()), std::fma(s0, d.y(), ray.origin.y()),
             std::fma(s0, d.z(), ray.origin.z()));
    return true;
  }
  double t(double s) const { return t0 + s / dlen; }
};

// Sorts `hits` and appends those in (tmin, tmax) to `out`; returns whether ray.at(tmin) is
// inside.
inline bool emit_by_parity(std::vector<LineHit>& hits, const LineFrame& f, double tmin, double tmax,
                           std::vector<LocalCrossing>& out) {
  std::sort(hits.begin(), hits.end(), [](const LineHit& a, const LineHit& b) { return a.s < b.s; });
  bool state = false, inside_start = false;
  for (const LineHit& h : hits) {
    const double t = f.t(h.s);
    state = !state;
    if (t <= tmin) {
      inside_start = state;
      continue;
    }
    if (!(t < tmax)) break;
    Vec3 n = h.normal;
    if ((n.dot(f.d) < 0) != state) n = -n;  // entering: against the ray
    out.push_back({t, n, state, h.id, h.surface});
  }
  return inside_start;
}

}  // namespace pss::sweep
