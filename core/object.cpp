#include "core/object.h"

namespace pss {

bool Object::occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const {
  const size_t mark = ctx.lists.mark();
  CrossingList& list = ctx.lists.acquire();
  intersect(ray, tmin, tmax, list, ctx);
  bool hit = false;
  for (const Crossing& c : list.crossings) hit = hit || c.surface;
  ctx.lists.release(ctx.lists.mark() - mark);
  return hit;
}

bool Object::nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
                     RenderContext& ctx) const {
  const size_t mark = ctx.lists.mark();
  CrossingList& list = ctx.lists.acquire();
  intersect(ray, tmin, tmax, list, ctx);
  bool found = false;
  for (const Crossing& c : list.crossings) {
    if (!c.surface) continue;  // a clipping object's boundary
    if (sight != RaySight::All && c.prim && c.prim->hidden_from(sight)) continue;
    out = c;
    found = true;
    break;
  }
  ctx.lists.release(ctx.lists.mark() - mark);
  return found;
}

Primitive::Primitive(std::shared_ptr<const Shape> shape, Transform object_to_world)
    : shape_(std::move(shape)), xf_(object_to_world), own_first_hit_(shape_->has_first_hit()) {
  update_bounds();
}

void Primitive::update_bounds() { bounds_ = inverted_ ? AABB::infinite() : xf_.box(shape_->bounds()); }

void Primitive::intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                          RenderContext& ctx) const {
  ++ctx.stats.shape_tests;
  const Ray local_ray = local(ray);
  ctx.local.clear();
  const bool inside_start = shape_->intersect(local_ray, tmin, tmax, ctx.local, ctx);
  out.inside_at_start = inside_start != inverted_;
  out.crossings.clear();
  if (!ctx.local.empty()) ++ctx.stats.shape_hits;
  for (const LocalCrossing& c : ctx.local) out.crossings.push_back(world(c));
}

bool Primitive::nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
                        RenderContext& ctx) const {
  ++ctx.stats.shape_tests;
  if (hidden_from(sight)) return false;  // every crossing is this primitive's
  if (own_first_hit_) {
    LocalCrossing c;
    if (!shape_->first_hit(local(ray), tmin, tmax, c, ctx)) return false;
    ++ctx.stats.shape_hits;
    out = world(c);
    return true;
  }
  ctx.local.clear();
  shape_->intersect(local(ray), tmin, tmax, ctx.local, ctx);
  for (const LocalCrossing& c : ctx.local)
    if (c.surface) {
      ++ctx.stats.shape_hits;
      out = world(c);
      return true;
    }
  return false;
}

bool Primitive::occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const {
  ++ctx.stats.shape_tests;
  return shape_->occluded(local(ray), tmin, tmax, ctx);
}

Ray Primitive::local(const Ray& ray) const {
  Ray r = xf_.inv_ray(ray);
  if (ray.leaves && ray.leaves->prim == this) r.leaves = ray.leaves;
  return r;
}

bool Primitive::inside(const Vec3& p) const { return shape_->inside(xf_.inv_point(p)) != inverted_; }

AABB Primitive::bounds() const { return bounds_; }

bool Primitive::blocks_all_light() const {
  if (no_shadow) return false;
  for (const auto& t : surface_textures)
    if (t && !t->opaque()) return false;
  return !texture || texture->opaque();
}

}  // namespace pss
