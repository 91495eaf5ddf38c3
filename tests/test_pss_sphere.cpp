// The paper's experiment (Adamson & Alexa 2003, section 6): the vertices of a subdivided
// icosahedron on the unit sphere, radial normals, random rays, epsilon 1e-13 absolute.
#include <doctest/doctest.h>

#include <optional>
#include <random>
#include <string>

#include "core/pss/point_set_shape.h"
#include "tests/pss_oracle.h"
#include "tests/pss_test_clouds.h"

using namespace pss;

namespace {

// Measured bounds (Gaussian, cutoff 3, h = the default rule = 0.0897 on level 5, 8000 hits):
// the MLS sphere lies 1.54e-5 to 1.66e-5 inside the unit sphere (a bias of the operator, not an
// iteration error); hit normals are within 2.9e-5 rad of radial: the weighted plane tilts by
// up to 3e-3 rad on the icosphere's uneven sampling and a quadratic over a tilted plane
// follows the sphere's slope only to that order. APSS fits spheres exactly.
constexpr double kRadiusBound = 2e-5;
constexpr double kNormalAngle = 5e-5;

const PointSetShape& ico_shape(ProjectionKind kind = ProjectionKind::mls) {
  static std::unique_ptr<PointSetShape> shapes[2];
  auto& s = shapes[kind == ProjectionKind::mls ? 0 : 1];
  if (!s) {
    PointCloud cloud = test::icosphere(5);
    PointKdTree tree(cloud.points);
    PssParams p;
    p.h = default_feature_size(tree);
    p.epsilon = 1e-13;
    p.projection = kind;
    s = std::make_unique<PointSetShape>(std::move(cloud), p);
  }
  return *s;
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

// A ray from radius 3 towards a random point of the ball of radius `aim`.
Ray random_ray(std::mt19937& rng, double aim) {
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 o = 3 * random_unit(rng);
  const Vec3 target = aim * std::cbrt(u(rng)) * random_unit(rng);
  return {o, (target - o).normalized()};
}

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

TEST_CASE("icosphere level 5 has 10242 points and the default h is 2.5 x spacing") {
  const auto& s = ico_shape();
  CHECK(s.cloud().points.size() == 10242);
  CHECK(s.params().h == doctest::Approx(2.5 * s.tree().mean_spacing()));
  CHECK(s.params().h > 0.08);
  CHECK(s.params().h < 0.095);
}

TEST_CASE("random rays: two crossings, on the sphere, radial normals, <= 3 projections per hit") {
  for (auto kind : {ProjectionKind::mls, ProjectionKind::apss}) {
    CAPTURE(static_cast<int>(kind));
    const auto& s = ico_shape(kind);
    std::mt19937 rng(42);
    ThreadContext ctx;
    std::vector<LocalCrossing> out;
    double worst_r = 0, worst_a = 0;
    int bad = 0;
    for (int i = 0; i < 4000; ++i) {
      const Ray ray = random_ray(rng, 0.95);
      out.clear();
      const bool inside = s.intersect(ray, 0, kInfinity, out, ctx);
      CHECK_FALSE(inside);
      if (out.size() != 2 || !out[0].entering || out[1].entering) {
        ++bad;
        continue;
      }
      for (const auto& c : out) {
        const Vec3 p = ray.at(c.t);
        worst_r = std::max(worst_r, std::abs(p.norm() - 1));
        worst_a = std::max(worst_a, angle(c.normal, p));
      }
    }
    CHECK(bad == 0);
    const TraceStats& st = ctx.stats;
    CHECK(st.pss_non_converged == 0);
    CHECK(st.pss_hits == 8000);
    const double mean = double(st.pss_projections) / double(st.pss_hits);
    std::string histogram;
    for (int k = 1; k < TraceStats::kProjHistogram; ++k)
      histogram += ' ' + std::to_string(k) + ':' + std::to_string(st.pss_projections_per_hit[size_t(k)]);
    MESSAGE("projections per hit " << mean << " (histogram" << histogram << "), max |r-1| " << worst_r
                                   << ", max normal angle " << worst_a << ", cache hits " << st.pss_cache_hits
                                   << " misses " << st.pss_cache_misses);
    CHECK(mean <= 3.0);
    // The paper's claim per hit, not only on average: measured 2: 594, 3: 7,406, none more.
    uint64_t over3 = 0;
    for (int k = 4; k < TraceStats::kProjHistogram; ++k) over3 += st.pss_projections_per_hit[size_t(k)];
    CHECK(over3 == 0);
    if (kind == ProjectionKind::mls) {
      CHECK(worst_r < kRadiusBound);
      CHECK(worst_a < kNormalAngle);
    } else {
      CHECK(worst_r < 1e-9);
      CHECK(worst_a < 1e-9);
    }
  }
}

TEST_CASE("every hit reaches epsilon: the projection at the hit point moves it by < 1e-13") {
  const auto& s = ico_shape();
  std::mt19937 rng(3);
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    const Ray ray = random_ray(rng, 0.9);
    out.clear();
    s.intersect(ray, 0, kInfinity, out, ctx);
    for (const auto& c : out) worst = std::max(worst, (s.projector().project(ray.at(c.t)) - ray.at(c.t)).norm());
  }
  CHECK(worst < 1e-13);
}

TEST_CASE("rays that miss, start inside, are cut short, or have a long direction") {
  const auto& s = ico_shape();
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  std::mt19937 rng(5);
  SUBCASE("a ray passing at distance 1.2 finds nothing") {
    CHECK_FALSE(s.intersect({Vec3(-3, 1.2, 0), Vec3(1, 0, 0)}, 0, kInfinity, out, ctx));
    CHECK(out.empty());
  }
  SUBCASE("rays starting inside report inside_at_start and one exit") {
    for (int i = 0; i < 500; ++i) {
      std::uniform_real_distribution<double> u(0, 0.9);
      const Ray ray{u(rng) * random_unit(rng), random_unit(rng)};
      out.clear();
      CHECK(s.intersect(ray, 0, kInfinity, out, ctx));
      REQUIRE(out.size() == 1);
      CHECK_FALSE(out[0].entering);
      CHECK(std::abs(ray.at(out[0].t).norm() - 1) < kRadiusBound);
    }
  }
  SUBCASE("tmin and tmax clip the list; the start state follows tmin") {
    const Ray ray{Vec3(-3, 0.1, 0.2), Vec3(1, 0, 0)};
    out.clear();
    CHECK_FALSE(s.intersect(ray, 0, 2.5, out, ctx));  // entry only
    REQUIRE(out.size() == 1);
    CHECK(out[0].entering);
    out.clear();
    CHECK(s.intersect(ray, 2.5, 3.5, out, ctx));  // inside all along: no crossing
    CHECK(out.empty());
    out.clear();
    CHECK(s.intersect(ray, 2.5, 10, out, ctx));  // exit only
    REQUIRE(out.size() == 1);
    CHECK_FALSE(out[0].entering);
  }
  SUBCASE("an unnormalised direction scales t") {
    const Ray unit{Vec3(0.1, -3, 0.05), Vec3(0, 1, 0)}, longer{unit.origin, 4.0 * unit.dir};
    std::vector<LocalCrossing> a, b;
    s.intersect(unit, 0, kInfinity, a, ctx);
    s.intersect(longer, 0, kInfinity, b, ctx);
    REQUIRE(a.size() == 2);
    REQUIRE(b.size() == 2);
    for (int i = 0; i < 2; ++i) CHECK(b[i].t * 4 == doctest::Approx(a[i].t).epsilon(1e-12));
  }
}

TEST_CASE("inside() agrees with the analytic sphere and with the sign of the MLS implicit function") {
  const auto& s = ico_shape();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (std::abs(p.norm() - 1) < 1e-3) continue;
    CHECK(s.inside(p) == (p.norm() < 1));
    ++checked;
  }
  CHECK(checked > 300);
  // Near the surface (the MLS sphere lies 1.6e-5 inside the unit sphere, see kRadiusBound),
  // inside() follows the implicit function's sign, which follows the sphere.
  std::uniform_real_distribution<double> d(2e-4, 0.3 * s.params().h);
  int near_checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double offset = (i % 2 ? 1 : -1) * d(rng);
    const Vec3 p = (1 + offset) * random_unit(rng);
    const std::optional<bool> oracle = test::implicit_inside(s, p, 1e-6);
    REQUIRE(oracle.has_value());
    CHECK(*oracle == (offset < 0));
    CHECK(s.inside(p) == *oracle);
    ++near_checked;
  }
  CHECK(near_checked == 300);
}

TEST_CASE("crossings along random rays alternate and bound spans that are inside the sphere") {
  const auto& s = ico_shape();
  std::mt19937 rng(13);
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  for (int i = 0; i < 100; ++i) {
    const Ray ray = random_ray(rng, 0.9);
    out.clear();
    bool state = s.intersect(ray, 0, kInfinity, out, ctx);
    double prev = 0;
    for (size_t k = 0; k <= out.size(); ++k) {
      const double next = k < out.size() ? out[k].t : prev + 1;
      CHECK((ray.at(0.5 * (prev + next)).norm() < 1) == state);  // the analytic sphere
      if (k < out.size()) {
        CHECK(out[k].entering == !state);  // alternation
        state = out[k].entering;
        prev = next;
      }
    }
  }
}

TEST_CASE("occluded: segments through, inside and outside the sphere") {
  const auto& s = ico_shape();
  ThreadContext ctx;
  CHECK(s.occluded({Vec3(-3, 0.2, 0.1), Vec3(1, 0, 0)}, 0, 10, ctx));
  CHECK(s.occluded({Vec3(-3, 0.2, 0.1), Vec3(1, 0, 0)}, 2.5, 10, ctx));        // exit only
  CHECK_FALSE(s.occluded({Vec3(-3, 0.2, 0.1), Vec3(1, 0, 0)}, 2.5, 3.5, ctx)); // wholly inside
  CHECK_FALSE(s.occluded({Vec3(-3, 0.2, 0.1), Vec3(1, 0, 0)}, 0, 1.5, ctx));   // stops short
  CHECK_FALSE(s.occluded({Vec3(-3, 1.2, 0.1), Vec3(1, 0, 0)}, 0, 10, ctx));    // passes by
  std::mt19937 rng(9);
  int hits = 0;
  for (int i = 0; i < 300; ++i)
    if (s.occluded(random_ray(rng, 0.95), 0, kInfinity, ctx)) ++hits;
  CHECK(hits == 300);
}

TEST_CASE("rays starting on the surface: their start crossing is not reported, the far side is") {
  const auto& s = ico_shape();
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  const Ray primary{Vec3(-3, 0.2, 0.1), Vec3(1, 0, 0)};
  REQUIRE_FALSE(s.intersect(primary, 0, kInfinity, out, ctx));
  REQUIRE(out.size() == 2);
  const Vec3 p = primary.at(out[0].t), n = out[0].normal;
  Crossing entry;
  entry.local_normal = n;
  for (bool says_so : {true, false}) {
    CAPTURE(says_so);
    // A shadow ray leaving the sphere: nothing in the way. A ray that says it leaves the entry
    // crossing costs no projection; one that does not is found on the surface by a probe.
    const Crossing* leaves = says_so ? &entry : nullptr;
    const uint64_t before = ctx.stats.pss_projections;
    CHECK_FALSE(s.occluded({p, n, leaves}, 1e-9, kInfinity, ctx));
    CHECK(ctx.stats.pss_projections - before == (says_so ? 0u : 1u));
    // A refracted ray into the sphere: it starts inside and meets only the far side.
    out.clear();
    CHECK(s.intersect({p, (Vec3(1, 0.1, 0) - 0.3 * n).normalized(), leaves}, 1e-9, kInfinity, out, ctx));
    REQUIRE(out.size() == 1);
    CHECK_FALSE(out[0].entering);
    CHECK(std::abs(Vec3(p + out[0].t * (Vec3(1, 0.1, 0) - 0.3 * n).normalized()).norm() - 1) < 1e-4);
  }
}
