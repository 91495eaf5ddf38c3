// Crossings of a ray with a solid's boundary, and the list a shape returns for CSG.
//
// A solid's answer to a ray is: whether the ray's start (at tmin) is inside it, followed by
// every boundary crossing in (tmin, tmax), sorted by t. Between two consecutive crossings the
// inside state is constant, so the list is an interval list: [t_in, t_out] spans are the
// stretches between an entering and the next exiting crossing. CSG combines such lists by
// linear sweeps (csg/combine.h).
#pragma once

#include <vector>

#include "core/math.h"

namespace pss {

class Primitive;

struct Crossing {
  double t = 0;
  // Outward surface normal of the primitive at the crossing, in world space, not normalised.
  // "Outward" already accounts for the primitive's inverse flag.
  Vec3 normal = Vec3::Zero();
  const Primitive* prim = nullptr;  // the primitive whose surface this is (texture, interior)
  bool entering = false;                // the ray goes from outside to inside this primitive
  // Shape-defined extra data (e.g. which face of a box), for the shading of the winning hit.
  int surface_id = 0;
  // Whether the ray is inside the solid that returned this list just after this crossing.
  // Equals `entering` for a primitive; differs for a union's internal surfaces, where the
  // ray enters a child while already inside the union.
  bool inside_after = false;
  // The normal as the kernel returned it, in the primitive's object space (before the
  // inverse flag), for a ray that leaves this crossing (Ray::leaves).
  Vec3 local_normal = Vec3::Zero();
  // False: only a change of the inside state, with nothing to see or shade there - the
  // boundary of a clipping object (clipped_by, csg/clipped.h).
  bool surface = true;
};

struct CrossingList {
  bool inside_at_start = false;  // the point ray.at(tmin) is inside the solid
  std::vector<Crossing> crossings;  // sorted by t, all in (tmin, tmax)

  void clear(bool inside = false) {
    inside_at_start = inside;
    crossings.clear();
  }
  // Inside state just after the i-th crossing (-1 = at the start).
  bool inside_after(int i) const {
    return i < 0 ? inside_at_start : crossings[static_cast<size_t>(i)].inside_after;
  }
};

}  // namespace pss
