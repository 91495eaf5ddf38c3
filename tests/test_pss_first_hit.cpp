// PssIntersector::first_hit (Shape::first_hit of a point set) against the all-crossings query
// on the bunny: over random rays of every kind a renderer casts (from outside, with a finite
// tmax, from inside the box, and secondary rays leaving a hit in both directions), the first
// hit must be exactly the first crossing intersect() lists: the same t, orientation and
// normal, or none when the list is empty. A first hit that skipped a nearer crossing, or
// stopped at one the full list drops, fails here.
#include <doctest/doctest.h>

#include <random>

#include "core/crossing.h"
#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "core/pss/point_set_shape.h"
#include "tests/test_support.h"

using namespace pss;

namespace {

const PointSetShape& bunny_shape() {
  static std::unique_ptr<PointSetShape> shape;
  if (!shape) {
    std::vector<std::string> warnings;
    PointCloud cloud = load_point_cloud(test::source_path("samples/data/bunny.ply"), warnings);
    if (!cloud.has_normals()) estimate_normals(cloud);
    PssParams p;
    p.h = 0.0025;
    shape = std::make_unique<PointSetShape>(std::move(cloud), p);
  }
  return *shape;
}

struct Comparison {
  int rays = 0, hits = 0, mismatches = 0;
  uint64_t full_projections = 0, first_projections = 0;
};

// One ray through both queries; each gets its own context so the projection counts compare.
void compare(const PointSetShape& s, const Ray& ray, double tmin, double tmax, Comparison& cmp,
             std::vector<LocalCrossing>* hits_out = nullptr) {
  static ThreadContext full_ctx, first_ctx;
  std::vector<LocalCrossing> all;
  const uint64_t full_before = full_ctx.stats.pss_projections, first_before = first_ctx.stats.pss_projections;
  s.intersect(ray, tmin, tmax, all, full_ctx);
  LocalCrossing first;
  const bool found = s.first_hit(ray, tmin, tmax, first, first_ctx);
  cmp.full_projections += full_ctx.stats.pss_projections - full_before;
  cmp.first_projections += first_ctx.stats.pss_projections - first_before;
  ++cmp.rays;
  const bool expected = !all.empty();
  bool same = found == expected;
  if (found && expected)
    same = first.t == all.front().t && first.entering == all.front().entering && first.normal == all.front().normal;
  if (!same) {
    ++cmp.mismatches;
    MESSAGE("ray " << ray.origin.transpose() << " -> " << ray.dir.transpose() << " in (" << tmin << ", " << tmax
                   << "): first_hit " << (found ? first.t : kInfinity) << ", intersect's first "
                   << (expected ? all.front().t : kInfinity) << " of " << all.size());
  }
  if (expected) {
    ++cmp.hits;
    if (hits_out) hits_out->push_back(all.front());
  }
}

}  // namespace

TEST_CASE("bunny first_hit is intersect()'s first crossing, over random rays of every kind") {
  const PointSetShape& s = bunny_shape();
  AABB box;
  for (const Vec3& q : s.cloud().points) box.extend(q);
  const Vec3 c = box.center(), ext = box.hi - box.lo;
  const double r = 0.5 * ext.norm() + 0.05, h = s.params().h;
  std::mt19937 rng(12);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  auto in_box = [&] { return Vec3(box.lo + Vec3(u(rng) * ext.x(), u(rng) * ext.y(), u(rng) * ext.z())); };
  auto any_dir = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };

  Comparison outside, limited, inner, secondary;
  std::vector<LocalCrossing> hits;
  std::vector<Ray> primaries;
  for (int i = 0; i < 600; ++i) {  // camera-like rays from a sphere around the box
    const Vec3 o = c + r * any_dir();
    const Ray ray{o, (in_box() - o).normalized()};
    const size_t before = hits.size();
    compare(s, ray, 1e-4, kInfinity, outside, &hits);
    if (hits.size() > before) primaries.push_back(ray);
  }
  for (int i = 0; i < 300; ++i) {  // tmax before, at and past the surface (another object nearer)
    const Vec3 o = c + r * any_dir();
    const Ray ray{o, (in_box() - o).normalized()};
    compare(s, ray, 1e-4, (r - 0.5 * ext.norm()) + u(rng) * ext.norm(), limited);
  }
  for (int i = 0; i < 300; ++i) compare(s, {in_box(), any_dir()}, 1e-6, kInfinity, inner);  // starts in the box
  // Secondary rays leaving each primary hit, as the integrator casts them: into the solid
  // (refraction) and out of it (reflection), the ray carrying the crossing it leaves.
  for (size_t i = 0; i < hits.size(); ++i) {
    const Vec3 p = primaries[i].at(hits[i].t), n = hits[i].normal.normalized();
    Crossing from;
    from.t = hits[i].t;
    from.local_normal = hits[i].normal;
    from.entering = hits[i].entering;
    for (const double side : {-1.0, 1.0}) {
      Vec3 d = any_dir();
      if (d.dot(n) * side < 0) d = -d;
      compare(s, {p, d, &from}, 1e-4 * h, kInfinity, secondary);
    }
  }
  MESSAGE("hits: outside " << outside.hits << "/" << outside.rays << ", limited " << limited.hits << "/"
                           << limited.rays << ", from the box " << inner.hits << "/" << inner.rays << ", secondary "
                           << secondary.hits << "/" << secondary.rays);
  for (const Comparison* k : {&outside, &limited, &inner, &secondary}) {
    CHECK(k->mismatches == 0);
    CHECK(k->hits > k->rays / 10);              // not a test of empty answers
    CHECK(k->first_projections <= k->full_projections);
  }
  // Camera-like rays: the first hit skips the far side's crossings.
  MESSAGE("projections from outside: intersect " << outside.full_projections << ", first_hit "
                                                 << outside.first_projections);
  CHECK(outside.first_projections < outside.full_projections);
}
