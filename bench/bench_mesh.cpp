// Times a mesh file's loading, its BVH build and its ray queries (one thread): prints the
// seconds, the bytes per triangle and the rays per second of all-hits (CSG crossing lists)
// and any-hit (shadow) queries on rays from around the mesh aimed at its bounds.
// Usage: bench_mesh [mesh file, default bench/data/bunny_mesh.ply] [rays, default 1000000]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/shapes/mesh/mesh_bvh.h"
#include "core/shapes/mesh/mesh_file.h"
#include "core/shapes/mesh/mesh_shape.h"

using namespace pss;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "bench/data/bunny_mesh.ply";
  const long rays = argc > 2 ? std::atol(argv[2]) : 1000000;
  try {
    auto t0 = std::chrono::steady_clock::now();
    const std::shared_ptr<const MeshData> mesh = read_mesh_file(path);
    const double load = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const MeshBvh bvh(*mesh);
    const double build = seconds_since(t0);
    const std::size_t tris = mesh->triangles.size();
    const std::size_t data_bytes = mesh->vertices.capacity() * sizeof(Vec3) + mesh->normals.capacity() * sizeof(Vec3) +
                                   mesh->uvs.capacity() * sizeof(Eigen::Vector2d) + mesh->triangles.capacity() * sizeof(MeshTriangle);
    std::printf("%s: %zu triangles, %zu vertices\n", path.c_str(), tris, mesh->vertices.size());
    std::printf("load %.3f s, BVH build %.3f s (%zu nodes)\n", load, build, bvh.node_count());
    std::printf("memory: mesh data %.1f B/triangle, BVH %.1f B/triangle\n", double(data_bytes) / double(tris),
                double(bvh.memory_bytes()) / double(tris));
    const AABB b = bvh.bounds();
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u01(0, 1);
    std::normal_distribution<double> gauss(0, 1);
    std::vector<Ray> list(std::size_t(std::max(1L, rays)));
    for (Ray& r : list) {
      Vec3 target;
      for (int a = 0; a < 3; ++a) target[a] = b.lo[a] + u01(rng) * (b.hi[a] - b.lo[a]);
      r.origin = b.center() + 2 * (b.hi - b.lo).norm() * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
      r.dir = target - r.origin;
    }
    std::vector<MeshHit> hits;
    std::size_t found = 0, any = 0;
    t0 = std::chrono::steady_clock::now();
    for (const Ray& r : list) {
      hits.clear();
      bvh.all_hits(r, -kInfinity, kInfinity, hits);
      found += hits.size();
    }
    const double all_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    for (const Ray& r : list) any += bvh.any_hit(r, 0, kInfinity);
    const double any_s = seconds_since(t0);
    std::printf("all hits: %.0f rays/s (%.2f hits per ray); any hit: %.0f rays/s (%.1f%% hit)\n",
                double(list.size()) / all_s, double(found) / double(list.size()), double(list.size()) / any_s,
                100.0 * double(any) / double(list.size()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mesh: %s\n", e.what());
    return 1;
  }
  return 0;
}
