#include "core/pss/ball_cache.h"

namespace pss {

BallCache::BallCache(size_t balls) : slots_(balls), states_(new std::atomic<uint8_t>[balls]) {
  for (size_t i = 0; i < balls; ++i) states_[i].store(kEmpty, std::memory_order_relaxed);
}

size_t BallCache::filled() const {
  size_t n = 0;
  for (size_t i = 0; i < slots_.size(); ++i)
    if (states_[i].load(std::memory_order_acquire) == kReady) ++n;
  return n;
}

}  // namespace pss
