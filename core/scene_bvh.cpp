#include "core/scene_bvh.h"

#include <algorithm>
#include <numeric>

namespace pss {

SceneBvh::SceneBvh(const std::vector<std::unique_ptr<Object>>& objects) {
  for (const auto& o : objects) {
    const AABB b = o->bounds();
    if (b.empty()) continue;  // e.g. an intersection of disjoint solids: never hit
    if (b.is_finite()) {
      bounded_.push_back(o.get());
      boxes_.push_back(b);
    } else {
      unbounded_.push_back(o.get());
      unbounded_blocks_.push_back(shadow_of(*o));
    }
  }
  if (!bounded_.empty()) {
    nodes_.reserve(2 * bounded_.size());
    build(0, static_cast<int>(bounded_.size()), 0);
  }
  for (const Object* o : bounded_) bounded_blocks_.push_back(shadow_of(*o));
}

// Builds a node over [first, first+count) and returns its index: median split on the longest
// axis of the centroid box. Depth is capped so the traversal stack of 64 suffices.
int SceneBvh::build(int first, int count, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  AABB box, centroids;
  for (int i = first; i < first + count; ++i) {
    box.extend(boxes_[static_cast<size_t>(i)]);
    centroids.extend(boxes_[static_cast<size_t>(i)].center());
  }
  nodes_[static_cast<size_t>(index)].box = box;
  if (count <= 2 || depth >= 30) {
    nodes_[static_cast<size_t>(index)].first = first;
    nodes_[static_cast<size_t>(index)].count = count;
    return index;
  }
  const Vec3 extent = centroids.hi - centroids.lo;
  int axis = 0;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  // Reorder objects and their boxes together by centroid along the axis.
  std::vector<int> perm(static_cast<size_t>(count));
  std::iota(perm.begin(), perm.end(), first);
  const int mid = count / 2;
  std::nth_element(perm.begin(), perm.begin() + mid, perm.end(), [&](int a, int b) {
    return boxes_[static_cast<size_t>(a)].center()[axis] < boxes_[static_cast<size_t>(b)].center()[axis];
  });
  std::vector<const Object*> objs;
  std::vector<AABB> bxs;
  for (int p : perm) {
    objs.push_back(bounded_[static_cast<size_t>(p)]);
    bxs.push_back(boxes_[static_cast<size_t>(p)]);
  }
  std::copy(objs.begin(), objs.end(), bounded_.begin() + first);
  std::copy(bxs.begin(), bxs.end(), boxes_.begin() + first);

  const int left = build(first, mid, depth + 1);
  const int right = build(first + mid, count - mid, depth + 1);
  nodes_[static_cast<size_t>(index)].left = left;
  nodes_[static_cast<size_t>(index)].right = right;
  return index;
}

Hit SceneBvh::closest(const Ray& ray, double tmin, double tmax, RenderContext& ctx, RaySight sight) const {
  Hit best;
  best.t = tmax;
  bool found = false;
  Crossing c;
  auto test = [&](const Object& o) {
    if (o.nearest(ray, tmin, best.t, sight, c, ctx) && c.t < best.t) {
      best.crossing = c;
      best.t = c.t;
      found = true;
    }
  };
  for (const Object* o : unbounded_) test(*o);
  if (!nodes_.empty()) {
    const Vec3 inv_dir = ray.dir.cwiseInverse();
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[static_cast<size_t>(stack[--top])];
      ++ctx.stats.bvh_node_visits;
      if (!n.box.hit(ray.origin, inv_dir, tmin, best.t)) continue;
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i)
          if (boxes_[static_cast<size_t>(i)].hit(ray.origin, inv_dir, tmin, best.t)) test(*bounded_[static_cast<size_t>(i)]);
      } else {
        // Visit the nearer child first so best.t shrinks early.
        const Node& a = nodes_[static_cast<size_t>(n.left)];
        const Node& b = nodes_[static_cast<size_t>(n.right)];
        const bool a_first = (a.box.center() - ray.origin).dot(ray.dir) <= (b.box.center() - ray.origin).dot(ray.dir);
        stack[top++] = a_first ? n.right : n.left;
        stack[top++] = a_first ? n.left : n.right;
      }
    }
  }
  if (!found) best.t = kInfinity;
  return best;
}

}  // namespace pss
