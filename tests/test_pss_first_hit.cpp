// PssIntersector::first_hit (Shape::first_hit of a point set), checked two ways on the bunny:
// - against the all-crossings query: over random rays of every kind a renderer casts (from
//   outside, with a finite tmax, from inside the box, and secondary rays leaving a hit in both
//   directions), the first hit must be exactly the first crossing intersect() lists (the same
//   t, orientation and normal, or none when the list is empty), except where intersect()
//   drops a lone last entry whose exit it missed or a first exit of a ray from outside whose
//   entry lies beyond the balls (a CSG list must alternate; first_hit keeps either, as a mesh
//   shows it): there the brute force below decides. A first hit that
//   skipped a nearer crossing, or stopped at one the full list drops, fails here.
// - against a brute force that shares nothing with the intersector but the projection: a
//   fine march of the MLS implicit function (x's offset from its projection) along camera-like
//   rays, within the balls, with its first sign change bisected.
#include <doctest/doctest.h>

#include <cmath>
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

// The brute force: the MLS implicit f(x) = offset of x from its projection (a fresh
// neighbourhood per point), sampled every h/8 along the unit-direction ray in (t0, t1) where
// x lies within a ball (Br of a point: beyond every ball the intersector looks for nothing),
// and its first sign change between neighbouring samples near the surface (|f| < h, so not
// a far-field flip of a fit) bisected to 1e-9 h. Crossings closer than h/8 to each other
// (grazing) can hide between samples.
struct MarchHit {
  double t;
  bool entering;
};
bool march_first(const PointSetShape& s, const Ray& ray, double t0, double t1, MarchHit& out) {
  const double h = s.params().h, br = s.params().ball(), step = h / 8;
  auto f_at = [&](double t, double& f) {
    const Vec3 x = ray.at(t);
    const auto near = s.tree().nearest(x, 1);
    if (near.empty() || near[0].second >= br * br) return false;
    const LocalSurface fit = s.projector().fit(x);
    f = fit.offset;
    return fit.valid() && std::abs(f) < h;
  };
  double prev_t = 0, prev_f = 0;
  bool have_prev = false;
  for (double t = t0 + 0.5 * step; t < t1; t += step) {
    double f;
    if (!f_at(t, f)) {
      have_prev = false;
      continue;
    }
    if (have_prev && (prev_f > 0) != (f > 0)) {
      double lo = prev_t, hi = t, f_lo = prev_f, f_mid;
      while (hi - lo > 1e-9 * h) {
        const double mid = 0.5 * (lo + hi);
        if (!f_at(mid, f_mid)) break;
        if ((f_mid > 0) == (f_lo > 0)) lo = mid, f_lo = f_mid;
        else hi = mid;
      }
      out = {0.5 * (lo + hi), prev_f > 0};
      return true;
    }
    prev_t = t, prev_f = f, have_prev = true;
  }
  return false;
}

struct Comparison {
  int rays = 0, hits = 0, mismatches = 0, lone = 0;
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
  // The list alternates; only its last crossing may be surface-less (a lone entry's exit).
  for (size_t i = 1; i < all.size(); ++i) CHECK(all[i].entering != all[i - 1].entering);
  for (size_t i = 0; i + 1 < all.size(); ++i) CHECK(all[i].surface);

  cmp.full_projections += full_ctx.stats.pss_projections - full_before;
  cmp.first_projections += first_ctx.stats.pss_projections - first_before;
  ++cmp.rays;
  const bool expected = !all.empty();
  bool same = found == expected;
  if (found && expected)
    same = first.t == all.front().t && first.entering == all.front().entering && first.normal == all.front().normal;
  if (found && (!expected || (!first.entering && all.front().entering))) {
    // intersect() dropped a lone last entry (no exit found behind it) or a first exit from
    // outside (its entry beyond the balls); first_hit keeps either, so the brute force
    // decides: the implicit function's first crossing after the start.
    ++cmp.lone;
    MarchHit m{};
    const double h = s.params().h, from = std::max(tmin, 0.0) + (ray.leaves ? 0.25 * h : 0.0);
    same = march_first(s, ray, from, std::min(tmax, 10.0), m) && m.entering == first.entering &&
           std::abs(m.t - first.t) < 1e-3 * h;
  }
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

TEST_CASE("bunny first_hit is the first crossing of the MLS implicit function, marched along the ray") {
  const PointSetShape& s = bunny_shape();
  AABB box;
  for (const Vec3& q : s.cloud().points) box.extend(q);
  const Vec3 c = box.center(), ext = box.hi - box.lo;
  const double r = 0.5 * ext.norm() + 0.05, h = s.params().h;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  ThreadContext ctx;
  int rays = 0, both = 0, neither = 0, agree = 0, only_march = 0, only_first = 0;
  double worst = 0;
  for (int i = 0; i < 150; ++i) {
    const Vec3 o = c + r * Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 target = box.lo + Vec3(u(rng) * ext.x(), u(rng) * ext.y(), u(rng) * ext.z());
    const Ray ray{o, (target - o).normalized()};
    double t0, t1;
    if (!s.bounds().hit(ray.origin, ray.dir.cwiseInverse(), 0, kInfinity)) continue;
    t0 = std::max(0.0, (o - c).norm() - r - 0.1), t1 = (o - c).norm() + r + 0.1;
    ++rays;
    LocalCrossing first;
    MarchHit march{};
    const bool found = s.first_hit(ray, 1e-4, kInfinity, first, ctx);
    const bool marched = march_first(s, ray, t0, t1, march);
    if (found && marched) {
      ++both;
      // The same crossing: its distance along the ray, in h, over the cosine's floor.
      const double dt = std::abs(first.t - march.t) / h;
      if (dt < 1e-3 && first.entering == march.entering) ++agree;
      else MESSAGE("ray " << i << ": first_hit " << first.t << (first.entering ? " in" : " out") << ", march "
                          << march.t << (march.entering ? " in" : " out") << " (" << dt << " h)");
      worst = std::max(worst, dt);
    } else if (found) {
      ++only_first;
      MESSAGE("ray " << i << ": first_hit " << first.t << ", the march none");
    } else if (marched) {
      ++only_march;
      std::vector<LocalCrossing> all;
      s.intersect(ray, 1e-4, kInfinity, all, ctx);
      const LocalSurface at = s.projector().fit(ray.at(march.t));
      MESSAGE("ray " << i << ": the march " << march.t << ", first_hit none, intersect "
                     << all.size() << ", f " << at.offset / h << " h, cosine " << at.normal.dot(ray.dir) << ", nearest point "
                     << std::sqrt(s.tree().nearest(ray.at(march.t), 1)[0].second) / h << " h");
    } else {
      ++neither;
    }
  }
  MESSAGE(rays << " rays: both " << both << " (agree " << agree << ", worst " << worst << " h), neither " << neither
               << ", only first_hit " << only_first << ", only the march " << only_march);
  CHECK(both > rays / 3);
  CHECK(neither > rays / 10);
  CHECK(agree == both);
  CHECK(only_first == 0);
  // Ray 77 of this seed comes up through the bunny's open base: the implicit function is
  // negative where it enters the balls (the surface closing the hole lies beyond them) and its
  // first zero there is an exit. intersect() drops that exit (CSG); first_hit keeps it.
  CHECK(only_march == 0);
}

TEST_CASE("bunny first_hit is intersect()'s first crossing where intersect() keeps it, over random rays of every kind") {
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
                           << secondary.hits << "/" << secondary.rays << "; lone crossings intersect() drops: outside "
                           << outside.lone << ", limited " << limited.lone << ", from the box " << inner.lone
                           << ", secondary " << secondary.lone);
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
