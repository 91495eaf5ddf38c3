// The ball cache under many threads: same crossings as a serial run, cache filled once.
#include <doctest/doctest.h>

#include <cstring>
#include <random>

#include "core/parallel.h"
#include "core/pss/point_set_shape.h"
#include "tests/pss_test_clouds.h"

using namespace pss;

namespace {

// ThreadSanitizer makes the rays about 20 times slower and ASan+UBSan about 10 times (31 s for
// 6000 rays in .ci/run): the sanitizer steps trace fewer.
#ifdef PSSRAY_TSAN_BUILD
constexpr int kRays = 500;
#elif defined(__SANITIZE_ADDRESS__)
constexpr int kRays = 1500;
#else
constexpr int kRays = 6000;
#endif

std::unique_ptr<PointSetShape> make_ico(ProjectionKind kind) {
  PointCloud cloud = test::icosphere(5);
  PssParams p;
  p.h = 0.09;
  p.projection = kind;
  return std::make_unique<PointSetShape>(std::move(cloud), p);
}

struct Result {
  bool inside = false;
  bool occluded = false;
  std::vector<LocalCrossing> crossings;
};

bool same(const Result& a, const Result& b) {
  if (a.inside != b.inside || a.occluded != b.occluded || a.crossings.size() != b.crossings.size()) return false;
  for (size_t i = 0; i < a.crossings.size(); ++i) {
    const auto &x = a.crossings[i], &y = b.crossings[i];
    // Bitwise: the cached fit must be exactly the one a thread would compute itself.
    if (std::memcmp(&x.t, &y.t, sizeof(double)) != 0 || x.entering != y.entering || x.normal != y.normal)
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("parallel rays on a cold cache give the serial answers") {
  for (auto kind : {ProjectionKind::mls, ProjectionKind::apss}) {
    CAPTURE(static_cast<int>(kind));
    const int n = kRays;
    std::vector<Ray> rays;
    std::mt19937 rng(1);
    std::normal_distribution<double> g;
    for (int i = 0; i < n; ++i) {
      const Vec3 o = 2.5 * Vec3(g(rng), g(rng), g(rng)).normalized();
      const Vec3 target = 0.9 * Vec3(g(rng), g(rng), g(rng)).normalized();
      rays.push_back({o, target - o});
    }
    auto serial_shape = make_ico(kind);
    std::vector<Result> serial(n);
    ThreadContext ctx;
    for (int i = 0; i < n; ++i) {
      Result& r = serial[size_t(i)];
      r.inside = serial_shape->intersect(rays[size_t(i)], 0, kInfinity, r.crossings, ctx);
      r.occluded = serial_shape->occluded(rays[size_t(i)], 0, kInfinity, ctx);
    }

    auto shared = make_ico(kind);  // cold cache, filled concurrently
    std::vector<Result> parallel(n);
    std::vector<TraceStats> stats(static_cast<size_t>(n));
    parallel_for_chunks(0, size_t(n), 1, [&](size_t begin, size_t end) {
      for (size_t i = begin; i != end; ++i) {
        ThreadContext local;
        Result& r = parallel[i];
        r.inside = shared->intersect(rays[i], 0, kInfinity, r.crossings, local);
        r.occluded = shared->occluded(rays[i], 0, kInfinity, local);  // shares the cache too
        stats[i] = local.stats;
      }
    });
    int mismatches = 0;
    for (int i = 0; i < n; ++i) mismatches += !same(serial[size_t(i)], parallel[size_t(i)]);
    CHECK(mismatches == 0);
    TraceStats total;
    for (const auto& s : stats) total.add(s);
    CHECK(total.pss_hits > 0);
    CHECK(total.pss_cache_hits > total.pss_cache_misses);
    CHECK(shared->cached_balls() == serial_shape->cached_balls());
  }
}
