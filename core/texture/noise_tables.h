// POV-Ray 3.7's noise lattice, measured from its renders by tools/measure_noise/measure.py
// (the generated core/texture/noise_tables.cpp; docs/language.md, "Noise").
//
// Integer lattice point (x, y, z) carries data entry
//   kEntryZ[Z ^ kHashY[Y ^ kHashX[x & 4095]]],  Y = (y + kOffsetY) & 4095, Z = (z + kOffsetZ) & 4095,
// so the lattice repeats every 4096 units along each axis. An entry is a value and a gradient.
#pragma once

#include <cstdint>

namespace pss::noise::tables {

struct Entry {
  double value;
  double grad[3];
};

extern const int kOffsetY;
extern const int kOffsetZ;
// noise_generator 1 = kGenerator1Gain * generator 2 + kGenerator1Offset, clipped to [0,1].
extern const double kGenerator1Gain;
extern const double kGenerator1Offset;
extern const uint16_t kHashX[4096];
extern const uint16_t kHashY[4096];
extern const uint16_t kEntryZ[4096];
// noise_generator 2's scalar noise (bozo's value) and the three components of the vector
// noise that turbulence displaces points by.
extern const Entry kNoise[256];
extern const Entry kVectorNoise[3][256];

}  // namespace pss::noise::tables
