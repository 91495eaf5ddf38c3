#include "core/atmosphere/rainbow.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace pss {

namespace {

// POV-Ray jitters with a random number; a hash of the ray direction keeps images the same for
// any thread count. In [-1, 1).
double direction_noise(const Vec3& d) {
  uint64_t bits[3];
  std::memcpy(bits, d.data(), sizeof bits);
  uint64_t h = bits[0] * 0x9e3779b97f4a7c15ull ^ bits[1] * 0xc2b2ae3d27d4eb4full ^ bits[2] * 0x165667b19e3779f9ull;
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  return double(h >> 11) / double(1ull << 52) - 1.0;
}

Color color_at(const BlendMap<Color>& map, double v) {
  const Color *lo, *hi;
  double w;
  map.lookup(v, lo, hi, w);
  return w <= 0 ? *lo : Color::mix(*lo, *hi, w);
}

}  // namespace

RGB apply_rainbows(const std::vector<Rainbow>& rainbows, const Ray& ray, double length, const RGB& color) {
  RGB sum = RGB::Zero();
  int hits = 0;
  const Vec3& d = ray.dir;
  for (const Rainbow& r : rainbows) {
    if (r.colors.entries.empty() || r.distance == 0 || r.width == 0) continue;
    // The position round the arc: the angle from up in the plane across the antisolar axis.
    const double x = d.dot(r.right);
    double y = d.dot(r.up);
    const double l = std::sqrt(x * x + y * y);
    if (l > 0) y /= l;
    const double around = std::abs(std::acos(std::clamp(y, -1.0, 1.0)));
    if (around > r.arc_half) continue;
    const double dot = d.dot(r.antisolar);
    if (dot < 0) continue;
    double index = (std::acos(std::min(dot, 1.0)) - r.angle) / r.width;
    if (r.jitter > 0) index += direction_noise(d) * r.jitter;
    if (index < 0 || index > 1 - kPovrayEpsilon) continue;
    Color c = color_at(r.colors, index);
    double fade = 0;
    const double falloff_width = r.arc_half - r.falloff_half;
    if (falloff_width > 0 && around > r.falloff_half) {
      fade = (around - r.falloff_half) / falloff_width;
      fade = (3 - 2 * fade) * fade * fade;
    }
    double k = std::exp(-length / r.distance);
    k = std::max(k, fade * (1 - c.transmit) + c.transmit);  // transmit: the least that shows through
    const double ki = 1 - k;
    c.filter *= ki;
    sum += k * color * ((1 - c.filter) + c.filter * c.rgb) + ki * c.rgb;
    ++hits;
  }
  return hits > 0 ? RGB(sum / hits) : color;
}

}  // namespace pss
