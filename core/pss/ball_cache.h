// Each ball's centre fit (plane + polynomial, or APSS sphere), computed lazily by the first
// ray that needs it and shared by every later ray on every thread.
//
// Lock-free: one atomic state byte per ball. A thread that finds the ball empty computes the
// fit itself, claims the slot with a compare-exchange (empty -> writing), writes it and
// publishes with a release store (-> ready); readers load the state with acquire and read the
// slot only when it is ready. A thread that loses the race (or sees "writing") uses its own
// copy, which is identical because the fit is a pure function of the ball: nobody waits.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/pss/local_surface.h"

namespace pss {

class BallCache {
 public:
  explicit BallCache(size_t balls);

  // The ball's fit: from the cache when ready (hit = true), else computed by make() (a
  // callable returning LocalSurface) and published for later rays.
  template <class Make>
  LocalSurface get(uint32_t ball, Make&& make, bool& hit) {
    std::atomic<uint8_t>& state = states_[ball];
    if (state.load(std::memory_order_acquire) == kReady) {
      hit = true;
      return slots_[ball];
    }
    hit = false;
    LocalSurface fit = make();
    uint8_t expected = kEmpty;
    if (state.compare_exchange_strong(expected, kWriting, std::memory_order_acquire,
                                      std::memory_order_relaxed)) {
      slots_[ball] = fit;
      state.store(kReady, std::memory_order_release);
    }
    return fit;
  }

  size_t size() const { return slots_.size(); }
  size_t filled() const;  // balls ready (for statistics)

 private:
  static constexpr uint8_t kEmpty = 0, kWriting = 1, kReady = 2;
  std::vector<LocalSurface> slots_;
  std::unique_ptr<std::atomic<uint8_t>[]> states_;
};

}  // namespace pss
