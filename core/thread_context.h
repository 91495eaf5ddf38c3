// The per-thread context every intersect call receives: counters, and the scratch space the
// modules below it reuse from ray to ray so that inner loops allocate nothing once warm.
//
// Each module keeps its scratch type to itself (csg/combine.cpp's sweep state, the point-set
// intersector's segments and neighbourhood, ...): the context holds one instance of each type
// a module asks for, made on first use, in a slot numbered by the type. So core does not know
// the scratch types of csg or pss, and a module's scratch is plain data it owns, passed down
// explicitly instead of living in function-level thread_local variables.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/stats.h"

namespace pss {

class ScratchSlots {
 public:
  ScratchSlots() = default;
  // A context belongs to one thread and is never shared: copying one would share nothing
  // useful, and moving is all a container of contexts needs.
  ScratchSlots(const ScratchSlots&) = delete;
  ScratchSlots& operator=(const ScratchSlots&) = delete;
  ScratchSlots(ScratchSlots&&) = default;
  ScratchSlots& operator=(ScratchSlots&&) = default;

  // This context's instance of T (default-constructed on first use). Fetch it once per
  // public call and pass the reference down: the lookup is cheap but not free.
  template <class T>
  T& get() {
    const size_t i = slot_of<T>();
    if (i >= slots_.size()) slots_.resize(i + 1);
    std::unique_ptr<Slot>& s = slots_[i];
    if (!s) s = std::make_unique<Holder<T>>();
    return static_cast<Holder<T>&>(*s).value;
  }

 private:
  struct Slot {
    virtual ~Slot() = default;
  };
  template <class T>
  struct Holder final : Slot {
    T value{};
  };
  static size_t next_slot() {
    static std::atomic<size_t> next{0};
    return next.fetch_add(1, std::memory_order_relaxed);
  }
  template <class T>
  static size_t slot_of() {
    static const size_t slot = next_slot();  // one number per type, for the whole process
    return slot;
  }

  std::vector<std::unique_ptr<Slot>> slots_;
};

// Scratch space and counters owned by one render thread; passed down every intersect call.
struct ThreadContext {
  TraceStats stats;
  int thread_index = 0;
  ScratchSlots scratch;
};

}  // namespace pss
