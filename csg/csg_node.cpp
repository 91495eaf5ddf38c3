#include "csg/csg_node.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace pss {

CsgNode::CsgNode(CsgOp op, std::vector<std::unique_ptr<Object>> children)
    : op_(op), children_(std::move(children)) {
  update_bounds();
}

namespace {

// Fewer children are tested box by box.
constexpr size_t kBvhChildren = 8;

// A thread's CSG scratch: the children's lists of every node being intersected (a stack:
// nested nodes push above their parent's stretch), the children met, and the sweep's state.
struct CsgScratch {
  std::vector<const CrossingList*> lists;
  std::vector<int> met;
  CombineScratch combine;
};

// The first crossing of a list that is a surface visible to `sight` (Object::nearest's rule).
const Crossing* first_visible(const CrossingList& list, RaySight sight) {
  for (const Crossing& c : list.crossings) {
    if (!c.surface) continue;
    if (sight != RaySight::All && c.prim && c.prim->hidden_from(sight)) continue;
    return &c;
  }
  return nullptr;
}

}  // namespace

void CsgNode::update_bounds() {
  child_bounds_.clear();
  for (const auto& c : children_) child_bounds_.push_back(c->bounds());
  if (op_ == CsgOp::Intersection) {
    bounds_ = AABB::infinite();
    for (const AABB& b : child_bounds_) bounds_ = bounds_.intersected(b);
  } else {
    bounds_ = AABB();
    for (const AABB& b : child_bounds_) bounds_.extend(b);
  }
  bvh_.reset();
  if (op_ != CsgOp::Intersection && children_.size() >= kBvhChildren) bvh_ = std::make_unique<ChildBvh>(child_bounds_);
}

template <class Fn>
void CsgNode::for_each_child_met(const Ray& ray, double tmin, const double& tmax, Fn&& fn) const {
  if (bvh_) {
    bvh_->visit(ray.origin, ray.dir, tmin, tmax, fn);
    return;
  }
  const Vec3 inv_dir = ray.dir.cwiseInverse();
  for (size_t i = 0; i < children_.size(); ++i) {
    // Unbounded (inverted) children report infinite bounds, so they are always asked.
    const AABB& b = child_bounds_[i];
    if (b.empty() || (b.is_finite() && !b.hit(ray.origin, inv_dir, tmin, tmax))) continue;
    if (!fn(static_cast<int>(i))) return;
  }
}

// The children met, appended to `out` in child order.
void CsgNode::gather_children_met(const Ray& ray, double tmin, double tmax, std::vector<int>& out) const {
  const size_t base = out.size();
  for_each_child_met(ray, tmin, tmax, [&](int i) {
    out.push_back(i);
    return true;
  });
  std::sort(out.begin() + std::ptrdiff_t(base), out.end());
}

void CsgNode::intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                        RenderContext& ctx) const {
  const size_t mark = ctx.lists.mark();
  CsgScratch& scratch = ctx.scratch.get<CsgScratch>();
  // Both vectors are reused by nested nodes, so each node works in its own stretch of them.
  std::vector<const CrossingList*>& lists = scratch.lists;
  const size_t base = lists.size(), met_base = scratch.met.size();
  // A child the ray's segment misses is outside all along and crosses nothing: a union or
  // merge is the same without it, an intersection has nothing on the ray.
  size_t met = 0;
  bool empty = false;
  auto ask = [&](int i) {
    ++met;
    CrossingList& l = ctx.lists.acquire();
    children_[static_cast<size_t>(i)]->intersect(ray, tmin, tmax, l, ctx);
    // A child the ray stays outside of: the intersection has nothing on the ray either
    // (what the sweep would find), so the later children need not be asked.
    empty = op_ == CsgOp::Intersection && l.crossings.empty() && !l.inside_at_start;
    lists.push_back(&l);
    return !empty;
  };
  if (bvh_) {  // the children met, in child order (the sweep's order at equal t)
    gather_children_met(ray, tmin, tmax, scratch.met);
    for (size_t k = met_base; k < scratch.met.size() && ask(scratch.met[k]);) ++k;
  } else {
    for_each_child_met(ray, tmin, tmax, ask);
  }
  empty = empty || (op_ == CsgOp::Intersection && met < children_.size());
  if (empty) out.clear(false);
  else
    combine_crossings(op_, std::span<const CrossingList* const>(lists.data() + base, lists.size() - base), out,
                      scratch.combine);
  lists.resize(base);
  scratch.met.resize(met_base);
  ctx.lists.release(ctx.lists.mark() - mark);
}

bool CsgNode::nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
                      RenderContext& ctx) const {
  if (op_ != CsgOp::Union) return Object::nearest(ray, tmin, tmax, sight, out, ctx);
  // The union's list is its children's merged by t, a lower child first at equal t: so the
  // nearest child crossing wins, at equal t the lower child's.
  // Each child is asked over the whole (tmin, tmax), as inside the union's intersect() (a
  // point set's list may depend on tmax); only the boxes are culled by the best t so far.
  double limit = tmax;  // boxes up to and including the best t so far
  double best = tmax;
  int best_child = -1;
  const size_t mark = ctx.lists.mark();
  CrossingList& list = ctx.lists.acquire();
  for_each_child_met(ray, tmin, limit, [&](int i) {
    children_[static_cast<size_t>(i)]->intersect(ray, tmin, tmax, list, ctx);
    const Crossing* c = first_visible(list, sight);
    if (c && (c->t < best || (c->t == best && i < best_child))) {
      out = *c;
      best = c->t, best_child = i;
      limit = std::nextafter(best, kInfinity);
    }
    return true;
  });
  ctx.lists.release(ctx.lists.mark() - mark);
  return best_child >= 0;
}

bool CsgNode::occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const {
  if (op_ != CsgOp::Union) return Object::occludes(ray, tmin, tmax, ctx);
  bool hit = false;
  const size_t mark = ctx.lists.mark();
  CrossingList& list = ctx.lists.acquire();
  for_each_child_met(ray, tmin, tmax, [&](int i) {
    children_[static_cast<size_t>(i)]->intersect(ray, tmin, tmax, list, ctx);
    for (const Crossing& c : list.crossings) hit = hit || c.surface;
    return !hit;
  });
  ctx.lists.release(ctx.lists.mark() - mark);
  return hit;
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
