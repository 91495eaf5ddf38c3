// The render loop: tiles over all cores, anti-aliasing, progress, statistics.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "core/image.h"
#include "core/scene.h"
#include "core/stats.h"

namespace pss {

struct RenderOptions {
  int width = 320;
  int height = 240;
  double aa_threshold = -1;  // < 0: anti-aliasing off; else POV-Ray +A threshold
  int aa_depth = 3;          // POV-Ray +R: supersampling grid R x R
  int threads = 0;           // 0: all cores
  int tile_size = 32;
  bool progress = false;     // a progress line on stderr
  bool want_depth = false;
  bool want_normal = false;
  // Set (e.g. by a signal handler) to stop early: tiles not yet started are skipped and
  // started ones stop at their next pixel row. Unrendered pixels stay black.
  const std::atomic<bool>* cancel = nullptr;
};

struct RenderStats {
  TraceStats trace;
  uint64_t pixels = 0;
  uint64_t supersampled_pixels = 0;
  double seconds_prepare = 0;  // bounding hierarchy and per-object preparation
  double seconds_render = 0;
  int threads = 1;
  bool completed = true;      // false: stopped by RenderOptions::cancel
  uint64_t pixels_done = 0;   // pixels of the first pass (one ray each) that were rendered
};

Image render(const Scene& scene, const RenderOptions& opt, RenderStats& stats);

}  // namespace pss
