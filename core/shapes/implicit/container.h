// The region an isosurface or a parametric surface is sampled in (POV-Ray's contained_by):
// a box or a sphere, in the shape's object space. Side ids: box faces 1..6 (-x, +x, -y, +y,
// -z, +z), the sphere 7; 0 is left for the shape's own surface.
#pragma once

#include "core/math.h"
#include "core/ray.h"
#include "core/shape_args.h"

namespace pss {

class Container {
 public:
  static Container box(const Vec3& corner1, const Vec3& corner2);
  static Container sphere(const Vec3& center, double radius);

  // The span of the ray's line inside the container: false when the line misses it. Sides
  // say which face is crossed at each end.
  bool span(const Ray& ray, double& t_in, double& t_out, int& side_in, int& side_out) const;
  bool inside(const Vec3& p) const;
  Vec3 normal(const Vec3& p, int side) const;  // outward, unit
  AABB bounds() const;
  double diagonal() const;  // the longest chord, for the bound on subdivision steps
  bool is_sphere() const { return sphere_; }

 private:
  bool sphere_ = false;
  Vec3 lo_ = Vec3(-1, -1, -1), hi_ = Vec3(1, 1, 1);  // box
  Vec3 center_ = Vec3::Zero();                      // sphere
  double radius_ = 1;
};

// contained_by { box { c1, c2 } | sphere { c, r } } as a shape reads it; errors name `shape`.
Container container_of(const NestedShapeArgs& n, const char* shape);

}  // namespace pss
