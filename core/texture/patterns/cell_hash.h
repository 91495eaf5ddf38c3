// Fixed pseudo-random numbers per integer lattice cell, our own (facets' tilts, ripples' and
// waves' centres): the same cell always gets the same numbers. crackle's and cells' data are
// POV-Ray's own (crackle_points.h).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/math.h"

namespace pss {

inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A number in [0,1) for cell (i, j, k) and stream s.
inline double cell_random(int64_t i, int64_t j, int64_t k, unsigned s) {
  uint64_t h = mix64(uint64_t(i) * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull);
  h = mix64(h ^ (uint64_t(j) * 0xc2b2ae3d27d4eb4full));
  h = mix64(h ^ (uint64_t(k) * 0x165667b19e3779f9ull) ^ (uint64_t(s) << 56));
  return double(h >> 11) / double(1ull << 53);
}

// Cell index of a coordinate, saturated so that huge coordinates cannot overflow.
inline int64_t cell_of(double x) {
  const double f = std::floor(x);
  if (!(f > -4.0e15)) return int64_t(-4.0e15);
  if (f > 4.0e15) return int64_t(4.0e15);
  return int64_t(f);
}

}  // namespace pss
