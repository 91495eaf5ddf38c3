// Shared by tests/test_texture_patterns_*.cpp: patterns built through the registry with a
// small PatternArgs, and their comparison with POV-Ray's renders in tests/reference/patterns
// (made by tests/reference/patterns/make_pattern_references.sh, cases.txt).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/texture/pattern.h"
#include "core/texture/pattern_args.h"

namespace pss::test {

// Parameters by name: numbers (a vector is its three components) and words.
class TestPatternArgs final : public PatternArgs {
 public:
  TestPatternArgs& set(const std::string& name, std::vector<double> v) {
    nums_[name] = std::move(v);
    return *this;
  }
  TestPatternArgs& set_word(const std::string& name, const std::string& w) {
    words_[name] = w;
    return *this;
  }
  bool has(const std::string& name) const override { return nums_.count(name) || words_.count(name); }
  double number(const std::string& name, double fallback) const override;
  Vec3 vector(const std::string& name, const Vec3& fallback) const override;
  std::vector<double> numbers(const std::string& name) const override;
  std::string word(const std::string& name) const override;
  std::string resolve_path(const std::string& path) const override { return path; }
  void warn(const std::string& message) const override { warnings.push_back(message); }
  mutable std::vector<std::string> warnings;

 private:
  std::map<std::string, std::vector<double>> nums_;
  std::map<std::string, std::string> words_;
};

// The registry's pattern `keyword` made from `args` with `mods`; throws if unknown.
Pattern make_test_pattern(const std::string& keyword, const TestPatternArgs& args, PatternModifiers mods = {});

// The world point the reference camera sees at pixel (i, j) of a 64x64 reference.
Vec3 reference_pixel_point(int i, int j);

// A reference image's values (0..1, row-major from the top-left, 64x64).
std::vector<double> read_reference(const std::string& name);
// A colour reference's pixels (linear 0..1 per channel, row-major from the top-left, 64x64).
std::vector<RGB> read_colour_reference(const std::string& name);

// Our pattern's values at the reference's pixel centres; a list pattern's entry k of n is
// k / (n - 1), as the references write them.
std::vector<double> evaluate_on_reference_plane(const Pattern& p);

struct LevelComparison {
  double max_levels = 0;  // largest |ours - POV-Ray| in 8-bit levels
  int differing = 0;      // pixels more than half a level apart
  double psnr = 0;        // dB over 8-bit levels (99 when identical)
};
LevelComparison compare_levels(const std::vector<double>& ours, const std::vector<double>& ref);

// Value statistics in 8-bit levels, for the noise patterns whose pixels cannot match.
struct ValueStats {
  double mean = 0, sd = 0;
  double hist[16] = {};  // fraction of pixels per 16-level bin
  // Histogram distance: half the L1 distance of the two histograms (0 same, 1 disjoint).
  double hist_distance(const ValueStats& o) const;
  // Mean |difference| between horizontally adjacent pixels: how fast the value changes.
  double roughness = 0;
};
ValueStats value_stats(const std::vector<double>& v);

}  // namespace pss::test

namespace pss::test {

// Compares the pattern with POV-Ray's render `name` and gates on both figures (printed).
void check_against_povray(const std::string& name, const Pattern& p, double max_levels, int max_differing);

// The noise patterns: gates on the mean and spread (levels) and the histogram distance.
void check_stats_against_povray(const std::string& name, const Pattern& p, double max_mean_diff,
                                double max_sd_diff, double max_hist_distance);

// Transforms written in order (pattern-forward), as a scene writes them.
inline Transform rotated(const Vec3& deg) { return Transform::rotate(deg); }
inline Transform scaled(double s) { return Transform::scale(Vec3::Constant(s)); }
inline Transform translated(const Vec3& v) { return Transform::translate(v); }

// A pattern without arguments.
inline const TestPatternArgs kNone;

// Modifiers that only place the pattern.
inline PatternModifiers with_space(const Transform& t) {
  PatternModifiers m;
  m.space = t;
  return m;
}

}  // namespace pss::test
