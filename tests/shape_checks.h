// Property checks shared by the shape tests: run a kernel, and check a random ray's crossing
// list against the shape's own inside() test, its normals and its bounds.
#pragma once

#include <doctest/doctest.h>

#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/shape.h"
#include "core/shape_args.h"

namespace pss::test {

struct Hits {
  bool inside = false;
  std::vector<LocalCrossing> x;
};

inline Hits run(const Shape& s, const Ray& r, double tmin = 0, double tmax = kInfinity) {
  ThreadContext ctx;
  Hits h;
  h.inside = s.intersect(r, tmin, tmax, h.x, ctx);
  return h;
}

inline Ray ray(const Vec3& o, const Vec3& d) { return {o, d}; }

// ShapeArgs with values set by index / keyword, for the factory overloads.
class TestArgs final : public ShapeArgs {
 public:
  std::map<int, double> numbers;
  std::map<int, Vec3> vectors;
  std::map<std::string, double> keywords;
  std::vector<std::string> flags;

  double number(int i) const override { return numbers.at(i); }
  Vec3 vector(int i) const override { return vectors.at(i); }
  std::string string(int) const override { throw ShapeError("no string"); }
  std::map<int, std::vector<double>> lists;
  std::vector<double> coefficients(int i) const override { return lists.at(i); }
  bool flag(const std::string& k) const override {
    for (const auto& f : flags)
      if (f == k) return true;
    return false;
  }
  std::optional<double> keyword_number(const std::string& k) const override {
    auto it = keywords.find(k);
    if (it == keywords.end()) return std::nullopt;
    return it->second;
  }
  std::optional<std::string> keyword_word(const std::string&) const override { return std::nullopt; }
  std::string resolve_path(const std::string& p) const override { return p; }
  void warn(const std::string&) const override {}
};

struct PropertyOptions {
  int rays = 20000;
  bool closed = true;        // crossings alternate and agree with inside()
  double scale = 1;          // size of the shape, for tolerances
  AABB region;               // where ray origins are drawn (default: bounds grown by 50%)
  uint64_t seed = 12345;
};

// Counters so a test can also assert that the random rays exercised something.
struct PropertyStats {
  int crossings = 0;
  int starts_inside = 0;
  int samples_checked = 0;
};

// Where random ray origins and targets are drawn: opt.region, or the shape's bounds grown by
// half their size on every side.
inline AABB sampling_region(const Shape& s, const PropertyOptions& opt) {
  if (!opt.region.empty()) return opt.region;
  AABB region = s.bounds();
  const Vec3 grow = 0.5 * (region.hi - region.lo);
  region.lo -= grow;
  region.hi += grow;
  return region;
}

inline PropertyStats check_random_rays(const Shape& s, PropertyOptions opt) {
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  const AABB region = sampling_region(s, opt);
  const AABB b = s.bounds();
  const double tol = 1e-7 * opt.scale;
  PropertyStats st;
  for (int i = 0; i < opt.rays; ++i) {
    Ray r;
    for (int a = 0; a < 3; ++a) r.origin[a] = region.lo[a] + u01(rng) * (region.hi[a] - region.lo[a]);
    r.dir = Vec3(gauss(rng), gauss(rng), gauss(rng));
    r.dir *= std::pow(10.0, 2 * u01(rng) - 1) / r.dir.norm();  // |dir| in [0.1, 10]
    if (i % 7 == 0) r.dir[i % 3] = 0;  // axis-parallel rays exercise the d == 0 paths
    const double span = 4 * opt.scale / r.dir.norm();  // t range that crosses the region
    const double tmin = (i % 3 == 0) ? 0.0 : -span * u01(rng);
    const double tmax = (i % 4 == 0) ? kInfinity : tmin + 2 * span * u01(rng);
    const Hits h = run(s, r, tmin, tmax);
    INFO("ray ", i, " origin ", r.origin.transpose(), " dir ", r.dir.transpose(), " tmin ", tmin,
         " tmax ", tmax);
    st.crossings += static_cast<int>(h.x.size());
    st.starts_inside += h.inside;
    // Random starts are never within rounding distance of the surface, so both must agree.
    if (opt.closed) REQUIRE(h.inside == s.inside(r.at(tmin)));
    bool state = h.inside;
    for (size_t k = 0; k < h.x.size(); ++k) {
      const LocalCrossing& c = h.x[k];
      REQUIRE(c.t > tmin);
      REQUIRE(c.t < tmax);
      if (k > 0) REQUIRE(c.t >= h.x[k - 1].t);
      REQUIRE(c.normal.allFinite());
      REQUIRE(c.normal.norm() > 0);
      const Vec3 p = r.at(c.t);
      const Vec3 n = c.normal.normalized();
      // The hit lies on the surface: just inside along -n, just outside along +n.
      const double eps = 1e-5 * opt.scale;
      CHECK(s.inside(p - eps * n));
      CHECK(!s.inside(p + eps * n));
      if (std::abs(n.dot(r.dir.normalized())) > 1e-9) CHECK(c.entering == (n.dot(r.dir) < 0));
      if (b.is_finite()) {
        CHECK((p.array() >= b.lo.array() - tol).all());
        CHECK((p.array() <= b.hi.array() + tol).all());
      }
      if (opt.closed) {
        REQUIRE(c.entering == !state);
        state = c.entering;
      }
    }
    if (!opt.closed) continue;
    // The inside state between crossings equals inside() at random points of the ray.
    const double t_hi = std::isfinite(tmax) ? tmax : tmin + 2 * span;
    for (int k = 0; k < 8; ++k) {
      const double t = tmin + u01(rng) * (t_hi - tmin);
      bool near = std::abs(t - tmin) < 1e-6 * span;
      bool expect = h.inside;
      for (const LocalCrossing& c : h.x) {
        if (std::abs(t - c.t) < 1e-6 * span) near = true;
        if (c.t < t) expect = c.entering;
      }
      if (near) continue;
      ++st.samples_checked;
      CHECK_MESSAGE(s.inside(r.at(t)) == expect, "t = ", t);
    }
  }
  return st;
}

// From every crossing of random rays, a ray continuing from the hit point must not find that
// hit again, and must start on the side the crossing went to.
inline int check_reintersection(const Shape& s, PropertyOptions opt) {
  std::mt19937_64 rng(opt.seed + 1);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  const AABB region = sampling_region(s, opt);
  int checked = 0;
  for (int i = 0; i < opt.rays; ++i) {
    Ray r;
    for (int a = 0; a < 3; ++a) r.origin[a] = region.lo[a] + u01(rng) * (region.hi[a] - region.lo[a]);
    r.dir = Vec3(gauss(rng), gauss(rng), gauss(rng));
    r.dir *= std::pow(10.0, 2 * u01(rng) - 1) / r.dir.norm();
    const Hits h = run(s, r, 0, kInfinity);
    for (size_t k = 0; k < h.x.size(); ++k) {
      const LocalCrossing& c = h.x[k];
      const Ray r2{r.at(c.t), r.dir};
      const double tmin = 1e-6 * std::max(1.0, r2.origin.norm()) / r.dir.norm();
      // Gap to the next crossing of the first ray; a span shorter than tmin (a ray clipping
      // an edge) is legitimately skipped by the second ray, so such hits are not checked.
      const double gap = k + 1 < h.x.size() ? h.x[k + 1].t - c.t : kInfinity;
      if (gap < 10 * tmin) continue;
      const Hits h2 = run(s, r2, tmin, kInfinity);
      INFO("ray ", i, " origin ", r.origin.transpose(), " dir ", r.dir.transpose(), " t ", c.t);
      if (!h2.x.empty()) CHECK(h2.x.front().t > 0.5 * gap);  // not the same hit again
      if (opt.closed) CHECK(h2.inside == c.entering);
      ++checked;
    }
  }
  return checked;
}

}  // namespace pss::test
