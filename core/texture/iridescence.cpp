#include "core/texture/iridescence.h"

#include <cmath>

#include "core/texture/noise.h"

namespace pss {

RGB iridescence(const Finish& f, const RGB& wavelength, double cos_light, double cos_eye, const Vec3& p) {
  double thickness = f.irid_thickness;
  if (f.irid_turbulence != 0) {
    // POV-Ray's fixed turbulence for irid: 5 octaves, omega 0.5, lambda 2; the thickness
    // becomes t (1 + u turbulence) (measured: the thickness recovered per pixel of a flat
    // irid plane has median 1.95 t for u = 1 and 4.8 t for u = 4, p10 1.11 and p90 2.67 x).
    Turbulence t;
    t.octaves = 5;
    t.omega = 0.5;
    t.lambda = 2.0;
    thickness *= 1 + f.irid_turbulence * noise::turbulence(p, t, 2);
  }
  const double path = 2 * kPi * thickness * (std::abs(cos_light) + std::abs(cos_eye));
  RGB out;
  for (int k = 0; k < 3; ++k) out[k] = 1 + f.irid * std::cos(path / wavelength[k]);
  return out;
}

}  // namespace pss
