// crackle (Voronoi distances over POV-Ray's feature points, one per unit cube: form, metric,
// offset, solid), cells (POV-Ray's value per unit cube; both from crackle_points.h) and
// facets (normal only: the normal tilted per crackle cell, by a tilt of our own).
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
  // One coordinate's share of the sum.
  double term(double d) const {
    if (m_ == 2) return d * d;
    return m_ == 1 ? std::fabs(d) : std::pow(std::fabs(d), m_);
  }
  double sum(const Vec3& v) const { return term(v.x()) + term(v.y()) + term(v.z()) + offset_term_; }
  double offset_term() const { return offset_term_; }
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

// The nearest feature points among the 5 x 5 x 5 cubes around p, as POV-Ray searches
// (measured: the second and third distances need the cubes two away; none farther was
// seen). The 27 nearest cubes come first; a cube of the outer ring is skipped when its
// nearest corner is no closer than the worst point kept (per axis: the gap to cube c - 2 is
// f + 1, to c + 2 it is 2 - f, f the fraction of p in its cube).
Nearest nearest_points(const Vec3& p, const Metric& metric, int count) {
  Nearest n(count);
  int64_t c[3];
  double bound[3][5];  // per axis and offset -2..2: the gap's term, 0 within the inner ring
  for (int a = 0; a < 3; ++a) {
    c[a] = cell_of(p[a]);
    const double f = p[a] - double(c[a]);
    bound[a][0] = metric.term(f + 1);
    bound[a][1] = bound[a][2] = bound[a][3] = 0;
    bound[a][4] = metric.term(2 - f);
  }
  const auto visit = [&](int di, int dj, int dk) {
    const Vec3 pt = crackle::feature_point(c[0] + di, c[1] + dj, c[2] + dk);
    n.add(metric.sum(pt - p), pt);
  };
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj)
      for (int dk = -1; dk <= 1; ++dk) visit(di, dj, dk);
  for (int di = -2; di <= 2; ++di)
    for (int dj = -2; dj <= 2; ++dj)
      for (int dk = -2; dk <= 2; ++dk) {
        if (std::abs(di) < 2 && std::abs(dj) < 2 && std::abs(dk) < 2) continue;  // inner ring: done
        const double nearest = bound[0][di + 2] + bound[1][dj + 2] + bound[2][dk + 2] + metric.offset_term();
        if (nearest < n.worst()) visit(di, dj, dk);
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
