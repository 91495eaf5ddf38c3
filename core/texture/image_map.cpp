#include "core/texture/image_map.h"

#include <cmath>

namespace pss {

namespace {

// map_type 0: the image covers the unit square of the x-y plane, x to the right, y up,
// repeating unless `once`.
bool planar_uv(const Vec3& p, bool once, double& u, double& v) {
  u = p.x();
  v = p.y();
  if (once && (u < 0 || u >= 1 || v < 0 || v >= 1)) return false;
  u -= std::floor(u);
  v -= std::floor(v);
  return true;
}

}  // namespace

Color ImageMap::lookup(const Vec3& p, bool& inside) const {
  double u, v;
  inside = planar_uv(p, once, u, v);
  if (!inside || width <= 0 || height <= 0) return {};
  const int col = std::min(width - 1, static_cast<int>(u * width));
  const int row = std::min(height - 1, static_cast<int>((1 - v) * height));
  return pixels[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)];
}

double ImageMap::gray(const Vec3& p) const {
  bool inside;
  const Color c = lookup(p, inside);
  return inside ? 0.297 * c.rgb[0] + 0.589 * c.rgb[1] + 0.114 * c.rgb[2] : 0;
}

}  // namespace pss
