// Per-thread counters, summed over threads at the end of a render. Plain integers so that
// a thread never shares a cache line it writes with another thread.
#pragma once

#include <array>
#include <cstdint>

namespace pss {

struct TraceStats {
  // rays by kind
  uint64_t camera_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t reflected_rays = 0;
  uint64_t refracted_rays = 0;
  // geometry
  uint64_t shape_tests = 0;   // primitive intersect() calls
  uint64_t shape_hits = 0;    // of which returned at least one crossing
  uint64_t bvh_node_visits = 0;
  // point set surfaces
  uint64_t pss_rays = 0;            // rays that reached a point set's ball hierarchy
  uint64_t pss_balls_crossed = 0;   // balls a ray crossed (summed)
  uint64_t pss_balls_tried = 0;     // balls whose polynomial was iterated
  uint64_t pss_hits = 0;            // converged surface crossings
  uint64_t pss_projections = 0;     // MLS projections computed
  uint64_t pss_cache_hits = 0;      // ball-centre polynomials reused from the cache
  uint64_t pss_cache_misses = 0;    // ball-centre polynomials computed
  uint64_t pss_non_converged = 0;   // balls that hit the iteration bound
  uint64_t pss_plane_passes = 0;    // passes over the neighbours of every fit (projections and
                                    // cache misses): MLS plane iterations, 1 per APSS fit
  // projections per hit: 0,1,2,...,kProjHistogram-2, and "that many or more" in the last bin
  static constexpr int kProjHistogram = 10;
  std::array<uint64_t, kProjHistogram> pss_projections_per_hit{};

  void add(const TraceStats& o);
};

}  // namespace pss
