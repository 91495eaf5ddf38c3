// POV-Ray 3.7's `seed` / `rand` generator, reproduced exactly (checked against sequences
// POV-Ray printed, tests/test_parser_language_builtins.cpp): a 32-bit linear congruential
// generator, state' = state * 1812433253 + 12345 (mod 2^32), rand = state' / (2^32 - 1).
#pragma once

#include <cmath>
#include <cstdint>

namespace pss {

// seed(N)'s starting state: N converted to a C int (truncated), two's complement. POV-Ray's
// conversion of a value outside the int range gives INT_MIN on x86 (measured: seed(1e20) and
// seed(2^32 + 5) start the same sequence), and so does NaN here.
inline uint32_t povray_seed_state(double n) {
  if (!(n > -2147483649.0 && n < 2147483648.0)) return 0x80000000u;
  return static_cast<uint32_t>(static_cast<int32_t>(n));
}

// Advances a stream and returns its next number in [0, 1].
inline double povray_rand(uint32_t& state) {
  state = state * 1812433253u + 12345u;
  return static_cast<double>(state) / 4294967295.0;
}

}  // namespace pss
