#include "core/pss/point_set_shape.h"

#include <cmath>
#include <sstream>

#include "core/shape_args.h"

namespace pss {

namespace {

// The ball hierarchy holds the balls in floats relative to the cloud's centre, so the float
// step at the cloud's extent (2^-24 of it) must stay far below the feature size; 1e6 x h
// keeps it under 6% of h, with room for any real scan (a 1 km lidar scan at 1 cm spacing is
// 4e4 x h). Beyond it the surface dissolves into a blank image.
constexpr double kMaxExtentOverFeature = 1e6;

void check_float_resolution(const std::vector<Vec3>& points, double h) {
  Vec3 lo = points.front(), hi = lo;
  for (const Vec3& q : points) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const double extent = (hi - lo).cwiseAbs().maxCoeff();
  if (extent > kMaxExtentOverFeature * h) {
    std::ostringstream m;
    m << "point_set: the cloud spans " << extent << ", more than 1e6 x its feature size " << h
      << ": Embree's single-precision balls cannot resolve that (is a point far from the others?)";
    throw ShapeError(m.str());
  }
}

}  // namespace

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
  check_float_resolution(cloud_.points, params_.h);
  projector_ = make_projector(cloud_.points, cloud_.normals, *tree_, params_);
  balls_ = std::make_unique<BallHierarchy>(cloud_.points, params_.ball());
  cache_ = std::make_unique<BallCache>(cloud_.points.size());
  intersector_ = std::make_unique<PssIntersector>(cloud_.points, *projector_, *balls_, *cache_);
}

bool PointSetShape::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                              ThreadContext& ctx) const {
  return intersector_->intersect(ray, tmin, tmax, out, ctx);
}

bool PointSetShape::first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit,
                              ThreadContext& ctx) const {
  return intersector_->first_hit(ray, tmin, tmax, hit, ctx);
}

bool PointSetShape::occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const {
  return intersector_->occluded(ray, tmin, tmax, ctx);
}

bool PointSetShape::inside(const Vec3& p) const {
  // inside() has no context (it is not on a render path): a fresh one, counts unused.
  ThreadContext ctx;
  return intersector_->inside(p, ctx);
}

}  // namespace pss
