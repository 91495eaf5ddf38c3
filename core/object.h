// Scene objects: a tree whose leaves are primitives (a Shape placed in the world with a
// texture) and whose inner nodes are CSG operators (csg/csg_node.h). Every object answers a
// ray with a CrossingList (core/crossing.h), so CSG nodes combine their children's lists.
#pragma once

#include <memory>
#include <vector>

#include "core/crossing.h"
#include "core/texture/texture.h"
#include "core/shape.h"
#include "core/transform.h"

namespace pss {

struct LightGroup;  // core/light.h

// Per-thread pool of crossing lists, so CSG nodes need no allocation per ray.
class CrossingListPool {
 public:
  CrossingList& acquire() {
    if (top_ == lists_.size()) lists_.emplace_back(std::make_unique<CrossingList>());
    return *lists_[top_++];
  }
  void release(size_t n) { top_ -= n; }
  size_t mark() const { return top_; }

 private:
  std::vector<std::unique_ptr<CrossingList>> lists_;
  size_t top_ = 0;
};

struct RenderContext : ThreadContext {
  CrossingListPool lists;
  std::vector<LocalCrossing> local;  // scratch for Primitive::intersect
  int continued_depth = 0;           // nested continued rays (they use no trace level)
  bool after_reflection = false;     // the ray being traced descends from a reflected ray
};

// Object modifiers that hide a surface from some rays or light its back: POV-Ray's no_image
// (camera rays and what they see through transparent surfaces), no_reflection (rays after a
// reflection) and double_illuminate (lights behind the surface light it with its diffuse).
// A CSG's flags apply to every primitive in it.
struct Visibility {
  bool no_image = false;
  bool no_reflection = false;
  bool double_illuminate = false;

  Visibility with(const Visibility& inner) const {
    return {no_image || inner.no_image, no_reflection || inner.no_reflection,
            double_illuminate || inner.double_illuminate};
  }
};

// Which rays a surface must be visible to: rays on the camera's path (no reflection yet), and
// rays after a reflection; shadow and query rays see everything.
enum class RaySight { All, Camera, Reflection };

class Object {
 public:
  virtual ~Object() = default;
  // All crossings of the world-space ray in (tmin, tmax), sorted, with the start state.
  virtual void intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                         RenderContext& ctx) const = 0;
  // Nearest-hit query: into `out` the first crossing of intersect()'s list in (tmin, tmax) that
  // is a surface visible to `sight`; false when there is none (SceneBvh::closest). The default
  // takes it from intersect(); a primitive asks its shape, which may stop at that crossing.
  virtual bool nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
                       RenderContext& ctx) const;
  // Shadow query: does any surface that casts shadows lie in (tmin, tmax)? Used for opaque
  // occluders only; transparent ones are walked with intersect().
  virtual bool occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const;
  // Strict inside test at a world-space point.
  virtual bool inside(const Vec3& p) const = 0;
  // World-space bounds (AABB::infinite() when unbounded).
  virtual AABB bounds() const = 0;
  // Whether every surface in this subtree is opaque and casts shadows (no no_shadow), so a
  // shadow ray may stop at any hit. Evaluated once per top-level object when rendering starts.
  virtual bool blocks_all_light() const = 0;
  // Whether any surface in this subtree casts a shadow (not no_shadow): shadow rays skip a
  // subtree without one. Evaluated once per top-level object when rendering starts.
  virtual bool casts_shadow() const = 0;
  // Flip inside and outside (POV-Ray `inverse`), in place.
  virtual void invert() = 0;
};

// A shape placed in the world: object-to-world transform, inverse flag, appearance. Shapes
// are immutable once built, so copies of one declared object (object { Bunny } twice) share
// one shape: a point set's kd-tree, ball hierarchy and cache exist once.
class Primitive final : public Object {
 public:
  Primitive(std::shared_ptr<const Shape> shape, Transform object_to_world = {});

  void intersect(const Ray& ray, double tmin, double tmax, CrossingList& out,
                 RenderContext& ctx) const override;
  bool nearest(const Ray& ray, double tmin, double tmax, RaySight sight, Crossing& out,
               RenderContext& ctx) const override;
  bool occludes(const Ray& ray, double tmin, double tmax, RenderContext& ctx) const override;
  bool inside(const Vec3& p) const override;
  AABB bounds() const override;
  bool blocks_all_light() const override;
  bool casts_shadow() const override { return !no_shadow; }
  void invert() override {
    inverted_ = !inverted_;
    update_bounds();
  }

  // Appearance. texture may be null until the builder propagates a default.
  std::shared_ptr<const Texture> texture;
  // interior_texture { }: the texture seen from inside the object; null = `texture` there too.
  std::shared_ptr<const Texture> interior_texture;
  std::shared_ptr<const Interior> interior;  // null = no interior given (ior 1)
  // Per-surface textures (mesh triangles' own, a blob's components'), chosen by
  // Shape::texture_slot; a null entry or a slot past the end shows `texture`.
  std::vector<std::shared_ptr<const Texture>> surface_textures;
  bool no_shadow = false;
  bool hollow = false;
  Visibility visibility;
  const LightGroup* light_group = nullptr;  // null: lit by the scene's lights (Scene owns groups)

  bool hidden_from(RaySight sight) const {
    return (sight == RaySight::Camera && visibility.no_image) ||
           (sight == RaySight::Reflection && visibility.no_reflection);
  }

  // The texture shown at a crossing with this surface_id: interior_texture where the surface
  // is seen from inside (its outward normal faces along the ray), else a triangle's own, else
  // `texture`.
  const Texture& texture_at(int surface_id, bool from_inside = false) const {
    if (from_inside && interior_texture) return *interior_texture;
    const int slot = shape_->texture_slot(surface_id);
    const bool own = slot >= 0 && size_t(slot) < surface_textures.size() && surface_textures[size_t(slot)];
    return own ? *surface_textures[size_t(slot)] : *texture;
  }

  const Shape& shape() const { return *shape_; }
  const Transform& transform() const { return xf_; }
  void set_transform(const Transform& t) {
    xf_ = t;
    update_bounds();
  }
  bool inverted() const { return inverted_; }
  // The shape's uv coordinates at a world point of its surface (uv_mapping); false when the
  // shape has none.
  bool uv_at(const Vec3& world_p, int surface_id, double& u, double& v) const {
    return shape_->uv(xf_.inv_point(world_p), surface_id, u, v);
  }

 private:
  std::shared_ptr<const Shape> shape_;
  Transform xf_;
  bool inverted_ = false;
  bool own_first_hit_;  // shape_->has_first_hit(), asked once
  AABB bounds_;  // cached world bounds

  void update_bounds();
  // A kernel's crossing in world space, for this primitive (inline: once per crossing).
  Crossing world(const LocalCrossing& c) const {
    Vec3 n = xf_.normal(c.normal);
    if (inverted_) n = -n;
    const bool entering = c.entering != inverted_;
    return {c.t, n, this, entering, c.surface_id, entering, c.normal, c.surface};
  }
  // The ray in object space; it keeps the crossing it leaves only when that is this one's.
  Ray local(const Ray& ray) const;
};

}  // namespace pss
