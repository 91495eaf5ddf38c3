// A point cloud as a solid: the MLS (or APSS) surface of its points, with the kd-tree, the
// ball hierarchy and the ball cache built once at construction.
#pragma once

#include <memory>
#include <vector>

#include "core/pointcloud/point_cloud.h"
#include "core/pss/ball_cache.h"
#include "core/pss/ball_hierarchy.h"
#include "core/pss/intersector.h"
#include "core/pss/kd_tree.h"
#include "core/pss/projector.h"
#include "core/shape.h"

namespace pss {

class PointSetShape final : public Shape {
 public:
  // cloud must have one unit outward normal per point. params.h = 0 picks the default rule
  // (default_feature_size). Throws ShapeError on an empty cloud or missing normals.
  PointSetShape(PointCloud cloud, const PssParams& params);

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override;
  bool has_first_hit() const override { return true; }
  bool first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext& ctx) const override;
  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const override;
  bool inside(const Vec3& p) const override;
  AABB bounds() const override { return intersector_->bounds(); }
  const char* name() const override { return "point_set"; }

  const PointCloud& cloud() const { return cloud_; }
  const PssParams& params() const { return params_; }
  const Projector& projector() const { return *projector_; }
  const PointKdTree& tree() const { return *tree_; }
  size_t cached_balls() const { return cache_->filled(); }

 private:
  PointCloud cloud_;
  PssParams params_;
  std::unique_ptr<PointKdTree> tree_;
  std::unique_ptr<Projector> projector_;
  std::unique_ptr<BallHierarchy> balls_;
  std::unique_ptr<BallCache> cache_;
  std::unique_ptr<PssIntersector> intersector_;
};

// The default feature size h: 2.5 x the mean nearest-neighbour spacing (measured with the
// kd-tree on an even sample of up to 4000 points).
double default_feature_size(const PointKdTree& tree);

}  // namespace pss
