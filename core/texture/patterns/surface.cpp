// The patterns of the surface rather than the point (r3_4 "Normal-Dependent Patterns"):
// slope (the normal against a direction, optionally mixed with an altitude gradient) and
// aoi (the angle between the ray and the normal).
#include <cmath>

#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

// Not clamped: outside [lo, hi] the value leaves [0,1] and Pattern wraps it, as POV-Ray
// does (measured on slope { <1, 1, 0>, 0.2, 0.8 }).
double stretch(double v, double lo, double hi) {
  if (hi == lo) return v < lo ? 0 : 1;
  return (v - lo) / (hi - lo);
}

class Slope final : public PatternFunction {
 public:
  Slope(const Vec3& dir, double lo, double hi, const Vec3& alt, double alo, double ahi)
      : dir_(dir), lo_(lo), hi_(hi), alt_(alt), alo_(alo), ahi_(ahi) {}
  // 0 with the normal against the direction, 0.5 across it, 1 along it, linear in the angle
  // (measured on a sphere: a normal 10.2 degrees from the direction reads 0.943, not the
  // 0.992 of (1 + cos) / 2).
  double value(const Vec3& p, const PatternPoint& at, const PatternModifiers& m, ThreadContext&) const override {
    Vec3 n = at.normal;
    if (n.squaredNorm() == 0) return 0;
    n = m.space.inv_vector(n);  // into pattern space (directions follow the pattern's transforms)
    n.normalize();
    const double s = stretch(1 - std::acos(std::clamp(n.dot(dir_.normalized()), -1.0, 1.0)) / kPi, lo_, hi_);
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
  // altitude <a> [, lo, hi]: the vector's components, then the optional range.
  const std::vector<double> alt = a.numbers("altitude");
  if (!alt.empty() && alt.size() != 3 && alt.size() != 5)
    throw PatternError("slope altitude needs a vector, optionally followed by two numbers");
  const Vec3 alt_dir = alt.size() >= 3 ? Vec3(alt[0], alt[1], alt[2]) : Vec3::Zero();
  const double alo = alt.size() == 5 ? alt[3] : 0, ahi = alt.size() == 5 ? alt[4] : 1;
  return std::make_shared<Slope>(dir, a.number("lo_slope", 0), a.number("hi_slope", 1), alt_dir, alo, ahi);
}
std::shared_ptr<const PatternFunction> make_aoi(const PatternArgs&) { return std::make_shared<Aoi>(); }

}  // namespace pss
