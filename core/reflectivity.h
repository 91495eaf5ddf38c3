// POV-Ray 3.7's angle-dependent surface terms: variable and fresnel reflection, the
// metallic tint of highlights and reflections, the fading of light inside an interior, and
// the deterministic grain of crand.
#pragma once

#include "core/material.h"

namespace pss {

// POV-Ray's approximation of the Fresnel term used by `metallic`: 0 facing the viewer (or
// light), rising to 1 at grazing angles. cos_angle is the cosine to the normal.
double metallic_fresnel(double cos_angle);

// The reflectivity of a finish for a ray meeting the surface at cos_i = -d.n (n the layer's
// normal), with ior_ratio = ior beyond / ior before the surface, and the layer's pigment
// colour (reflection metallic).
RGB reflectivity(const Finish& f, double cos_i, double ior_ratio, const RGB& pigment);
// The largest weight the reflected ray carries, for ADC (POV-Ray: the larger of min and max
// for variable reflection, the computed reflectivity for fresnel).
double reflection_weight(const Finish& f, const RGB& reflectivity);
bool has_reflection(const Finish& f);

// What reaches the end of a path of `distance` inside an interior with fade_distance and
// fade_power (ones when the interior does not fade).
RGB interior_fade(const Interior& in, double distance);

// A uniform number in [0,1) from the point and a light number: crand's grain. Hashing the
// point keeps images identical for any thread count and from run to run (POV-Ray draws from
// a per-thread random stream, so its grain differs between runs and thread counts).
double crand_noise(const Vec3& p, int light_index);

}  // namespace pss
