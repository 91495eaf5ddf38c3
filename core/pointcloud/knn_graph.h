// Internal to core/pointcloud: k-nearest-neighbour lists (nanoflann kd-tree), shared by normal
// estimation and orientation. No nanoflann types here.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace pss::detail {

// Neighbour lists of every point, the point itself excluded, nearest first.
// Row i is neighbours[i * k .. i * k + k); k = min(requested, points - 1).
struct KnnGraph {
  int k = 0;
  std::vector<std::uint32_t> neighbours;

  const std::uint32_t* row(std::size_t i) const { return neighbours.data() + i * std::size_t(k); }
};

KnnGraph build_knn_graph(const std::vector<Vec3>& points, int k);

// Flips normals (in place) to a consistent, outward orientation; see orient_normals_outward.
void orient_by_mst(const std::vector<Vec3>& points, std::vector<Vec3>& normals, const KnnGraph& graph);

}  // namespace pss::detail
