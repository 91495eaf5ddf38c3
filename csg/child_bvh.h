// A bounding volume hierarchy over a CSG node's children. POV-Ray's examples unite thousands
// of objects in one union (advanced/teapot: 3,121 spheres), and a node that tests every
// child's box spends a ray's time there; with the hierarchy a ray visits only the children
// whose boxes it meets. Unbounded children (inverted solids, planes) are visited always.
#pragma once

#include <vector>

#include "core/math.h"

namespace pss {

class ChildBvh {
 public:
  // Over the children's boxes (empty ones are never visited).
  explicit ChildBvh(const std::vector<AABB>& boxes);

  // Calls fn(child index) for every child whose box the segment (tmin, tmax) touches, nearer
  // subtrees first; tmax is re-read after each call, so fn may shrink it (a nearest query).
  // fn returns false to stop.
  template <class Fn>
  void visit(const Vec3& origin, const Vec3& dir, double tmin, const double& tmax, Fn&& fn) const;

 private:
  struct Node {
    AABB box;
    int first = 0, count = 0;  // leaf: a stretch of order_; inner node: count 0
    int left = 0, right = 0;
  };
  int build(int first, int count, int depth);

  std::vector<AABB> boxes_;  // by child index
  std::vector<int> order_;   // bounded children, grouped by leaf
  std::vector<int> always_;  // unbounded children
  std::vector<Node> nodes_;
};

template <class Fn>
void ChildBvh::visit(const Vec3& origin, const Vec3& dir, double tmin, const double& tmax, Fn&& fn) const {
  for (int i : always_)
    if (!fn(i)) return;
  if (nodes_.empty()) return;
  const Vec3 inv_dir = dir.cwiseInverse();
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[static_cast<size_t>(stack[--top])];
    if (!n.box.hit(origin, inv_dir, tmin, tmax)) continue;
    if (n.count > 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        const int i = order_[static_cast<size_t>(k)];
        if (boxes_[static_cast<size_t>(i)].hit(origin, inv_dir, tmin, tmax) && !fn(i)) return;
      }
      continue;
    }
    const Node& a = nodes_[static_cast<size_t>(n.left)];
    const Node& b = nodes_[static_cast<size_t>(n.right)];
    const bool a_first = (a.box.center() - origin).dot(dir) <= (b.box.center() - origin).dot(dir);
    stack[top++] = a_first ? n.right : n.left;
    stack[top++] = a_first ? n.left : n.right;
  }
}

}  // namespace pss
