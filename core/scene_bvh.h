// Bounding volume hierarchy over a scene's top-level objects, so that scenes with hundreds
// of objects stay fast. Unbounded objects (planes, inverted solids) are tested on every ray.
#pragma once

#include <vector>

#include "core/object.h"

namespace pss {

struct Hit {
  double t = kInfinity;
  Crossing crossing;
  bool found() const { return t < kInfinity; }
};

class SceneBvh {
 public:
  explicit SceneBvh(const std::vector<std::unique_ptr<Object>>& objects);

  // Nearest crossing with t in (tmin, tmax) of a surface visible to `sight`.
  Hit closest(const Ray& ray, double tmin, double tmax, RenderContext& ctx, RaySight sight = RaySight::All) const;

  // Calls fn(object, blocks_all_light) for every object that casts a shadow and whose bounds
  // the ray segment (tmin, tmax) touches, in no particular order (shadow rays). fn returns
  // false to stop.
  template <class Fn>
  void for_each_candidate(const Ray& ray, double tmin, double tmax, RenderContext& ctx, Fn&& fn) const;

 private:
  struct Node {
    AABB box;
    int first = 0;  // leaf: first index into bounded_
    int count = 0;  // leaf: number of objects (> 0); inner node: 0
    int left = 0, right = 0;  // inner node: children
  };
  int build(int first, int count, int depth);

  std::vector<const Object*> bounded_;   // reordered by build
  std::vector<AABB> boxes_;              // bounds_ of bounded_[i]
  // What an object does to a shadow ray: nothing (no surface casts one), filter it, or stop it.
  enum Shadow : char { kCastsNone, kFilters, kBlocks };
  static char shadow_of(const Object& o) { return !o.casts_shadow() ? kCastsNone : o.blocks_all_light() ? kBlocks : kFilters; }
  std::vector<char> bounded_blocks_;     // shadow_of(bounded_[i])
  std::vector<const Object*> unbounded_;
  std::vector<char> unbounded_blocks_;
  std::vector<Node> nodes_;
};

template <class Fn>
void SceneBvh::for_each_candidate(const Ray& ray, double tmin, double tmax, RenderContext& ctx,
                                  Fn&& fn) const {
  for (size_t i = 0; i < unbounded_.size(); ++i)
    if (unbounded_blocks_[i] != kCastsNone && !fn(*unbounded_[i], unbounded_blocks_[i] == kBlocks)) return;
  if (nodes_.empty()) return;
  const Vec3 inv_dir = ray.dir.cwiseInverse();
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[static_cast<size_t>(stack[--top])];
    ++ctx.stats.bvh_node_visits;
    if (!n.box.hit(ray.origin, inv_dir, tmin, tmax)) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const char shadow = bounded_blocks_[static_cast<size_t>(i)];
        if (shadow != kCastsNone && boxes_[static_cast<size_t>(i)].hit(ray.origin, inv_dir, tmin, tmax))
          if (!fn(*bounded_[static_cast<size_t>(i)], shadow == kBlocks)) return;
      }
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
}

}  // namespace pss
