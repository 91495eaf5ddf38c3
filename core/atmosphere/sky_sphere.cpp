#include "core/atmosphere/sky_sphere.h"

namespace pss {

RGB SkySphere::color(const Vec3& dir, const RGB& background, ThreadContext& ctx) const {
  PatternPoint at;
  // POV-Ray moves the direction as a point (a translated sky shifts), then normalises it.
  at.p = xf.inv_point(dir).normalized();
  at.ray_dir = dir;
  RGB sum = RGB::Zero();
  if (!legacy_layers) {
    // As a layered texture on a huge sphere: each layer's own colour is filtered by the
    // layers above it, and what all of them let through shows the background.
    RGB pass = RGB::Ones();
    for (auto layer = pigments.rbegin(); layer != pigments.rend(); ++layer) {
      const Color c = (*layer)->eval(at, ctx);
      sum += pass * c.rgb * (1.0 - c.filter - c.transmit);
      pass *= c.transmitted();
    }
    return sum * emission + pass * background;
  }
  RGB filter_rgb = RGB::Ones();
  double filter = 1.0, transmit = 1.0, share = 1.0;
  for (auto layer = pigments.rbegin(); layer != pigments.rend(); ++layer) {
    const Color c = (*layer)->eval(at, ctx);
    sum += share * (1.0 - c.filter - c.transmit) * c.rgb;
    filter_rgb *= c.rgb;
    filter *= c.filter;
    transmit *= c.transmit;
    share = std::abs(filter) + std::abs(transmit);
  }
  return sum * emission + background * (filter_rgb * filter + transmit);
}

}  // namespace pss
