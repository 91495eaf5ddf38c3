// image_pattern { }: the grey value (or palette index, or alpha) of an image at the point,
// projected as an image_map is (core/texture/image_map.h); 0 off the image. The pattern of an
// image_map pigment and a bump_map normal too, so that they take turbulence and warps.
#include <algorithm>
#include <cmath>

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

// material_map: a list pattern whose entry is the image's index at the point (interpolated
// first, as POV-Ray does); texture 0 off the image (once). Past the last texture, measured on
// POV-Ray 3.7 (tests/reference 38_average_material): a palette index picks the last texture,
// an 8-bit red value is taken modulo the number of textures.
class MaterialMapPattern final : public PatternFunction {
 public:
  MaterialMapPattern(std::shared_ptr<const ImageMap> image, int count) : image_(std::move(image)), count_(count) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    double x, y;
    if (!image_->image_coords(p, x, y)) return 0;
    const double v = image_->value_at(x, y);  // -(palette index + 1), or the red value
    if (v < 0) return std::min(std::floor(-v - 1), double(count_ - 1));
    return std::fmod(std::floor(v), count_);
  }
  int list_size() const override { return count_; }

 private:
  std::shared_ptr<const ImageMap> image_;
  int count_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_material_map_pattern(std::shared_ptr<const ImageMap> image, int count) {
  return std::make_shared<MaterialMapPattern>(std::move(image), count);
}

std::shared_ptr<const PatternFunction> make_image_pattern(std::shared_ptr<const ImageMap> image) {
  return std::make_shared<ImagePattern>(std::move(image));
}

}  // namespace pss
