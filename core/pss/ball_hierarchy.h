// The balls of radius Br around the points, in an Embree BVH of sphere points. A query returns
// every ball a ray segment touches (Embree's all-hits pattern: an intersection filter that
// records each hit and rejects it, so the traversal goes on).
// Embree is float only, so the balls are stored relative to the cloud's centre and each query
// starts at a point near the cloud; the caller recomputes exact segments in double.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/ray.h"

namespace pss {

class BallHierarchy {
 public:
  BallHierarchy(const std::vector<Vec3>& centres, double radius);
  ~BallHierarchy();
  BallHierarchy(const BallHierarchy&) = delete;
  BallHierarchy& operator=(const BallHierarchy&) = delete;

  // Appends (unsorted, each once) the balls that may meet ray.at(t) for t in [t0, t1];
  // t0 and t1 must be finite. Superset of the exact answer (the stored radius is slightly
  // inflated against float error); `out` is cleared first. Thread-safe.
  void collect(const Ray& ray, double t0, double t1, std::vector<uint32_t>& out) const;

 private:
  void* device_ = nullptr;  // RTCDevice
  void* scene_ = nullptr;   // RTCScene
  Vec3 offset_ = Vec3::Zero();
  double radius_ = 0;
};

}  // namespace pss
