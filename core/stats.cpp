#include "core/stats.h"

namespace pss {

void TraceStats::add(const TraceStats& o) {
  camera_rays += o.camera_rays;
  shadow_rays += o.shadow_rays;
  reflected_rays += o.reflected_rays;
  refracted_rays += o.refracted_rays;
  shape_tests += o.shape_tests;
  shape_hits += o.shape_hits;
  bvh_node_visits += o.bvh_node_visits;
  pss_rays += o.pss_rays;
  pss_balls_crossed += o.pss_balls_crossed;
  pss_balls_tried += o.pss_balls_tried;
  pss_hits += o.pss_hits;
  pss_projections += o.pss_projections;
  pss_cache_hits += o.pss_cache_hits;
  pss_cache_misses += o.pss_cache_misses;
  pss_non_converged += o.pss_non_converged;
  pss_plane_passes += o.pss_plane_passes;
  for (int i = 0; i < kProjHistogram; ++i) pss_projections_per_hit[i] += o.pss_projections_per_hit[i];
}

}  // namespace pss
