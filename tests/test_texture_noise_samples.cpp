// Our noise and wood's turbulence against the values POV-Ray 3.7 computes at 240 scattered
// points (near the origin and at large coordinates), read back from its renders to about 1e-7
// and committed in tests/data/noise/povray_samples.tsv (tools/measure_noise/samples.py).
// A mismatch here means the measured tables or the formulas on them are wrong.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/texture/noise.h"
#include "core/thread_context.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

namespace {

struct Sample {
  Vec3 p;
  double value;
};

std::map<std::string, std::vector<Sample>> read_samples() {
  std::ifstream in("tests/data/noise/povray_samples.tsv");
  REQUIRE_MESSAGE(in.good(), "tests/data/noise/povray_samples.tsv is missing (run from the repository root)");
  std::map<std::string, std::vector<Sample>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string name;
    double x, y, z, v;
    REQUIRE_MESSAGE(bool(s >> name >> x >> y >> z >> v), "bad sample line: " << line);
    out[name].push_back({Vec3(x, y, z), v});
  }
  return out;
}

// Largest difference over the case; `cyclic` compares values modulo 1 (wood's ramp wraps).
template <class F>
double worst_difference(const std::vector<Sample>& samples, F ours, bool cyclic) {
  double worst = 0;
  for (const Sample& s : samples) {
    double d = ours(s.p) - s.value;
    if (cyclic) d -= std::round(d);
    worst = std::max(worst, std::fabs(d));
  }
  return worst;
}

double wood_value(const Vec3& p, const Turbulence& t) {
  PatternModifiers m;
  m.turbulence = t;
  m.wave = WaveType::Ramp;
  const Pattern wood = make_test_pattern("wood", TestPatternArgs(), m);
  ThreadContext ctx;
  PatternPoint at;
  at.p = p;
  at.normal = Vec3(0, 0, 1);
  at.ray_dir = Vec3(0, 0, 1);
  return wood.value(at, ctx);
}

}  // namespace

TEST_CASE("noise: generators 1, 2 and 3 give POV-Ray's values at sample points") {
  const auto samples = read_samples();
  for (int g = 1; g <= 3; ++g) {
    const auto& s = samples.at("bozo" + std::to_string(g));
    REQUIRE(s.size() == 48);
    const double worst = worst_difference(s, [g](const Vec3& p) { return noise::noise(p, g); }, false);
    MESSAGE("noise_generator " << g << ": largest difference " << worst);
    CHECK(worst < 2e-6);
  }
  // functions.inc's f_noise3d is the scene's noise (core/function/internal_noise.cpp).
  for (int g = 2; g <= 3; ++g) {
    const auto& s = samples.at("f_noise3d_" + std::to_string(g));
    const double worst = worst_difference(s, [g](const Vec3& p) { return noise::noise(p, g); }, false);
    MESSAGE("f_noise3d under noise_generator " << g << ": largest difference " << worst);
    CHECK(worst < 2e-6);
  }
}

TEST_CASE("noise: wood's turbulence gives POV-Ray's values at sample points") {
  const auto samples = read_samples();
  const Turbulence per_axis{Vec3(0.05, 0.13, 0.3), 6, 0.5, 2.0};
  const Turbulence octaves3{Vec3::Constant(0.1), 3, 0.5, 3.0};
  const double a = worst_difference(samples.at("wood_turb"), [&](const Vec3& p) { return wood_value(p, per_axis); }, true);
  const double b = worst_difference(samples.at("wood_turb_oct3"), [&](const Vec3& p) { return wood_value(p, octaves3); }, true);
  MESSAGE("wood turbulence: largest difference " << a << " (per axis), " << b << " (3 octaves, lambda 3)");
  CHECK(a < 2e-6);
  // Generator 3's tables are good to about 5e-7; six octaves through the sine amplify that.
  CHECK(b < 1e-5);
}

// The largest difference of pattern `keyword` (ramp wave, turbulence `turb`, `generator`) from
// the samples of `name`.
double pattern_difference(const std::string& name, const std::string& keyword, double turb, int generator) {
  const auto samples = read_samples();
  PatternModifiers m;
  m.turbulence.amount = Vec3::Constant(turb);
  m.wave = WaveType::Ramp;
  m.noise_generator = generator;
  const Pattern pattern = make_test_pattern(keyword, TestPatternArgs(), m);
  ThreadContext ctx;
  return worst_difference(samples.at(name), [&](const Vec3& p) {
    PatternPoint at;
    at.p = p;
    at.normal = Vec3(0, 0, 1);
    at.ray_dir = Vec3(0, 0, 1);
    return pattern.value(at, ctx);
  }, true);
}

TEST_CASE("noise: marble's scalar turbulence and granite under noise_generator 1 and 3 give POV-Ray's values") {
  const double m3 = pattern_difference("marble_turb3", "marble", 0.5, 3);
  const double m1 = pattern_difference("marble_turb1", "marble", 0.5, 1);
  const double g1 = pattern_difference("granite1", "granite", 0, 1);
  MESSAGE("marble turbulence 0.5: largest difference " << m3 << " (generator 3), " << m1 << " (generator 1); granite, generator 1: " << g1);
  CHECK(m3 < 2e-6);
  CHECK(m1 < 2e-6);
  CHECK(g1 < 2e-6);
}

TEST_CASE("noise: agate's own turbulence gives POV-Ray's values") {
  const auto samples = read_samples();
  ThreadContext ctx;
  auto agate = [&](double turb, int generator) {
    PatternModifiers m;
    m.noise_generator = generator;
    return make_test_pattern("agate", TestPatternArgs().set("agate_turb", {turb}), m);
  };
  auto value_of = [&](const Pattern& pattern) {
    return [&pattern, &ctx](const Vec3& p) {
      PatternPoint at;
      at.p = p;
      at.normal = Vec3(0, 0, 1);
      at.ray_dir = Vec3(0, 0, 1);
      return pattern.value(at, ctx);
    };
  };
  const Pattern plain = agate(1.0, 2), half3 = agate(0.5, 3);
  const double a = worst_difference(samples.at("agate"), value_of(plain), false);
  const double b = worst_difference(samples.at("agate_half3"), value_of(half3), false);
  MESSAGE("agate: largest difference " << a << ", agate_turb 0.5 under noise_generator 3: " << b);
  CHECK(a < 2e-6);
  // Generator 3's tables are good to about 5e-7; six octaves through the sine amplify that.
  CHECK(b < 1e-5);
}
