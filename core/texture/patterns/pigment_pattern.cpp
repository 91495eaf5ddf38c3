// pigment_pattern { PIGMENT }: the grey value of a pigment's colour at the point (r3_4
// "Pigment_Pattern"), 0.297 r + 0.589 g + 0.114 b as for image_pattern (measured on POV-Ray
// 3.7: rgb <1,0,0>, <0,1,0>, <0,0,1> read back 76, 150 and 29 of 255). The inner pigment is
// evaluated at the pattern-space point, so the outer pattern's transforms move it too.
#include "core/texture/pigment.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

class PigmentPattern final : public PatternFunction {
 public:
  explicit PigmentPattern(std::shared_ptr<const Pigment> pigment) : pigment_(std::move(pigment)) {}
  double value(const Vec3& p, const PatternPoint& at, const PatternModifiers&, ThreadContext& ctx) const override {
    PatternPoint local = at;
    local.p = p;
    const RGB c = pigment_->eval(local, ctx).rgb;
    return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2];
  }

 private:
  std::shared_ptr<const Pigment> pigment_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_pigment_pattern(std::shared_ptr<const Pigment> pigment) {
  return std::make_shared<PigmentPattern>(std::move(pigment));
}

}  // namespace pss
