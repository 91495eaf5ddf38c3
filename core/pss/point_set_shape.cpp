#include "core/pss/point_set_shape.h"

#include <cmath>

#include "core/shape_args.h"

namespace pss {

double default_feature_size(const PointKdTree& tree) { return 2.5 * tree.mean_spacing(4000); }

PointSetShape::PointSetShape(PointCloud cloud, const PssParams& params)
    : cloud_(std::move(cloud)), params_(params) {
  if (cloud_.points.empty()) throw ShapeError("point_set: the cloud has no points");
  if (cloud_.normals.size() != cloud_.points.size())
    throw ShapeError("point_set: the cloud needs one normal per point");
  tree_ = std::make_unique<PointKdTree>(cloud_.points);
  if (params_.h == 0) params_.h = default_feature_size(*tree_);
  if (!(params_.h > 0) || !std::isfinite(params_.h))
    throw ShapeError("point_set: feature_size must be positive (are all points at one place?)");
  projector_ = make_projector(cloud_.points, cloud_.normals, *tree_, params_);
  balls_ = std::make_unique<BallHierarchy>(cloud_.points, params_.ball());
  cache_ = std::make_unique<BallCache>(cloud_.points.size());
  intersector_ = std::make_unique<PssIntersector>(cloud_.points, *projector_, *balls_, *cache_);
}

bool PointSetShape::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                              ThreadContext& ctx) const {
  return intersector_->intersect(ray, tmin, tmax, out, ctx.stats);
}

bool PointSetShape::occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const {
  return intersector_->occluded(ray, tmin, tmax, ctx.stats);
}

bool PointSetShape::inside(const Vec3& p) const {
  TraceStats unused;  // inside() has no context to report to
  return intersector_->inside(p, unused);
}

}  // namespace pss
