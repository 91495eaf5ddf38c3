// Point set surfaces: a scanned point cloud as a smooth MLS solid (Adamson & Alexa 2003).
// Public face of core/pss/: loading, normals, projection, intersector. No PCL/Embree types here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/pointcloud/point_cloud.h"
#include "core/shape.h"
#include "core/shape_args.h"

namespace pss {

class PointSetShape;

// point_set { "file" feature_size h sphere_radius f precision e normals file|estimate
//             projection mls|apss }
// Identical statements (same file, unchanged on disk, same options) share one surface while
// any scene holds it: one copy of the cloud, one kd-tree, one ball hierarchy, one ball cache.
// Each statement still reports the surface's warnings at its own location.
std::unique_ptr<Shape> make_point_set(const ShapeArgs& args);

// What make_point_set returns: one scene object's handle on a shared surface.
class SharedPointSet final : public Shape {
 public:
  explicit SharedPointSet(std::shared_ptr<const PointSetShape> s);
  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override;
  bool has_first_hit() const override { return true; }
  bool first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext& ctx) const override;
  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const override;
  bool inside(const Vec3& p) const override;
  AABB bounds() const override;
  const char* name() const override;
  const PointSetShape& surface() const { return *s_; }

 private:
  std::shared_ptr<const PointSetShape> s_;
};

}  // namespace pss
