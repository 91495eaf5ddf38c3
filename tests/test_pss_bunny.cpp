// The acceptance checks on real data: the Stanford bunny (samples/data/bunny.ply,
// 35,947 points with normals) at h = 0.0025 (2.5 x its mean spacing), default settings (the
// paper's Gaussian MLS, epsilon 1e-6 h). Sizes are kept small for the sanitizer build.
#include <doctest/doctest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <sstream>

#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "core/pss/point_set_shape.h"
#include "tests/pss_front_view.h"
#include "tests/pss_oracle.h"
#include "tests/test_support.h"

using namespace pss;

namespace {

const PointSetShape& bunny() {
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

AABB cloud_box(const PointSetShape& s) {
  AABB box;
  for (const Vec3& q : s.cloud().points) box.extend(q);
  return box;
}

// Distance from a point to its own projection (fresh neighbours, no warm start).
double residual(const PointSetShape& s, const Vec3& x) { return (s.projector().project(x) - x).norm(); }

bool alternates(const std::vector<LocalCrossing>& out, bool inside) {
  for (const LocalCrossing& c : out) {
    if (c.entering == inside) return false;
    inside = c.entering;
  }
  return !inside;
}

}  // namespace

TEST_CASE("bunny primary rays: every hit within 1e-6 h of its projection, no pinholes") {
  const PointSetShape& s = bunny();
  const double h = s.params().h, eps = s.params().eps();
  CHECK(eps == doctest::Approx(1e-6 * h));
  // Orthographic view down -z, the bunny's height filling 70% of a 120 x 90 grid.
  const int width = 120, height = 90;
  const test::FrontView view(cloud_box(s), h, width, height);
  std::vector<uint8_t> hit(size_t(width) * size_t(height));
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  int over = 0, not_alternating = 0, crossings = 0;
  double worst = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Ray ray = view.ray(x, y);
      out.clear();
      CHECK_FALSE(s.intersect(ray, 0, kInfinity, out, ctx));
      hit[size_t(y) * size_t(width) + size_t(x)] = !out.empty();
      if (!alternates(out, false)) ++not_alternating;
      for (const LocalCrossing& cr : out) {
        const double d = residual(s, ray.at(cr.t));
        worst = std::max(worst, d);
        if (d > eps) ++over;
        ++crossings;
      }
    }
  int hits = 0;
  for (uint8_t v : hit) hits += v;
  const size_t pinholes = test::pinholes(hit, width, height).size();
  const TraceStats& st = ctx.stats;
  const double mean = double(st.pss_projections) / double(st.pss_hits);
  std::ostringstream histogram;
  for (int k = 0; k < TraceStats::kProjHistogram; ++k) histogram << ' ' << k << ':' << st.pss_projections_per_hit[size_t(k)];
  MESSAGE("bunny 120x90: pixels hit " << hits << ", crossings " << crossings << ", worst residual " << worst / h
                                      << " h, projections per hit " << mean << " (histogram" << histogram.str()
                                      << "), non-converged balls " << st.pss_non_converged);
  CHECK(hits > 2000);  // the bunny covers about a fifth of the grid
  CHECK(over == 0);
  CHECK(not_alternating == 0);
  CHECK(pinholes == 0);
  // Every projection counts, including those of balls that gave no hit (see intersector.h).
  // Measured 2.26 here (2.29 at 640 x 480): the polynomials carry the MLS surface's own
  // slope (mls_projection.cpp), so most hits converge on the second projection.
  CHECK(mean <= 3.0);
}

TEST_CASE("bunny mean projections per hit <= 3 at 1e-6 h, over a grid of the whole box") {
  const PointSetShape& s = bunny();
  const AABB box = cloud_box(s);
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const Vec3 o(box.lo.x() + (x + 0.5) / 40 * (box.hi.x() - box.lo.x()),
                   box.lo.y() + (y + 0.5) / 40 * (box.hi.y() - box.lo.y()), box.hi.z() + 0.01);
      out.clear();
      s.intersect({o, Vec3(0, 0, -1)}, 0, kInfinity, out, ctx);
    }
  REQUIRE(ctx.stats.pss_hits > 0);
  const double mean = double(ctx.stats.pss_projections) / double(ctx.stats.pss_hits);
  MESSAGE("bunny 40x40 over the box: projections per hit " << mean);
  CHECK(mean <= 3.0);
}

TEST_CASE("bunny random rays: crossings alternate; inside() and the spans follow the implicit function") {
  const PointSetShape& s = bunny();
  const AABB box = cloud_box(s);
  const Vec3 c = box.center(), ext = box.hi - box.lo;
  const double r = 0.5 * ext.norm() + 0.05, h = s.params().h;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  int bad_order = 0, bad_span = 0, bad_inside = 0, bad_middle = 0, with_hits = 0, probes = 0, middles = 0,
      far_middles = 0;
  for (int i = 0; i < 2000; ++i) {
    // From a sphere around the box towards a random point of the box.
    const Vec3 o = c + r * Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 target = box.lo + Vec3(u(rng) * ext.x(), u(rng) * ext.y(), u(rng) * ext.z());
    const Ray ray{o, (target - o).normalized()};
    out.clear();
    CHECK_FALSE(s.intersect(ray, 0, kInfinity, out, ctx));
    if (!alternates(out, false)) {
      ++bad_order;
      continue;
    }
    if (out.empty()) continue;
    ++with_hits;
    // Just before and just after each crossing (a quarter h, or a third of a thinner gap),
    // where the implicit function is defined: its sign and the state the crossing list gives
    // must agree, and so must inside(). Points too near the surface for a trusted sign are
    // skipped. (inside() itself answers by that sign within 0.75 h of the surface, so it is
    // checked against the crossing list, an independent answer: roots along another ray.)
    for (size_t k = 0; k < out.size(); ++k) {
      const double gap_before = k == 0 ? kInfinity : out[k].t - out[k - 1].t;
      const double gap_after = k + 1 == out.size() ? kInfinity : out[k + 1].t - out[k].t;
      for (const int side : {-1, 1}) {
        const double step = std::min(0.25 * h, (side < 0 ? gap_before : gap_after) / 3);
        const Vec3 p = ray.at(out[k].t + side * step);
        const std::optional<bool> oracle = test::implicit_inside(s, p, 1e-2 * h);
        if (!oracle) continue;
        ++probes;
        const bool listed = side < 0 ? !out[k].entering : out[k].entering;
        if (listed != *oracle) ++bad_span;
        if (s.inside(p) != listed) {
          ++bad_inside;
          MESSAGE("inside() is " << !listed << " at " << p.transpose() << ", implicit function "
                                 << s.projector().fit(p).offset / h << " h");
        }
      }
    }
    // Halfway between consecutive crossings: the state the list gives there. Where the gap
    // is wide this is far from the surface, where inside() answers by its own rays.
    for (size_t k = 0; k + 1 < out.size(); ++k) {
      const Vec3 p = ray.at(0.5 * (out[k].t + out[k + 1].t));
      ++middles;
      const LocalSurface f = s.projector().fit(p);
      far_middles += !f.valid() || std::abs(f.offset) >= 0.75 * h;
      if (s.inside(p) != out[k].entering) {
        ++bad_middle;
        MESSAGE("inside() is " << !out[k].entering << " halfway at " << p.transpose() << ", implicit function "
                               << (f.valid() ? f.offset / h : kInfinity) << " h");
      }
    }
  }
  MESSAGE("random rays with hits " << with_hits << ", implicit-function probes " << probes << ", halfway probes "
                                   << middles << " (" << far_middles << " beyond 0.75 h)");
  CHECK(with_hits > 500);
  CHECK(probes > 2 * with_hits);
  CHECK(far_middles > 100);
  CHECK(bad_order == 0);
  CHECK(bad_span == 0);
  CHECK(bad_inside == 0);
  CHECK(bad_middle == 0);
}
