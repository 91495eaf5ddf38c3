// The pssray command end to end: options, exit codes, outputs, statistics.
#include <doctest/doctest.h>

#include <stb_image.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <vector>

#include "tests/test_support.h"

namespace {

struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

RunResult run_pssray(const std::string& args) {
  const std::string cmd = std::string(PSSRAY_BINARY) + " " + args + " 2>&1";
  RunResult r{-1, {}};
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string tmp(const std::string& name) {
  return pss::test::temp_path("cli_" + name);
}

std::vector<unsigned char> load_rgb(const std::string& path, int& w, int& h) {
  int n = 0;
  unsigned char* d = stbi_load(path.c_str(), &w, &h, &n, 3);
  REQUIRE(d != nullptr);
  std::vector<unsigned char> v(d, d + size_t(w) * size_t(h) * 3);
  stbi_image_free(d);
  return v;
}

const std::string kSmall = pss::test::source_path("tests/data/cli/small.pss");

}  // namespace

TEST_CASE("cli: --help documents the options and exits 0") {
  const RunResult r = run_pssray("--help");
  CHECK(r.exit_code == 0);
  for (const char* opt : {"--output", "--width", "--height", "--aa", "--threads", "--quiet", "--stats", "--aov", "+W",
                          "--no-default-include", "--allow-read", "--allow-write", "--no-partial", "130 / 143"})
    CHECK_MESSAGE(r.output.find(opt) != std::string::npos, opt);
}

TEST_CASE("cli: usage errors exit 2") {
  CHECK(run_pssray("").exit_code == 2);
  CHECK(run_pssray(kSmall + " --bogus").exit_code == 2);
  CHECK(run_pssray(kSmall + " +Q9").exit_code == 2);
  CHECK(run_pssray(kSmall + " --width 0").exit_code == 2);
  CHECK(run_pssray(kSmall + " -o out.tga").exit_code == 2);
  CHECK(run_pssray(kSmall + " -W 65536 -H 65536 -o out.png").exit_code == 2);
  CHECK(run_pssray(kSmall + " --aa nan -o out.png").exit_code == 2);
}

TEST_CASE("cli: a missing scene file is a scene error, exit 1, no output file") {
  const std::string out = tmp("missing.png");
  std::filesystem::remove(out);
  const RunResult r = run_pssray("/nonexistent/scene.pss -q -o " + out);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("/nonexistent/scene.pss") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("cli: a syntax error names file:line:col, shows the line and a caret") {
  const std::string out = tmp("syntax.png");
  std::filesystem::remove(out);
  const RunResult r = run_pssray(pss::test::source_path("tests/data/cli/syntax_error.pss") + " -q -o " + out);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("syntax_error.pss:4:") != std::string::npos);
  CHECK(r.output.find("  translate <1, , 2>") != std::string::npos);
  CHECK(r.output.find('^') != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("cli: renders a PNG with POV-Ray style options, and the statistics JSON") {
  const std::string out = tmp("small.png"), stats = tmp("small.json");
  std::filesystem::remove(out);
  const RunResult r = run_pssray("+I" + kSmall + " +O" + out + " +W64 +H48 -D -A -q --stats " + stats);
  CHECK_MESSAGE(r.exit_code == 0, r.output);
  int w = 0, h = 0;
  const auto px = load_rgb(out, w, h);
  CHECK(w == 64);
  CHECK(h == 48);
  std::ifstream f(stats);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string json = ss.str();
  for (const char* key : {"\"rays\"", "\"camera\"", "\"shadow\"", "\"refracted\"", "\"seconds\"", "\"peak_memory_bytes\"",
                          "\"projections_per_hit_histogram\""})
    CHECK_MESSAGE(json.find(key) != std::string::npos, key);
  CHECK(json.find("\"camera\": 3072") != std::string::npos);
}

TEST_CASE("cli: anti-aliased output is identical for 1 and 2 threads") {
  const std::string a = tmp("aa1.png"), b = tmp("aa2.png");
  REQUIRE(run_pssray(kSmall + " -q -W 80 -H 60 --aa 0.3 -j 1 -o " + a).exit_code == 0);
  REQUIRE(run_pssray(kSmall + " -q -W 80 -H 60 --aa 0.3 -j 2 -o " + b).exit_code == 0);
  int w1, h1, w2, h2;
  CHECK(load_rgb(a, w1, h1) == load_rgb(b, w2, h2));
}

TEST_CASE("cli: EXR output with depth and normal layers; AOVs need EXR") {
  const std::string out = tmp("small.exr");
  std::filesystem::remove(out);
  const RunResult r = run_pssray(kSmall + " -q -W 32 -H 24 --aov depth,normal -o " + out);
  CHECK_MESSAGE(r.exit_code == 0, r.output);
  CHECK(std::filesystem::file_size(out) > 0);
  CHECK(run_pssray(kSmall + " -q -W 32 -H 24 --aov depth -o " + tmp("x.png")).exit_code == 2);
  CHECK(run_pssray(kSmall + " -q -W 32 -H 24 --aov colour -o " + out).exit_code == 2);
}

TEST_CASE("cli: thousands of transparent surfaces in a row render without overflowing") {
  const std::string out = tmp("many.png");
  const RunResult r = run_pssray(pss::test::source_path("tests/data/render/many_transparent.pss") + " -q -W 8 -H 6 -o " + out);
  CHECK_MESSAGE(r.exit_code == 0, r.output);
  int w, h;
  const auto px = load_rgb(out, w, h);
  // Past 256 continued rays the ray returns black, like a ray past max_trace_level.
  CHECK(int(px[0]) == 0);
}
