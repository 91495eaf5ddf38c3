// The parallel loops: TBB in every build except ThreadSanitizer builds (-fsanitize=thread).
// Debian's TBB is not built with TSan, so TSan cannot see parallel_for hand work to its
// threads and reports every read of data written before the loop as a race. TSan builds
// run the same work on plain std::threads instead: TSan intercepts thread creation and
// join, so it sees those edges and reports only real races.
#pragma once

// GCC defines __SANITIZE_THREAD__ under -fsanitize=thread; clang has __has_feature.
#if defined(__SANITIZE_THREAD__)
#define PSSRAY_TSAN_BUILD 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define PSSRAY_TSAN_BUILD 1
#endif
#endif

#include <cstddef>

#ifndef PSSRAY_TSAN_BUILD
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#else
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#endif

namespace pss {

#ifndef PSSRAY_TSAN_BUILD

// Embree's device configuration: its defaults, but in TSan builds one thread, so that Embree
// runs no TBB threads either and builds its BVHs on the calling thread.
inline constexpr const char* kEmbreeDeviceConfig = nullptr;

// The thread count when none is asked for.
inline int default_concurrency() { return tbb::info::default_concurrency(); }

// Calls fn(b, e) on disjoint ranges of about `grain` indices covering [begin, end), in parallel.
template <class Fn>
void parallel_for_chunks(std::size_t begin, std::size_t end, std::size_t grain, Fn&& fn) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { fn(r.begin(), r.end()); });
}

// Runs loops on at most `threads` threads, each thread with its own Context that lives as
// long as the loop object (so per-thread state, e.g. statistics, survives between loops).
template <class Context>
class PerThreadLoop {
 public:
  explicit PerThreadLoop(int threads) : arena_(threads) {}

  // Calls fn(i, this thread's context) for every i in [0, n).
  template <class Fn>
  void run(std::size_t n, Fn&& fn) {
    arena_.execute([&] { tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { fn(i, contexts_.local()); }); });
  }

  template <class Fn>
  void for_each_context(Fn&& fn) const {
    for (const Context& ctx : contexts_) fn(ctx);
  }

 private:
  tbb::task_arena arena_;
  tbb::enumerable_thread_specific<Context> contexts_;
};

#else  // PSSRAY_TSAN_BUILD

inline constexpr const char* kEmbreeDeviceConfig = "threads=1";

inline int default_concurrency() { return int(std::max(1u, std::thread::hardware_concurrency())); }

namespace detail {
// Runs body(t) for t in [0, threads) on that many std::threads and joins them; the first
// exception thrown is rethrown here, as tbb::parallel_for would.
template <class Body>
void run_threads(int threads, Body&& body) {
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t)
    pool.emplace_back([&, t] {
      try {
        body(t);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    });
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}
}  // namespace detail

template <class Fn>
void parallel_for_chunks(std::size_t begin, std::size_t end, std::size_t grain, Fn&& fn) {
  const std::size_t step = std::max<std::size_t>(1, grain);
  std::atomic<std::size_t> next{begin};
  detail::run_threads(default_concurrency(), [&](int) {
    for (std::size_t b; (b = next.fetch_add(step)) < end;) fn(b, std::min(end, b + step));
  });
}

template <class Context>
class PerThreadLoop {
 public:
  explicit PerThreadLoop(int threads) : contexts_(std::size_t(std::max(1, threads))) {}

  template <class Fn>
  void run(std::size_t n, Fn&& fn) {
    std::atomic<std::size_t> next{0};
    detail::run_threads(int(contexts_.size()), [&](int t) {
      for (std::size_t i; (i = next.fetch_add(1)) < n;) fn(i, contexts_[std::size_t(t)]);
    });
  }

  template <class Fn>
  void for_each_context(Fn&& fn) const {
    for (const Context& ctx : contexts_) fn(ctx);
  }

 private:
  std::vector<Context> contexts_;
};

#endif

}  // namespace pss
