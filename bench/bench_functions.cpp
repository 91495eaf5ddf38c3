// Times user functions (core/function/) the way patterns call them: a scene's
// `pigment { function { ... } }` is parsed and its pattern function evaluated at random
// points, on one thread. Prints evaluations per second and ns per evaluation per function, in
// this thread's CPU time (the machine is often shared: wall time would count other processes).
// Usage: bench_functions [evaluations per function, default 5000000]
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/object.h"
#include "parser/load_scene.h"

using namespace pss;

namespace {

struct Case {
  const char* name;
  const char* body;  // the function pattern's body
};

const Case kCases[] = {
    {"x (the call itself)", "x"},
    {"arithmetic (sin, cos, a user function)", "0.5 + 0.5 * sin(x * 4 + F(y, z)) * cos(z * 3)"},
    {"f_noise3d", "f_noise3d(x * 2, y * 2, z * 2) * 0.7 + 0.3"},
    {"f_rounded_box - 0.3 f_noise3d", "f_rounded_box(x, y, z, 0.3, 1.5, 1.5, 1.5) - f_noise3d(x * 3, y * 3, z * 3) * 0.3"},
};

double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 5000000;
  if (n <= 0) {
    std::fprintf(stderr, "usage: bench_functions [evaluations per function]\n");
    return 2;
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<Vec3> points(4096);
  for (Vec3& p : points) p = Vec3(u(rng), u(rng), u(rng));
  for (const Case& c : kCases) {
    const std::string text = std::string("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#include \"functions.inc\"\n") +
                             "#declare F = function(a, b) { a * a + b * b }\n" + "plane { z, 0 pigment { function { " +
                             c.body + " } } }\n";
    const Scene scene = load_scene_string(text, "bench.pov", ParseOptions{});
    const auto* prim = dynamic_cast<const Primitive*>(scene.objects.at(0).get());
    const PatternFunction& f = *prim->texture->pigment->pattern.function();
    const PatternModifiers& mods = prim->texture->pigment->pattern.modifiers();
    ThreadContext ctx;
    PatternPoint at;
    double sink = 0;
    const double t0 = thread_seconds();
    for (long i = 0; i < n; ++i) sink += f.value(points[static_cast<size_t>(i) & 4095], at, mods, ctx);
    const double s = thread_seconds() - t0;
    std::printf("%-40s %8.2f M evaluations/s  %6.1f ns each  (checksum %.6g)\n", c.name, n / s / 1e6, s / n * 1e9, sink);
  }
  return 0;
}
