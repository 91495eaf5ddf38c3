// The list patterns (hexagon, square, triangular, brick) and the fractals against
// POV-Ray's renders (tests/reference/patterns), and their parameter errors.
#include <doctest/doctest.h>

#include "core/thread_context.h"
#include "tests/texture_pattern_support.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("patterns: list patterns against POV-Ray") {
  const Transform xz = rotated(Vec3(-90, 0, 0)).then(scaled(0.5));
  check_against_povray("hexagon", make_test_pattern("hexagon", kNone, with_space(xz)), 1, 0);
  check_against_povray("square", make_test_pattern("square", kNone, with_space(xz)), 1, 0);
  check_against_povray("triangular", make_test_pattern("triangular", kNone, with_space(xz)), 1, 0);
  check_against_povray("brick", make_test_pattern("brick", kNone, with_space(scaled(0.1))), 1, 0);
}

TEST_CASE("patterns: a face lying on brick's mortar boundary is mortar") {
  // POV-Ray draws a box side at x = 0.75 under brick scale 0.1 (7.5 = 8 - mortar 0.5) as mortar
  // on every row (measured on a rotated box); the hit point comes back a rounding error short.
  const Pattern brick = make_test_pattern("brick", kNone);
  ThreadContext ctx;
  PatternPoint at;
  at.p = Vec3(7.5 - 1e-12, 1, 1);
  CHECK(brick.value(at, ctx) == 0);
  at.p = Vec3(7.4, 1, 1);
  CHECK(brick.value(at, ctx) == 1);
}

TEST_CASE("patterns: fractals against POV-Ray") {
  check_against_povray("mandel",
                       make_test_pattern("mandel", TestPatternArgs().set("iterations", {30}),
                                         with_space(translated(Vec3(-0.5, 0, 0)))),
                       1, 0);
  check_against_povray("julia",
                       make_test_pattern("julia", TestPatternArgs().set("complex", {0.353, 0.288}).set("iterations", {30})),
                       1, 0);
  check_against_povray("mandel3",
                       make_test_pattern("mandel", TestPatternArgs()
                                                       .set("iterations", {20})
                                                       .set("exponent", {3})
                                                       .set("interior", {1, 1})
                                                       .set("exterior", {1, 1})),
                       1, 0);
  TestPatternArgs magnet;
  magnet.set("type", {1}).set("first", {20}).set_word("form", "mandel");
  check_against_povray("magnet1",
                       make_test_pattern("magnet", magnet, with_space(scaled(0.7).then(translated(Vec3(1.3, 0, 0))))),
                       1, 0);
  TestPatternArgs magnet2;
  magnet2.set("type", {2}).set("first", {0.3, 0.2}).set("second", {20}).set_word("form", "julia");
  check_against_povray("magnet2_julia", make_test_pattern("magnet", magnet2, with_space(scaled(0.7))), 1, 0);
  check_against_povray("julia_types",
                       make_test_pattern("julia", TestPatternArgs()
                                                      .set("complex", {-0.7, 0.3})
                                                      .set("iterations", {40})
                                                      .set("interior", {2, 1})
                                                      .set("exterior", {7, 5})),
                       1, 0);
}

TEST_CASE("patterns: parameter errors") {
  CHECK_THROWS_WITH(make_test_pattern("brick", TestPatternArgs().set("brick_size", {1, 0, 1})),
                    "brick_size components must be greater than 0");
  CHECK_THROWS_WITH(make_test_pattern("mandel", TestPatternArgs().set("iterations", {20}).set("exponent", {40})),
                    "fractal exponent must be 2 to 33");
  CHECK_THROWS_WITH(make_test_pattern("mandel", TestPatternArgs().set("iterations", {0})),
                    "fractal iterations must be 1 to 1e9");
  CHECK_THROWS_WITH(make_test_pattern("julia", TestPatternArgs().set("iterations", {9}).set("interior", {7, 1})),
                    "interior type must be 0 to 6");
  CHECK_THROWS_WITH(make_test_pattern("magnet", TestPatternArgs().set("type", {3}).set("first", {9})),
                    "magnet type must be 1 or 2");
  CHECK_THROWS_WITH(make_test_pattern("gradient", TestPatternArgs().set("orientation", {0, 0, 0})),
                    "gradient needs a non-zero orientation vector");
  CHECK_THROWS_WITH(make_test_pattern("crackle", TestPatternArgs().set("metric", {0})),
                    "crackle metric must be greater than 0");
}

#include <fstream>

#include "core/thread_context.h"
#include "tests/test_support.h"

namespace {
std::string write_df3(const std::string& name, const std::vector<unsigned char>& bytes) {
  const std::string path = pss::test::temp_path(name);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}
}  // namespace

TEST_CASE("patterns: density_file reads df3 and refuses hostile files") {
  // 2x1x1 voxels of 8 bits: 0 and 255; nearest voxel over the unit cube, 0 outside.
  const std::string ok = write_df3("ok.df3", {0, 2, 0, 1, 0, 1, 0, 255});
  const Pattern df = make_test_pattern("density_file", TestPatternArgs().set_word("format", "df3").set_word("file", ok));
  ThreadContext ctx;
  PatternPoint at;
  at.p = Vec3(0.75, 0.5, 0.5);
  CHECK(df.value(at, ctx) == doctest::Approx(1.0));
  at.p = Vec3(0.25, 0.5, 0.5);
  CHECK(df.value(at, ctx) == doctest::Approx(0.0));
  at.p = Vec3(1.5, 0.5, 0.5);
  CHECK(df.value(at, ctx) == 0);
  const std::string trunc = write_df3("trunc.df3", {0, 4, 0, 4, 0, 4, 1, 2, 3});
  CHECK_THROWS_WITH(make_test_pattern("density_file", TestPatternArgs().set_word("format", "df3").set_word("file", trunc)),
                    ("density file \"" + trunc + "\" is truncated or not df3: 3 data bytes for 4x4x4 voxels").c_str());
  const std::string huge = write_df3("huge.df3", {255, 255, 255, 255, 255, 255, 0});
  CHECK_THROWS_WITH(make_test_pattern("density_file", TestPatternArgs().set_word("format", "df3").set_word("file", huge)),
                    ("density file \"" + huge + "\" has too many voxels").c_str());
  const std::string shortf = write_df3("short.df3", {0, 1});
  CHECK_THROWS_WITH(make_test_pattern("density_file", TestPatternArgs().set_word("format", "df3").set_word("file", shortf)),
                    ("density file \"" + shortf + "\" is too short for a df3 header").c_str());
  CHECK_THROWS_WITH(make_test_pattern("density_file", TestPatternArgs().set_word("format", "df3").set_word("file", "/nonexistent/x.df3")),
                    "cannot open density file \"/nonexistent/x.df3\"");
}
