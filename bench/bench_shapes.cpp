// Times the analytic primitives' intersect() on random rays: prints ns per ray and the share
// of rays that found a crossing. Usage: bench_shapes [rays per shape, default 1000000]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/shapes/shapes.h"

using namespace pss;

namespace {

struct Entry {
  std::string name;
  std::unique_ptr<Shape> shape;
};

// Rays from a sphere around the shape, aimed at random points of its (finite) bounds, so a
// good share of them hit; directions are deliberately not unit length.
std::vector<Ray> make_rays(const Shape& s, size_t n, uint64_t seed) {
  AABB b = s.bounds();
  if (!b.is_finite()) b = {Vec3::Constant(-1), Vec3::Constant(1)};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  const double radius = 3 * (b.hi - b.lo).norm();
  std::vector<Ray> rays(n);
  for (Ray& r : rays) {
    Vec3 target, dir(gauss(rng), gauss(rng), gauss(rng));
    for (int a = 0; a < 3; ++a) target[a] = b.lo[a] + u01(rng) * (b.hi[a] - b.lo[a]);
    r.origin = b.center() + radius * dir.normalized();
    r.dir = (target - r.origin) * (0.5 + u01(rng));
  }
  return rays;
}

}  // namespace

int main(int argc, char** argv) {
  const long total = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (total <= 0) {
    std::fprintf(stderr, "usage: bench_shapes [rays per shape]\n");
    return 2;
  }
  std::vector<Entry> shapes;
  shapes.push_back({"sphere", make_sphere(Vec3(0, 0, 0), 1)});
  shapes.push_back({"box", make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1))});
  shapes.push_back({"plane", make_plane(Vec3(0, 1, 0), 0)});
  shapes.push_back({"cylinder", make_cylinder(Vec3(0, -1, 0), Vec3(0, 1, 0), 1, false)});
  shapes.push_back({"cylinder open", make_cylinder(Vec3(0, -1, 0), Vec3(0, 1, 0), 1, true)});
  shapes.push_back({"cone", make_cone(Vec3(0, -1, 0), 1, Vec3(0, 1, 0), 0.3, false)});
  shapes.push_back({"disc", make_disc(Vec3(0, 0, 0), Vec3(0, 1, 0), 1, 0.3)});
  shapes.push_back({"torus", make_torus(1, 0.3)});
  shapes.push_back({"torus spindle", make_torus(0.5, 1)});

  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  out.reserve(8);
  constexpr size_t kPool = 1 << 16;  // reused cyclically; fits in cache like real coherent rays
  std::printf("%-14s %10s %8s\n", "shape", "ns/ray", "hit %");
  size_t sink = 0;
  for (const Entry& e : shapes) {
    const std::vector<Ray> rays = make_rays(*e.shape, kPool, 1234);
    long hits = 0;
    const auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < total; ++i) {
      out.clear();
      sink += e.shape->intersect(rays[static_cast<size_t>(i) & (kPool - 1)], 0, kInfinity, out, ctx);
      hits += !out.empty();
    }
    const auto stop = std::chrono::steady_clock::now();
    const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
    std::printf("%-14s %10.1f %8.1f\n", e.name.c_str(), ns / static_cast<double>(total),
                100.0 * static_cast<double>(hits) / static_cast<double>(total));
  }
  return sink == 42 ? 1 : 0;  // keeps the inside results observable
}
