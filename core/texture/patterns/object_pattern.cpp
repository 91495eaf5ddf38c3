// object { OBJECT A, B }: a two-entry list pattern, entry 0 (A) outside the object and entry 1
// (B) inside it (r3_4 "Object Pattern"). The object lives in pattern space: the pattern's
// transforms move it with the pattern.
#include "core/object.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

class ObjectPattern final : public PatternFunction {
 public:
  explicit ObjectPattern(std::shared_ptr<const Object> object) : object_(std::move(object)) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return object_->inside(p) ? 1 : 0;
  }
  int list_size() const override { return 2; }

 private:
  std::shared_ptr<const Object> object_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_object_pattern(std::shared_ptr<const Object> object) {
  return std::make_shared<ObjectPattern>(std::move(object));
}

}  // namespace pss
