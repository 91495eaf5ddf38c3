// The patterns defined by a formula of the point (r3_4 gives each): gradient, onion,
// spherical, cylindrical, planar, boxed, leopard, radial.
#include <cmath>

#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

class Gradient final : public PatternFunction {
 public:
  explicit Gradient(const Vec3& axis) : axis_(axis) {}
  // Wrapped above 0 but not below: POV-Ray's frequency then wraps the product, so with
  // `frequency 0.5` the stripes at x in [-1,0) read 0.5..1 (measured), not 0..0.5.
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    const double d = p.dot(axis_);
    return d >= 0 ? fract(d) : d;
  }

 private:
  Vec3 axis_;
};

// One formula of the point; a plain function keeps each pattern to one line.
class GeometricFormula final : public PatternFunction {
 public:
  using Fn = double (*)(const Vec3&);
  explicit GeometricFormula(Fn fn) : fn_(fn) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return fn_(p);
  }

 private:
  Fn fn_;
};

double onion(const Vec3& p) { return fract(p.norm()); }
double spherical(const Vec3& p) { return 1 - std::min(1.0, p.norm()); }
double cylindrical(const Vec3& p) { return 1 - std::min(1.0, std::hypot(p.x(), p.z())); }
double planar(const Vec3& p) { return 1 - std::min(1.0, std::fabs(p.y())); }
double boxed(const Vec3& p) { return 1 - std::min(1.0, p.cwiseAbs().maxCoeff()); }
double leopard(const Vec3& p) {
  const double s = (std::sin(p.x()) + std::sin(p.y()) + std::sin(p.z())) / 3;
  return s * s;
}
// 0 at +x, 0.25 at -z, 0.5 at -x, 0.75 at +z (r3_4 "Radial Pattern").
double radial(const Vec3& p) {
  if (p.x() == 0 && p.z() == 0) return 0.25;
  return fract(std::atan2(-p.z(), p.x()) / (2 * kPi));
}

}  // namespace

std::shared_ptr<const PatternFunction> make_gradient(const PatternArgs& a) {
  const Vec3 v = a.vector("orientation", Vec3(1, 0, 0));
  if (v.norm() == 0) throw PatternError("gradient needs a non-zero orientation vector");
  return std::make_shared<Gradient>(v.normalized());
}
std::shared_ptr<const PatternFunction> make_onion(const PatternArgs&) { return std::make_shared<GeometricFormula>(&onion); }
std::shared_ptr<const PatternFunction> make_spherical(const PatternArgs&) {
  return std::make_shared<GeometricFormula>(&spherical);
}
std::shared_ptr<const PatternFunction> make_cylindrical(const PatternArgs&) {
  return std::make_shared<GeometricFormula>(&cylindrical);
}
std::shared_ptr<const PatternFunction> make_planar(const PatternArgs&) { return std::make_shared<GeometricFormula>(&planar); }
std::shared_ptr<const PatternFunction> make_boxed(const PatternArgs&) { return std::make_shared<GeometricFormula>(&boxed); }
std::shared_ptr<const PatternFunction> make_leopard(const PatternArgs&) { return std::make_shared<GeometricFormula>(&leopard); }
std::shared_ptr<const PatternFunction> make_radial(const PatternArgs&) { return std::make_shared<GeometricFormula>(&radial); }

}  // namespace pss
