// poly { Order, <A1, ... An> }, cubic { <A1 ... A20> }, quartic { <A1 ... A35> }: the surface
// P(x, y, z) = 0 of a polynomial of order 2..35, inside where P < 0 (as quadric). The
// coefficients come in POV-Ray's term order: x's power from Order down to 0, within it y's
// power from what is left down to 0, then z's likewise (order 2: x2 xy xz x y2 yz y z2 z 1).
// Unbounded, like POV-Ray's; `sturm` is accepted: the derivative-cascade root finder already
// brackets every sign change.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/shapes/polynomial.h"
#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

constexpr int kMaxOrder = kMaxDegree;
// Roots beyond this ray parameter (object space) are not looked for: the Fujiwara bound of a
// ray nearly along an asymptotic direction can be astronomically large, and the root finder's
// tolerance for critical points scales with the interval.
constexpr double kFarthest = 1e7;

struct Term {
  int x, y, z;
  double c;
};

// (o + t d)^k for k = 0..order, as coefficient rows ascending in t.
struct AxisPowers {
  std::array<std::array<double, kMaxOrder + 1>, kMaxOrder + 1> row;
  void fill(double o, double d, int order) {
    row[0].fill(0);
    row[0][0] = 1;
    for (int k = 1; k <= order; ++k) {
      row[k][0] = row[k - 1][0] * o;
      for (int i = 1; i < k; ++i) row[k][i] = row[k - 1][i] * o + row[k - 1][i - 1] * d;
      row[k][k] = row[k - 1][k - 1] * d;
    }
  }
};

// A bound on the magnitude of every real root (Fujiwara): 2 max |c_{n-k} / c_n|^(1/k).
double root_bound(const double* c, int degree) {
  double b = 0;
  for (int k = 1; k <= degree; ++k) {
    const double r = std::abs(c[degree - k] / c[degree]);
    b = std::max(b, std::pow(k == degree ? 0.5 * r : r, 1.0 / k));
  }
  return 2 * b;
}

class Poly final : public Shape {
 public:
  Poly(int order, std::vector<Term> terms) : order_(order), terms_(std::move(terms)) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    double c[kMaxOrder + 1];
    const int degree = along_ray(ray, c);
    if (degree < 0) return value(ray.at(tmin)) < 0;  // P is constant along the ray
    // Every root lies within the bound, so P's sign at its ends is the leading term's.
    const double bound = std::min(root_bound(c, degree), kFarthest);
    const double lo = std::min(-bound, tmin), hi = std::min(std::max(bound, tmin), tmax);
    double roots[kMaxOrder];
    const int n = lo < hi ? real_roots(c, degree, lo, hi, roots) : 0;
    // Inside at lo when P(lo) < 0; each root flips the state. Deriving the state at tmin from
    // the same roots keeps the list alternating when tmin sits on the surface.
    bool inside_start = poly_eval(c, degree, lo) < 0;
    int i = 0;
    for (; i < n && roots[i] <= tmin; ++i) inside_start = !inside_start;
    bool state = inside_start;
    for (; i < n && roots[i] < tmax; ++i) {
      state = !state;
      out.push_back({roots[i], gradient(ray.at(roots[i])), state, 0});
    }
    return inside_start;
  }

  bool inside(const Vec3& p) const override { return value(p) < 0; }
  AABB bounds() const override { return AABB::infinite(); }
  const char* name() const override { return "poly"; }

 private:
  int order_;
  std::vector<Term> terms_;  // the non-zero coefficients only

  // P(o + t d) as coefficients ascending in t; returns the degree after dropping leading
  // coefficients lost in rounding, or -1 when P does not vary along the ray.
  int along_ray(const Ray& ray, double* c) const {
    AxisPowers px, py, pz;
    px.fill(ray.origin.x(), ray.dir.x(), order_);
    py.fill(ray.origin.y(), ray.dir.y(), order_);
    pz.fill(ray.origin.z(), ray.dir.z(), order_);
    std::fill(c, c + order_ + 1, 0.0);
    double xy[kMaxOrder + 1];
    for (const Term& t : terms_) {
      std::fill(xy, xy + t.x + t.y + 1, 0.0);
      for (int i = 0; i <= t.x; ++i)
        for (int j = 0; j <= t.y; ++j) xy[i + j] += px.row[t.x][i] * py.row[t.y][j];
      for (int i = 0; i <= t.x + t.y; ++i)
        for (int k = 0; k <= t.z; ++k) c[i + k] += t.c * xy[i] * pz.row[t.z][k];
    }
    double scale = 0;
    for (int i = 0; i <= order_; ++i) scale = std::max(scale, std::abs(c[i]));
    int degree = order_;
    while (degree > 0 && std::abs(c[degree]) <= 1e-13 * scale) --degree;
    return degree == 0 ? -1 : degree;
  }

  static double power(double b, int e) {
    double r = 1;
    for (int i = 0; i < e; ++i) r *= b;
    return r;
  }

  double value(const Vec3& p) const {
    double v = 0;
    for (const Term& t : terms_) v += t.c * power(p.x(), t.x) * power(p.y(), t.y) * power(p.z(), t.z);
    return v;
  }

  Vec3 gradient(const Vec3& p) const {
    Vec3 g = Vec3::Zero();
    for (const Term& t : terms_) {
      const double X = power(p.x(), t.x), Y = power(p.y(), t.y), Z = power(p.z(), t.z);
      if (t.x > 0) g.x() += t.c * t.x * power(p.x(), t.x - 1) * Y * Z;
      if (t.y > 0) g.y() += t.c * t.y * X * power(p.y(), t.y - 1) * Z;
      if (t.z > 0) g.z() += t.c * t.z * X * Y * power(p.z(), t.z - 1);
    }
    return g;
  }
};

}  // namespace

int poly_term_count(int order) { return (order + 1) * (order + 2) * (order + 3) / 6; }

std::unique_ptr<Shape> make_poly(int order, const std::vector<double>& coefficients, const char* keyword) {
  if (order < 2 || order > kMaxOrder)
    fail(keyword, "order must be 2 to " + std::to_string(kMaxOrder) + ", got " + std::to_string(order));
  const int n = poly_term_count(order);
  if (static_cast<int>(coefficients.size()) != n)
    fail(keyword, "order " + std::to_string(order) + " needs " + std::to_string(n) + " coefficients, got " +
                      std::to_string(coefficients.size()));
  std::vector<Term> terms;
  int index = 0;
  for (int x = order; x >= 0; --x)
    for (int y = order - x; y >= 0; --y)
      for (int z = order - x - y; z >= 0; --z) {
        const double c = coefficients[static_cast<size_t>(index++)];
        if (!std::isfinite(c)) fail(keyword, "coefficient " + std::to_string(index) + " is not finite");
        if (c != 0) terms.push_back({x, y, z, c});
      }
  const bool has_variable_term = std::any_of(terms.begin(), terms.end(), [](const Term& t) { return t.x + t.y + t.z > 0; });
  if (!has_variable_term) fail(keyword, "every coefficient of x, y and z is zero (no surface)");
  return std::make_unique<Poly>(order, std::move(terms));
}

std::unique_ptr<Shape> make_poly(const ShapeArgs& args) {
  const double order = args.number(0);
  if (!(order >= 2 && order <= kMaxOrder) || order != std::floor(order))
    fail("poly", "order must be a whole number from 2 to " + std::to_string(kMaxOrder) + ", got " + num(order));
  return make_poly(static_cast<int>(order), args.coefficients(1), "poly");
}

std::unique_ptr<Shape> make_cubic(const ShapeArgs& args) { return make_poly(3, args.coefficients(0), "cubic"); }
std::unique_ptr<Shape> make_quartic(const ShapeArgs& args) { return make_poly(4, args.coefficients(0), "quartic"); }

}  // namespace pss
