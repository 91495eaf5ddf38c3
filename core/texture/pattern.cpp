#include "core/texture/pattern.h"

#include <cmath>

namespace pss {

Vec3 Pattern::pattern_point(const PatternPoint& at, ThreadContext&) const {
  if (at.has_uv) return Vec3(at.u, at.v, 0);
  return mods_.space.inv_point(at.p);
}

int Pattern::index(const PatternPoint& at, ThreadContext& ctx) const {
  const Vec3 p = pattern_point(at, ctx);
  const int i = static_cast<int>(fn_->value(p, at, mods_, ctx));
  return std::clamp(i, 0, fn_->list_size() - 1);
}

double Pattern::value(const PatternPoint& at, ThreadContext& ctx) const {
  return value_at(pattern_point(at, ctx), at, ctx);
}

double Pattern::value_at(const Vec3& p, const PatternPoint& at, ThreadContext& ctx) const {
  return fn_->value(p, at, mods_, ctx);
}

}  // namespace pss
