// The geometry kernel interface every primitive implements, in its own object space.
//
// Adding a primitive: one file core/shapes/<name>.cpp defining a Shape subclass and a
// factory `std::unique_ptr<Shape> make_<name>(ShapeArgs&)`, plus one line in the parser's
// shape registry (parser/shape_registry.cpp) naming its syntax.
#pragma once

#include <memory>
#include <string>

#include "core/crossing.h"
#include "core/math.h"
#include "core/ray.h"
#include "core/stats.h"

namespace pss {

// One crossing as a kernel reports it, in object space.
struct LocalCrossing {
  double t;
  Vec3 normal;  // outward, object space, any length > 0
  bool entering;
  int surface_id = 0;
};

// Scratch space and counters owned by one render thread; passed down every intersect call.
struct ThreadContext {
  TraceStats stats;
  int thread_index = 0;
};

class Shape {
 public:
  virtual ~Shape() = default;

  // Appends every boundary crossing of the object-space ray within (tmin, tmax) to `out`,
  // sorted by t, and returns whether ray.at(tmin) is inside. Crossings alternate
  // entering/exiting for closed solids. noexcept in spirit: kernels do not throw.
  virtual bool intersect(const Ray& ray, double tmin, double tmax,
                         std::vector<LocalCrossing>& out, ThreadContext& ctx) const = 0;

  // Strict inside test (a point on the surface is outside), object space.
  virtual bool inside(const Vec3& p) const = 0;

  // Object-space bounds; AABB::infinite() for unbounded shapes (plane).
  virtual AABB bounds() const = 0;

  // Shadow query: is there any crossing in (tmin, tmax)? Shapes with a faster any-hit path
  // (point sets) override this.
  virtual bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const {
    scratch_.clear();
    intersect(ray, tmin, tmax, scratch_, ctx);
    return !scratch_.empty();
  }

  virtual const char* name() const = 0;

 private:
  static thread_local inline std::vector<LocalCrossing> scratch_;
};

}  // namespace pss
