// Two-lane double vectors for the projections' loops over neighbours (GCC/Clang vector
// extensions; one SSE2 register, the x86-64 baseline, or one NEON register). Not four lanes:
// without AVX, GCC splits 32-byte comparisons and selects into scalar code.
//
// Why by hand: the loops are sums, and a compiler may not reorder floating-point sums without
// -ffast-math, so it leaves them scalar. Here each lane keeps its own partial sums, combined
// in a fixed order at the end: the same result whatever the instruction set, and a pure
// function of the neighbour list (images identical for any thread count).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace pss::simd {

using Vd = double __attribute__((vector_size(16)));
using Vm = int64_t __attribute__((vector_size(16)));  // a comparison's lanes: -1 true, 0 false
inline constexpr size_t kLanes = sizeof(Vd) / sizeof(double);

inline Vd splat(double x) { return Vd{x, x}; }
// Loads and stores at any double's alignment. Through a vector of doubles, not memcpy: a
// char-typed copy may alias anything, and the compiler would then reload every pointer and
// constant of the loop after each store.
using VdUnaligned = double __attribute__((vector_size(16), aligned(alignof(double))));
inline Vd load(const double* p) { return *reinterpret_cast<const VdUnaligned*>(p); }
inline void store(double* p, Vd v) { *reinterpret_cast<VdUnaligned*>(p) = v; }
inline Vd select(Vm mask, Vd yes, Vd no) { return mask ? yes : no; }
inline Vd max(Vd a, Vd b) { return a > b ? a : b; }
inline Vd min(Vd a, Vd b) { return a < b ? a : b; }
// Lanes summed in a fixed order.
inline double sum(Vd v) { return v[0] + v[1]; }
inline int64_t count(Vm mask) { return -(mask[0] + mask[1]); }

// exp(-u) for u >= 0 (u above 708 gives exp(-708)), within 2e-16 relative of the exact value:
// -u = r - k ln 2 with k = round(u / ln 2), exp(r) by its Taylor series to r^12 (|r| <= ln2/2,
// truncation 1.7e-16), times 2^-k built in the exponent bits. libm's exp costs a call and
// about 40 instructions a value; this is ~30 vector instructions for two.
inline Vd exp_neg(Vd u) {
  u = min(max(u, splat(0.0)), splat(708.0));
  const Vd shifter = splat(0x1.8p52);  // adding it rounds to an integer in the low bits
  const Vd t = u * splat(1.4426950408889634) + shifter;
  const Vd k = t - shifter;
  // Cody & Waite: ln 2 in two parts, the first exact in k's product.
  const Vd r = (k * splat(6.93147180369123816490e-01) - u) + k * splat(1.90821492927058770002e-10);
  Vd p = splat(1.0 / 479001600.0);  // 1/12!
  p = p * r + splat(1.0 / 39916800.0);
  p = p * r + splat(1.0 / 3628800.0);
  p = p * r + splat(1.0 / 362880.0);
  p = p * r + splat(1.0 / 40320.0);
  p = p * r + splat(1.0 / 5040.0);
  p = p * r + splat(1.0 / 720.0);
  p = p * r + splat(1.0 / 120.0);
  p = p * r + splat(1.0 / 24.0);
  p = p * r + splat(1.0 / 6.0);
  p = p * r + splat(0.5);
  p = p * r + splat(1.0);
  p = p * r + splat(1.0);
  // t's low bits hold k (0..1022): 2^-k has the biased exponent 1023 - k.
  Vm kb;
  std::memcpy(&kb, &t, sizeof kb);
  Vm sb;
  const Vd sh = shifter;
  std::memcpy(&sb, &sh, sizeof sb);
  const Vm scale_bits = (Vm{1023, 1023} - (kb - sb)) << 52;
  Vd scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  return p * scale;
}

}  // namespace pss::simd
