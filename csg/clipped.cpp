#include "csg/clipped.h"

#include <span>

#include "csg/combine.h"

namespace pss {

namespace {

struct ClipScratch {
  std::vector<const CrossingList*> lists;  // a stack, as in CsgNode: nested clips push above
  CombineScratch combine;
};

// Whether the ray may meet the object at all, by its bounds (as CsgNode asks its children).
bool may_meet(const Object& o, const Ray& ray, double tmin, double tmax) {
  const AABB b = o.bounds();
  return !b.empty() && (!b.is_finite() || b.hit(ray.origin, ray.dir.cwiseInverse(), tmin, tmax));
}

}  // namespace

ClippedObject::ClippedObject(std::unique_ptr<Object> object, std::vector<std::unique_ptr<Object>> clips)
    : object_(std::move(object)), clips_(std::move(clips)) {
  update_bounds();
}

void ClippedObject::update_bounds() {
  bounds_ = object_->bounds();
  for (const auto& c : clips_) bounds_ = bounds_.intersected(c->bounds());
}

void ClippedObject::invert() {
  object_->invert();
  update_bounds();
}

void ClippedObject::intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                              RenderContext& ctx) const {
  const size_t mark = ctx.lists.mark();
  ClipScratch& scratch = ctx.scratch.get<ClipScratch>();
  const size_t base = scratch.lists.size();
  CrossingList& own = ctx.lists.acquire();
  object_->intersect(ray, tmin, tmax, own, ctx);
  scratch.lists.push_back(&own);
  for (const auto& c : clips_) {
    CrossingList& l = ctx.lists.acquire();
    if (may_meet(*c, ray, tmin, tmax)) c->intersect(ray, tmin, tmax, l, ctx);
    else l.clear(false);
    for (Crossing& x : l.crossings) x.surface = false;
    scratch.lists.push_back(&l);
  }
  // Intersection keeps the object's crossings where every clip is inside, and the clips'
  // (surface-less) crossings where the object and the other clips are inside.
  combine_crossings(CsgOp::Intersection,
                    std::span<const CrossingList* const>(scratch.lists.data() + base, clips_.size() + 1), out,
                    scratch.combine);
  scratch.lists.resize(base);
  ctx.lists.release(ctx.lists.mark() - mark);
}

bool ClippedObject::inside(const Vec3& p) const {
  if (!object_->inside(p)) return false;
  for (const auto& c : clips_)
    if (!c->inside(p)) return false;
  return true;
}

BoundedObject::BoundedObject(std::unique_ptr<Object> object, std::vector<std::unique_ptr<Object>> bounds)
    : object_(std::move(object)), bounding_(std::move(bounds)) {
  update_bounds();
}

void BoundedObject::update_bounds() {
  AABB b;  // empty
  for (const auto& o : bounding_) b.extend(o->bounds());
  bounds_ = object_->bounds().intersected(b);
}

void BoundedObject::invert() {
  object_->invert();
  update_bounds();
}

// POV-Ray tests a bounding object by its surface: the ray meets it when it crosses it in
// (tmin, tmax) or starts inside it.
bool BoundedObject::ray_meets_bound(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const {
  const size_t mark = ctx.lists.mark();
  CrossingList& l = ctx.lists.acquire();
  bool meets = false;
  for (const auto& b : bounding_) {
    if (!may_meet(*b, ray, tmin, tmax)) continue;
    b->intersect(ray, tmin, tmax, l, ctx);
    meets = l.inside_at_start || !l.crossings.empty();
    if (meets) break;
  }
  ctx.lists.release(ctx.lists.mark() - mark);
  return meets;
}

void BoundedObject::intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                              RenderContext& ctx) const {
  if (ray_meets_bound(ray, tmin, tmax, ctx)) object_->intersect(ray, tmin, tmax, out, ctx);
  else out.clear(false);  // a ray that misses the bound sees nothing of the object
}

bool BoundedObject::nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
                            RenderContext& ctx) const {
  return ray_meets_bound(ray, tmin, tmax, ctx) && object_->nearest(ray, tmin, tmax, sight, out, ctx);
}

bool BoundedObject::occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const {
  return ray_meets_bound(ray, tmin, tmax, ctx) && object_->occludes(ray, tmin, tmax, ctx);
}

}  // namespace pss
