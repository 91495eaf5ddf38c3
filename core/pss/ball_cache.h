// Each ball's centre fit (plane + polynomial, or APSS sphere), computed lazily by the first
// ray that needs it and shared by every later ray on every thread.
//
// Lock-free: one atomic state byte per ball. A thread that finds the ball empty computes the
// fit itself, claims the slot with a compare-exchange (empty -> writing), writes it and
// publishes with a release store (-> ready); readers load the state with acquire and read the
// slot only when it is ready. A thread that loses the race (or sees "writing") uses its own
// copy, which is identical because the fit is a pure function of the ball: nobody waits.
//
// Slots are compact (CompactFit, 44 bytes instead of LocalSurface's 216): one per point of a
// scan of millions. Every caller, the computing thread included, gets the unpacked compact
// form, so all rays see the same fit whichever thread filled the slot.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/pss/local_surface.h"

namespace pss {

// A cached fit in floats, its origin relative to the ball's centre. The cached fits only seed
// the iteration (first points, signs along the ray); projections refine those to epsilon, so
// float precision (1e-7 of h here) is far below what they need (first points are ~1e-3 h off).
// A height fit at the centre has its origin on the centre's normal line (the plane's fixed
// point q is the centre projected on the plane), so one float along n places it, and its
// tangent u is a fixed function of n and a coordinate axis: 44 bytes a ball.
struct CompactFit {
  float along = 0;            // height fits: (origin - the ball's centre) . n
  std::array<float, 3> n{};   // height fits: the plane's normal
  std::array<float, 6> c{};
  LocalSurface::Kind kind = LocalSurface::Kind::invalid;
  uint8_t axis = 0;           // height fits: tangent_axis of the fitted n

  // fit: the fit made at `centre` (a projection of the centre itself).
  static CompactFit pack(const LocalSurface& fit, const Vec3& centre);
  // The local surface for ray cutting (projected, normal and offset describe the fit point
  // itself and are not kept: projected and normal are recomputed, offset is 0).
  LocalSurface unpack(const Vec3& centre, double inv_h) const;
};

class BallCache {
 public:
  explicit BallCache(size_t balls);

  // The ball's fit: from the cache when ready (hit = true), else computed by make() (a
  // callable returning LocalSurface) and published for later rays. centre: the ball's centre.
  template <class Make>
  LocalSurface get(uint32_t ball, const Vec3& centre, double inv_h, Make&& make, bool& hit) {
    std::atomic<uint8_t>& state = states_[ball];
    if (state.load(std::memory_order_acquire) == kReady) {
      hit = true;
      return slots_[ball].unpack(centre, inv_h);
    }
    hit = false;
    const CompactFit fit = CompactFit::pack(make(), centre);
    uint8_t expected = kEmpty;
    if (state.compare_exchange_strong(expected, kWriting, std::memory_order_acquire,
                                      std::memory_order_relaxed)) {
      slots_[ball] = fit;
      state.store(kReady, std::memory_order_release);
    }
    return fit.unpack(centre, inv_h);
  }

  size_t size() const { return slots_.size(); }
  size_t filled() const;  // balls ready (for statistics)

 private:
  static constexpr uint8_t kEmpty = 0, kWriting = 1, kReady = 2;
  std::vector<CompactFit> slots_;
  std::unique_ptr<std::atomic<uint8_t>[]> states_;
};

}  // namespace pss
