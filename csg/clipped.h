// Object modifiers that restrict where an object is seen: clipped_by and bounded_by.
//
// clipped_by { A B ... }: only the parts of the object's surface inside every clipping object
// remain; the clipping objects add no surface, so the object is left open (POV-Ray's
// reference, "Clipped By Object Modifier"). As a solid in CSG it is the intersection of the
// object and the clipping objects. The clipping objects' crossings stay in the crossing list,
// marked as no surface (Crossing::surface), so an enclosing CSG node sees the inside state
// change where the ray leaves a clipping object while nothing is drawn there.
//
// bounded_by { A }: a ray that misses the bounding objects skips the object; a ray that meets
// them tests the whole object (POV-Ray uses it to save time; a bound smaller than its object
// cuts what is seen, as in POV-Ray).
#pragma once

#include <memory>
#include <vector>

#include "core/object.h"

namespace pss {

class ClippedObject final : public Object {
 public:
  ClippedObject(std::unique_ptr<Object> object, std::vector<std::unique_ptr<Object>> clips);

  void intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                 RenderContext& ctx) const override;
  // occludes(): Object's, which already skips surface-less crossings.
  bool inside(const Vec3& p) const override;
  AABB bounds() const override { return bounds_; }
  bool blocks_all_light() const override { return object_->blocks_all_light(); }
  bool casts_shadow() const override { return object_->casts_shadow(); }  // clips add no surface
  // inverse on a clipped object inverts the object; the clipping stays.
  void invert() override;

 private:
  void update_bounds();

  std::unique_ptr<Object> object_;
  std::vector<std::unique_ptr<Object>> clips_;
  AABB bounds_;
};

class BoundedObject final : public Object {
 public:
  BoundedObject(std::unique_ptr<Object> object, std::vector<std::unique_ptr<Object>> bounds);

  void intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                 RenderContext& ctx) const override;
  // The object's own nearest (a point set's first_hit) behind the same cull as intersect().
  bool nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
               RenderContext& ctx) const override;
  bool occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const override;
  bool inside(const Vec3& p) const override { return object_->inside(p); }
  AABB bounds() const override { return bounds_; }
  bool blocks_all_light() const override { return object_->blocks_all_light(); }
  bool casts_shadow() const override { return object_->casts_shadow(); }
  void invert() override;

 private:
  bool ray_meets_bound(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const;
  void update_bounds();

  std::unique_ptr<Object> object_;
  std::vector<std::unique_ptr<Object>> bounding_;
  AABB bounds_;
};

}  // namespace pss
