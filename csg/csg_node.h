// A CSG operator node over child objects. Transforms are pushed down to the primitives when
// the scene is built, so a node has none of its own.
#pragma once

#include <memory>
#include <vector>

#include "core/object.h"
#include "csg/combine.h"

namespace pss {

class CsgNode final : public Object {
 public:
  CsgNode(CsgOp op, std::vector<std::unique_ptr<Object>> children);

  void intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                 RenderContext& ctx) const override;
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

  CsgOp op_;
  std::vector<std::unique_ptr<Object>> children_;
  AABB bounds_;
};

// difference { A B C } = intersection { A, inverse B, inverse C }.
std::unique_ptr<Object> make_difference(std::vector<std::unique_ptr<Object>> children);

}  // namespace pss
