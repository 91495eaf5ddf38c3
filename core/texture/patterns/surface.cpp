// The patterns of the surface rather than the point (r3_4 "Normal-Dependent Patterns"):
// slope (the normal against a direction, optionally mixed with an altitude gradient) and
// aoi (the angle between the ray and the normal).
#include <cmath>

#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

double stretch(double v, double lo, double hi) {
  if (hi == lo) return v < lo ? 0 : 1;
  return std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
}

class Slope final : public PatternFunction {
 public:
  Slope(const Vec3& dir, double lo, double hi, const Vec3& alt, double alo, double ahi)
      : dir_(dir), lo_(lo), hi_(hi), alt_(alt), alo_(alo), ahi_(ahi) {}
  // 0 with the normal against the direction, 0.5 across it, 1 along it.
  double value(const Vec3& p, const PatternPoint& at, const PatternModifiers& m, ThreadContext&) const override {
    Vec3 n = at.normal;
    if (n.squaredNorm() == 0) return 0;
    n = m.space.inv_vector(n);  // into pattern space (directions follow the pattern's transforms)
    n.normalize();
    const double s = stretch(0.5 * (1 + n.dot(dir_.normalized())), lo_, hi_);
    if (alt_.squaredNorm() == 0) return s;
    const double g = stretch(p.dot(alt_.normalized()), alo_, ahi_);
    const double wd = dir_.norm(), wa = alt_.norm();
    return (wd * s + wa * g) / (wd + wa);
  }

 private:
  Vec3 dir_;
  double lo_, hi_;
  Vec3 alt_;
  double alo_, ahi_;
};

class Aoi final : public PatternFunction {
 public:
  // 1 where the ray meets the surface head on, 0.5 at grazing incidence.
  double value(const Vec3&, const PatternPoint& at, const PatternModifiers&, ThreadContext&) const override {
    if (at.normal.squaredNorm() == 0 || at.ray_dir.squaredNorm() == 0) return 0;
    const double c = -at.normal.normalized().dot(at.ray_dir.normalized());
    return 1 - std::acos(std::clamp(c, -1.0, 1.0)) / kPi;
  }
};

}  // namespace

std::shared_ptr<const PatternFunction> make_slope(const PatternArgs& a) {
  const Vec3 dir = a.vector("direction", Vec3(0, 1, 0));
  if (dir.norm() == 0) throw PatternError("slope needs a non-zero direction");
  const std::vector<double> alt_range = a.numbers("altitude_range");
  const double alo = alt_range.size() > 0 ? alt_range[0] : 0, ahi = alt_range.size() > 1 ? alt_range[1] : 1;
  return std::make_shared<Slope>(dir, a.number("lo_slope", 0), a.number("hi_slope", 1),
                                 a.vector("altitude", Vec3::Zero()), alo, ahi);
}
std::shared_ptr<const PatternFunction> make_aoi(const PatternArgs&) { return std::make_shared<Aoi>(); }

}  // namespace pss
