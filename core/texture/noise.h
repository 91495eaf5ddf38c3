// Solid noise for the patterns: POV-Ray 3.7's noise_generator 1, 2 and 3, its vector form
// (what turbulence displaces points by), and turbulence summed over octaves.
//
// All are POV-Ray's, measured from its renders. noise_generator 1 and 2 and the vector noise
// (tools/measure_noise/measure.py wrote the tables, core/texture/noise_tables.h): value-plus-
// gradient lattice noise with a cubic s-curve. noise_generator 3 (tools/measure_noise/
// measure_gen3.py, core/texture/noise_gen3_tables.h): gradient noise with the same s-curve on a
// lattice of its own (not Perlin's 2002 improved noise, whose quintic fade does not fit).
// Images of bozo and turbulence agree with POV-Ray to its 16-bit output step.
// Tables are constant or built once (thread-safe static initialisation); nothing allocates.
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
// One octave of the scalar turbulence (measured through marble: the slope in the amount with
// octaves 1, then a fit of the octave weights): for generators 2 and 3 2 noise(p) - 1/2,
// clipped to [0,1] in the first octave only; for generator 1 noise(p) itself.
double octave_noise(const Vec3& p, int generator, bool first);
// POV-Ray's scalar turbulence: sum_i omega^i octave_noise(p lambda^i), i = 0..octaves-1
// (exact, see marble_wood.cpp).
double turbulence(const Vec3& p, const Turbulence& t, int generator);
// The same sum of dnoise(): the displacement direction of classic turbulence.
Vec3 dturbulence(const Vec3& p, const Turbulence& t, int generator);
// Classic turbulence: p displaced by dturbulence times the per-axis amount.
Vec3 turbulate(const Vec3& p, const Turbulence& t, int generator);

}  // namespace pss::noise
