// crackle (Voronoi distances over POV-Ray's feature points, one per unit cube: form, metric,
// offset, solid), cells (POV-Ray's value per unit cube; both crackle_points.h) and facets (normal only: the normal tilted
// per crackle cell).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/texture/noise.h"
#include "core/texture/patterns/cell_hash.h"
#include "core/texture/patterns/crackle_points.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

// facets' tilt per unit of bump amount, fitted to the spread of POV-Ray's lit-plane render
// (tests/test_texture_patterns_normals.cpp).
constexpr double kFacetsGain = 1.54;

// The metric of crackle: |v|_m with the offset as a fourth coordinate (measured:
// (sum |v_i|^m + offset^m)^(1/m), offset^m keeping its sign for odd m; metric 1 and 2 exact).
// Points are ranked by the sum before the root, which orders them the same way.
class Metric {
 public:
  Metric(double metric, double offset)
      : m_(metric), offset_term_(metric == 1 ? offset : metric == 2 ? offset * offset : std::pow(offset, metric)) {}
  double sum(const Vec3& v) const {
    if (m_ == 2) return v.squaredNorm() + offset_term_;
    const Vec3 a = v.cwiseAbs();
    if (m_ == 1) return a.sum() + offset_term_;
    return std::pow(a.x(), m_) + std::pow(a.y(), m_) + std::pow(a.z(), m_) + offset_term_;
  }
  double distance(double sum) const {
    if (m_ == 2) return std::sqrt(sum);
    if (m_ == 1) return sum;
    return std::pow(sum, 1 / m_);
  }

 private:
  double m_, offset_term_;
};

// The closest `count` (1 to 3) feature points, by their metric sums.
struct Nearest {
  int count;
  double sum[3] = {kInfinity, kInfinity, kInfinity};
  Vec3 point = Vec3::Zero();  // the closest feature point
  explicit Nearest(int n) : count(n) {}
  double worst() const { return sum[count - 1]; }
  void add(double s, const Vec3& pt) {
    if (s >= worst()) return;
    int at = count - 1;
    while (at > 0 && s < sum[at - 1]) sum[at] = sum[at - 1], --at;
    sum[at] = s;
    if (at == 0) point = pt;
  }
};

// Gap from coordinate c to the unit interval [i, i + 1] (0 inside).
double gap(double c, int64_t i) { return std::max({0.0, double(i) - c, c - double(i + 1)}); }

// The nearest feature points among the 5 x 5 x 5 cubes around p, as POV-Ray searches
// (measured: the second and third distances need the cubes two away; none farther was
// seen). The 27 nearest cubes come first, so most of the outer 98 are pruned by their gap.
Nearest nearest_points(const Vec3& p, const Metric& metric, int count) {
  Nearest n(count);
  const int64_t c[3] = {cell_of(p.x()), cell_of(p.y()), cell_of(p.z())};
  for (int ring = 1; ring <= 2; ++ring)
    for (int64_t i = c[0] - ring; i <= c[0] + ring; ++i)
      for (int64_t j = c[1] - ring; j <= c[1] + ring; ++j)
        for (int64_t k = c[2] - ring; k <= c[2] + ring; ++k) {
          const int64_t reach = std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])});
          if (ring == 2 && reach < 2) continue;  // seen in the first ring
          if (reach == 2 && metric.sum(Vec3(gap(p.x(), i), gap(p.y(), j), gap(p.z(), k))) >= n.worst()) continue;
          const Vec3 pt = crackle::feature_point(i, j, k);
          n.add(metric.sum(pt - p), pt);
        }
  return n;
}

int distances_needed(const Vec3& form) {
  if (form.z() != 0) return 3;
  return form.y() != 0 ? 2 : 1;
}

class Crackle final : public PatternFunction {
 public:
  Crackle(const Vec3& form, double metric, double offset, bool solid)
      : form_(form), metric_(metric, offset), solid_(solid), count_(solid ? 1 : distances_needed(form)) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    const Nearest n = nearest_points(p, metric_, count_);
    if (solid_) return noise::noise(n.point, m.noise_generator);
    double v = 0;
    for (int i = 0; i < count_; ++i) v += form_[i] * metric_.distance(n.sum[i]);
    return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;  // a negative root's NaN reads 0
  }

 private:
  Vec3 form_;
  Metric metric_;
  bool solid_;
  int count_;
};

class Cells final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return crackle::cell_value(cell_of(p.x()), cell_of(p.y()), cell_of(p.z()));
  }
};

// facets: each crackle cell a flat facet, its normal the surface normal tilted by a random
// direction of the cell (coords: the cell size).
// n and the tilt are in pattern space; Normal::perturb carries the result to world space.
class Facets final : public PatternFunction {
 public:
  explicit Facets(double coords) : coords_(coords > 0 ? coords : 1) {}
  double value(const Vec3&, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return 0;
  }
  bool perturb_normal(const Vec3& p, const PatternModifiers&, double amount, Vec3& n,
                      ThreadContext&) const override {
    const Nearest near = nearest_points(p / coords_, Metric(2, 0), 1);
    const Vec3 c = near.point;
    const int64_t i = cell_of(c.x()), j = cell_of(c.y()), k = cell_of(c.z());
    const Vec3 tilt(cell_random(i, j, k, 4) - 0.5, cell_random(i, j, k, 5) - 0.5, cell_random(i, j, k, 6) - 0.5);
    const Vec3 out = n + kFacetsGain * amount * tilt;
    if (out.squaredNorm() > 0) n = out.normalized();
    return true;
  }

 private:
  double coords_;
};

}  // namespace

std::shared_ptr<const PatternFunction> make_crackle(const PatternArgs& a) {
  const double metric = a.number("metric", 2);
  if (!(metric > 0)) throw PatternError("crackle metric must be greater than 0");
  return std::make_shared<Crackle>(a.vector("form", Vec3(-1, 1, 0)), metric, a.number("offset", 0), a.has("solid"));
}
std::shared_ptr<const PatternFunction> make_cells(const PatternArgs&) { return std::make_shared<Cells>(); }
std::shared_ptr<const PatternFunction> make_facets(const PatternArgs& a) {
  return std::make_shared<Facets>(a.number("coords", a.number("size", 1)));
}

}  // namespace pss
