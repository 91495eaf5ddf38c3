#include "core/atmosphere/fog.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/texture/noise.h"

namespace pss {

namespace {

// The mean density of ground fog between heights start and end (in units of alt above
// offset): 1 below 0, 1 / (1 + h^2) above, integrated along the ray.
double ground_density(double start, double end) {
  if (start <= 0.0) return end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
  if (end <= 0.0) return (std::atan(start) - end) / (start - end);
  const double delta = start - end;
  if (std::abs(delta) > kPovrayEpsilon) return (std::atan(start) - std::atan(end)) / delta;
  return 1.0 / (start * start + 1.0);
}

}  // namespace

double Fog::attenuation(const Ray& ray, double length) const {
  const Vec3& d = ray.dir;
  double density = 1.0;
  if (type == Type::Ground) {
    const double h1 = ray.origin.dot(up), h2 = (ray.origin + length * d).dot(up);
    density = ground_density((h1 - offset) / alt, (h2 - offset) / alt);
  }
  double width = length;
  if (turbulent) {
    // POV-Ray: turbulence at the segment's midpoint thins the fog, less so far away.
    const Vec3 mid = ray.origin + 0.5 * length * d;
    const Vec3 p = xf.inv_point(mid).cwiseProduct(turbulence.amount);
    const double k = std::exp(-width / distance);
    width *= 1.0 - k * std::min(1.0, noise::turbulence(p, turbulence, noise_generator) * turb_depth);
  }
  return std::exp(-width * density / distance);
}

namespace {

// POV-Ray's sum over the fogs: the light that passes all of them, and their own colour.
void fog_sums(const std::vector<Fog>& fogs, const Ray& ray, double length, RGB& pass, RGB& own) {
  pass = RGB::Ones();
  own = RGB::Zero();
  for (const Fog& fog : fogs) {
    if (std::abs(fog.distance) <= kPovrayEpsilon) continue;
    const double att = std::max(fog.attenuation(ray, length), fog.color.transmit);
    const double f = fog.color.filter;
    pass *= att * ((1.0 - f) + f * fog.color.rgb);
    own += (1.0 - att) * fog.color.rgb;
  }
}

}  // namespace

RGB apply_fogs(const std::vector<Fog>& fogs, const Ray& ray, double length, const RGB& color) {
  RGB pass, own;
  fog_sums(fogs, ray, length, pass, own);
  return own + pass * color;
}

RGB fog_transmittance(const std::vector<Fog>& fogs, const Ray& ray, double length) {
  RGB pass, own;
  fog_sums(fogs, ray, length, pass, own);
  return pass;
}

}  // namespace pss
