// Determinism: every sample renders to the same bits with 1 and 2 threads, with and without
// anti-aliasing. Each render loads its scene afresh, so every run starts with cold point-set
// ball caches that the threads fill in whatever order they reach them; small tiles make the
// two threads interleave. Small images keep the point-set samples fast, also under ASan:
// 64x48 without anti-aliasing, 24x18 with it (the glass bunny supersamples nearly every
// pixel: 48x36 with AA costs it 7 s of CPU).
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/render.h"
#include "parser/load_scene.h"
#include "tests/test_support.h"

namespace {

struct Setting {
  int width, height, tile_size;
  double aa_threshold;  // < 0: off
};
constexpr Setting kPlain{64, 48, 8, -1.0};   // 48 tiles
constexpr Setting kAntiAliased{24, 18, 4, 0.3};  // 30 tiles

pss::Image render_sample(const std::string& path, int threads, const Setting& set) {
  const pss::Scene scene = pss::load_scene_file(path);
  pss::RenderOptions opt;
  opt.width = set.width;
  opt.height = set.height;
  opt.threads = threads;
  opt.aa_threshold = set.aa_threshold;
  opt.tile_size = set.tile_size;  // small tiles: the two threads take turns many times
  pss::RenderStats stats;
  return pss::render(scene, opt, stats);
}

// Pixels whose colour differs in any bit.
size_t differing_pixels(const pss::Image& a, const pss::Image& b) {
  REQUIRE(a.color.size() == b.color.size());
  size_t n = 0;
  for (size_t i = 0; i < a.color.size(); ++i)
    n += std::memcmp(a.color[i].data(), b.color[i].data(), sizeof(a.color[i][0]) * 3) != 0;
  return n;
}

std::vector<std::string> samples() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(pss::test::source_path("samples")))
    if (e.path().extension() == ".pss") out.push_back(e.path().string());
  return out;
}

void check_samples(const Setting& set) {
  const std::vector<std::string> all = samples();
  CHECK(all.size() >= 6);
  for (const std::string& path : all) {
    CAPTURE(path);
    const pss::Image one = render_sample(path, 1, set);
    const pss::Image two = render_sample(path, 2, set);
    CHECK(differing_pixels(one, two) == 0);
  }
}

}  // namespace

TEST_CASE("determinism: every sample is bit-identical with 1 and 2 threads, no anti-aliasing") {
  check_samples(kPlain);
}

TEST_CASE("determinism: every sample is bit-identical with 1 and 2 threads, anti-aliased") {
  check_samples(kAntiAliased);
}
