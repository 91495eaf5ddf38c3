#include "csg/csg_node.h"

#include <cassert>

namespace pss {

CsgNode::CsgNode(CsgOp op, std::vector<std::unique_ptr<Object>> children)
    : op_(op), children_(std::move(children)) {
  update_bounds();
}

void CsgNode::update_bounds() {
  if (op_ == CsgOp::Intersection) {
    bounds_ = AABB::infinite();
    for (const auto& c : children_) bounds_ = bounds_.intersected(c->bounds());
  } else {
    bounds_ = AABB();
    for (const auto& c : children_) bounds_.extend(c->bounds());
  }
}

namespace {

// A thread's CSG scratch: the children's lists of every node being intersected (a stack:
// nested nodes push above their parent's stretch) and the sweep's state.
struct CsgScratch {
  std::vector<const CrossingList*> lists;
  CombineScratch combine;
};

}  // namespace

void CsgNode::intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                        RenderContext& ctx) const {
  const size_t mark = ctx.lists.mark();
  CsgScratch& scratch = ctx.scratch.get<CsgScratch>();
  std::vector<const CrossingList*>& lists = scratch.lists;
  // `lists` is reused by nested nodes, so gather into a local stretch of it.
  const size_t base = lists.size();
  const Vec3 inv_dir = ray.dir.cwiseInverse();
  for (const auto& child : children_) {
    CrossingList& l = ctx.lists.acquire();
    // A bounded child the ray misses contributes nothing and is outside all along. Unbounded
    // (inverted) children report infinite bounds, so they are always asked.
    const AABB b = child->bounds();
    if (b.empty() || (b.is_finite() && !b.hit(ray.origin, inv_dir, tmin, tmax)))
      l.clear(false);
    else
      child->intersect(ray, tmin, tmax, l, ctx);
    if (op_ == CsgOp::Intersection && l.crossings.empty() && !l.inside_at_start) {
      // A child the ray stays outside of: the intersection has nothing on the ray either
      // (what the sweep would find), so the later children need not be asked.
      out.clear(false);
      lists.resize(base);
      ctx.lists.release(ctx.lists.mark() - mark);
      return;
    }
    lists.push_back(&l);
  }
  combine_crossings(op_, std::span<const CrossingList* const>(lists.data() + base, children_.size()), out,
                    scratch.combine);
  lists.resize(base);
  ctx.lists.release(ctx.lists.mark() - mark);
}

bool CsgNode::inside(const Vec3& p) const {
  if (op_ == CsgOp::Intersection) {
    for (const auto& c : children_)
      if (!c->inside(p)) return false;
    return true;
  }
  for (const auto& c : children_)
    if (c->inside(p)) return true;
  return false;
}

bool CsgNode::blocks_all_light() const {
  for (const auto& c : children_)
    if (!c->blocks_all_light()) return false;
  return true;
}

bool CsgNode::casts_shadow() const {
  for (const auto& c : children_)
    if (c->casts_shadow()) return true;
  return false;
}

void CsgNode::invert() {
  for (auto& c : children_) c->invert();
  op_ = op_ == CsgOp::Intersection ? CsgOp::Merge : CsgOp::Intersection;
  update_bounds();
}

std::unique_ptr<Object> make_difference(std::vector<std::unique_ptr<Object>> children) {
  for (size_t i = 1; i < children.size(); ++i) children[i]->invert();
  return std::make_unique<CsgNode>(CsgOp::Intersection, std::move(children));
}

}  // namespace pss
