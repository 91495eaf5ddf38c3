// SIGINT and SIGTERM sent to a running pssray: during the render it stops within a second,
// writes the finished pixels (the rest black) or, with --no-partial, nothing; before the
// render it exits at once with nothing written. Never a temporary file left behind.
#include <doctest/doctest.h>

#include <stb_image.h>

#include <regex>

#include "tests/app_process.h"
#include "tests/test_support.h"

using namespace pss::test;

namespace {

using Clock = std::chrono::steady_clock;
const std::string kSlow = source_path("tests/data/cli/slow.pss");
constexpr int kW = 128, kH = 96;

// Starts the slow render on a terminal and waits for its first progress line.
void start_render(PssrayProcess& p) {
  REQUIRE_MESSAGE(p.read_until("%", 60), p.output());
}

// Sends sig and waits; returns the seconds from the signal to the exit.
double signal_and_wait(PssrayProcess& p, int sig, int& exit_code) {
  const auto t0 = Clock::now();
  REQUIRE(kill(p.pid(), sig) == 0);
  exit_code = p.finish();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Pixels that are exactly black in the PNG (the slow scene renders none).
long black_pixels(const std::string& png, int& w, int& h) {
  int n = 0;
  unsigned char* d = stbi_load(png.c_str(), &w, &h, &n, 3);
  REQUIRE(d != nullptr);
  long black = 0;
  for (long i = 0; i < long(w) * h; ++i) black += d[3 * i] == 0 && d[3 * i + 1] == 0 && d[3 * i + 2] == 0;
  stbi_image_free(d);
  return black;
}

// The bound is a second; sanitizer builds run several times slower (1.26 s was seen under
// ASan on a loaded machine), so they get more room.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kStopSeconds = 5.0;
#else
constexpr double kStopSeconds = 1.0;
#endif

}  // namespace

TEST_CASE("app interrupt: a signal during the render writes the finished pixels, the rest black") {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    CAPTURE(name);
    TempFolder dir("interrupt_" + name);
    const std::string out = dir / "out.png";
    PssrayProcess p({kSlow, "-W", std::to_string(kW), "-H", std::to_string(kH), "-j", "2", "-o", out}, on_terminal());
    start_render(p);
    int code = 0;
    const double seconds = signal_and_wait(p, sig, code);
    CHECK(code == 128 + sig);
    CHECK(seconds < kStopSeconds);
    const std::regex notice("pssray: interrupted by " + name + ": wrote partial image " + out +
                            " with ([0-9]+) of 12288 pixels rendered \\([0-9.]+%\\), the rest black");
    std::smatch m;
    REQUIRE_MESSAGE(std::regex_search(p.output(), m, notice), p.output());
    const long done = std::stol(m[1]);
    CHECK(done >= 32 * 32);  // the progress line came after a whole tile
    CHECK(done < kW * kH);
    int w = 0, h = 0;
    CHECK(black_pixels(out, w, h) == kW * kH - done);
    CHECK(w == kW);
    CHECK(h == kH);
    CHECK(dir.files() == std::vector<std::string>{"out.png"});
  }
}

TEST_CASE("app interrupt: --no-partial writes nothing and keeps the old file byte for byte") {
  TempFolder dir("interrupt_no_partial");
  const std::string out = dir / "out.png";
  write_bytes(out, "an older image\n");
  PssrayProcess p({kSlow, "-W", std::to_string(kW), "-H", std::to_string(kH), "--no-partial", "-o", out}, on_terminal());
  start_render(p);
  int code = 0;
  const double seconds = signal_and_wait(p, SIGINT, code);
  CHECK(code == 130);
  CHECK(seconds < kStopSeconds);
  CHECK_MESSAGE(p.output().find("pssray: interrupted by SIGINT with ") != std::string::npos, p.output());
  CHECK(p.output().find("; nothing written (--no-partial)") != std::string::npos);
  CHECK(read_bytes(out) == "an older image\n");
  CHECK(dir.files() == std::vector<std::string>{"out.png"});
}

TEST_CASE("app interrupt: a signal while the scene is read exits at once with nothing written") {
  TempFolder dir("interrupt_parse");
  const std::string out = dir / "out.png";
  write_bytes(out, "an older image\n");
  PssrayProcess p({source_path("tests/data/cli/slow_parse.pss"), "-q", "-W", "8", "-H", "6", "-o", out});
  const auto start = Clock::now();
  while (!p.catches(SIGTERM) && Clock::now() - start < std::chrono::seconds(30)) usleep(1000);
  REQUIRE(p.catches(SIGTERM));
  usleep(100000);  // into the parse (seconds of loops), past the output folder check
  int code = 0;
  const double seconds = signal_and_wait(p, SIGTERM, code);
  CHECK(code == 143);
  CHECK(seconds < kStopSeconds);
  CHECK_MESSAGE(p.output() == "pssray: interrupted by SIGTERM; stopped, nothing (more) written\n", p.output());
  CHECK(read_bytes(out) == "an older image\n");
  CHECK(dir.files() == std::vector<std::string>{"out.png"});
}
