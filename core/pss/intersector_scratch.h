// A thread's buffers for PssIntersector (private to core/pss/intersector*.cpp), shared by
// every point set the thread traces: no allocation per ray once warm.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pss/intersector.h"

namespace pss {

struct PssIntersector::Scratch {
  // Sign of an overlapping ball's centre polynomial at a point of its segment (find_missing).
  struct Probe {
    double t;
    bool outside;
    size_t seg;
  };
  std::vector<uint32_t> ids;  // balls the hierarchy reports
  std::vector<Segment> segs;  // the ray's segments in them
  std::vector<LocalCrossing> found;
  std::vector<Probe> probes;
  Neighbourhood nb;
  uint32_t nb_ball = UINT32_MAX;  // the ball whose neighbours nb holds
  uint64_t nb_owner = 0;          // ... of which intersector (serial, never reused)
  Neighbourhood start_nb;         // for the projection of a ray's origin (start_surface)
};

}  // namespace pss
