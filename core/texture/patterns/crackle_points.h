// POV-Ray 3.7's cell data of crackle and cells, measured (tools/measure_crackle): one feature
// point per unit cube, the same 4096-periodic table along each axis.
//
// Cube (x, y, z) (integers) takes slot k = (z & 4095) ^ P[(y & 4095) ^ P[x & 4095]], and its
// point is (x, y, z) + (R[j], R[j+1], R[j+2]) / 2^32 with j = P[k], where
// - P is the permutation of 0..4095 made by swapping entry i with entry r % 4096 for i from
//   4095 down to 0, r the successive numbers (s >> 16) & 0x7fff of the generator
//   s = s * 1812433253 + 12345 (mod 2^32) from s = 0;
// - R are the first 4098 outputs of the Mersenne Twister MT19937 with its default seed 5489.
// cells' value in a cube is its point's first fraction, R[j] / 2^32. Both read back exactly
// (to the last of 32 bits) from POV-Ray's renders.
#pragma once

#include <cstdint>

#include "core/math.h"

namespace pss::crackle {

// The feature point of cube (x, y, z).
Vec3 feature_point(int64_t x, int64_t y, int64_t z);
// cells' value of cube (x, y, z), in [0, 1).
double cell_value(int64_t x, int64_t y, int64_t z);

}  // namespace pss::crackle
