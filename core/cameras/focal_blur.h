// Focal blur (camera aperture): each pixel is the mean of rays from points on a disc of
// diameter `aperture` across the lens, all meeting on the focal plane, taken in batches until
// the mean is likely within `variance` (with probability `confidence`) or blur_samples is
// reached, as POV-Ray 3.7 does. The sample points are a fixed sequence per pixel (a golden
// angle spiral turned by a hash of the pixel, sub-pixel jitter hashed likewise), so the image
// is the same for any thread count and any tile order.
#pragma once

#include <cstdint>

#include "core/camera.h"

namespace pss {

struct LensSample {
  double dx = 0, dy = 0;  // sub-pixel offset in pixels, in [-0.5, 0.5)
  double u = 0, v = 0;    // point on the unit disc
};

// The i-th sample of the pixel whose sample position hashes to (hx, hy).
LensSample lens_sample(uint32_t hx, uint32_t hy, int i, int count);

// The ray through the lens point (u, v) that meets `ray` (from the camera location, unit
// direction) on the focal plane.
Ray through_lens(const Camera& c, const Ray& ray, double u, double v);

// POV-Ray's stopping test after n samples: the variance of the mean of each channel must
// be below variance * the chi-square quantile of n degrees of freedom at 1 - confidence.
double blur_threshold(const Camera& c, int n);

}  // namespace pss
