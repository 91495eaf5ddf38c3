// Every sample scene renders out of the box and shows something: at a small size, a good
// share of its pixels differ from the background.
#include <doctest/doctest.h>

#include <filesystem>

#include "core/render.h"
#include "parser/load_scene.h"
#include "tests/test_support.h"

namespace {

// Sanitizer builds render a quarter of the pixels: the samples' code paths are the same.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr int kSampleWidth = 32, kSampleHeight = 24;
#else
constexpr int kSampleWidth = 64, kSampleHeight = 48;
#endif

double covered_fraction(const std::string& sample, std::vector<std::string>* warnings = nullptr) {
  const pss::Scene scene = pss::load_scene_file(pss::test::source_path("samples/" + sample));
  if (warnings) *warnings = scene.warnings;
  pss::RenderOptions opt;
  opt.width = kSampleWidth;
  opt.height = kSampleHeight;
  pss::RenderStats stats;
  const pss::Image img = pss::render(scene, opt, stats);
  size_t covered = 0;
  for (const pss::RGB& c : img.color)
    if ((c - scene.background.rgb).abs().maxCoeff() > 1e-6) ++covered;
  return double(covered) / double(img.color.size());
}

}  // namespace

TEST_CASE("samples: every scene in samples/ renders and is not empty") {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(pss::test::source_path("samples"))) {
    if (e.path().extension() != ".pss") continue;
    ++count;
    const double f = covered_fraction(e.path().filename().string());
    MESSAGE(e.path().filename().string() << ": " << f * 100 << "% of pixels show objects");
    CHECK_MESSAGE(f > 0.1, e.path().filename().string());
  }
  CHECK(count >= 6);
}

TEST_CASE("samples: the raw scan is rendered as an open surface") {
  std::vector<std::string> warnings;
  const double f = covered_fraction("raw_scan.pss", &warnings);
  bool open_warning = false;
  for (const auto& w : warnings) open_warning |= w.find("open surface") != std::string::npos;
  CHECK(open_warning);
  // The bunny fills about a fifth of the frame; a solid-style intersector that drops the
  // unmatched entries of an open sheet shows almost nothing.
  CHECK(f > 0.12);
}
