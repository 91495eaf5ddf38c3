// PCA normal estimation over k nearest neighbours; orientation is in mst_orientation.cpp.
#include "core/pointcloud/normals.h"

#include <Eigen/Eigenvalues>
#include <string>

#include "core/parallel.h"
#include "core/pointcloud/knn_graph.h"

namespace pss {

namespace {

void check_arguments(const PointCloud& cloud, int neighbours, int min_neighbours, const char* what) {
  if (neighbours < min_neighbours)
    throw PointCloudError(std::string(what) + ": needs at least " + std::to_string(min_neighbours) +
                          " neighbours, got " + std::to_string(neighbours));
  if (cloud.points.size() < 3)
    throw PointCloudError(std::string(what) + ": needs at least 3 points, has " + std::to_string(cloud.points.size()));
}

}  // namespace

void estimate_normals(PointCloud& cloud, int neighbours) {
  check_arguments(cloud, neighbours, 3, "estimate_normals");
  const detail::KnnGraph graph = detail::build_knn_graph(cloud.points, neighbours);
  const auto& pts = cloud.points;
  std::vector<Vec3> normals(pts.size());
  parallel_for_chunks(0, pts.size(), 512, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      const std::uint32_t* nb = graph.row(i);
      // Centre on the point itself first: keeps the covariance sums well scaled for clouds far
      // from the origin, then shift to the true centroid.
      Vec3 sum = Vec3::Zero();
      Mat3 outer = Mat3::Zero();
      for (int j = -1; j < graph.k; ++j) {
        const Vec3 d = (j < 0 ? pts[i] : pts[nb[j]]) - pts[i];
        sum += d;
        outer += d * d.transpose();
      }
      const double n = graph.k + 1;
      const Vec3 mean = sum / n;
      const Mat3 cov = outer / n - mean * mean.transpose();
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
      Vec3 normal = eig.eigenvectors().col(0);  // eigenvalues ascending
      if (!normal.allFinite() || normal.squaredNorm() == 0) normal = Vec3::UnitZ();
      normals[i] = normal.normalized();
    }
  });
  detail::orient_by_mst(pts, normals, graph);
  cloud.normals = std::move(normals);
}

void orient_normals_outward(PointCloud& cloud, int neighbours) {
  check_arguments(cloud, neighbours, 1, "orient_normals_outward");
  if (cloud.normals.size() != cloud.points.size())
    throw PointCloudError("orient_normals_outward: the cloud has " + std::to_string(cloud.normals.size()) +
                          " normals for " + std::to_string(cloud.points.size()) + " points");
  const detail::KnnGraph graph = detail::build_knn_graph(cloud.points, neighbours);
  detail::orient_by_mst(cloud.points, cloud.normals, graph);
}

}  // namespace pss
