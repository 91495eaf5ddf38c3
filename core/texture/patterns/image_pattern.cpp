// image_pattern { }: the grey value (or palette index, or alpha) of an image at the point,
// projected as an image_map is (core/texture/image_map.h); 0 off the image. The pattern of an
// image_map pigment and a bump_map normal too, so that they take turbulence and warps.
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

class ImagePattern final : public PatternFunction {
 public:
  explicit ImagePattern(std::shared_ptr<const ImageMap> image) : image_(std::move(image)) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return image_->value(p);
  }

 private:
  std::shared_ptr<const ImageMap> image_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_image_pattern(std::shared_ptr<const ImageMap> image) {
  return std::make_shared<ImagePattern>(std::move(image));
}

}  // namespace pss
