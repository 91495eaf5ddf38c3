// checker: two entries alternating over unit cubes.
#include <cmath>

#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

class Checker final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    // Parity of the sum of floors, with a tiny offset so that faces lying exactly on integer
    // planes (a floor at y = 0) pick a consistent cell, as POV-Ray does.
    const long s = static_cast<long>(std::floor(p.x() + 1e-10)) + static_cast<long>(std::floor(p.y() + 1e-10)) +
                   static_cast<long>(std::floor(p.z() + 1e-10));
    return static_cast<double>(s & 1);
  }
  int list_size() const override { return 2; }
};

}  // namespace

std::shared_ptr<const PatternFunction> make_checker(const PatternArgs&) { return std::make_shared<Checker>(); }

}  // namespace pss
