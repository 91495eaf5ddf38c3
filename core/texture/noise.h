// Solid noise for the patterns: POV-Ray 3.7's noise_generator 1, 2 and 3, its vector form
// (what turbulence displaces points by), and turbulence summed over octaves.
//
// Our own gradient noise, not POV-Ray's code: it keeps POV-Ray's documented characteristics
// and measured statistics (r3_4 "Noise Generators"; bozo on a plane, see docs):
//   1  the POV-Ray 3.1 noise: a wide range clipped to [0,1], so it shows plateaus at 0 and 1;
//   2  the same noise range corrected (scaled to stay inside [0,1]; POV-Ray's default);
//   3  Perlin's improved noise (quintic fade, edge gradients).
// Tables are built once (thread-safe static initialisation) and only read afterwards; nothing
// allocates.
#pragma once

#include "core/math.h"
#include "core/texture/pattern.h"

namespace pss::noise {

// Scalar noise in [0,1], mean 0.5.
double noise(const Vec3& p, int generator);
// Vector noise, each component in about [-1,1] with mean 0 (POV-Ray's DNoise).
Vec3 dnoise(const Vec3& p, int generator);
// Gradient of noise() at p (central differences on the smooth noise).
Vec3 noise_gradient(const Vec3& p, int generator);
// noise() summed over octaves: noise(p) + sum_i omega^i noise(p lambda^i), i = 1..octaves-1.
double turbulence(const Vec3& p, const Turbulence& t, int generator);
// The same sum of dnoise(): the displacement direction of classic turbulence.
Vec3 dturbulence(const Vec3& p, const Turbulence& t, int generator);
// Classic turbulence: p displaced by dturbulence times the per-axis amount.
Vec3 turbulate(const Vec3& p, const Turbulence& t, int generator);

}  // namespace pss::noise
