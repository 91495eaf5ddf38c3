#include "csg/child_bvh.h"

#include <algorithm>

namespace pss {

ChildBvh::ChildBvh(const std::vector<AABB>& boxes) : boxes_(boxes) {
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i) {
    const AABB& b = boxes_[static_cast<size_t>(i)];
    if (b.empty()) continue;
    (b.is_finite() ? order_ : always_).push_back(i);
  }
  if (!order_.empty()) {
    nodes_.reserve(2 * order_.size());
    build(0, static_cast<int>(order_.size()), 0);
  }
}

// A node over order_[first, first + count): median split of the box centres on the longest
// axis of their extent, leaves of up to 4; the depth cap keeps the traversal stack of 64 enough.
int ChildBvh::build(int first, int count, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  AABB box, centres;
  for (int k = first; k < first + count; ++k) {
    const AABB& b = boxes_[static_cast<size_t>(order_[static_cast<size_t>(k)])];
    box.extend(b);
    centres.extend(b.center());
  }
  nodes_[static_cast<size_t>(index)].box = box;
  if (count <= 4 || depth >= 30) {
    nodes_[static_cast<size_t>(index)].first = first;
    nodes_[static_cast<size_t>(index)].count = count;
    return index;
  }
  const Vec3 extent = centres.hi - centres.lo;
  int axis = 0;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const auto begin = order_.begin() + first;
  const int mid = count / 2;
  std::nth_element(begin, begin + mid, begin + count, [&](int a, int b) {
    return boxes_[static_cast<size_t>(a)].center()[axis] < boxes_[static_cast<size_t>(b)].center()[axis];
  });
  const int left = build(first, mid, depth + 1);
  const int right = build(first + mid, count - mid, depth + 1);
  nodes_[static_cast<size_t>(index)].left = left;
  nodes_[static_cast<size_t>(index)].right = right;
  return index;
}

}  // namespace pss
