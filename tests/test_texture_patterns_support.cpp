// Helpers of the pattern tests (named test_* so the test glob builds it; it holds no cases).
#include "tests/texture_pattern_support.h"

#include <cmath>
#include <stdexcept>

#include "core/thread_context.h"
#include "parser/texture/pattern_registry.h"
#include "tests/test_support.h"

// stb_image: Debian's libstb, linked (see test_render_reference.cpp on why no copy here).
#if __has_include(<stb_image.h>)
#include <stb_image.h>
#else
#include <stb/stb_image.h>
#endif

namespace pss::test {

namespace {
constexpr int kSize = 64;
}

double TestPatternArgs::number(const std::string& name, double fallback) const {
  const auto it = nums_.find(name);
  return it == nums_.end() || it->second.empty() ? fallback : it->second[0];
}

Vec3 TestPatternArgs::vector(const std::string& name, const Vec3& fallback) const {
  const auto it = nums_.find(name);
  if (it == nums_.end() || it->second.empty()) return fallback;
  const std::vector<double>& v = it->second;
  if (v.size() == 1) return Vec3::Constant(v[0]);
  return Vec3(v[0], v.size() > 1 ? v[1] : 0, v.size() > 2 ? v[2] : 0);
}

std::vector<double> TestPatternArgs::numbers(const std::string& name) const {
  const auto it = nums_.find(name);
  return it == nums_.end() ? std::vector<double>{} : it->second;
}

std::string TestPatternArgs::word(const std::string& name) const {
  const auto it = words_.find(name);
  return it == words_.end() ? "" : it->second;
}

Pattern make_test_pattern(const std::string& keyword, const TestPatternArgs& args, PatternModifiers mods) {
  const PatternEntry* e = find_pattern(keyword);
  if (!e) throw std::runtime_error("no pattern " + keyword);
  return Pattern(e->factory(args), std::move(mods));
}

Vec3 reference_pixel_point(int i, int j) {
  return Vec3(((i + 0.5) / kSize - 0.5) * 4, (0.5 - (j + 0.5) / kSize) * 4, 0);
}

std::vector<double> read_reference(const std::string& name) {
  const std::string path = source_path("tests/reference/patterns/" + name + ".png");
  int w = 0, h = 0, channels = 0;
  stbi_us* data = stbi_load_16(path.c_str(), &w, &h, &channels, 1);
  if (!data) throw std::runtime_error("cannot read " + path);
  std::vector<double> v(size_t(w) * size_t(h));
  for (size_t k = 0; k < v.size(); ++k) v[k] = data[k] / 65535.0;
  stbi_image_free(data);
  if (w != kSize || h != kSize) throw std::runtime_error(path + " is not 64x64");
  return v;
}

std::vector<RGB> read_colour_reference(const std::string& name) {
  const std::string path = source_path("tests/reference/patterns/" + name + ".png");
  int w = 0, h = 0, channels = 0;
  stbi_us* data = stbi_load_16(path.c_str(), &w, &h, &channels, 3);
  if (!data) throw std::runtime_error("cannot read " + path);
  std::vector<RGB> v(size_t(w) * size_t(h));
  for (size_t k = 0; k < v.size(); ++k) v[k] = RGB(data[3 * k], data[3 * k + 1], data[3 * k + 2]) / 65535.0;
  stbi_image_free(data);
  if (w != kSize || h != kSize) throw std::runtime_error(path + " is not 64x64");
  return v;
}

std::vector<double> evaluate_on_reference_plane(const Pattern& p) {
  ThreadContext ctx;
  std::vector<double> v;
  v.reserve(kSize * kSize);
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      PatternPoint at;
      at.p = reference_pixel_point(i, j);
      at.normal = Vec3(0, 0, 1);
      at.ray_dir = Vec3(0, 0, 1);
      if (p.is_list())
        v.push_back(double(p.index(at, ctx)) / double(p.list_size() - 1));
      else
        v.push_back(p.value(at, ctx));
    }
  return v;
}

LevelComparison compare_levels(const std::vector<double>& ours, const std::vector<double>& ref) {
  LevelComparison c;
  for (size_t k = 0; k < ours.size() && k < ref.size(); ++k) {
    const double d = std::fabs(ours[k] - ref[k]) * 255;
    c.max_levels = std::max(c.max_levels, d);
    if (d > 0.5) ++c.differing;
    c.psnr += d * d;  // the squared-error sum until the end
  }
  const double mse = c.psnr / double(std::max<size_t>(1, std::min(ours.size(), ref.size())));
  c.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99;
  return c;
}

ValueStats value_stats(const std::vector<double>& v) {
  ValueStats s;
  const double n = double(v.size());
  for (double x : v) s.mean += x * 255 / n;
  for (double x : v) s.sd += (x * 255 - s.mean) * (x * 255 - s.mean) / n;
  s.sd = std::sqrt(s.sd);
  for (double x : v) s.hist[std::clamp(int(x * 16), 0, 15)] += 1 / n;
  double rough = 0;
  int count = 0;
  for (size_t k = 0; k + 1 < v.size(); ++k)
    if ((k + 1) % kSize != 0) rough += std::fabs(v[k + 1] - v[k]) * 255, ++count;
  s.roughness = count ? rough / count : 0;
  return s;
}

double ValueStats::hist_distance(const ValueStats& o) const {
  double d = 0;
  for (int k = 0; k < 16; ++k) d += std::fabs(hist[k] - o.hist[k]);
  return d / 2;
}

}  // namespace pss::test

#include <doctest/doctest.h>

namespace pss::test {

void check_against_povray(const std::string& name, const Pattern& p, double max_levels, int max_differing) {
  const LevelComparison c = compare_levels(evaluate_on_reference_plane(p), read_reference(name));
  MESSAGE(name << ": max " << c.max_levels << " levels, " << c.differing << " of 4096 pixels differ, PSNR "
               << c.psnr << " dB");
  CHECK_MESSAGE(c.max_levels <= max_levels, name << " max level difference " << c.max_levels);
  CHECK_MESSAGE(c.differing <= max_differing, name << " differing pixels " << c.differing);
}

void check_stats_against_povray(const std::string& name, const Pattern& p, double max_mean_diff,
                                double max_sd_diff, double max_hist_distance) {
  const ValueStats ours = value_stats(evaluate_on_reference_plane(p));
  const ValueStats pov = value_stats(read_reference(name));
  const double dm = std::fabs(ours.mean - pov.mean), ds = std::fabs(ours.sd - pov.sd);
  const double dh = ours.hist_distance(pov);
  MESSAGE(name << ": PSNR " << compare_levels(evaluate_on_reference_plane(p), read_reference(name)).psnr
               << " dB, mean " << ours.mean << " vs " << pov.mean << ", sd " << ours.sd << " vs " << pov.sd
               << ", histogram distance " << dh << ", roughness " << ours.roughness << " vs " << pov.roughness);
  CHECK_MESSAGE(dm <= max_mean_diff, name << " mean differs by " << dm);
  CHECK_MESSAGE(ds <= max_sd_diff, name << " spread differs by " << ds);
  CHECK_MESSAGE(dh <= max_hist_distance, name << " histogram distance " << dh);
}

}  // namespace pss::test
