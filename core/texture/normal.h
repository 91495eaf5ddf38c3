// normal { }: a perturbation of the shading normal by a pattern's slope (or the pattern's own
// formula: bumps, dents, ripples, waves, wrinkles, facets), a normal map, a list pattern's
// normals, a bump map, or an average.
#pragma once

#include <memory>
#include <vector>

#include "core/math.h"
#include "core/texture/blend_map.h"
#include "core/texture/image_map.h"
#include "core/texture/pattern.h"

namespace pss {

class Normal {
 public:
  enum class Kind { Pattern, NormalMap, List, BumpMap, Average };
  Kind kind = Kind::Pattern;
  Pattern pattern;     // every kind but Average; BumpMap: its space
  double amount = 0.5; // the bump size (`normal { bumps 0.3 }`, bump_size)
  // slope_map { [value <height, slope>] }: shapes a continuous pattern's profile.
  BlendMap<Eigen::Vector2d> slopes;
  BlendMap<std::shared_ptr<const Normal>> normals;  // NormalMap; Average: value = weight
  std::vector<std::shared_ptr<const Normal>> list;  // List
  std::shared_ptr<const ImageMap> image;            // BumpMap
  double accuracy = 0.02;     // finite-difference step in pattern space
  bool no_bump_scale = false; // do not scale the bumps with the object

  // The perturbed unit normal at the point; n is the unperturbed unit normal in world space.
  Vec3 perturb(const Vec3& n, const PatternPoint& at, ThreadContext& ctx) const;
  std::shared_ptr<const Normal> uv_mapped() const;  // as Pigment::uv_mapped
  // by_object: as Pigment::transformed.
  std::shared_ptr<const Normal> transformed(const Transform& t, bool by_object = false) const;

 private:
  Vec3 perturb_by_pattern(const Vec3& n, const PatternPoint& at, ThreadContext& ctx) const;
  Vec3 perturb_by_image(const Vec3& n, const PatternPoint& at, ThreadContext& ctx) const;
};

}  // namespace pss
