// k-nearest-neighbour lists with a nanoflann kd-tree. Debian 12 ships nanoflann 1.4, not the 1.5 of
// the online docs: SearchParams (not SearchParameters), pair results, squared radii for L2.
#include "core/pointcloud/knn_graph.h"

#include <nanoflann.hpp>

#include "core/parallel.h"

namespace pss::detail {

namespace {

struct PointsAdaptor {
  const std::vector<Vec3>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][Eigen::Index(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                                 PointsAdaptor, 3, std::uint32_t>;

}  // namespace

KnnGraph build_knn_graph(const std::vector<Vec3>& points, int k) {
  KnnGraph graph;
  if (points.size() < 2 || k < 1) return graph;
  graph.k = int(std::min<std::size_t>(std::size_t(k), points.size() - 1));
  graph.neighbours.resize(points.size() * std::size_t(graph.k));

  PointsAdaptor adaptor{points};
  Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();

  const std::size_t want = std::size_t(graph.k) + 1;  // the point itself comes back too
  parallel_for_chunks(0, points.size(), 256, [&](std::size_t begin, std::size_t end) {
    std::vector<std::uint32_t> idx(want);
    std::vector<double> dist(want);
    for (std::size_t i = begin; i != end; ++i) {
      const std::size_t found = tree.knnSearch(points[i].data(), want, idx.data(), dist.data());
      std::uint32_t* out = graph.neighbours.data() + i * std::size_t(graph.k);
      std::size_t n = 0;
      // Skip i itself; with coincident points it need not be first, so drop it by index,
      // or drop the farthest if it was not returned at all.
      for (std::size_t j = 0; j < found && n < std::size_t(graph.k); ++j)
        if (idx[j] != i) out[n++] = idx[j];
    }
  });
  return graph;
}

}  // namespace pss::detail
