// crackle (Voronoi distances over one random point per unit cube: form, metric, offset,
// solid), cells (a random value per unit cube) and facets (normal only: the normal tilted
// per crackle cell).
#include <cmath>

#include "core/texture/noise.h"
#include "core/texture/patterns/cell_hash.h"
#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

// facets' tilt per unit of bump amount, fitted to the spread of POV-Ray's lit-plane render
// (tests/test_texture_patterns_normals.cpp).
constexpr double kFacetsGain = 1.54;

struct Nearest {
  double d[3] = {kInfinity, kInfinity, kInfinity};
  Vec3 point = Vec3::Zero();  // the closest feature point
  void add(double dist, const Vec3& pt) {
    if (dist < d[0]) {
      d[2] = d[1], d[1] = d[0], d[0] = dist, point = pt;
    } else if (dist < d[1]) {
      d[2] = d[1], d[1] = dist;
    } else if (dist < d[2]) {
      d[2] = dist;
    }
  }
};

double metric_distance(const Vec3& v, double metric) {
  if (metric == 2) return v.norm();
  if (metric == 1) return v.cwiseAbs().sum();
  const Vec3 a = v.cwiseAbs();
  return std::pow(std::pow(a.x(), metric) + std::pow(a.y(), metric) + std::pow(a.z(), metric), 1 / metric);
}

// The three closest feature points among the 27 cubes around p (no cache needed: a point is
// a hash of its cube).
Nearest nearest_points(const Vec3& p, double metric) {
  Nearest n;
  const int64_t ci = cell_of(p.x()), cj = cell_of(p.y()), ck = cell_of(p.z());
  for (int64_t i = ci - 1; i <= ci + 1; ++i)
    for (int64_t j = cj - 1; j <= cj + 1; ++j)
      for (int64_t k = ck - 1; k <= ck + 1; ++k) {
        const Vec3 pt = cell_point(i, j, k);
        n.add(metric_distance(pt - p, metric), pt);
      }
  return n;
}

class Crackle final : public PatternFunction {
 public:
  Crackle(const Vec3& form, double metric, double offset, bool solid)
      : form_(form), metric_(metric), offset_(offset), solid_(solid) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers& m, ThreadContext&) const override {
    const Nearest n = nearest_points(p, metric_);
    if (solid_) return noise::noise(n.point, m.noise_generator);
    const double v = form_.x() * n.d[0] + form_.y() * n.d[1] + form_.z() * n.d[2] + offset_;
    return std::clamp(v, 0.0, 1.0);
  }

 private:
  Vec3 form_;
  double metric_, offset_;
  bool solid_;
};

class Cells final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return cell_random(cell_of(p.x()), cell_of(p.y()), cell_of(p.z()), 3);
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
    const Nearest near = nearest_points(p / coords_, 2);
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
