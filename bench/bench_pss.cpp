// Point set surface intersector benchmark: orthographic primary rays over a point cloud's
// front view (70% of the image height), optional shadow rays, on all cores.
//
//   bench_pss [cloud.ply|.xyz|...] [--fibonacci N] [--size W H] [--h H] [--precision E] [--apss]
//             [--wendland] [--threads N] [--shadows] [--repeat N] [--verify]
//
// Without a file: the unit icosphere of level 5 (10,242 points), the paper's experiment.
// --fibonacci N: N points spread evenly on the unit sphere (a Fibonacci lattice), for scale.
// The last line gives the process's peak resident memory.
// Prints hits, pinholes (miss pixels whose four neighbours hit), projections per hit
// (histogram), non-converged balls, us per projection and rays per second. --verify re-traces
// the primary rays after timing and projects every crossing found: it prints how many sit
// farther than epsilon from their own projection, and the worst distance in units of h.
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/crossing.h"
#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "core/pss/point_set_shape.h"
#include "tests/pss_front_view.h"
#include "tests/pss_test_clouds.h"

using namespace pss;

int main(int argc, char** argv) {
  std::string file;
  int width = 640, height = 480, threads = 0, repeat = 1;
  long fibonacci = 0;
  bool shadows = false, verify = false;
  PssParams params;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_pss: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--size") {
      width = std::atoi(next());
      height = std::atoi(next());
    } else if (a == "--h") params.h = std::atof(next());
    else if (a == "--precision") params.precision = std::atof(next());
    else if (a == "--apss") params.projection = ProjectionKind::apss;
    else if (a == "--wendland") params.weight = WeightKind::wendland;
    else if (a == "--threads") threads = std::atoi(next());
    else if (a == "--shadows") shadows = true;
    else if (a == "--verify") verify = true;
    else if (a == "--fibonacci") fibonacci = std::atol(next());
    else if (a == "--repeat") repeat = std::atoi(next());
    else if (!a.empty() && a[0] != '-') file = a;
    else {
      std::fprintf(stderr, "bench_pss: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (width < 2 || height < 2 || repeat < 1) {
    std::fprintf(stderr, "bench_pss: bad --size or --repeat\n");
    return 2;
  }

  PointCloud cloud;
  try {
    if (fibonacci > 0) {
      // Point i at height z_i = 1 - (2i + 1)/N, turned by the golden angle from the last.
      const double golden = M_PI * (3 - std::sqrt(5.0));
      for (long i = 0; i < fibonacci; ++i) {
        const double z = 1 - (2.0 * double(i) + 1) / double(fibonacci), r = std::sqrt(1 - z * z);
        const Vec3 p(r * std::cos(golden * double(i)), r * std::sin(golden * double(i)), z);
        cloud.points.push_back(p);
        cloud.normals.push_back(p);
      }
    } else if (file.empty()) {
      cloud = test::icosphere(5);
    } else {
      std::vector<std::string> warnings;
      cloud = load_point_cloud(file, warnings);
      for (const auto& w : warnings) std::fprintf(stderr, "%s: %s\n", file.c_str(), w.c_str());
      if (!cloud.has_normals()) estimate_normals(cloud);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pss: %s\n", e.what());
    return 1;
  }
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

  const auto t_build = std::chrono::steady_clock::now();
  PointSetShape shape(std::move(cloud), params);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  const PssParams& p = shape.params();
  std::printf("points %zu  h %.6g (spacing %.6g)  Br %.3g h  epsilon %.3g  %s/%s  build %.3f s\n",
              shape.cloud().points.size(), p.h, shape.tree().mean_spacing(), p.ball_radius, p.eps(),
              p.projection == ProjectionKind::mls ? "mls" : "apss",
              p.weight == WeightKind::gaussian ? "gaussian" : "wendland", build_s);

  // Orthographic view down -z; the object's height fills 70% of the image.
  AABB box;
  for (const Vec3& q : shape.cloud().points) box.extend(q);
  const test::FrontView view(box, p.h, width, height);
  const Vec3 light = Vec3(0.3, 0.8, 0.5).normalized();
  auto primary = [&](int x, int y) { return view.ray(x, y); };

  std::vector<uint8_t> hit(size_t(width) * size_t(height));
  TraceStats total;
  double trace_s = 0;
  uint64_t shadow_blocked = 0;
  for (int rep = 0; rep < repeat; ++rep) {
    std::vector<TraceStats> rows(static_cast<size_t>(height));
    std::vector<uint64_t> blocked(static_cast<size_t>(height));
    const auto t0 = std::chrono::steady_clock::now();
    tbb::parallel_for(0, height, [&](int y) {
      ThreadContext ctx;
      std::vector<LocalCrossing> out;
      for (int x = 0; x < width; ++x) {
        const Ray ray = primary(x, y);
        out.clear();
        shape.intersect(ray, 0, kInfinity, out, ctx);
        ++ctx.stats.camera_rays;
        hit[size_t(y) * size_t(width) + size_t(x)] = !out.empty();
        if (shadows && !out.empty()) {
          ++ctx.stats.shadow_rays;
          Crossing from;  // the shadow ray leaves the first crossing (see Ray::leaves)
          from.local_normal = out[0].normal;
          if (shape.occluded({ray.at(out[0].t), light, &from}, 1e-4 * p.h, kInfinity, ctx)) ++blocked[size_t(y)];
        }
      }
      rows[size_t(y)] = ctx.stats;
    });
    trace_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (int y = 0; y < height; ++y) {
      total.add(rows[size_t(y)]);
      shadow_blocked += blocked[size_t(y)];
    }
  }

  int hits = 0;
  for (uint8_t v : hit) hits += v;
  const std::vector<size_t> holes = test::pinholes(hit, width, height);
  const int pinholes = int(holes.size());
  for (size_t k = 0; k < holes.size() && k < 10; ++k) {
    const int x = int(holes[k] % size_t(width)), y = int(holes[k] / size_t(width));
    std::printf("pinhole at pixel %d %d (ray origin %.9g %.9g)\n", x, y, primary(x, y).origin.x(), primary(x, y).origin.y());
  }
  const double per_hit = total.pss_hits ? double(total.pss_projections) / double(total.pss_hits) : 0;
  std::printf("image %dx%d x%d  pixels hit %d  pinholes %d\n", width, height, repeat, hits, pinholes);
  std::printf("rays %llu (+%llu shadow, %llu blocked)  %.3f s  %.0f rays/s  %.3f us/projection\n",
              (unsigned long long)total.camera_rays, (unsigned long long)total.shadow_rays,
              (unsigned long long)shadow_blocked, trace_s,
              double(total.camera_rays + total.shadow_rays) / trace_s,
              total.pss_projections ? 1e6 * trace_s / double(total.pss_projections) : 0.0);
  std::printf("surface hits %llu  projections %llu  per hit %.3f  non-converged %llu\n",
              (unsigned long long)total.pss_hits, (unsigned long long)total.pss_projections, per_hit,
              (unsigned long long)total.pss_non_converged);
  std::printf("balls crossed per pss ray %.2f  tried %.2f  cache hits %llu misses %llu (%zu of %zu balls filled)\n",
              total.pss_rays ? double(total.pss_balls_crossed) / double(total.pss_rays) : 0.0,
              total.pss_rays ? double(total.pss_balls_tried) / double(total.pss_rays) : 0.0,
              (unsigned long long)total.pss_cache_hits, (unsigned long long)total.pss_cache_misses,
              shape.cached_balls(), shape.cloud().points.size());
  std::printf("projections per hit:");
  for (int k = 0; k < TraceStats::kProjHistogram; ++k)
    std::printf(" %d%s:%llu", k, k == TraceStats::kProjHistogram - 1 ? "+" : "",
                (unsigned long long)total.pss_projections_per_hit[size_t(k)]);
  std::printf("\n");

  if (verify) {
    std::vector<uint64_t> over(static_cast<size_t>(height));
    std::vector<double> worst(static_cast<size_t>(height));
    tbb::parallel_for(0, height, [&](int y) {
      ThreadContext ctx;
      std::vector<LocalCrossing> out;
      for (int x = 0; x < width; ++x) {
        const Ray ray = primary(x, y);
        out.clear();
        shape.intersect(ray, 0, kInfinity, out, ctx);
        for (const LocalCrossing& cr : out) {
          const double d = (shape.projector().project(ray.at(cr.t)) - ray.at(cr.t)).norm();
          worst[size_t(y)] = std::max(worst[size_t(y)], d);
          if (d > p.eps()) ++over[size_t(y)];
        }
      }
    });
    uint64_t n_over = 0;
    double w = 0;
    for (int y = 0; y < height; ++y) {
      n_over += over[size_t(y)];
      w = std::max(w, worst[size_t(y)]);
    }
    std::printf("verify: crossings farther than epsilon from their projection %llu, worst %.3g h\n",
                (unsigned long long)n_over, w / p.h);
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak memory %.1f MiB\n", double(ru.ru_maxrss) / 1024.0);  // Linux: KiB
  return 0;
}
