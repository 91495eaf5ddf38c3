// The render loop on several threads: per-thread contexts and their scratch (point sets, CSG,
// area lights), and the point-set ball cache filled by both threads at once: the image, the
// cache and the work counts must not depend on which thread did what.
#include <doctest/doctest.h>

#include "core/parallel.h"
#include "core/render.h"
#include "parser/load_scene.h"
#include "tests/test_support.h"

namespace {

// ThreadSanitizer makes this scene about 14 times slower; .ci/run's TSan step (a 3-minute
// budget, build included) renders it at 12 x 9 in tiles of 3: still 12 tiles taken in
// turns by both threads on a cold cache.
// ASan+UBSan makes it about 8 times slower (113 s at 40 x 30 in .ci/run): 20 x 15 in tiles of
// 4, still 20 tiles on a cold cache.
#ifdef PSSRAY_TSAN_BUILD
constexpr int kWidth = 12, kHeight = 9, kTile = 3;
#elif defined(__SANITIZE_ADDRESS__)
constexpr int kWidth = 20, kHeight = 15, kTile = 4;
#else
constexpr int kWidth = 40, kHeight = 30, kTile = 8;
#endif

pss::Image render_scene(const pss::Scene& scene, int threads, pss::RenderStats& stats) {
  pss::RenderOptions opt;
  opt.width = kWidth;
  opt.height = kHeight;
  opt.aa_threshold = 0.3;
  opt.tile_size = kTile;  // many tiles, so both threads take turns on them
  opt.threads = threads;
  return pss::render(scene, opt, stats);
}

}  // namespace

TEST_CASE("threads: 2 threads on a cold ball cache render the 1-thread image") {
  const pss::Scene scene = pss::load_scene_file(pss::test::source_path("tests/data/render/threads.pss"));
  pss::RenderStats two_stats, one_stats;
  const pss::Image two = render_scene(scene, 2, two_stats);  // fills the cache concurrently
  const pss::Image one = render_scene(scene, 1, one_stats);  // reads what the two left
  CHECK(two_stats.threads == 2);
  CHECK(two_stats.trace.pss_cache_misses > 0);
  CHECK(two_stats.trace.shadow_rays > 0);
  CHECK(two_stats.trace.refracted_rays > 0);
  CHECK(two_stats.supersampled_pixels > 0);
  // The same rays need the same balls: the second render finds every one in the cache.
  CHECK(one_stats.trace.pss_cache_misses == 0);
  // Nothing a thread did before decides how much work a ray takes (no per-thread memory of
  // earlier rays): the same projections and hits.
  CHECK(one_stats.trace.pss_projections == two_stats.trace.pss_projections);
  CHECK(one_stats.trace.pss_hits == two_stats.trace.pss_hits);
  REQUIRE(one.color.size() == two.color.size());
  size_t differ = 0;
  for (size_t i = 0; i < one.color.size(); ++i) differ += (one.color[i] != two.color[i]).any();
  CHECK(differ == 0);
}
