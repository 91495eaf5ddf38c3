#include "core/pss/kd_tree.h"

#include <nanoflann.hpp>

namespace pss {

// A named namespace, not an anonymous one: PointKdTree::Impl holds these types, and GCC warns
// (-Wsubobject-linkage) when a unity build puts this file's anonymous types in another file's unit.
namespace kd_tree_detail {

struct Adaptor {
  const std::vector<Vec3>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return (*pts)[i][static_cast<int>(dim)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>,
                                                 Adaptor, 3, uint32_t>;

// Collects indices only: the distances are recomputed by the caller relative to its own
// centre anyway, and skipping the pairs saves the copy.
struct IndexCollector {
  double radius2;
  std::vector<uint32_t>* out;
  void init() {}
  void clear() { out->clear(); }
  size_t size() const { return out->size(); }
  bool full() const { return true; }
  bool addPoint(double d2, uint32_t index) {
    if (d2 < radius2) out->push_back(index);
    return true;
  }
  double worstDist() const { return radius2; }
};

}  // namespace kd_tree_detail

using kd_tree_detail::Adaptor;
using kd_tree_detail::IndexCollector;
using kd_tree_detail::Tree;

struct PointKdTree::Impl {
  Adaptor adaptor;
  Tree tree;
  explicit Impl(const std::vector<Vec3>& p)
      : adaptor{&p}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {}
};

PointKdTree::PointKdTree(const std::vector<Vec3>& points) : impl_(std::make_unique<Impl>(points)) {}
PointKdTree::~PointKdTree() = default;

void PointKdTree::radius_search(const Vec3& centre, double radius, std::vector<uint32_t>& out) const {
  out.clear();
  if (impl_->adaptor.pts->empty()) return;
  IndexCollector rs{radius * radius, &out};
  impl_->tree.findNeighbors(rs, centre.data(), nanoflann::SearchParams(32, 0.0f, false));
}

std::vector<std::pair<uint32_t, double>> PointKdTree::nearest(const Vec3& centre, size_t k) const {
  const size_t n = std::min(k, impl_->adaptor.pts->size());
  std::vector<uint32_t> idx(n);
  std::vector<double> d2(n);
  const size_t found = n ? impl_->tree.knnSearch(centre.data(), n, idx.data(), d2.data()) : 0;
  std::vector<std::pair<uint32_t, double>> out;
  out.reserve(found);
  for (size_t i = 0; i < found; ++i) out.emplace_back(idx[i], d2[i]);
  return out;
}

double PointKdTree::mean_spacing(size_t sample) const {
  const auto& pts = *impl_->adaptor.pts;
  if (pts.size() < 2 || sample == 0) return 0;
  const size_t step = std::max<size_t>(1, pts.size() / sample);
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < pts.size(); i += step) {
    // The nearest "other" point: skip exact duplicates, which would report spacing 0.
    for (const auto& [j, d2] : nearest(pts[i], 8)) {
      if (j != i && d2 > 0) {
        sum += std::sqrt(d2);
        ++count;
        break;
      }
    }
  }
  return count ? sum / static_cast<double>(count) : 0;
}

}  // namespace pss
