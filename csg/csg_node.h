// A CSG operator node over child objects. Transforms are pushed down to the primitives when
// the scene is built, so a node has none of its own.
#pragma once

#include <memory>
#include <vector>

#include "core/object.h"
#include "csg/child_bvh.h"
#include "csg/combine.h"

namespace pss {

class CsgNode final : public Object {
 public:
  CsgNode(CsgOp op, std::vector<std::unique_ptr<Object>> children);

  void intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                 RenderContext& ctx) const override;
  // A union's first crossing and any-hit are its children's (it keeps every crossing of
  // each): only the children the ray meets are asked, and no combined list is made. Each
  // child answers with its intersect() list, as inside the union (a point set's own first
  // hit differs from it on rare rays). Other operators: Object's, from intersect().
  bool nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
               RenderContext& ctx) const override;
  bool occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const override;
  bool inside(const Vec3& p) const override;
  AABB bounds() const override { return bounds_; }
  bool blocks_all_light() const override;
  bool casts_shadow() const override;
  // De Morgan, as POV-Ray does: inverse(union/merge) = intersection of inverted children,
  // inverse(intersection) = merge of inverted children.
  void invert() override;

  CsgOp op() const { return op_; }
  const std::vector<std::unique_ptr<Object>>& children() const { return children_; }

 private:
  void update_bounds();
  // Calls fn(child index) for the children whose boxes the segment (tmin, tmax) meets, in
  // no fixed order; tmax is re-read after each call. fn returns false to stop.
  template <class Fn>
  void for_each_child_met(const Ray& ray, double tmin, const double& tmax, Fn&& fn) const;
  void gather_children_met(const Ray& ray, double tmin, double tmax, std::vector<int>& out) const;

  CsgOp op_;
  std::vector<std::unique_ptr<Object>> children_;
  std::vector<AABB> child_bounds_;
  // Unions and merges of many children: a hierarchy over their boxes (an intersection's
  // children all overlap its box, and its sweep needs every list anyway).
  std::unique_ptr<ChildBvh> bvh_;
  AABB bounds_;
};

// difference { A B C } = intersection { A, inverse B, inverse C }.
std::unique_ptr<Object> make_difference(std::vector<std::unique_ptr<Object>> children);

}  // namespace pss
