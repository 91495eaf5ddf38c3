// irid { amount thickness t turbulence u }: thin-film interference, POV-Ray 3.7's model as
// measured on its renders (a lit sphere, 16-bit output, light at and off the eye): each light's
// colour is multiplied per channel by 1 + amount cos(2 pi t (cos_light + cos_eye) / wavelength),
// the wavelengths global_settings' irid_wavelength (default 0.70, 0.52, 0.48 for red, green,
// blue; measured: another one replaces them as given), cos_light and cos_eye the cosines of
// the light and the eye to the normal. Turbulence u makes the thickness t (1 + u turbulence(p)).
#pragma once

#include "core/material.h"
#include "core/math.h"

namespace pss {

// The factor for one light; f.irid > 0.
RGB iridescence(const Finish& f, const RGB& wavelength, double cos_light, double cos_eye, const Vec3& p);

}  // namespace pss
