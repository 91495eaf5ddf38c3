// Image tests against POV-Ray itself: each scene in tests/reference/scenes was rendered by
// Debian's POV-Ray 3.7 without anti-aliasing (tests/reference/make_references.sh); pssray's
// render of the same file must match the reference at PSNR >= 35 dB over 8-bit RGB.
// The render size is the reference's size, so a scene can be re-rendered larger without
// touching this file. On failure the pssray render and an amplified difference image are
// written next to the test binary (reference_out/) for inspection.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/render.h"
#include "core/scene.h"
#include "parser/load_scene.h"
#include "tests/test_support.h"

// stb_image is only linked privately into core; its functions are made static here so that
// this file's copy cannot clash with anyone else's.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#if __has_include(<stb_image.h>)
#include <stb_image.h>
#else
#include <stb/stb_image.h>
#endif

namespace {

struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major from the top-left, 3 bytes a pixel
};

Rgb8Image read_png_rgb8(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (!data) throw std::runtime_error("cannot read reference image " + path);
  Rgb8Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(data, data + size_t(w) * size_t(h) * 3);
  stbi_image_free(data);
  return img;
}

Rgb8Image to_rgb8(const pss::Image& img, const pss::OutputGamma& g) {
  Rgb8Image out;
  out.width = img.width;
  out.height = img.height;
  out.rgb.reserve(img.color.size() * 3);
  for (const pss::RGB& c : img.color)
    for (int k = 0; k < 3; ++k) out.rgb.push_back(pss::encode_8bit(double(c[k]), g));
  return out;
}

struct Comparison {
  double psnr = 0;            // dB; infinity when identical
  size_t pixels_off_by_8 = 0; // pixels where some channel differs by more than 8 levels
  int max_diff = 0;
};

Comparison compare(const Rgb8Image& a, const Rgb8Image& b) {
  Comparison c;
  double sum_sq = 0;
  const size_t n = a.rgb.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(a.rgb[3 * i + k]) - int(b.rgb[3 * i + k]));
      sum_sq += double(d) * double(d);
      worst = std::max(worst, d);
    }
    if (worst > 8) ++c.pixels_off_by_8;
    c.max_diff = std::max(c.max_diff, worst);
  }
  const double mse = sum_sq / double(a.rgb.size());
  c.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return c;
}

std::filesystem::path output_dir() {
#ifdef PSSRAY_BINARY
  return std::filesystem::path(PSSRAY_BINARY).parent_path() / "reference_out";
#else
  return std::filesystem::temp_directory_path() / "pssray_reference_out";
#endif
}

// The difference image is written as plain values, no gamma.
pss::OutputGamma raw_output() {
  pss::OutputGamma g;
  g.raw = true;
  return g;
}

// Writes the pssray render and |render - reference| x 8 (linear PNG) for a failed scene.
void write_failure_images(const std::string& name, const pss::Image& render, const pss::OutputGamma& g,
                          const Rgb8Image& ours, const Rgb8Image& ref) {
  const auto dir = output_dir();
  std::filesystem::create_directories(dir);
  pss::write_png((dir / (name + ".png")).string(), render, g);
  pss::Image diff(ours.width, ours.height);
  for (size_t i = 0; i < diff.color.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(ours.rgb[3 * i + k]) - int(ref.rgb[3 * i + k]));
      diff.color[i][k] = std::min(1.0, 8.0 * d / 255.0);
    }
  pss::write_png((dir / (name + "_diff.png")).string(), diff, raw_output());
  MESSAGE("render written to " << (dir / (name + ".png")).string());
}

void check_scene(const std::string& name) {
  const std::string scene_path = pss::test::source_path("tests/reference/scenes/" + name + ".pov");
  const std::string ref_path = pss::test::source_path("tests/reference/images/" + name + ".png");
  const Rgb8Image ref = read_png_rgb8(ref_path);

  const pss::Scene scene = pss::load_scene_file(scene_path);
  pss::RenderOptions opt;
  opt.width = ref.width;
  opt.height = ref.height;
  opt.aa_threshold = -1;  // the references are rendered with -A
  opt.threads = 0;
  pss::RenderStats stats;
  const pss::Image img = pss::render(scene, opt, stats);
  REQUIRE(img.width == ref.width);
  REQUIRE(img.height == ref.height);

  const pss::OutputGamma gamma = pss::output_gamma_for(scene.globals);
  const Rgb8Image ours = to_rgb8(img, gamma);
  const Comparison c = compare(ours, ref);
  MESSAGE(name << ": PSNR " << (std::isinf(c.psnr) ? 999.0 : c.psnr) << " dB, " << c.pixels_off_by_8
               << " of " << ref.width * ref.height << " pixels off by more than 8 levels, max diff " << c.max_diff);
  CHECK(c.psnr >= 35.0);
  if (c.psnr < 35.0) write_failure_images(name, img, gamma, ours, ref);
}

}  // namespace

TEST_CASE("render reference: 01_basics") { check_scene("01_basics"); }
TEST_CASE("render reference: 02_primitives") { check_scene("02_primitives"); }
TEST_CASE("render reference: 03_transforms") { check_scene("03_transforms"); }
TEST_CASE("render reference: 04_csg") { check_scene("04_csg"); }
TEST_CASE("render reference: 05_merge_transparent") { check_scene("05_merge_transparent"); }
TEST_CASE("render reference: 06_finish") { check_scene("06_finish"); }
TEST_CASE("render reference: 07_reflection") { check_scene("07_reflection"); }
TEST_CASE("render reference: 08_refraction") { check_scene("08_refraction"); }
TEST_CASE("render reference: 09_shadows") { check_scene("09_shadows"); }
TEST_CASE("render reference: 10_area_light") { check_scene("10_area_light"); }
TEST_CASE("render reference: 11_orthographic") { check_scene("11_orthographic"); }
TEST_CASE("render reference: 12_camera_sky_angle") { check_scene("12_camera_sky_angle"); }
TEST_CASE("render reference: 13_language") { check_scene("13_language"); }
TEST_CASE("render reference: 14_legacy_gamma") { check_scene("14_legacy_gamma"); }
TEST_CASE("render reference: 15_negative_light") { check_scene("15_negative_light"); }

// Every scene in the folder has a test case above and a committed reference image.
TEST_CASE("render reference: every scene is listed and has a reference") {
  const std::vector<std::string> listed = {
      "01_basics",     "02_primitives",  "03_transforms",   "04_csg",          "05_merge_transparent",
      "06_finish",     "07_reflection",  "08_refraction",   "09_shadows",      "10_area_light",
      "11_orthographic", "12_camera_sky_angle", "13_language", "14_legacy_gamma", "15_negative_light"};
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(pss::test::source_path("tests/reference/scenes")))
    if (e.path().extension() == ".pov") found.push_back(e.path().stem().string());
  std::sort(found.begin(), found.end());
  CHECK(found == listed);
  for (const auto& name : listed)
    CHECK_MESSAGE(std::filesystem::exists(pss::test::source_path("tests/reference/images/" + name + ".png")),
                  name << " has no reference image");
}
