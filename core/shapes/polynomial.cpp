#include "core/shapes/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss::shapes_detail {

double poly_eval(const double* c, int degree, double x) {
  double v = c[degree];
  for (int i = degree - 1; i >= 0; --i) v = v * x + c[i];
  return v;
}

namespace {

// p(x) and p'(x) by Horner.
void eval_with_derivative(const double* c, int degree, double x, double& p, double& dp) {
  p = c[degree];
  dp = 0;
  for (int i = degree - 1; i >= 0; --i) {
    dp = dp * x + p;
    p = p * x + c[i];
  }
}

// The sign change of p inside [a, b], where (p(a) > 0) != (p(b) > 0) and p is monotonic.
// Newton steps while they stay in the bracket and shrink fast enough, bisection otherwise
// (the safeguard of Numerical Recipes' rtsafe, written afresh); the bracket always holds the
// sign change, so the result is never worse than bisection's.
// Stops when the step or the bracket is below `tol` (0: full double precision).
double refine(const double* c, int degree, double a, double b, double tol) {
  const bool a_pos = poly_eval(c, degree, a) > 0;
  tol = std::max(tol, 2 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b)));
  double dx_old = b - a, dx = dx_old;
  double x = 0.5 * (a + b);
  double p, dp;
  eval_with_derivative(c, degree, x, p, dp);
  for (int it = 0; it < 200; ++it) {
    if (p == 0) return x;
    if ((p > 0) == a_pos) a = x;
    else b = x;
    const bool newton_leaves = ((x - b) * dp - p) * ((x - a) * dp - p) >= 0;
    const bool newton_slow = std::abs(2 * p) > std::abs(dx_old * dp);
    dx_old = dx;
    if (newton_leaves || newton_slow) {
      dx = 0.5 * (b - a);
      x = a + dx;
    } else {
      dx = p / dp;
      x -= dx;
    }
    if (std::abs(dx) <= tol || b - a <= tol) return x;
    eval_with_derivative(c, degree, x, p, dp);
  }
  return x;
}

int quadratic_roots(double c0, double c1, double c2, double lo, double hi, double* roots) {
  int n = 0;
  if (c2 == 0) {
    if (c1 == 0) return 0;
    const double r = -c0 / c1;
    if (r > lo && r < hi) roots[n++] = r;
    return n;
  }
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (disc < 0) return 0;
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  double r0 = q / c2, r1 = q != 0 ? c0 / q : r0;
  if (r0 > r1) std::swap(r0, r1);
  if (r0 > lo && r0 < hi) roots[n++] = r0;
  if (r1 > lo && r1 < hi) roots[n++] = r1;
  return n;
}

}  // namespace

namespace {

int roots_to(const double* c, int degree, double lo, double hi, double tol, double* roots) {
  while (degree > 0 && c[degree] == 0) --degree;
  if (degree <= 0 || !(lo < hi)) return 0;
  if (degree <= 2) return quadratic_roots(c[0], c[1], degree == 2 ? c[2] : 0, lo, hi, roots);

  // The critical points need no full precision: they only split [lo, hi]. If one is off by
  // the tolerance, a root pair within that distance of it (a near-tangent) may be missed, but
  // the sign-change count of every piece keeps its parity, so pairs are never split.
  double d[kMaxDegree];
  for (int i = 0; i < degree; ++i) d[i] = (i + 1) * c[i + 1];
  double ends[kMaxDegree + 1];
  ends[0] = lo;
  const int crit = roots_to(d, degree - 1, lo, hi, 1e-9 * (hi - lo), ends + 1);
  ends[crit + 1] = hi;

  int n = 0;
  bool prev_pos = poly_eval(c, degree, lo) > 0;
  for (int i = 0; i < crit + 1; ++i) {
    const bool pos = poly_eval(c, degree, ends[i + 1]) > 0;
    if (pos != prev_pos) roots[n++] = refine(c, degree, ends[i], ends[i + 1], tol);
    prev_pos = pos;
  }
  return n;
}

}  // namespace

int real_roots(const double* c, int degree, double lo, double hi, double* roots) {
  return roots_to(c, degree, lo, hi, 0, roots);
}

}  // namespace pss::shapes_detail
