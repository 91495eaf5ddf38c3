// A static kd-tree over a point set's positions (nanoflann behind a narrow interface, so no
// nanoflann header leaks into the rest of pss). Built once per point set; const queries are
// safe from any number of threads.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/math.h"

namespace pss {

class PointKdTree {
 public:
  // Keeps a reference to `points`: they must outlive the tree and not change.
  explicit PointKdTree(const std::vector<Vec3>& points);
  ~PointKdTree();
  PointKdTree(const PointKdTree&) = delete;
  PointKdTree& operator=(const PointKdTree&) = delete;

  // Indices of all points strictly closer than `radius` to `centre`, in an order that depends
  // only on the query (deterministic, unsorted). `out` is cleared first.
  void radius_search(const Vec3& centre, double radius, std::vector<uint32_t>& out) const;

  // The k nearest points (index, squared distance), nearest first.
  std::vector<std::pair<uint32_t, double>> nearest(const Vec3& centre, size_t k) const;

  // Mean distance from a point to its nearest other point, over an even sample of at most
  // `sample` points (0 for fewer than two points).
  double mean_spacing(size_t sample = 4000) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pss
