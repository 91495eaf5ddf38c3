// Normal perturbation, POV-Ray 3.7's method, measured on POV-Ray renders of a lit plane
// (gradient x/y with amounts, accuracies, scales, slope maps and no_bump_scale):
// - the normal goes into pattern space by the transpose of the pattern's linear transform,
//   normalised unless no_bump_scale; the bump vector is added there; the result comes back by
//   the normal transform (inverse transpose) and is normalised. So a uniformly scaled
//   pattern keeps its bump depth, a pattern stretched along the surface gets flatter bumps,
//   and with no_bump_scale the depth follows the scale;
// - a continuous pattern's slope is sampled at the four corners of a tetrahedron of radius
//   `accuracy` around the warped point: bump = -(0.1 amount / accuracy) * sum(v_i * corner_i),
//   which is -(2/15) amount grad(v) for a smooth v, whatever the accuracy (the accuracy only
//   decides how far a discontinuity reaches);
// - a slope_map reshapes each sampled value by a cubic Hermite curve with the slopes in
//   units of the entry interval.
#include "core/texture/normal.h"

#include <array>

namespace pss {

namespace {

// Unit vectors to the corners of a regular tetrahedron (POV-Ray's sampling pyramid).
const std::array<Vec3, 4>& pyramid() {
  static const std::array<Vec3, 4> corners = {
      Vec3(0.942809041, -0.333333333, 0.0), Vec3(-0.471404521, -0.333333333, 0.816496581),
      Vec3(-0.471404521, -0.333333333, -0.816496581), Vec3(0.0, 1.0, 0.0)};
  return corners;
}

// The bump vector per unit value gradient sum, at accuracy 0.02: POV-Ray's "-5 * amount".
constexpr double kSlopeScale = -5.0 * 0.02;

Vec3 to_pattern_space(const Transform& space, const Vec3& n, bool no_bump_scale) {
  const Vec3 m = space.matrix().topLeftCorner<3, 3>().transpose() * n;
  return no_bump_scale ? m : m.normalized();
}

Vec3 to_world(const Transform& space, const Vec3& n_pattern) {
  return space.normal(n_pattern).normalized();
}

// POV-Ray's cubic Hermite between two slope_map entries <height, slope>, t in [0,1].
double hermite(double t, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return t * t * t * (2.0 * (a[0] - b[0]) + (a[1] + b[1])) +
         t * t * (3.0 * (b[0] - a[0]) - 2.0 * a[1] - b[1]) + t * a[1] + a[0];
}

double apply_slope_map(const BlendMap<Eigen::Vector2d>& map, double v) {
  if (map.entries.empty()) return v;
  const size_t n = map.entries.size();
  size_t i = 0;
  while (i < n && map.entries[i].value <= v) ++i;
  if (i == 0) return map.entries[0].item[0];
  if (i == n) return map.entries[n - 1].item[0];
  const auto& a = map.entries[i - 1];
  const auto& b = map.entries[i];
  const double span = b.value - a.value;
  if (span <= 0) return b.item[0];
  return hermite((v - a.value) / span, a.item, b.item);
}

}  // namespace

Vec3 Normal::perturb(const Vec3& n, const PatternPoint& at, ThreadContext& ctx) const {
  switch (kind) {
    case Kind::Pattern:
      return perturb_by_pattern(n, at, ctx);
    case Kind::NormalMap: {
      const std::shared_ptr<const Normal> *lo, *hi;
      double w;
      normals.lookup(pattern.value(at, ctx), lo, hi, w);
      const Vec3 a = (*lo)->perturb(n, at, ctx);
      if (w <= 0) return a;
      return ((1 - w) * a + w * (*hi)->perturb(n, at, ctx)).normalized();
    }
    case Kind::List:
      return list[static_cast<size_t>(pattern.index(at, ctx))]->perturb(n, at, ctx);
    case Kind::BumpMap:
      return perturb_by_image(n, at, ctx);
    case Kind::Average: {
      Vec3 sum = Vec3::Zero();
      double total = 0;
      for (const auto& e : normals.entries) {
        sum += e.value * e.item->perturb(n, at, ctx);
        total += e.value;
      }
      if (total == 0 || sum.squaredNorm() == 0) return n;
      return (sum / total).normalized();
    }
  }
  return n;
}

Vec3 Normal::perturb_by_pattern(const Vec3& n, const PatternPoint& at, ThreadContext& ctx) const {
  const PatternFunction* fn = pattern.function();
  if (!fn || amount == 0) return n;
  const Transform& space = pattern.modifiers().space;
  Vec3 np = to_pattern_space(space, n, no_bump_scale);
  const Vec3 p = pattern.pattern_point(at, ctx);
  if (!fn->perturb_normal(p, pattern.modifiers(), amount, np, ctx)) {
    const double k = kSlopeScale * amount / accuracy;
    for (const Vec3& corner : pyramid())
      np += (k * apply_slope_map(slopes, pattern.value_at(p + accuracy * corner, at, ctx))) * corner;
  }
  return to_world(space, np);
}

// bump_map, as POV-Ray 3.7 computes it (measured on ramps in x and y, with the wrap at the
// image's edge telling the neighbours apart): the heights (bump_size * the pixel's value) at
// the point and at the pixels one down-left and one down-right of it make a triangle, the
// neighbours one unit along -z' in a frame whose y' is the normal (in pattern space), x' is
// normal x (pattern) y and z' = x' x y' (up on a plane facing -z); the triangle's normal is the
// new normal. So the tilt follows the height step per pixel, not the image's size or scale.
// Off the image (once) the normal is left as it is.
Vec3 Normal::perturb_by_image(const Vec3& n, const PatternPoint& at, ThreadContext& ctx) const {
  if (!image || amount == 0) return n;
  double x, y;
  if (!image->image_coords(pattern.pattern_point(at, ctx), x, y)) return n;
  const Transform& space = pattern.modifiers().space;
  const Vec3 np = to_pattern_space(space, n, no_bump_scale);
  const double w = image->width(), h = image->height();
  auto wrap = [](double c, double size) { return c < 0 ? c + size : c >= size ? c - size : c; };
  const double yu = wrap(y - 1, h);
  const Vec3 p1(0, amount * image->value_at(x, y), 0);
  const Vec3 p2(-1, amount * image->value_at(wrap(x - 1, w), yu), -1);
  const Vec3 p3(1, amount * image->value_at(wrap(x + 1, w), yu), -1);
  const Vec3 bump = (p1 - p2).cross(p3 - p2).normalized();
  const Vec3 yp = np;
  Vec3 xp = yp.cross(Vec3(0, 1, 0));
  double len = xp.norm();
  if (len < 1e-10) {  // the normal is along y: POV-Ray's fixed frame
    xp = Vec3(1, 0, 0);
    len = 1;
  }
  xp /= len;
  const Vec3 zp = xp.cross(yp).normalized();
  return to_world(space, bump.x() * xp + bump.y() * yp + bump.z() * zp);
}

std::shared_ptr<const Normal> Normal::uv_mapped() const {
  auto out = std::make_shared<Normal>(*this);
  out->pattern.modifiers().uv_mapping = true;
  for (auto& e : out->normals.entries) e.item = e.item->uv_mapped();
  for (auto& e : out->list) e = e->uv_mapped();
  return out;
}

std::shared_ptr<const Normal> Normal::transformed(const Transform& t, bool by_object) const {
  auto out = std::make_shared<Normal>(*this);
  if (!(by_object && pattern.modifiers().uv_mapping)) out->pattern.modifiers().space = pattern.modifiers().space.then(t);
  for (auto& e : out->normals.entries) e.item = e.item->transformed(t, by_object);
  for (auto& e : out->list) e = e->transformed(t, by_object);
  return out;
}

}  // namespace pss
