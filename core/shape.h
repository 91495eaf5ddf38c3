// The geometry kernel interface every primitive implements, in its own object space.
//
// Adding a primitive: one file core/shapes/<name>.cpp defining a Shape subclass and a
// factory `std::unique_ptr<Shape> make_<name>(ShapeArgs&)`, plus one line in the parser's
// shape registry (parser/shape_registry.cpp) naming its syntax.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/crossing.h"
#include "core/math.h"
#include "core/ray.h"
#include "core/thread_context.h"

namespace pss {

// One crossing as a kernel reports it, in object space.
struct LocalCrossing {
  double t;
  Vec3 normal;  // outward, object space, any length > 0
  bool entering;
  int surface_id = 0;
  // False: only a change of the inside state, nothing to see (an open prism's or sor's
  // missing end), so the list alternates and CSG stays consistent with inside().
  bool surface = true;
};

class Shape {
 public:
  virtual ~Shape() = default;

  // Appends every boundary crossing of the object-space ray within (tmin, tmax) to `out`,
  // sorted by t, and returns whether ray.at(tmin) is inside. Crossings alternate
  // entering/exiting for closed solids. noexcept in spirit: kernels do not throw.
  // ray.leaves, when set, is a crossing this shape returned, whose point is the ray's origin
  // (a secondary ray); kernels whose crossings are exact may ignore it.
  virtual bool intersect(const Ray& ray, double tmin, double tmax,
                         std::vector<LocalCrossing>& out, ThreadContext& ctx) const = 0;

  // Strict inside test (a point on the surface is outside), object space.
  virtual bool inside(const Vec3& p) const = 0;

  // Object-space bounds; AABB::infinite() for unbounded shapes (plane).
  virtual AABB bounds() const = 0;

  // Nearest-hit query: into `hit` the first crossing with `surface` set that intersect() would
  // append for the same arguments; false when there is none. For rays that need only the
  // nearest hit (SceneBvh::closest: camera, reflected and refracted rays; CSG keeps using
  // intersect). Shapes whose intersect() does real work past the first crossing (point sets)
  // override this; their answer must stay intersect()'s first crossing (a point set's
  // keeps an entry whose exit intersect() missed and drops: core/pss/intersector.h).
  // has_first_hit() says whether a shape overrides it: Primitive::nearest takes the first
  // surface crossing of intersect() straight from its own list for the others (no scratch
  // lookup, no second virtual call: analytic shapes' nearest costs what intersect() did).
  virtual bool has_first_hit() const { return false; }
  virtual bool first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext& ctx) const {
    std::vector<LocalCrossing>& found = ctx.scratch.get<OccludedScratch>().crossings;
    found.clear();
    intersect(ray, tmin, tmax, found, ctx);
    for (const LocalCrossing& c : found)
      if (c.surface) {
        hit = c;
        return true;
      }
    return false;
  }

  // Shadow query: is there any crossing in (tmin, tmax)? Shapes with a faster any-hit path
  // (point sets) override this.
  virtual bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const {
    std::vector<LocalCrossing>& found = ctx.scratch.get<OccludedScratch>().crossings;
    found.clear();
    intersect(ray, tmin, tmax, found, ctx);
    for (const LocalCrossing& c : found)
      if (c.surface) return true;
    return false;
  }

  virtual const char* name() const = 0;

  // Diagnostics learnt while rendering (an isosurface's max_gradient warning), each a whole
  // message; the command prints them after the render.
  virtual void render_notes(std::vector<std::string>& out) const { (void)out; }

  // uv_mapping: the surface coordinates of an object-space point of the surface (surface_id
  // as the crossing reported it), POV-Ray's UVCoord. False where the shape has none.
  virtual bool uv(const Vec3& p, int surface_id, double& u, double& v) const {
    (void)p, (void)surface_id, (void)u, (void)v;
    return false;
  }

  // Which of its object's per-surface textures (mesh triangles', blob components') a crossing with
  // this surface_id shows; -1: the object's texture.
  virtual int texture_slot(int surface_id) const {
    (void)surface_id;
    return -1;
  }

 private:
  struct OccludedScratch {
    std::vector<LocalCrossing> crossings;
  };
};

}  // namespace pss
