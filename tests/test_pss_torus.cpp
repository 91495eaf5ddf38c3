// A torus cloud: up to four crossings per ray, alternating; the spans between them and
// inside() agree with the analytic torus.
#include <doctest/doctest.h>

#include <random>

#include "core/pss/point_set_shape.h"
#include "tests/pss_test_clouds.h"

using namespace pss;

namespace {

constexpr double kR = 1.0, kr = 0.35;

const PointSetShape& torus_shape() {
  static std::unique_ptr<PointSetShape> s;
  if (!s) {
    PointCloud cloud = test::torus(kR, kr, 260, 90);
    PointKdTree tree(cloud.points);
    PssParams p;
    p.h = default_feature_size(tree);
    s = std::make_unique<PointSetShape>(std::move(cloud), p);
  }
  return *s;
}

}  // namespace

TEST_CASE("torus: crossings alternate, lie on the torus; spans and inside() agree with the analytic torus") {
  const auto& s = torus_shape();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  int four = 0;
  double worst = 0;
  for (int i = 0; i < 600; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng) * 0.5), b(u(rng), u(rng), u(rng) * 0.5);
    const Ray ray{a, b - a};
    out.clear();
    bool state = s.intersect(ray, 0, kInfinity, out, ctx);
    CHECK(state == test::inside_torus(a, kR, kr));
    if (out.size() == 4) ++four;
    CHECK(out.size() % 2 == (state ? 1u : 0u));
    double prev = 0;
    for (size_t k = 0; k < out.size(); ++k) {
      CHECK(out[k].entering == !state);
      const Vec3 p = ray.at(out[k].t);
      const double q = std::hypot(p.x(), p.y()) - kR;
      worst = std::max(worst, std::abs(std::hypot(q, p.z()) - kr));
      // Between crossings the state is constant: test the middle of each span.
      const Vec3 mid = ray.at(0.5 * (prev + out[k].t));
      if (std::abs(std::hypot(std::hypot(mid.x(), mid.y()) - kR, mid.z()) - kr) > 2e-3) {
        CHECK(test::inside_torus(mid, kR, kr) == state);
        CHECK(s.inside(mid) == test::inside_torus(mid, kR, kr));
      }
      state = out[k].entering;
      prev = out[k].t;
    }
    CHECK_FALSE(state);  // the ray leaves the torus' box
  }
  MESSAGE("max distance of a crossing from the torus " << worst << ", rays with four crossings " << four);
  CHECK(four > 20);
  CHECK(worst < 1e-3);
  CHECK(ctx.stats.pss_non_converged == 0);
}
