// POV-Ray's internal functions (functions.inc: `#declare f_sphere = function { internal(61) }`):
// numbered built-ins of x, y, z and a fixed number of extra parameters. Our own implementations
// of the formulas functions.inc and r3_3 document; see docs/language.md for which exist.
#pragma once

namespace pss::fn {

struct InternalEnv {
  int noise_generator = 2;  // f_noise3d's generator: the scene's, when the call was compiled
};

using InternalFn = double (*)(const double* p, const InternalEnv& env);

struct InternalEntry {
  const char* name;  // functions.inc's name
  int params;        // x, y, z and the extras
  InternalFn fn;     // null: not implemented here
};

// A parameter used as a count: truncated and clamped to lo..hi (NaN gives lo), so that no
// argument makes a loop run away or the conversion undefined.
inline int whole(double v, int lo, int hi) {
  if (!(v >= lo)) return lo;
  if (v >= hi) return hi;
  return static_cast<int>(v);
}

// POV-Ray's numbering is the index: internal(0) .. internal(78).
constexpr int kInternalCount = 79;
const InternalEntry& internal_entry(int index);

// The implementations, by family (internal_surfaces.cpp, internal_algebraic.cpp,
// internal_noise.cpp).
InternalFn internal_surface(int index);
InternalFn internal_algebraic(int index);
InternalFn internal_noise(int index);

}  // namespace pss::fn
