// POV-Ray 3.7's noise_generator 3, measured from its renders by
// tools/measure_noise/measure_gen3.py (the generated core/texture/noise_gen3_tables.cpp;
// docs/language.md, "Noise").
//
// Gradient noise through the cubic s-curve on a lattice shifted by kLatticeShift: the lattice
// point (x, y, z) of q = p + kLatticeShift carries the unit gradient
//   kGradient[(kHash[(kHash[x & 2047] + y) & 2047] + z) & 2047],
// so the noise repeats every 2048 units along each axis, and
//   noise(p) = kLatticeValue + kGradientLength * sum over the corners of w(c) g_c . (q - c).
#pragma once

#include <cstdint>

namespace pss::noise::gen3 {

extern const double kLatticeShift;
extern const double kLatticeValue;
extern const double kGradientLength;
extern const uint16_t kHash[2048];
extern const double kGradient[2048][3];

}  // namespace pss::noise::gen3
